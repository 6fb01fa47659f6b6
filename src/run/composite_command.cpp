// Composite roadmaps on the command line (issue 13, 12 joints as two 6-joint roadmaps):
// `bolt compose` packs part roadmaps into one composite file, and the composite half of
// `bolt verify` (spanner/composite.hpp searches the parts' product).
#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>

#include "bolt/eval/arm_verify.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
int runCompose(const ComposeCommand &c, std::ostream &out, std::ostream &err)
{
    using detail::badInput;
    if (c.parts.size() < 2)
        return badInput(err, Status::error("", "parts", "give at least two part roadmap files"));
    auto job = loadJob(c.job);
    if (!job)
        return badInput(err, job.status());
    if (!job->robot)
        return badInput(err, Status::error(c.job, "space.robot", "a composite is of a robot job (missing)"));
    auto hash = modelHash(job->robotSpec);
    if (!hash)
        return badInput(err, inJob(*job, hash.status()));
    auto arm = makeArm(*job);
    if (!arm)
        return badInput(err, arm.status());
    std::vector<RoadmapFile> parts;
    for (const std::string &f : c.parts)
    {
        auto rf = readRoadmapFile(f);
        if (!rf)
            return badInput(err, rf.status());
        if (rf->meta.jointNames.empty())
            return badInput(err, Status::error(f, "/roadmap/joint_names", "missing (a part needs its joint names)"));
        if (rf->meta.robotModelHash != *hash)
            return badInput(err, Status::error(f, "/roadmap@robot_model_hash",
                                               "'" + rf->meta.robotModelHash + "' is not the hash '" + *hash +
                                                   "' of the URDF, SRDF and scene of " + c.job));
        parts.push_back(std::move(*rf));
    }
    std::vector<const RoadmapFile *> ptrs;
    for (const RoadmapFile &p : parts)
        ptrs.push_back(&p);
    RoadmapMetadata meta;
    meta.robotModel = job->robotSpec.urdf;
    meta.robotModelHash = *hash;
    meta.jobText = job->text;
    if (const Status st = writeCompositeRoadmapFile(c.out, arm->jointNames, ptrs, meta); !st)
    {
        // A part's joints that do not fit are the part file's fault: name it.
        const std::string field = st.field();
        const std::string prefix = "/composite/part_";
        if (field.rfind(prefix, 0) == 0)
        {
            const std::size_t k = std::stoul(field.substr(prefix.size()));
            if (k < c.parts.size())
                return badInput(err, Status::error(c.parts[k], "/roadmap/joint_names",
                                                   st.message() + " (joints of " + c.job + ": " +
                                                       detail::joinNames(arm->jointNames) + ")"));
        }
        return badInput(err, st);
    }
    auto back = readCompositeRoadmapFile(c.out);
    if (!back)
        return badInput(err, back.status());
    std::size_t vertices = 0, edges = 0;
    for (const RoadmapFile &p : parts)
    {
        vertices += p.roadmap.numVertices();
        edges += p.roadmap.numEdges();
    }
    if (c.json)
    {
        nlohmann::json j{{"out", c.out},
                         {"content_hash", back->contentHash},
                         {"joint_names", back->jointNames},
                         {"vertices", vertices},
                         {"edges", edges}};
        for (std::size_t k = 0; k < parts.size(); ++k)
            j["parts"].push_back({{"file", c.parts[k]},
                                  {"content_hash", parts[k].contentHash},
                                  {"joint_names", parts[k].meta.jointNames},
                                  {"vertices", parts[k].roadmap.numVertices()},
                                  {"edges", parts[k].roadmap.numEdges()},
                                  {"delta", parts[k].meta.delta}});
        out << j.dump(2) << "\n";
    }
    else
    {
        out << "bolt: wrote " << c.out << ": composite of " << parts.size() << " parts over " << back->jointNames.size()
            << " joints, " << vertices << " vertices, " << edges << " edges, content hash " << back->contentHash
            << "\n";
        for (std::size_t k = 0; k < parts.size(); ++k)
            out << "  part " << k << ": " << c.parts[k] << " " << detail::joinNames(parts[k].meta.jointNames) << "\n";
    }
    return kExitOk;
}

