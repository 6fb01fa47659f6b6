// GraphML and CSV exports (export/): exact numbers (the shortest round-trip decimals), one row
// or element per vertex and edge, escaping, the CSV round trip, and failed writes.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"
#include "bolt/export/csv.hpp"
#include "bolt/export/graphml.hpp"

using namespace bolt;

namespace
{
/// Coordinates that 6 significant digits (Boost's write_graphml) would change.
RoadmapFile sample()
{
    RoadmapFile rf;
    rf.roadmap = Roadmap(3);
    const double s[4][3] = {{0.1, 1.0 / 3.0, 2e-17},
                            {12.345678901234567, 0.30000000000000004, 49},
                            {-3.141592653589793, 1e300, 5e-324},
                            {7, 8, 9}};
    for (int i = 0; i < 4; ++i)
        rf.roadmap.addVertex(s[i], static_cast<VertexType>(i));
    rf.roadmap.addEdge(0, 1);
    rf.roadmap.addEdge(1, 3);
    rf.roadmap.addEdge(0, 3);
    rf.meta.algorithm = "bolt";
    rf.meta.spaceKind = "robot";
    rf.meta.delta = 1.5;
    rf.meta.stretch = 3.0;
    rf.meta.jointNames = {"a,b", "j\"2", "<j3>"};
    rf.contentHash = "0123456789abcdef";
    return rf;
}

std::string bytesOf(const std::string &p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string l;
    while (std::getline(ss, l))
        out.push_back(l);
    return out;
}

double parse(const std::string &s)
{
    double x = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << s;
    return x;
}

/// Splits a CSV row whose numeric fields hold no quotes (the data rows).
std::vector<std::string> fields(const std::string &row)
{
    std::vector<std::string> out;
    std::stringstream ss(row);
    std::string f;
    while (std::getline(ss, f, ','))
        out.push_back(f);
    return out;
}
}  // namespace

TEST(CsvExport, RoundTripIsExact)
{
    bolt::test::TempDir dir;
    const RoadmapFile rf = sample();
    ASSERT_TRUE(writeCsv(dir.file("r.csv"), rf).isOk());
    const auto [vpath, epath] = csvPaths(dir.file("r.csv"));
    EXPECT_EQ(vpath, dir.file("r.vertices.csv"));
    EXPECT_EQ(epath, dir.file("r.edges.csv"));
    const auto vl = lines(bytesOf(vpath)), el = lines(bytesOf(epath));
    ASSERT_EQ(vl.size(), 1 + rf.roadmap.numVertices());
    EXPECT_EQ(vl[0], "id,type,\"a,b\",\"j\"\"2\",<j3>");  // RFC 4180 quoting of the names
    Roadmap back(3);
    for (std::size_t i = 1; i < vl.size(); ++i)
    {
        const auto f = fields(vl[i]);
        ASSERT_EQ(f.size(), 5u) << vl[i];
        EXPECT_EQ(f[0], std::to_string(i - 1));
        EXPECT_EQ(f[1], vertexTypeName(rf.roadmap.type(static_cast<VertexId>(i - 1))));
        const double q[3] = {parse(f[2]), parse(f[3]), parse(f[4])};
        back.addVertex(q, rf.roadmap.type(static_cast<VertexId>(i - 1)));
    }
    EXPECT_EQ(back.states(), rf.roadmap.states());  // bit-identical coordinates
    ASSERT_EQ(el.size(), 1 + rf.roadmap.numEdges());
    EXPECT_EQ(el[0], "u,v,weight");
    const auto edges = rf.roadmap.edges();
    for (std::size_t i = 0; i < edges.size(); ++i)
    {
        const auto f = fields(el[i + 1]);
        ASSERT_EQ(f.size(), 3u);
        EXPECT_EQ(f[0], std::to_string(edges[i].u));
        EXPECT_EQ(f[1], std::to_string(edges[i].v));
        EXPECT_EQ(parse(f[2]), edges[i].weight);
        EXPECT_TRUE(back.addEdge(edges[i].u, edges[i].v));
    }
    EXPECT_EQ(roadmapContentHash(back), roadmapContentHash(rf.roadmap));
}

