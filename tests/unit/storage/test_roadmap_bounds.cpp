// The optional space bounds of the roadmap file (/roadmap/lower, /roadmap/upper): written when
// known, read back exactly, absent in older files (readers accept that), refused when broken;
// the content hash does not cover them.
#include <gtest/gtest.h>

#include <hdf5.h>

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
/// Replaces /roadmap/upper by a dataset of n values (a broken writer).
void rewriteUpper(const std::string &path, hsize_t n)
{
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, "/roadmap/upper", H5P_DEFAULT);
    std::vector<double> v(n, 1.0);
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(f, "/roadmap/upper", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(ds);
    H5Sclose(sp);
    H5Fclose(f);
    ASSERT_TRUE(bolt::sealFile(path).isOk());  // past the file guard: the reader's own checks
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
