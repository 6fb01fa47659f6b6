#include "bolt/export/graphml.hpp"

#include <ostream>

#include "bolt/util/atomic_file.hpp"
#include "bolt/util/xml.hpp"
#include "internal/columns.hpp"

namespace bolt
{
namespace
{
std::string joined(const std::vector<double> &v)
{
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        if (i)
            s += ' ';
        detail::appendDouble(s, v[i]);
    }
    return s;
}

}  // namespace

Status writeGraphml(const std::string &path, const RoadmapFile &rf)
{
    AtomicFile file(path);
    if (Status s = file.status(); !s)
        return s;
    const Roadmap &g = rf.roadmap;
    const auto &m = rf.meta;
    const std::size_t d = g.dimension();
    const auto names = detail::coordinateNames(rf, {"type"});
    {
        detail::BlockWriter w(file.stream());
        std::string &b = w.buffer();
        b += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<!-- Bolt roadmap export; layout in docs/FORMAT.md, \"GraphML export\" -->\n"
             "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
             "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
             "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
             "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
        const bool bounds = !m.lower.empty();
        b += "  <key id=\"g_dimension\" for=\"graph\" attr.name=\"dimension\" attr.type=\"int\"/>\n"
             "  <key id=\"g_algorithm\" for=\"graph\" attr.name=\"algorithm\" attr.type=\"string\"/>\n"
             "  <key id=\"g_space\" for=\"graph\" attr.name=\"space\" attr.type=\"string\"/>\n"
             "  <key id=\"g_delta\" for=\"graph\" attr.name=\"delta\" attr.type=\"double\"/>\n"
             "  <key id=\"g_stretch\" for=\"graph\" attr.name=\"stretch\" attr.type=\"double\"/>\n"
             "  <key id=\"g_content_hash\" for=\"graph\" attr.name=\"content_hash\" attr.type=\"string\"/>\n";
        if (bounds)
            b += "  <key id=\"g_lower\" for=\"graph\" attr.name=\"lower\" attr.type=\"string\"/>\n"
                 "  <key id=\"g_upper\" for=\"graph\" attr.name=\"upper\" attr.type=\"string\"/>\n";
        b += "  <key id=\"type\" for=\"node\" attr.name=\"type\" attr.type=\"string\"/>\n";
        for (std::size_t i = 0; i < d; ++i)
            b += "  <key id=\"q" + std::to_string(i) + "\" for=\"node\" attr.name=\"" + xmlEscape(names[i]) +
                 "\" attr.type=\"double\"/>\n";
        b += "  <key id=\"weight\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>\n";
        b += "  <graph id=\"roadmap\" edgedefault=\"undirected\">\n";
        b += "    <data key=\"g_dimension\">" + std::to_string(d) + "</data>\n";
        b += "    <data key=\"g_algorithm\">" + xmlEscape(m.algorithm) + "</data>\n";
        b += "    <data key=\"g_space\">" + xmlEscape(m.spaceKind) + "</data>\n";
        b += "    <data key=\"g_delta\">";
        detail::appendDouble(b, m.delta);
        b += "</data>\n    <data key=\"g_stretch\">";
        detail::appendDouble(b, m.stretch);
        b += "</data>\n    <data key=\"g_content_hash\">" + xmlEscape(rf.contentHash) + "</data>\n";
        if (bounds)
            b += "    <data key=\"g_lower\">" + joined(m.lower) + "</data>\n    <data key=\"g_upper\">" +
                 joined(m.upper) + "</data>\n";
        for (VertexId v = 0; v < g.numVertices(); ++v)
        {
            b += "    <node id=\"" + std::to_string(v) + "\"><data key=\"type\">" + vertexTypeName(g.type(v)) +
                 "</data>";
            const double *q = g.state(v);
            for (std::size_t i = 0; i < d; ++i)
            {
                b += "<data key=\"q" + std::to_string(i) + "\">";
                detail::appendDouble(b, q[i]);
                b += "</data>";
            }
            b += "</node>\n";
            w.maybeFlush();
        }
        for (const Edge &e : g.edges())
        {
            b += "    <edge source=\"" + std::to_string(e.u) + "\" target=\"" + std::to_string(e.v) +
                 "\"><data key=\"weight\">";
            detail::appendDouble(b, e.weight);
            b += "</data></edge>\n";
            w.maybeFlush();
        }
        b += "  </graph>\n</graphml>\n";
    }
    return file.commit();
}
}  // namespace bolt
