// The composite roadmap file (docs/FORMAT.md "Composite roadmap file"): parts with their joint
// names, written crash-safe, read back exactly, refused when the joints do not fit or a part
// was edited.
#include <gtest/gtest.h>

#include <hdf5.h>

#include "../test_support.hpp"
#include "bolt/storage/file_guard.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;

namespace
{
RoadmapFile part(std::vector<std::string> names, double offset)
{
    RoadmapFile f;
    f.roadmap = Roadmap(names.size());
    std::vector<double> q(names.size(), offset);
    f.roadmap.addVertex(q.data(), VertexType::Coverage);
    q[0] += 1;
    f.roadmap.addVertex(q.data(), VertexType::Connectivity);
    f.roadmap.addEdge(0, 1);
    f.meta.algorithm = "bolt";
    f.meta.spaceKind = "robot";
    f.meta.delta = 0.5 + offset;
    f.meta.stretch = 3;
    f.meta.jointNames = std::move(names);
    f.meta.robotModel = "robot.urdf";
    f.meta.robotModelHash = "0123456789abcdef";
    return f;
}
RoadmapMetadata meta()
{
    RoadmapMetadata m;
    m.robotModel = "robot.urdf";
    m.robotModelHash = "0123456789abcdef";
    m.jobText = "name: both\n";
    return m;
}
}  // namespace

TEST(CompositeFile, RoundTripKeepsThePartsAndMapsTheirColumns)
{
    bolt::test::TempDir dir;
    const RoadmapFile left = part({"l1", "l2"}, 0.0), right = part({"r1", "r2", "r3"}, 0.25);
    const std::vector<std::string> names{"r1", "l1", "r2", "l2", "r3"};
    const std::string path = dir.file("c.h5");
    ASSERT_TRUE(writeCompositeRoadmapFile(path, names, {&left, &right}, meta()).isOk());
    EXPECT_TRUE(isCompositeRoadmapFile(path));
    auto c = readCompositeRoadmapFile(path);
    ASSERT_TRUE(c.isOk()) << c.status().toString();
    EXPECT_EQ(c->jointNames, names);
    ASSERT_EQ(c->parts.size(), 2u);
    EXPECT_EQ(c->parts[0].contentHash, roadmapContentHash(left.roadmap));
    EXPECT_EQ(c->parts[1].contentHash, roadmapContentHash(right.roadmap));
    EXPECT_EQ(c->parts[1].roadmap.states(), right.roadmap.states());
    EXPECT_EQ(c->parts[1].meta.delta, 0.75);
    EXPECT_EQ(c->columns[0], (std::vector<std::size_t>{1, 3}));
    EXPECT_EQ(c->columns[1], (std::vector<std::size_t>{0, 2, 4}));
    EXPECT_EQ(c->meta.robotModelHash, "0123456789abcdef");
    EXPECT_EQ(c->meta.jobText, "name: both\n");
    EXPECT_EQ(c->contentHash,
              compositeContentHash(names, {roadmapContentHash(left.roadmap), roadmapContentHash(right.roadmap)}));
    // A plain roadmap file is not a composite, and the composite is not a plain roadmap.
    ASSERT_TRUE(writeRoadmapFile(dir.file("plain.h5"), left.roadmap, left.meta).isOk());
    EXPECT_FALSE(isCompositeRoadmapFile(dir.file("plain.h5")));
    auto plain = readCompositeRoadmapFile(dir.file("plain.h5"));
    ASSERT_FALSE(plain.isOk());
    EXPECT_EQ(plain.status().field(), "/composite");
    auto asPlain = readRoadmapFile(path);
    ASSERT_FALSE(asPlain.isOk());
    EXPECT_EQ(asPlain.status().field(), "/roadmap");
}

TEST(CompositeFile, JointsThatDoNotFitAreRefusedAndNothingIsWritten)
{
    bolt::test::TempDir dir;
    const RoadmapFile a = part({"a", "b"}, 0), b = part({"b", "c"}, 0), c = part({"c", "d"}, 0);
    const std::string path = dir.file("c.h5");
    Status st = writeCompositeRoadmapFile(path, {"a", "b", "c"}, {&a, &b}, meta());
    ASSERT_FALSE(st.isOk());
    EXPECT_EQ(st.field(), "/composite/part_1/roadmap/joint_names");
    EXPECT_NE(st.message().find("'b' is also in part 0"), std::string::npos) << st.message();
    st = writeCompositeRoadmapFile(path, {"a", "b", "c", "d", "e"}, {&a, &c}, meta());
    ASSERT_FALSE(st.isOk());
    EXPECT_EQ(st.field(), "/composite/joint_names");
    EXPECT_NE(st.message().find("'e' is in no part"), std::string::npos) << st.message();
    st = writeCompositeRoadmapFile(path, {"a", "b"}, {&a}, meta());
    EXPECT_FALSE(st.isOk());
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CompositeFile, AnEditedPartIsRefusedNamingThePart)
{
    bolt::test::TempDir dir;
    const RoadmapFile a = part({"a"}, 0), b = part({"b"}, 0.5);
    const std::string path = dir.file("c.h5");
    ASSERT_TRUE(writeCompositeRoadmapFile(path, {"a", "b"}, {&a, &b}, meta()).isOk());
    {
        const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(f, 0);
        const hid_t ds = H5Dopen2(f, "/composite/part_1/roadmap/vertices", H5P_DEFAULT);
        const double v[2] = {0.5, 7.0};
        H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        H5Dclose(ds);
        H5Fclose(f);
    }
    auto c = readCompositeRoadmapFile(path);
    ASSERT_FALSE(c.isOk());
    EXPECT_EQ(c.status().field(), "file_guard");  // edited since Bolt wrote it
    ASSERT_TRUE(sealFile(path).isOk());           // accepted as if trusted: the part's own hash
    c = readCompositeRoadmapFile(path);
    ASSERT_FALSE(c.isOk());
    EXPECT_EQ(c.status().field(), "/composite/part_1/roadmap@content_hash");
    EXPECT_EQ(c.status().file(), path);
}
