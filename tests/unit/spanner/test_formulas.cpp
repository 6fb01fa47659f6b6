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

TEST(Formulas, BelowTheHighDimensionRuleThePaperFormulaIsClampedToStayPositive)
{
    // d < kHighDimension with a large delta: delta is clamped to beta / 5, so t = 5 d
    EXPECT_NEAR(computedStretch(3, 1.0, 0.3), 15.0, 1e-12);
    EXPECT_NEAR(computedStretchFor(3, 1.0, 0.3, 3.0), 15.0, 1e-12);
    double dd = 0;
    EXPECT_NEAR(computedStretchFor(2, 0.99, 0.1, 3.0, &dd), 2 * 0.99 / (0.99 - 0.4), 1e-12);
    EXPECT_DOUBLE_EQ(dd, 0.1);
}

TEST(Formulas, HighDimensionsUseTheJobStretchOfAtMostThreeByDefault)
{
    // The paper's t = d beta / (beta - 4 delta) is at least d for every delta >= 0, so from
    // d = 4 on it cannot stay at or below 3; there the computed stretch is `stretch` (3).
    for (int d = 1; d <= 3; ++d)
        for (double dd : {0.0, 0.01, 0.05})
            EXPECT_GE(computedStretch(d, 1.0, dd), d - 1e-12);
    SpannerParams p;
    for (int d = kHighDimension; d <= 12; ++d)
    {
        const double extent = std::sqrt(static_cast<double>(d)) * 2 * M_PI;
        const auto r = deriveParams(p, d, extent);
        EXPECT_GT(r.latticeStep, 0);
        EXPECT_DOUBLE_EQ(r.stretch, 3.0) << d;
        EXPECT_TRUE(r.stretchFromDimension) << d;
        EXPECT_FALSE(r.denseDeltaClamped) << d;
        EXPECT_DOUBLE_EQ(r.denseDelta, 0.1 * r.delta) << d;
    }
    EXPECT_FALSE(deriveParams(p, 3, 10.0).stretchFromDimension);
    // a job's stretch is the high-dimension value (computed_stretch on) ...
    p.stretch = 1.5;
    EXPECT_DOUBLE_EQ(deriveParams(p, 6, 10.0).stretch, 1.5);
    // ... and overrides everywhere with computed_stretch off
    p.switches.computedStretch = false;
    EXPECT_DOUBLE_EQ(deriveParams(p, 2, 10.0).stretch, 1.5);
}

TEST(Formulas, InterfaceAndQualityStretchesAreOneOnMapsAndTInHighDimensions)
{
    struct Stretch
    {
        double SpannerParams::*given;
        double DerivedParams::*used;
        const char *field;
    };
    for (const Stretch &x :
         {Stretch{&SpannerParams::interfaceStretch, &DerivedParams::interfaceStretch, "interfaceStretch"},
          Stretch{&SpannerParams::qualityStretch, &DerivedParams::qualityStretch, "qualityStretch"}})
    {
        SpannerParams p;
        EXPECT_DOUBLE_EQ(deriveParams(p, 2, 69.3).*x.used, 1.0) << x.field;
        EXPECT_DOUBLE_EQ(deriveParams(p, 3, 69.3).*x.used, 1.0) << x.field;
        p.stretch = 2.0;
        for (int d = kHighDimension; d <= 12; ++d)
            EXPECT_DOUBLE_EQ(deriveParams(p, d, 10.0).*x.used, 2.0) << x.field << d;
        p.*x.given = 1.5;  // a job's value, everywhere
        EXPECT_DOUBLE_EQ(deriveParams(p, 2, 69.3).*x.used, 1.5) << x.field;
        EXPECT_DOUBLE_EQ(deriveParams(p, 6, 10.0).*x.used, 1.5) << x.field;
        p.*x.given = 0.5;
        const Status st = p.validate("job.yaml");
        ASSERT_FALSE(st) << x.field;
        EXPECT_EQ(st.field(), x.field);
    }
    // SPARS2 (no L1 relaxation): every interface edge; the quality stretch is then unused.
    SpannerParams p;
    p.switches.l1Relaxation = false;
    EXPECT_DOUBLE_EQ(deriveParams(p, 6, 10.0).interfaceStretch, 0.0);
}

TEST(Formulas, ComputedStretchCanBeSwitchedOff)
{
    SpannerParams p;
    p.switches.computedStretch = false;
    p.stretch = 3.0;
    EXPECT_DOUBLE_EQ(deriveParams(p, 2, 69.3).stretch, 3.0);
}

TEST(Params, ValidateNamesTheParameter)
{
    // The spanner names its own parameters; the job layer turns them into job keys (Job tests).
    SpannerParams p;
    EXPECT_TRUE(p.validate("j.yaml").isOk());
    p.deltaFraction = 0;
    EXPECT_EQ(p.validate("j.yaml").field(), "deltaFraction");
    EXPECT_EQ(p.validate("j.yaml").file(), "j.yaml");
    p = SpannerParams{};
    p.stretch = 0.5;
    EXPECT_EQ(p.validate("j.yaml").field(), "stretch");
    p = SpannerParams{};
    p.maxFailures = 0;
    EXPECT_EQ(p.validate("j.yaml").field(), "maxFailures");
    p = SpannerParams{};
    p.tileSize = {2, 2};
    EXPECT_TRUE(p.checkDimension(2, "j.yaml").isOk());
    EXPECT_EQ(p.checkDimension(3, "j.yaml").field(), "tileSize");
    p.latticeSpacing = {0.1, 0.2, 0.3};
    EXPECT_EQ(p.checkDimension(2, "j.yaml").field(), "latticeSpacing");
}