namespace detail
{
Status compositeRefusesFlags(const std::string &file, const std::string &scene,
                             const std::optional<double> &searchWeight, const std::optional<double> &quickWeight,
                             const std::optional<std::size_t> &shortcutRounds)
{
    if (!scene.empty())
        return Status::error(
            file, "--scene",
            "not supported on a composite roadmap (its parts are trusted in the scene they were built in)");
    if (searchWeight)
        return Status::error(file, "--search-weight",
                             "works on single roadmaps only (the composite searches its own way)");
    if (quickWeight)
        return Status::error(file, "--quick-weight",
                             "works on single roadmaps only (the composite searches its own way)");
    if (shortcutRounds)
        return Status::error(file, "--shortcut-rounds",
                             "works on single roadmaps only (the composite smooths its own way)");
    return Status::ok();
}

Status compositeModelMatches(const CompositeRoadmapFile &cf, const std::string &file, const std::string &hash,
                             const std::string &jobPath)
{
    if (cf.meta.robotModelHash == hash)
        return Status::ok();
    return Status::error(
        file, "/composite@robot_model_hash",
        "'" + cf.meta.robotModelHash + "' is not the hash '" + hash + "' of the URDF, SRDF and scene of " + jobPath);
}

Result<std::vector<LoadedArm>> compositePartArms(const Job &job, const CompositeRoadmapFile &cf)
{
    std::vector<LoadedArm> arms;
    for (const RoadmapFile &p : cf.parts)
    {
        ArmSpec spec = job.robotSpec;
        spec.group.clear();
        spec.chain.clear();
        spec.joints = p.meta.jointNames;
        spec.ignorePassiveLinks = true;
        auto a = loadArm(spec);
        if (!a)
            return inJob(job, a.status());
        arms.push_back(std::move(*a));
    }
    return arms;
}

int runCompositeVerify(const VerifyCommand &c, const Job &job, const ArmVerifyOptions &base, std::ostream &out,
                       std::ostream &err)
{
    if (const Status st = compositeRefusesFlags(c.file, c.scene, c.searchWeight, c.quickWeight, c.shortcutRounds); !st)
        return badInput(err, st);
    auto cf = readCompositeRoadmapFile(c.file);
    if (!cf)
        return badInput(err, cf.status());
    auto arm = makeArm(job);
    if (!arm)
        return badInput(err, arm.status());
    if (cf->jointNames != arm->jointNames)
        return badInput(err, Status::error(c.file, "/composite/joint_names",
                                           joinNames(cf->jointNames) + " are not the planning joints " +
                                               joinNames(arm->jointNames) + " of " + c.job));
    if (const Status st = compositeModelMatches(*cf, c.file, arm->modelHash, c.job); !st)
        return badInput(err, st);
    ArmVerifyOptions options = base;
    if (const Status st = resolveSeparationSets(job, c.job, arm->jointNames, options.separation); !st)
        return badInput(err, st);
    auto partArms = compositePartArms(job, *cf);
    if (!partArms)
        return badInput(err, partArms.status());
    std::vector<CompositePart> parts;
    double stretch = 0;
    for (std::size_t k = 0; k < cf->parts.size(); ++k)
    {
        const RoadmapFile &p = cf->parts[k];  // its delta is positive: the reader refuses others
        parts.push_back({&p.roadmap, (*partArms)[k].space.get(), cf->columns[k], p.meta.delta});
        stretch = std::max(stretch, p.meta.stretch);
    }
    const auto recheck = fineRecheck(*arm);
    silenceOmpl();
    setOmplSeed(base.seed);
    const ArmVerifyReport r = verifyCompositeRoadmap(parts, *arm->space, *recheck, stretch, options);
    if (!c.records.empty())
        if (const Status st = writeVerifyRecords(r, arm->jointNames, c.records); !st)
            return badInput(err, st);
    if (c.json)
    {
        nlohmann::json j = verifyReportJson(r, c, true, base.referenceRuns, arm->jointNames);
        j["composite"] = true;
        j["content_hash"] = cf->contentHash;
        for (std::size_t k = 0; k < cf->parts.size(); ++k)
        {
            const auto sizes = cf->parts[k].roadmap.componentSizes();
            j["parts"].push_back({{"joint_names", cf->parts[k].meta.jointNames},
                                  {"vertices", cf->parts[k].roadmap.numVertices()},
                                  {"edges", cf->parts[k].roadmap.numEdges()},
                                  {"components", sizes.size()},
                                  {"delta", cf->parts[k].meta.delta},
                                  {"content_hash", cf->parts[k].contentHash}});
        }
        out << j.dump(2) << "\n";
    }
    else
    {
        printVerifyText(r, c.file, arm->jointNames, out);
        out << "  composite of " << cf->parts.size()
            << " parts searched as their product; vertices and edges are the parts' sums, components the product's\n";
    }
    return kExitOk;
}
}  // namespace detail
}  // namespace bolt
