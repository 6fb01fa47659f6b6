#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "bolt/eval/arm_verify.hpp"
#include "bolt/eval/separation.hpp"

using namespace bolt;
using bolt::test::FnSpace;

namespace
{
SeparationOptions opts(std::size_t bins = 100, std::size_t samples = 200, std::size_t pairBins = 0)
{
    SeparationOptions o;
    o.bins = bins;
    o.samplesPerBin = samples;
    o.pairBins = pairBins;
    o.pairSamples = 100;
    return o;
}

std::size_t pieces(const JointPieces &p, std::size_t joint)
{
    return p.projections().at(joint).pieces;
}

/// q with joint j set to v, the others 0.5.
std::vector<double> at(std::size_t d, std::size_t j, double v)
{
    std::vector<double> q(d, 0.5);
    q[j] = v;
    return q;
}
}  // namespace

TEST(Separation, AWallAcrossTheSpaceSplitsItsJoint)
{
    const FnSpace s({0, 0}, {10, 10}, [](const double *q) { return q[0] < 4 || q[0] > 6; });
    const JointPieces p = JointPieces::estimate(s, opts());
    EXPECT_EQ(pieces(p, 0), 2u);
    EXPECT_EQ(pieces(p, 1), 1u);
    ASSERT_EQ(p.bands().size(), 1u);
    EXPECT_EQ(p.bands()[0].joint, 0u);
    // The band is the run of whole empty bins (0.1 wide) inside [4, 6].
    EXPECT_NEAR(p.bands()[0].lo, 4.0, 0.1 + 1e-9);
    EXPECT_NEAR(p.bands()[0].hi, 6.0, 0.1 + 1e-9);
    EXPECT_GE(p.bands()[0].lo, 4.0 - 1e-9);
    EXPECT_LE(p.bands()[0].hi, 6.0 + 1e-9);
    const double left[2] = {1, 5}, right[2] = {8, 5}, up[2] = {2, 9};
    EXPECT_EQ(p.separatingProjection(left, right), 0u);
    EXPECT_TRUE(p.separated(right, left));
    EXPECT_FALSE(p.separated(left, up));
    EXPECT_EQ(p.piece(0, at(2, 0, 1.0).data()), 0);
    EXPECT_EQ(p.piece(0, at(2, 0, 8.0).data()), 1);
    EXPECT_EQ(p.piece(0, at(2, 0, 5.0).data()), -1);   // inside the band: nothing is said
    EXPECT_EQ(p.piece(0, at(2, 0, 10.5).data()), -1);  // out of bounds
    const double inBand[2] = {5, 5};
    EXPECT_FALSE(p.separated(inBand, right));
}

TEST(Separation, AWallWithAGapSplitsNothing)
{
    // The wall leaves y > 9 open: 10 % of each band bin's draws are valid, found within 200.
    const FnSpace s({0, 0}, {10, 10}, [](const double *q) { return q[0] < 4 || q[0] > 6 || q[1] > 9; });
    const JointPieces p = JointPieces::estimate(s, opts());
    EXPECT_EQ(pieces(p, 0), 1u);
    EXPECT_TRUE(p.bands().empty());
    const double left[2] = {1, 5}, right[2] = {8, 5};
    EXPECT_FALSE(p.separated(left, right));
}

TEST(Separation, EmptyEndsOfABoundedRangeSplitNothing)
{
    const FnSpace s({0, 0}, {10, 10}, [](const double *q) { return q[0] > 1 && q[0] < 9; });
    const JointPieces p = JointPieces::estimate(s, opts());
    EXPECT_EQ(pieces(p, 0), 1u);
    EXPECT_TRUE(p.bands().empty());
    EXPECT_EQ(p.piece(0, at(2, 0, 0.5).data()), -1);
}

