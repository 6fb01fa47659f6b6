#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_support.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;

namespace
{
Roadmap sample()
{
    Roadmap g(3);
    const double s[4][3] = {{0, 0, 0}, {1, 2, 3}, {4, 5, 6.5}, {0.1, 0.2, 0.3}};
    for (int i = 0; i < 4; ++i)
        g.addVertex(s[i], static_cast<VertexType>(i));
    g.addEdge(0, 1);
    g.addEdge(2, 1);
    g.addEdge(3, 0);
    return g;
}
RoadmapMetadata meta()
{
    RoadmapMetadata m;
    m.algorithm = "bolt";
    m.spaceKind = "map3d";
    m.delta = 8.49;
    m.denseDelta = 0.849;
    m.stretch = 7.68;
    m.latticeStep = 5.5;
    m.seed = 9;
    m.jobHash = "0123456789abcdef";
    m.jobText = "seed: 9\n";
    m.buildStatus = "complete";
    return m;
}
std::string bytesOf(const std::string &p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(RoadmapFile, RoundTripKeepsEverything)
{
    bolt::test::TempDir dir;
    const auto path = dir.file("r.h5");
    const Roadmap g = sample();
    ASSERT_TRUE(writeRoadmapFile(path, g, meta()).isOk());
    auto r = readRoadmapFile(path);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    EXPECT_EQ(r->formatVersion, kRoadmapFormatVersion);
    EXPECT_EQ(r->roadmap.numVertices(), 4u);
    EXPECT_EQ(r->roadmap.numEdges(), 3u);
    EXPECT_EQ(r->roadmap.states(), g.states());
    EXPECT_EQ(r->roadmap.type(2), VertexType::Connectivity);
    EXPECT_EQ(roadmapContentHash(r->roadmap), roadmapContentHash(g));
    EXPECT_EQ(r->contentHash, roadmapContentHash(g));
    EXPECT_DOUBLE_EQ(r->meta.stretch, 7.68);
    EXPECT_EQ(r->meta.seed, 9u);
    EXPECT_EQ(r->meta.algorithm, "bolt");
    EXPECT_EQ(r->meta.jobText, "seed: 9\n");
    // no temp file left behind
    std::size_t files = 0;
    for (const auto &e : std::filesystem::directory_iterator(dir.path))
        files += e.is_regular_file();
    EXPECT_EQ(files, 1u);
}

TEST(RoadmapFile, TruncatedOrFlippedFilesAreRefused)
{
    bolt::test::TempDir dir;
    const auto path = dir.file("r.h5");
    ASSERT_TRUE(writeRoadmapFile(path, sample(), meta()).isOk());
    const std::string good = bytesOf(path);
    for (std::size_t cut : {std::size_t(0), std::size_t(10), good.size() / 3, good.size() / 2, good.size() - 100})
    {
        const auto p = bolt::test::writeFile(dir.file("cut.h5"), good.substr(0, cut));
        auto r = readRoadmapFile(p);
        EXPECT_FALSE(r.isOk()) << "cut at " << cut;
        EXPECT_EQ(r.status().file(), p);
    }
    // flip bytes inside the vertex data: found by the content hash (or HDF5's own checks)
    int refused = 0;
    for (std::size_t off = 0; off + 8 < good.size(); off += 97)
    {
        std::string bad = good;
        bad[off] = static_cast<char>(bad[off] ^ 0x5a);
        const auto p = bolt::test::writeFile(dir.file("flip.h5"), bad);
        auto r = readRoadmapFile(p);
        if (!r.isOk())
            ++refused;
        else
            EXPECT_EQ(roadmapContentHash(r->roadmap), roadmapContentHash(sample())) << "offset " << off;
    }
    EXPECT_GT(refused, 0);
}

TEST(RoadmapFile, WriteFailureLeavesNothingAndKeepsTheOldFile)
{
    bolt::test::TempDir dir;
    const auto missing = dir.file("no/such/folder/r.h5");
    const Status s = writeRoadmapFile(missing, sample(), meta());
    EXPECT_FALSE(s.isOk());
    EXPECT_EQ(s.file(), missing);
    const auto path = dir.file("r.h5");
    ASSERT_TRUE(writeRoadmapFile(path, sample(), meta()).isOk());
    const auto before = bytesOf(path);
    std::filesystem::permissions(dir.path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const Status s2 = writeRoadmapFile(path, Roadmap(3), meta());
    std::filesystem::permissions(dir.path, std::filesystem::perms::owner_all);
    if (::geteuid() != 0)  // root ignores folder permissions
    {
        EXPECT_FALSE(s2.isOk());
    }
    if (!s2.isOk())
    {
        EXPECT_EQ(bytesOf(path), before);
    }
}

TEST(RoadmapFile, NotHdf5IsAOneLineError)
{
    bolt::test::TempDir dir;
    const auto p = bolt::test::writeFile(dir.file("x.h5"), "this is not hdf5");
    auto r = readRoadmapFile(p);
    ASSERT_FALSE(r.isOk());
    EXPECT_EQ(r.status().field(), "file");
    EXPECT_EQ(r.status().toString().find('\n'), std::string::npos);
}

TEST(RoadmapFile, JointNamesAndRobotModelRoundTrip)
{
    bolt::test::TempDir dir;
    const auto path = dir.file("arm.h5");
    RoadmapMetadata m = meta();
    m.spaceKind = "robot";
    m.jointNames = {"shoulder_pan_joint", "elbow", "a_much_longer_wrist_joint_name"};
    m.robotModel = "/robots/arm.urdf";
    m.robotModelHash = "00112233445566ff";
    ASSERT_TRUE(writeRoadmapFile(path, sample(), m).isOk());
    auto r = readRoadmapFile(path);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    EXPECT_EQ(r->meta.jointNames, m.jointNames);
    EXPECT_EQ(r->meta.robotModel, m.robotModel);
    EXPECT_EQ(r->meta.robotModelHash, m.robotModelHash);
    // A name list that does not match the dimension is refused at write time, leaving nothing.
    m.jointNames.pop_back();
    const Status st = writeRoadmapFile(dir.file("bad.h5"), sample(), m);
    EXPECT_FALSE(st.isOk());
    EXPECT_NE(st.toString().find("/roadmap/joint_names"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5")));
}
