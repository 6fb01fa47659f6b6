#include <gtest/gtest.h>

#include <cmath>

#include "bolt/spanner/sizing.hpp"

using namespace bolt;

TEST(Sizing, L1BallVolumeAndLatticeBalls)
{
    EXPECT_NEAR(l1BallVolume(1, 1.5), 3.0, 1e-12);  // a segment
    EXPECT_NEAR(l1BallVolume(2, 1.0), 2.0, 1e-12);  // a diamond: 2 r^2
    EXPECT_NEAR(l1BallVolume(3, 1.0), 8.0 / 6.0, 1e-12);
    // the paper's lattice: d^d / d! beta-cells (beta = 2 Delta / d) per Delta ball
    for (int d : {2, 3, 6, 12})
    {
        const double beta = 2.0 / d;
        EXPECT_NEAR(l1BallVolume(d, 1.0) / std::pow(beta, d), std::pow(d, d) / std::tgamma(d + 1.0),
                    1e-9 * std::pow(d, d));
    }
    EXPECT_NEAR(coverBalls(8.0, 3, 1.0), 6.0, 1e-12);
    for (int d : {1, 2, 6, 12})
        EXPECT_DOUBLE_EQ(latticeBallCount(d, 1), 2.0 * d + 1);  // the point and its 2d neighbours
    EXPECT_DOUBLE_EQ(latticeBallCount(6, 3), 377.0);
    EXPECT_DOUBLE_EQ(latticeBallCount(2, 2), 13.0);
}

TEST(Sizing, ThinnedFractionOfTheGreedyRule)
{
    EXPECT_DOUBLE_EQ(thinnedFraction({1.0, 1.0}, 0.0), 1.0);
    // one step apart see each other, two do not: a checkerboard
    EXPECT_NEAR(thinnedFraction({1.0, 1.0}, 1.0), 0.5, 0.01);
    EXPECT_NEAR(thinnedFraction({1.5, 1.5, 1.5, 1.5, 1.5}, 2.24), 0.5, 0.02);
    // 1-D, radius 2: every third point
    EXPECT_NEAR(thinnedFraction({1.0}, 2.0), 1.0 / 3.0, 0.001);
    // the kept points are a packing: fewer than 1 / |ball of radius floor(r / 2)| and at least
    // 1 / |ball of radius floor(r)| of the lattice
    const double f = thinnedFraction(std::vector<double>(6, 1.0), 3.0);
    EXPECT_GT(f, 1.0 / latticeBallCount(6, 3));
    EXPECT_LE(f, 1.0 / latticeBallCount(6, 1));
    // too large to simulate: unknown
    EXPECT_LT(thinnedFraction(std::vector<double>(12, 1.0), 6.4, 1e8), 0.0);
}