TEST(Separation, OnACircleOneBandSplitsNothingAndTwoDo)
{
    const double pi = std::acos(-1.0);
    const FnSpace one({-pi, 0}, {pi, 1}, [](const double *q) { return std::abs(q[0] - 1) > 0.3; }, 0.02, {1, 0});
    const JointPieces p1 = JointPieces::estimate(one, opts());
    EXPECT_EQ(pieces(p1, 0), 1u);
    EXPECT_TRUE(p1.bands().empty());
    const double a[2] = {0, 0.5}, b[2] = {2, 0.5};
    EXPECT_FALSE(p1.separated(a, b));  // round through pi

    const FnSpace two({-pi, 0}, {pi, 1}, [](const double *q) { return std::abs(std::abs(q[0]) - 1) > 0.3; }, 0.02,
                      {1, 0});
    const JointPieces p2 = JointPieces::estimate(two, opts());
    EXPECT_EQ(pieces(p2, 0), 2u);
    EXPECT_EQ(p2.bands().size(), 2u);
    const double nearPi[2] = {pi - 0.1, 0.5}, nearMinusPi[2] = {-pi + 0.1, 0.5};
    EXPECT_EQ(p2.separatingProjection(a, b), 0u);
    EXPECT_TRUE(p2.separated(a, nearPi));
    EXPECT_FALSE(p2.separated(b, nearPi));
    EXPECT_FALSE(p2.separated(nearPi, nearMinusPi));  // one piece across pi
    EXPECT_EQ(p2.piece(0, nearPi), p2.piece(0, nearMinusPi));

    // Empty around 0 and across pi: two pieces, one band of them through pi.
    const FnSpace across({-pi, 0}, {pi, 1},
                         [](const double *q) { return std::abs(q[0]) > 0.2 && std::abs(q[0]) < 2.8; }, 0.02, {1, 0});
    const JointPieces p3 = JointPieces::estimate(across, opts());
    EXPECT_EQ(pieces(p3, 0), 2u);
    ASSERT_EQ(p3.bands().size(), 3u);  // [-pi, -2.8], [-0.2, 0.2], [2.8, pi]: the first and last are one
    const double pos[2] = {1.5, 0.5}, neg[2] = {-1.5, 0.5};
    EXPECT_TRUE(p3.separated(pos, neg));
}

TEST(Separation, SameEstimateEveryRunAndOffMeansNothingSeparated)
{
    const FnSpace s({0, 0, 0}, {10, 10, 10}, [](const double *q) { return (q[1] < 3 || q[1] > 4) && q[0] + q[2] > 2; });
    const JointPieces a = JointPieces::estimate(s, opts(64, 50)), b = JointPieces::estimate(s, opts(64, 50));
    EXPECT_EQ(a.checks(), b.checks());
    ASSERT_EQ(a.bands().size(), b.bands().size());
    for (std::size_t k = 0; k < a.bands().size(); ++k)
    {
        EXPECT_EQ(a.bands()[k].joint, b.bands()[k].joint);
        EXPECT_EQ(a.bands()[k].lo, b.bands()[k].lo);
        EXPECT_EQ(a.bands()[k].hi, b.bands()[k].hi);
    }
    EXPECT_EQ(pieces(a, 1), 2u);
    // An empty bin costs every draw, an occupied one stops at its first valid state.
    EXPECT_GE(a.checks(), 50u * 3u);
    EXPECT_LT(a.checks(), 3u * 64u * 50u);

    const JointPieces off = JointPieces::estimate(s, opts(64, 0));
    const double lo[3] = {5, 1, 5}, hi[3] = {5, 8, 5};
    EXPECT_TRUE(a.separated(lo, hi));
    EXPECT_FALSE(off.separated(lo, hi));
    EXPECT_FALSE(off.enabled());
    EXPECT_TRUE(off.projections().empty());
    EXPECT_EQ(off.checks(), 0u);
    EXPECT_EQ(off.piece(1, lo), -1);
}

