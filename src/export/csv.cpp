#include "bolt/export/csv.hpp"

#include <ostream>

#include "bolt/util/atomic_file.hpp"
#include "internal/columns.hpp"

namespace bolt
{
namespace
{
/// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csvField(const std::string &s)
{
    if (s.find_first_of(",\"\r\n") == std::string::npos)
        return s;
    std::string out = "\"";
    for (char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

void writeVertices(std::ostream &out, const RoadmapFile &rf)
{
    const Roadmap &g = rf.roadmap;
    const std::size_t d = g.dimension();
    const auto names = detail::coordinateNames(rf, {"id", "type"});
    detail::BlockWriter w(out);
    std::string &b = w.buffer();
    b += "id,type";
    for (const auto &n : names)
        b += "," + csvField(n);
    b += "\n";
    for (VertexId v = 0; v < g.numVertices(); ++v)
    {
        b += std::to_string(v);
        b += ',';
        b += vertexTypeName(g.type(v));
        const double *q = g.state(v);
        for (std::size_t i = 0; i < d; ++i)
        {
            b += ',';
            detail::appendDouble(b, q[i]);
        }
        b += '\n';
        w.maybeFlush();
    }
}

void writeEdges(std::ostream &out, const Roadmap &g)
{
    detail::BlockWriter w(out);
    std::string &b = w.buffer();
    b += "u,v,weight\n";
    for (const Edge &e : g.edges())
    {
        b += std::to_string(e.u);
        b += ',';
        b += std::to_string(e.v);
        b += ',';
        detail::appendDouble(b, e.weight);
        b += '\n';
        w.maybeFlush();
    }
}
}  // namespace

std::pair<std::string, std::string> csvPaths(const std::string &out)
{
    std::string prefix = out;
    const std::string ext = ".csv";
    if (prefix.size() > ext.size() && prefix.compare(prefix.size() - ext.size(), ext.size(), ext) == 0)
        prefix.resize(prefix.size() - ext.size());
    return {prefix + ".vertices.csv", prefix + ".edges.csv"};
}

Status writeCsv(const std::string &out, const RoadmapFile &rf)
{
    const auto [vpath, epath] = csvPaths(out);
    AtomicFile vf(vpath), ef(epath);
    if (Status s = vf.status(); !s)
        return s;
    if (Status s = ef.status(); !s)
        return s;
    writeVertices(vf.stream(), rf);
    writeEdges(ef.stream(), rf.roadmap);
    if (Status s = vf.finish(); !s)
        return s;
    if (Status s = ef.finish(); !s)
        return s;
    if (Status s = vf.commit(); !s)
        return s;
    return ef.commit();
}
}  // namespace bolt