TEST(CsvExport, PathsAndGenericColumnNames)
{
    EXPECT_EQ(csvPaths("out/r").first, "out/r.vertices.csv");
    EXPECT_EQ(csvPaths("out/r.csv").second, "out/r.edges.csv");
    EXPECT_EQ(csvPaths(".csv").first, ".csv.vertices.csv");
    bolt::test::TempDir dir;
    RoadmapFile rf = sample();
    rf.meta.jointNames = {"x", "id", "z"};  // "id" would collide with the id column
    ASSERT_TRUE(writeCsv(dir.file("r"), rf).isOk());
    EXPECT_EQ(lines(bytesOf(dir.file("r.vertices.csv")))[0], "id,type,q0,q1,q2");
    rf.meta.jointNames.clear();
    ASSERT_TRUE(writeCsv(dir.file("s"), rf).isOk());
    EXPECT_EQ(lines(bytesOf(dir.file("s.vertices.csv")))[0], "id,type,q0,q1,q2");
}

TEST(CsvExport, FailureLeavesNeitherFile)
{
    bolt::test::TempDir dir;
    const Status s = writeCsv(dir.file("missing/r"), sample());
    EXPECT_FALSE(s.isOk());
    EXPECT_EQ(s.field(), "file");
    EXPECT_NE(s.toString().find("missing/r.vertices.csv"), std::string::npos) << s.toString();
    // The edges target is a folder: the rename fails after both temp files were written; the
    // vertices file may then be new, but no temp file stays behind.
    std::filesystem::create_directories(dir.file("t.edges.csv/x"));
    EXPECT_FALSE(writeCsv(dir.file("t"), sample()).isOk());
    for (const auto &entry : std::filesystem::directory_iterator(dir.path))
        EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(GraphmlExport, HoldsEveryVertexAndEdgeWithExactNumbers)
{
    bolt::test::TempDir dir;
    const RoadmapFile rf = sample();
    ASSERT_TRUE(writeGraphml(dir.file("r.graphml"), rf).isOk());
    const std::string text = bytesOf(dir.file("r.graphml"));
    auto count = [&](const std::string &needle)
    {
        std::size_t n = 0;
        for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count("<node "), rf.roadmap.numVertices());
    EXPECT_EQ(count("<edge "), rf.roadmap.numEdges());
    EXPECT_NE(text.find("edgedefault=\"undirected\""), std::string::npos);
    EXPECT_NE(text.find("attr.name=\"a,b\""), std::string::npos);
    EXPECT_NE(text.find("attr.name=\"j&quot;2\""), std::string::npos);
    EXPECT_NE(text.find("attr.name=\"&lt;j3&gt;\""), std::string::npos);
    EXPECT_NE(text.find("<data key=\"q0\">12.345678901234567</data>"), std::string::npos);
    EXPECT_NE(text.find("<data key=\"q1\">0.30000000000000004</data>"), std::string::npos);
    EXPECT_NE(text.find("<data key=\"q2\">5e-324</data>"), std::string::npos);
    EXPECT_NE(text.find("<node id=\"2\"><data key=\"type\">connectivity</data>"), std::string::npos);
    EXPECT_NE(text.find("<data key=\"g_content_hash\">0123456789abcdef</data>"), std::string::npos);
    EXPECT_EQ(text.find("g_lower"), std::string::npos);  // no bounds in this file
    for (const Edge &e : rf.roadmap.edges())
    {
        std::string w(32, '\0');
        w.resize(static_cast<std::size_t>(std::to_chars(w.data(), w.data() + w.size(), e.weight).ptr - w.data()));
        EXPECT_NE(text.find("<edge source=\"" + std::to_string(e.u) + "\" target=\"" + std::to_string(e.v) +
                            "\"><data key=\"weight\">" + w + "</data></edge>"),
                  std::string::npos)
            << e.u << "-" << e.v;
    }
    RoadmapFile withBounds = rf;
    withBounds.meta.lower = {-1, 0.5, 0};
    withBounds.meta.upper = {20, 1e301, 1};
    ASSERT_TRUE(writeGraphml(dir.file("b.graphml"), withBounds).isOk());
    const std::string b = bytesOf(dir.file("b.graphml"));
    EXPECT_NE(b.find("<data key=\"g_lower\">-1 0.5 0</data>"), std::string::npos);
    EXPECT_NE(b.find("<data key=\"g_upper\">20 1e+301 1</data>"), std::string::npos);
}

TEST(GraphmlExport, FailedWriteKeepsTheOldFile)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("r.graphml");
    bolt::test::writeFile(path, "old");
    EXPECT_FALSE(writeGraphml(dir.file("nope/r.graphml"), sample()).isOk());
    EXPECT_EQ(bytesOf(path), "old");
}
