// The optional space bounds of the roadmap file (/roadmap/lower, /roadmap/upper): written when
// known, read back exactly, absent in older files (readers accept that), refused when broken;
// the content hash does not cover them. And the continuous-joint flags (/roadmap/continuous):
// read into the roadmap's metric, covered by the hash, refused when broken. And the stretch
// attribute: refused unless a finite number >= 0.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <limits>

#include "../test_support.hpp"
#include "bolt/storage/file_guard.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;

namespace
{
Roadmap square()
{
    Roadmap g(2);
    const double s[3][2] = {{0, 0}, {1, 2}, {49, 0.5}};
    for (const auto &q : s)
        g.addVertex(q, VertexType::Coverage);
    g.addEdge(0, 1);
    g.addEdge(1, 2);
    return g;
}
RoadmapMetadata meta()
{
    RoadmapMetadata m;
    m.algorithm = "bolt";
    m.spaceKind = "map2d";
    m.delta = 6.93;
    return m;
}
/// Replaces dataset `name` by `values` (a broken writer), then seals the file again so that the
/// reader's own checks see it.
template <typename T>
void rewriteDataset(const std::string &path, const char *name, hid_t fileType, hid_t memType,
                    const std::vector<T> &values)
{
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, name, H5P_DEFAULT);
    const hsize_t n = values.size();
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(f, name, fileType, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(ds);
    H5Sclose(sp);
    H5Fclose(f);
    ASSERT_TRUE(bolt::sealFile(path).isOk());  // past the file guard: the reader's own checks
}
/// Replaces /roadmap/upper by a dataset of n values.
void rewriteUpper(const std::string &path, hsize_t n)
{
    rewriteDataset(path, "/roadmap/upper", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, std::vector<double>(n, 1.0));
}
}  // namespace

TEST(RoadmapBounds, RoundTripAndAbsentInOlderFiles)
{
    bolt::test::TempDir dir;
    RoadmapMetadata m = meta();
    ASSERT_TRUE(writeRoadmapFile(dir.file("old.h5"), square(), m).isOk());
    auto old = readRoadmapFile(dir.file("old.h5"));
    ASSERT_TRUE(old.isOk()) << old.status().toString();
    EXPECT_TRUE(old->meta.lower.empty());
    EXPECT_TRUE(old->meta.upper.empty());
    m.lower = {0, 0};
    m.upper = {49, 49.000000000000007};
    ASSERT_TRUE(writeRoadmapFile(dir.file("new.h5"), square(), m).isOk());
    auto rf = readRoadmapFile(dir.file("new.h5"));
    ASSERT_TRUE(rf.isOk()) << rf.status().toString();
    EXPECT_EQ(rf->meta.lower, m.lower);
    EXPECT_EQ(rf->meta.upper, m.upper);
    EXPECT_EQ(rf->contentHash, old->contentHash);  // the bounds are not part of the hash
}

TEST(RoadmapBounds, WrongLengthsAreRefused)
{
    bolt::test::TempDir dir;
    RoadmapMetadata m = meta();
    m.lower = {0, 0, 0};
    m.upper = {1, 1, 1};
    const Status w = writeRoadmapFile(dir.file("w.h5"), square(), m);
    EXPECT_EQ(w.field(), "/roadmap/lower");
    EXPECT_FALSE(std::filesystem::exists(dir.file("w.h5")));
    m.lower = {0, 0};
    m.upper = {49, 49};
    const std::string path = dir.file("r.h5");
    ASSERT_TRUE(writeRoadmapFile(path, square(), m).isOk());
    rewriteUpper(path, 3);
    auto rf = readRoadmapFile(path);
    ASSERT_FALSE(rf.isOk());
    EXPECT_EQ(rf.status().field(), "/roadmap/upper");
    rewriteUpper(path, 2);  // two values again: accepted (the reader does not check the vertices against them)
    EXPECT_TRUE(readRoadmapFile(path).isOk());
}