TEST(Separation, APairOfJointsSplitsWhatNoSingleJointDoes)
{
    // A diagonal wall across x + y = 10: every x and every y has valid states, the pair does not.
    const FnSpace s({0, 0, 0}, {10, 10, 10}, [](const double *q) { return std::abs(q[0] + q[1] - 10) > 1; });
    const JointPieces alone = JointPieces::estimate(s, opts(100, 200, 0));
    const double a[3] = {2, 2, 5}, b[3] = {8, 8, 5}, c[3] = {1, 4, 9};
    EXPECT_EQ(alone.projections().size(), 3u);
    EXPECT_FALSE(alone.separated(a, b));
    const JointPieces p = JointPieces::estimate(s, opts(100, 200, 32));
    ASSERT_EQ(p.projections().size(), 6u);  // 3 joints, 3 pairs
    EXPECT_EQ(pieces(p, 0), 1u);
    EXPECT_EQ(pieces(p, 1), 1u);
    EXPECT_EQ(p.projections()[3].joints, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(p.projections()[3].pieces, 2u);
    EXPECT_EQ(p.projections()[4].pieces, 1u);  // x, z
    EXPECT_EQ(p.separatingProjection(a, b), 3u);
    EXPECT_FALSE(p.separated(a, c));
    EXPECT_TRUE(p.bands().empty());  // bands are of single joints

    // A gap at one corner of the wall joins the two sides (cells touching at a corner count).
    const FnSpace gap({0, 0, 0}, {10, 10, 10},
                      [](const double *q) { return std::abs(q[0] + q[1] - 10) > 1 || (q[0] < 1 && q[1] > 9); });
    EXPECT_FALSE(JointPieces::estimate(gap, opts(100, 200, 32)).separated(a, b));
}

TEST(Separation, APairWithACircleJointWrapsItsGrid)
{
    // Joint 0 a circle: a diagonal wall from (-pi, 0) to (pi, 1) cuts the rectangle in two, but
    // on the cylinder the two halves meet across pi. No single joint is split either way.
    const double pi = std::acos(-1.0);
    auto valid = [pi](const double *q) { return std::abs(q[0] - (-pi + 2 * pi * q[1])) > 0.5; };
    const FnSpace circle({-pi, 0}, {pi, 1}, valid, 0.02, {1, 0});
    const FnSpace bounded({-pi, 0}, {pi, 1}, valid);
    const double a[2] = {-1, 0.8}, b[2] = {1, 0.2};
    const JointPieces round = JointPieces::estimate(circle, opts(100, 200, 32));
    EXPECT_EQ(round.projections()[2].pieces, 1u);
    EXPECT_FALSE(round.separated(a, b));
    const JointPieces p = JointPieces::estimate(bounded, opts(100, 200, 32));
    EXPECT_EQ(pieces(p, 0), 1u);
    EXPECT_EQ(pieces(p, 1), 1u);
    EXPECT_EQ(p.separatingProjection(a, b), 2u);  // the pair (0, 1), after the two joints
}

namespace
{
/// A wall across x in [4, 6] with a slit at y > 9.99 that 200 draws per bin miss.
bool slitWall(const double *q)
{
    return q[0] < 4 || q[0] > 6 || q[1] > 9.99;
}
}  // namespace

TEST(Separation, VerificationCountsSeparatedPairsAndThePlannersThatDisproveThem)
{
    const FnSpace s({0, 0}, {10, 10}, slitWall, 0.002);
    ArmVerifyOptions o;
    o.queries = 40;
    o.minBlocked = 5;
    o.referenceRuns = 0;  // no RRTConnect: it can find the slit, and what solves a pair here is the engine
    o.coverageSamples = 0;
    o.separation = opts(100, 200, 0);
    // A planner that knows the slit: up to y = 9.995, across, down.
    bool useSlit = false;
    QueryEngine engine;
    engine.sees = [](const double *) { return false; };
    engine.plan = [&](const std::vector<double> &a, const std::vector<double> &b, double)
    {
        PlanResult r;
        if (!useSlit && (a[0] < 4) != (b[0] < 4))
            return r;
        if (a[1] < 1 || b[1] < 1)  // the planner's roadmap does not reach y < 1
            return r;
        r.solved = true;
        r.path = {a, {a[0], 9.995}, {b[0], 9.995}, b};
        r.rawPath = r.path;
        return r;
    };
    engine.seenComponent = [](const double *q) -> std::size_t { return q[1] < 1 ? 3 : 10; };
    engine.largestComponent = 10;
    const ArmVerifyReport blind = verifyQueries(engine, s, s, 1.0, 3.0, o);
    // The sides' count, from the states alone.
    std::size_t across = 0, acrossBlocked = 0, pocket = 0;
    for (const ArmQueryRecord &q : blind.records)
    {
        const bool sides = (q.start[0] < 4) != (q.goal[0] < 4);
        EXPECT_EQ(q.separated(), sides);
        EXPECT_EQ(q.startComponent, q.start[1] < 1 ? 3u : 10u);
        EXPECT_EQ(q.goalComponent, q.goal[1] < 1 ? 3u : 10u);
        across += sides && q.inRandomSet;
        acrossBlocked += sides && q.blocked;
        pocket += !sides && q.inRandomSet && (q.start[1] < 1 || q.goal[1] < 1);
    }
    ASSERT_GT(across, 0u);
    ASSERT_GT(pocket, 0u);
    EXPECT_EQ(blind.random.unsolvedOffLargest, pocket);  // separated pairs are not counted again
    EXPECT_EQ(blind.random.separated, across);
    EXPECT_EQ(blind.blocked.separated, acrossBlocked);
    EXPECT_EQ(blind.random.separatedSolved, 0u);
    EXPECT_EQ(blind.random.solvedUnseparated, blind.random.solved);
    EXPECT_DOUBLE_EQ(blind.random.unseparatedSuccessRate(),
                     1.0 - static_cast<double>(pocket) / static_cast<double>(blind.random.queries - across));
    EXPECT_LT(blind.random.successRate(), 1.0);

    useSlit = true;
    const ArmVerifyReport seeing = verifyQueries(engine, s, s, 1.0, 3.0, o);
    EXPECT_EQ(seeing.random.separated, across);
    std::size_t acrossInPocket = 0;
    for (const ArmQueryRecord &q : seeing.records)
        acrossInPocket += q.inRandomSet && q.separated() && (q.start[1] < 1 || q.goal[1] < 1);
    EXPECT_EQ(seeing.random.separatedSolved, across - acrossInPocket);  // each disproves the band
    EXPECT_EQ(seeing.random.solved, seeing.random.queries - pocket - acrossInPocket);
    EXPECT_EQ(seeing.random.solvedUnseparated, seeing.random.queries - across - pocket);
    engine.seenComponent = nullptr;  // an engine without it counts no pocket
    EXPECT_EQ(verifyQueries(engine, s, s, 1.0, 3.0, o).random.unsolvedOffLargest, 0u);

    o.separation.samplesPerBin = 0;
    const ArmVerifyReport off = verifyQueries(engine, s, s, 1.0, 3.0, o);
    EXPECT_EQ(off.random.separated, 0u);
    EXPECT_FALSE(off.pieces.enabled());
}

TEST(Separation, ListedSetsGetAGridOfTheirOwn)
{
    // The diagonal wall of the pair test, seen only through a listed set (no automatic pairs).
    const FnSpace s({0, 0, 0}, {10, 10, 10}, [](const double *q) { return std::abs(q[0] + q[1] - 10) > 1; });
    SeparationOptions o = opts(100, 200, 0);
    o.sets = {{1, 0}};  // order does not matter
    o.setBins = 40;
    o.setSamples = 100;
    const JointPieces p = JointPieces::estimate(s, o);
    ASSERT_EQ(p.projections().size(), 4u);
    EXPECT_EQ(p.projections()[3].joints, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(p.projections()[3].bins, 40u);
    const double a[3] = {2, 2, 5}, b[3] = {8, 8, 5};
    EXPECT_EQ(p.separatingProjection(a, b), 3u);
    for (const std::vector<std::size_t> &bad : {std::vector<std::size_t>{}, {0, 1, 2, 0}, {1, 1}, {3}, {0, 1, 2, 2}})
    {
        o.sets = {bad};
        EXPECT_THROW(JointPieces::estimate(s, o), std::invalid_argument);
    }
    o.sets = {{0}};
    o.setBins = 1;
    EXPECT_THROW(JointPieces::estimate(s, o), std::invalid_argument);
}
