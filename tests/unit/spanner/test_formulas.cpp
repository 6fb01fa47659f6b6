#include <gtest/gtest.h>

#include <cmath>

#include "bolt/spanner/params.hpp"

using namespace bolt;

// Table I of the paper: d, Delta, delta, t, Psi (Psi = 0.01 Delta, delta = 0.1 Delta).
TEST(Formulas, LatticeStepAndStretchMatchThePaperTable)
{
    SpannerParams p;
    const auto d2 = deriveParams(p, 2, 49 * std::sqrt(2.0));
    EXPECT_NEAR(d2.delta, 6.93, 0.005);
    EXPECT_NEAR(d2.denseDelta, 0.693, 0.0005);
    EXPECT_NEAR(d2.penetration, 0.0693, 0.0001);
    EXPECT_NEAR(d2.latticeStep, 2 * d2.delta / 2 - d2.penetration, 1e-12);
    EXPECT_NEAR(d2.stretch, 3.36, 0.005);
    EXPECT_FALSE(d2.denseDeltaClamped);
    const auto d3 = deriveParams(p, 3, 49 * std::sqrt(3.0));
    EXPECT_NEAR(d3.delta, 8.49, 0.005);
    EXPECT_NEAR(d3.denseDelta, 0.849, 0.0005);
    EXPECT_NEAR(d3.latticeStep, 2 * d3.delta / 3 - d3.penetration, 1e-12);
    EXPECT_NEAR(d3.stretch, 7.68, 0.005);
    EXPECT_FALSE(d3.denseDeltaClamped);
}

TEST(Formulas, StretchUsesFourDeltaNotTwo)
{
    // the printed eq. 6 (2 delta) would give 2.51 in 2-D, not the table's 3.36
    const double beta = 0.99, dd = 0.1;
    EXPECT_NEAR(computedStretch(2, beta, dd), 2 * beta / (beta - 4 * dd), 1e-12);
    EXPECT_GT(std::fabs(computedStretch(2, beta, dd) - 2 * beta / (beta - 2 * dd)), 0.5);
}

TEST(Formulas, HighDimensionsClampDeltaSoTheStretchStaysPositive)
{
    SpannerParams p;
    for (int d = 4; d <= 12; ++d)
    {
        const double extent = std::sqrt(static_cast<double>(d)) * 2 * M_PI;
        const auto r = deriveParams(p, d, extent);
        EXPECT_GT(r.latticeStep, 0);
        EXPECT_GT(r.stretch, 1) << d;
        EXPECT_TRUE(std::isfinite(r.stretch)) << d;
        EXPECT_LE(r.stretch, 5.0 * d + 1e-9) << d;
        EXPECT_GE(r.latticeStep - 4 * r.denseDelta, r.latticeStep / 5 - 1e-12) << d;
    }
    // d >= 5: the unclamped formula is negative, so the clamp is in force (t = 5 d)
    const auto r6 = deriveParams(p, 6, 10.0);
    EXPECT_TRUE(r6.denseDeltaClamped);
    EXPECT_NEAR(r6.stretch, 30.0, 1e-9);
}

TEST(Formulas, ComputedStretchCanBeSwitchedOff)
{
    SpannerParams p;
    p.switches.computedStretch = false;
    p.stretch = 3.0;
    EXPECT_DOUBLE_EQ(deriveParams(p, 2, 69.3).stretch, 3.0);
}

TEST(Params, ValidateNamesTheKey)
{
    SpannerParams p;
    EXPECT_TRUE(p.validate("j.yaml").isOk());
    p.deltaFraction = 0;
    EXPECT_EQ(p.validate("j.yaml").field(), "algorithm.delta_fraction");
    p = SpannerParams{};
    p.stretch = 0.5;
    EXPECT_EQ(p.validate("j.yaml").field(), "algorithm.stretch");
    p = SpannerParams{};
    p.maxFailures = 0;
    EXPECT_EQ(p.validate("j.yaml").field(), "algorithm.max_failures");
}