namespace
{
/// A 2-D roadmap whose column 0 is a continuous joint, with an edge across the seam.
Roadmap seam()
{
    Roadmap g(L1Metric(2, {1, 0}));
    const double s[3][2] = {{3.0, 0}, {-3.0, 1}, {0.0, -1}};
    for (const auto &q : s)
        g.addVertex(q, VertexType::Coverage);
    g.addEdge(0, 1);
    g.addEdge(1, 2);
    return g;
}
/// Replaces /roadmap/continuous by these flags.
void rewriteContinuous(const std::string &path, const std::vector<std::uint8_t> &flags)
{
    rewriteDataset(path, "/roadmap/continuous", H5T_STD_U8LE, H5T_NATIVE_UINT8, flags);
}
}  // namespace

TEST(RoadmapContinuous, FlagsRoundTripIntoTheMetricAndTheHash)
{
    bolt::test::TempDir dir;
    RoadmapMetadata m = meta();
    m.lower = {-kPi, -2};
    m.upper = {kPi, 2};
    const Roadmap g = seam();
    EXPECT_NEAR(g.distance(0, 1), kTwoPi - 6.0 + 1.0, 1e-15);
    ASSERT_TRUE(writeRoadmapFile(dir.file("c.h5"), g, m).isOk());
    auto rf = readRoadmapFile(dir.file("c.h5"));
    ASSERT_TRUE(rf.isOk()) << rf.status().toString();
    EXPECT_EQ(rf->roadmap.metric().wrapFlags(), (std::vector<std::uint8_t>{1, 0}));
    EXPECT_EQ(rf->roadmap.edges()[0].weight, g.distance(0, 1));
    EXPECT_EQ(rf->contentHash, roadmapContentHash(g));
    // A plain roadmap writes no flags, and its hash is what it always was.
    ASSERT_TRUE(writeRoadmapFile(dir.file("p.h5"), square(), meta()).isOk());
    const hid_t f = H5Fopen(dir.file("p.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_LE(H5Lexists(f, "/roadmap/continuous", H5P_DEFAULT), 0);
    H5Fclose(f);
}

TEST(RoadmapContinuous, BrokenFlagsAreRefusedNamingTheField)
{
    bolt::test::TempDir dir;
    RoadmapMetadata m = meta();
    m.lower = {-kPi, -2};
    m.upper = {kPi, 2};
    const std::string path = dir.file("c.h5");
    ASSERT_TRUE(writeRoadmapFile(path, seam(), m).isOk());
    for (const std::vector<std::uint8_t> &flags :
         {std::vector<std::uint8_t>{2, 0}, std::vector<std::uint8_t>{1}, std::vector<std::uint8_t>{1, 1}})
    {
        rewriteContinuous(path, flags);
        auto rf = readRoadmapFile(path);
        ASSERT_FALSE(rf.isOk());
        // {1, 1}: column 1's bounds are [-2, 2], not [-pi, pi].
        EXPECT_EQ(rf.status().field(), "/roadmap/continuous") << rf.status().toString();
    }
    // All zero: a plain L1 roadmap, whose stored weights (the shorter arc) no longer match.
    rewriteContinuous(path, {0, 0});
    auto rf = readRoadmapFile(path);
    ASSERT_FALSE(rf.isOk());
    EXPECT_EQ(rf.status().field(), "/roadmap@content_hash") << rf.status().toString();
}

TEST(RoadmapMeta, AStretchThatIsNotAFiniteNumberOfAtLeastZeroIsRefused)
{
    // The stretch is a promise planners keep (the Bolt planner's quick search): 0 (no promise, or
    // an older file without it) and positive values are read, anything else is a broken file.
    bolt::test::TempDir dir;
    for (double t : {0.0, 3.0})
    {
        RoadmapMetadata m = meta();
        m.stretch = t;
        const std::string path = dir.file("ok.h5");
        ASSERT_TRUE(writeRoadmapFile(path, square(), m).isOk());
        auto rf = readRoadmapFile(path);
        ASSERT_TRUE(rf.isOk()) << rf.status().toString();
        EXPECT_EQ(rf->meta.stretch, t);
    }
    for (double t : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        RoadmapMetadata m = meta();
        m.stretch = t;
        const std::string path = dir.file("bad.h5");
        ASSERT_TRUE(writeRoadmapFile(path, square(), m).isOk());
        auto rf = readRoadmapFile(path);
        ASSERT_FALSE(rf.isOk()) << t;
        EXPECT_EQ(rf.status().field(), "/roadmap@stretch") << t;
        EXPECT_EQ(rf.status().file(), path) << t;
    }
}
