#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "bolt/eval/reference.hpp"

using namespace bolt;
using bolt::test::mapFromArt;

TEST(GridReference, StraightLineIsTheL1Distance)
{
    MapSpace s(mapFromArt(std::vector<std::string>(30, std::string(30, '.'))), 2, 1.0);
    GridReference ref(s);
    const double a[2] = {2.3, 4.1}, b[2] = {20.7, 17.2};
    EXPECT_DOUBLE_EQ(ref.shortestLength(a, b), s.distance(a, b));
}

TEST(GridReference, AroundAWallIsTheL1Detour)
{
    // wall at x = 10 for rows 0..19 of a 30x30 map; clearance 1 -> free for y >= 20.5 + 1
    std::vector<std::string> art(30, std::string(30, '.'));
    for (int y = 0; y < 20; ++y)
        art[y][10] = '#';
    MapSpace s(mapFromArt(art), 2, 1.0);
    GridReference ref(s);
    const double a[2] = {5, 5}, b[2] = {15, 5};
    // L1 geodesic: go up to y = 20.5 (the square's edge at 19.5, plus clearance 1), across, down
    const double expect = (20.5 - 5) * 2 + 10;
    EXPECT_NEAR(ref.shortestLength(a, b), expect, 2 * ref.spacing() + 1e-9);
    // 3-D adds |dz|
    MapSpace s3(mapFromArt(art), 3, 1.0);
    GridReference ref3(s3);
    const double a3[3] = {5, 5, 1}, b3[3] = {15, 5, 9};
    EXPECT_NEAR(ref3.shortestLength(a3, b3), expect + 8, 2 * ref.spacing() + 1e-9);
}

TEST(GridReference, DisconnectedIsInfinite)
{
    std::vector<std::string> art(20, std::string(20, '.'));
    for (int y = 0; y < 20; ++y)
        art[y][10] = '#';
    MapSpace s(mapFromArt(art), 2, 1.0);
    GridReference ref(s);
    const double a[2] = {5, 5}, b[2] = {15, 5};
    EXPECT_TRUE(std::isinf(ref.shortestLength(a, b)));
}
