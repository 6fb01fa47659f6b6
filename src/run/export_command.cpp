// `bolt export` (issue 6): kept apart from commands.cpp so that the export path and the build
// path change independently.
#include <unistd.h>

#include <filesystem>
#include <ostream>

#include "bolt/export/csv.hpp"
#include "bolt/export/graphml.hpp"
#include "bolt/omplbridge/planner_data_file.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/storage/roadmap_file.hpp"

namespace bolt
{
namespace
{
/// The output folder must exist and be writable, and the target must not be a folder.
Status checkExportTarget(const std::string &path)
{
    namespace fs = std::filesystem;
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    if (path.empty())
        return Status::error(path, "--out", "is empty");
    if (!fs::is_directory(dir, ec))
        return Status::error(path, "--out", "folder " + dir.string() + " does not exist");
    if (fs::is_directory(p, ec))
        return Status::error(path, "--out", "is a folder");
    if (::access(dir.c_str(), W_OK) != 0)
        return Status::error(path, "--out", "folder " + dir.string() + " is not writable");
    return Status::ok();
}
}  // namespace

int runExport(const ExportCommand &c, std::ostream &out, std::ostream &err)
{
    auto badInput = [&](const Status &s)
    {
        err << "bolt: error: " << s.toString() << "\n";
        return kExitBadInput;
    };
    if (c.format != "ompl" && c.format != "graphml" && c.format != "csv")
        return badInput(Status::error("", "--format", "'" + c.format + "' is not one of ompl, graphml, csv"));
    if (!c.omplSpace.empty() && c.omplSpace != "joints" && c.omplSpace != "real")
        return badInput(Status::error("", "--ompl-space", "'" + c.omplSpace + "' is not one of joints, real"));
    if (!c.omplSpace.empty() && c.format != "ompl")
        return badInput(Status::error("", "--ompl-space", "applies to --format ompl only"));
    std::vector<std::string> targets{c.out};
    if (c.format == "csv")
    {
        const auto [v, e] = csvPaths(c.out);
        targets = {v, e};
    }
    for (const auto &t : targets)
        if (Status s = checkExportTarget(t); !s)
            return badInput(s);
    auto rf = readRoadmapFile(c.file);
    if (!rf)
        return badInput(rf.status());

    Status w;
    if (c.format == "ompl")
    {
        const bool arm = !rf->meta.robotModel.empty();
        const std::string space = c.omplSpace.empty() ? (arm ? "joints" : "real") : c.omplSpace;
        if (space == "real" && rf->roadmap.metric().anyWraps())
            return badInput(Status::error(c.file, "/roadmap/continuous",
                                          "has continuous joints: a real vector space cannot hold them "
                                          "(--ompl-space joints)"));
        std::vector<std::string> names;
        if (space == "joints")
        {
            names = rf->meta.jointNames;
            if (names.empty())
                for (std::size_t i = 0; i < rf->roadmap.dimension(); ++i)
                    names.push_back("column_" + std::to_string(i));
        }
        w = writePlannerDataFile(c.out, rf->roadmap, rf->meta.lower, rf->meta.upper, names);
    }
    else if (c.format == "graphml")
        w = writeGraphml(c.out, *rf);
    else
        w = writeCsv(c.out, *rf);
    if (!w)
    {
        err << "bolt: error: " << w.toString() << "\n";
        return w.field() == "file" ? kExitFailure : kExitBadInput;
    }
    out << "wrote " << targets[0];
    if (targets.size() > 1)
        out << " and " << targets[1];
    out << " (" << rf->roadmap.numVertices() << " vertices, " << rf->roadmap.numEdges() << " edges, " << c.format
        << ")\n";
    return kExitOk;
}
}  // namespace bolt
