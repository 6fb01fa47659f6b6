// The input files of `bolt query` (internal/query_files.hpp).
#include "internal/query_files.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace bolt::detail
{
/// Comma-separated coordinates; errors name `file` and `field`.
Result<std::vector<double>> parseState(const std::string &text, std::size_t dim, const std::string &file,
                                       const std::string &field)
{
    std::vector<double> q;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
    {
        try
        {
            std::size_t used = 0;
            q.push_back(std::stod(item, &used));
            if (used != item.size() || !std::isfinite(q.back()))
                throw std::invalid_argument("");
        }
        catch (...)
        {
            return Status::error(file, field, "'" + item + "' is not a number");
        }
    }
    if (q.size() != dim)
        return Status::error(file, field,
                             "has " + std::to_string(q.size()) + " coordinates, the space has " + std::to_string(dim));
    return q;
}

namespace
{
/// A node as text for an error message: a scalar's own text, else what kind of node it is
/// (as<std::string>() throws on a map or a list).
std::string scalarText(const YAML::Node &n)
{
    if (n.IsScalar())
        return n.Scalar();
    return n.IsMap() ? "(a mapping)" : n.IsSequence() ? "(a list)" : "(nothing)";
}

Result<std::vector<CellBox>> parseObstacleBoxes(const YAML::Node &root, const std::string &path, const GridMap &map)
{
    if (!root.IsMap())
        return Status::error(path, "boxes", "the file must be a mapping with the key 'boxes'");
    for (const auto &kv : root)
        if (scalarText(kv.first) != "boxes")
            return Status::error(path, "key '" + scalarText(kv.first) + "'", "unknown key (expected 'boxes')");
    const YAML::Node boxes = root["boxes"];
    if (!boxes || !boxes.IsSequence())
        return Status::error(path, "boxes", "must be a list of {x: [x0, x1], y: [y0, y1]}");
    std::vector<CellBox> out;
    for (std::size_t k = 0; k < boxes.size(); ++k)
    {
        const std::string where = "boxes[" + std::to_string(k) + "]";
        const YAML::Node b = boxes[k];
        if (!b.IsMap())
            return Status::error(path, where, "must be {x: [x0, x1], y: [y0, y1]}");
        int range[2][2] = {};
        const char *axes[2] = {"x", "y"};
        for (const auto &kv : b)
        {
            const std::string key = scalarText(kv.first);
            if (key != "x" && key != "y")
                return Status::error(path, where + "." + key, "unknown key (expected x and y)");
        }
        for (int a = 0; a < 2; ++a)
        {
            const std::string field = where + "." + axes[a];
            const YAML::Node r = b[axes[a]];
            if (!r || !r.IsSequence() || r.size() != 2)
                return Status::error(path, field, "must be a list of two cell indices [first, last]");
            for (int i = 0; i < 2; ++i)
            {
                try
                {
                    range[a][i] = r[i].as<int>();
                }
                catch (const YAML::Exception &)
                {
                    return Status::error(path, field, "'" + scalarText(r[i]) + "' is not an integer cell index");
                }
            }
            if (range[a][0] > range[a][1])
                return Status::error(path, field, "first is greater than last");
            const int size = a == 0 ? map.width : map.height;
            if (range[a][1] < 0 || range[a][0] >= size)
                return Status::error(path, field, "outside the map (cells 0.." + std::to_string(size - 1) + ")");
        }
        out.push_back({range[0][0], range[1][0], range[0][1], range[1][1]});
    }
    return out;
}
}  // namespace

/// docs/FORMAT.md "Added obstacles".
Result<std::vector<CellBox>> loadObstacleFile(const std::string &path, const GridMap &map)
{
    YAML::Node root;
    try
    {
        root = YAML::LoadFile(path);
    }
    catch (const YAML::BadFile &)
    {
        return Status::error(path, "--obstacles", "cannot open");
    }
    catch (const YAML::Exception &e)
    {
        return Status::error(path, "line " + std::to_string(e.mark.line + 1), "not YAML/JSON: " + e.msg);
    }
    // Every conversion below is checked; this catches what a check missed (tools/fuzz.sh), so a
    // malformed file is still the one-line error.
    try
    {
        return parseObstacleBoxes(root, path, map);
    }
    catch (const YAML::Exception &e)
    {
        return Status::error(path, "line " + std::to_string(e.mark.line + 1), "malformed: " + e.msg);
    }
}

/// docs/FORMAT.md "Query files".
Result<std::vector<Query>> loadQueryFile(const std::string &path, std::size_t dim)
{
    std::ifstream in(path);
    if (!in)
        return Status::error(path, "--queries", "cannot open");
    std::vector<Query> out;
    std::string line;
    for (std::size_t n = 1; std::getline(in, line); ++n)
    {
        if (const auto hash = line.find('#'); hash != std::string::npos)
            line.resize(hash);
        std::stringstream ss(line);
        std::vector<std::string> items;
        for (std::string item; ss >> item;)
            items.push_back(item);
        if (items.empty())
            continue;
        const std::string where = "line " + std::to_string(n);
        if (items.size() < 2)
            return Status::error(path, where, "needs a start and a goal (\"x1,y1 x2,y2\")");
        Query q;
        q.file = path;
        for (std::size_t k = 0; k < items.size(); ++k)
        {
            const std::string name = where + ": " +
                                     (k == 0                  ? std::string("start")
                                      : k + 1 == items.size() ? std::string("goal")
                                                              : "via " + std::to_string(k));
            auto s = parseState(items[k], dim, path, name);
            if (!s)
                return s.status();
            q.waypoints.push_back(std::move(*s));
            q.names.push_back(name);
        }
        out.push_back(std::move(q));
    }
    if (out.empty())
        return Status::error(path, "--queries", "holds no query");
    return out;
}
}  // namespace bolt::detail
