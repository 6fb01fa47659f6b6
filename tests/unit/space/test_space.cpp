#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "bolt/space/map_space.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using bolt::test::mapFromArt;

TEST(CSpace, L1DistanceAndExtent)
{
    auto m = mapFromArt(std::vector<std::string>(50, std::string(50, '.')));
    MapSpace s2(m, 2, 1.0), s3(m, 3, 1.0);
    const double a[3] = {1, 2, 3}, b[3] = {4, -2, 3.5};
    EXPECT_DOUBLE_EQ(s2.distance(a, b), 3 + 4);
    EXPECT_DOUBLE_EQ(s3.distance(a, b), 3 + 4 + 0.5);
    // OMPL's getMaximumExtent: the L2 diagonal; Delta = 0.1 x extent is the paper's 6.93 / 8.49.
    EXPECT_NEAR(0.1 * s2.maximumExtent(), 6.93, 0.005);
    EXPECT_NEAR(0.1 * s3.maximumExtent(), 8.49, 0.005);
}

TEST(CSpace, L1BallSamplesStayInTheBall)
{
    auto m = mapFromArt(std::vector<std::string>(50, std::string(50, '.')));
    MapSpace s(m, 3, 1.0);
    Rng rng(3, 0);
    const double c[3] = {25, 25, 25};
    double q[3];
    double maxD = 0;
    for (int i = 0; i < 10000; ++i)
    {
        ASSERT_TRUE(s.sampleL1Ball(rng, c, 2.0, q));
        const double d = s.distance(c, q);
        ASSERT_LE(d, 2.0 + 1e-12);
        maxD = std::max(maxD, d);
    }
    EXPECT_GT(maxD, 1.9);
}

TEST(MapSpace, ClearanceIsDistanceToTheObstacleSquare)
{
    // one obstacle cell at (5, 5): its square is [4.5, 5.5]^2
    std::vector<std::string> art(11, std::string(11, '.'));
    art[5][5] = '#';
    MapSpace s(mapFromArt(art), 2, 1.0);
    const double inside[2] = {5, 5}, justOut[2] = {6.51, 5}, justIn[2] = {6.49, 5}, corner[2] = {6.2, 6.2};
    EXPECT_FALSE(s.isValid(inside));
    EXPECT_TRUE(s.isValid(justOut));
    EXPECT_FALSE(s.isValid(justIn));
    // the corner (5.5, 5.5) is at distance 0.7 * sqrt(2) = 0.99 < 1
    EXPECT_FALSE(s.isValid(corner));
    const double diag[2] = {6.25, 6.25};  // 0.75 * sqrt(2) = 1.06
    EXPECT_TRUE(s.isValid(diag));
    const double outside[2] = {-0.1, 3};
    EXPECT_FALSE(s.isValid(outside));
}

TEST(MapSpace, MotionThroughAThinWallIsRejected)
{
    std::vector<std::string> art(20, std::string(20, '.'));
    for (int y = 0; y < 15; ++y)
        art[y][10] = '#';
    MapSpace s(mapFromArt(art), 2, 0.3);
    const double a[2] = {5, 5}, b[2] = {15, 5}, c[2] = {5, 18}, d[2] = {15, 18};
    EXPECT_FALSE(s.checkMotion(a, b));
    EXPECT_TRUE(s.checkMotion(c, d));
    // 3-D: the wall is extruded along z
    MapSpace s3(mapFromArt(art), 3, 0.3);
    const double a3[3] = {5, 5, 1}, b3[3] = {15, 5, 18};
    EXPECT_FALSE(s3.checkMotion(a3, b3));
}

TEST(MapSpace, BadParametersThrow)
{
    auto m = mapFromArt(std::vector<std::string>(5, std::string(5, '.')));
    EXPECT_THROW(MapSpace(m, 4, 1.0), std::invalid_argument);
    EXPECT_THROW(MapSpace(m, 2, 0.0), std::invalid_argument);
    EXPECT_THROW(MapSpace(m, 2, 1.0, 0.6), std::invalid_argument);
}

TEST(GridMap, ReadsAllFourNetpbmKinds)
{
    bolt::test::TempDir dir;
    // 3x2: obstacle at (1,0) and (0,1)
    const std::string p2 = "P2\n# comment\n3 2\n255\n255 0 255\n0 255 255\n";
    const std::string p3 = "P3\n3 2 255\n255 255 255  0 0 0  255 255 255\n 10 10 10 200 200 200 255 255 255\n";
    std::string p5 = "P5\n3 2\n255\n";
    p5 += std::string("\xff\x00\xff\x00\xff\xff", 6);
    std::string p6 = "P6\n3 2\n255\n";
    const unsigned char px[18] = {255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255};
    p6.append(reinterpret_cast<const char *>(px), 18);
    for (const auto &[name, bytes] :
         std::vector<std::pair<std::string, std::string>>{{"a.pgm", p2}, {"b.ppm", p3}, {"c.pgm", p5}, {"d.ppm", p6}})
    {
        auto m = loadGridMap(bolt::test::writeFile(dir.file(name), bytes));
        ASSERT_TRUE(m.isOk()) << name << ": " << m.status().toString();
        EXPECT_EQ(m->width, 3);
        EXPECT_EQ(m->height, 2);
        EXPECT_FALSE(m->isObstacle(0, 0)) << name;
        EXPECT_TRUE(m->isObstacle(1, 0)) << name;
        EXPECT_TRUE(m->isObstacle(0, 1)) << name;
        EXPECT_FALSE(m->isObstacle(2, 1)) << name;
    }
}

TEST(GridMap, MalformedFilesNameTheField)
{
    bolt::test::TempDir dir;
    auto err = [&](const std::string &bytes)
    {
        auto m = loadGridMap(bolt::test::writeFile(dir.file("bad.ppm"), bytes));
        EXPECT_FALSE(m.isOk());
        return m.status().field();
    };
    EXPECT_EQ(err("P7\n3 2\n255\n"), "magic");
    EXPECT_EQ(err("P6\nx 2\n255\n"), "width");
    EXPECT_EQ(err("P6\n3 0\n255\n"), "height");
    EXPECT_EQ(err("P6\n3 2\n0\n"), "maxval");
    EXPECT_EQ(err("P6\n3 2\n255\nabc"), "pixel data");
    EXPECT_EQ(err("P2\n3 2\n255\n1 2 3 4\n"), "pixel data");
    EXPECT_EQ(err("P2\n3 2\n9\n1 2 3 4 5 10\n"), "pixel data");
    auto missing = loadGridMap(dir.file("nope.ppm"));
    EXPECT_FALSE(missing.isOk());
    EXPECT_EQ(missing.status().file(), dir.file("nope.ppm"));
}

TEST(GridMap, PaperMapsLoad)
{
    for (int level = 1; level <= 5; ++level)
    {
        auto m = loadGridMap(bolt::test::paperMap(level));
        ASSERT_TRUE(m.isOk()) << m.status().toString();
        EXPECT_EQ(m->width, 50);
        EXPECT_EQ(m->height, 50);
    }
}
