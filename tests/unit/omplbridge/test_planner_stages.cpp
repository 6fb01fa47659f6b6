// The Bolt planner's stages one at a time (src/omplbridge/internal/planner_core.hpp, private to
// omplbridge: this test reaches it through the source tree): straight motions, connect, search
// with lazy validation, widen, repair and smoothing, on a chain roadmap along y = 25 of an empty
// 50 x 50 map, cut by a box or by a wall across the map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/space/map_space.hpp"
#include "bolt/util/rng.hpp"
#include "omplbridge/internal/planner_core.hpp"

using namespace bolt;
using detail::PlannerCore;
using detail::PlannerQuery;
using detail::RepairOutcome;

namespace
{
constexpr double kDelta = 6.93;
const std::function<bool()> never = [] { return false; }, always = [] { return true; };

/// 50 x 50 cells, free but for the cells x0 <= x < x1, y0 <= y < y1.
std::shared_ptr<MapSpace> mapWithBox(int x0, int y0, int x1, int y1)
{
    std::vector<std::string> rows(50, std::string(50, '.'));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '#';
    return std::make_shared<MapSpace>(bolt::test::mapFromArt(rows), 2, 1.0);
}

/// Vertices at x = 5, 9, ..., 45 on y = 25, each joined to the next.
Roadmap chain()
{
    Roadmap g(2);
    for (int x = 5; x <= 45; x += 4)
    {
        const double q[2] = {static_cast<double>(x), 25.0};
        g.addVertex(q, VertexType::Coverage);
        if (g.numVertices() > 1)
            g.addEdge(static_cast<VertexId>(g.numVertices() - 2), static_cast<VertexId>(g.numVertices() - 1));
    }
    return g;
}

struct Fixture
{
    std::shared_ptr<MapSpace> space;
    ompl::base::SpaceInformationPtr si;
    PlannerCore core;
    PlannerQuery q;
    BoltQueryStats stats;
    Fixture(std::shared_ptr<MapSpace> s, std::vector<std::vector<double>> waypoints)
        : space(std::move(s)), si(makeSpaceInformation(*space)), core(si.get(), chain(), kDelta, 0)
    {
        q.waypoints = std::move(waypoints);
        core.beginQuery(q);
    }
};
}  // namespace

TEST(PlannerStages, StraightMotionsAreTheAnswerWhenAllAreFree)
{
    Fixture f(mapWithBox(0, 0, 0, 0), {{5, 30}, {25, 40}, {45, 30}});
    ASSERT_TRUE(f.core.straightMotions(f.q, f.stats));
    const TaskPath p = f.core.straightPath(f.q);
    EXPECT_NEAR(p.length, 30 + 30, 1e-12);
    ASSERT_EQ(p.steps.size(), 3u);
    EXPECT_TRUE(p.steps[1].isWaypoint && p.steps[1].direct);
    // a box between the first two: the first motion is invalid, the rest not checked
    Fixture g(mapWithBox(10, 30, 20, 40), {{5, 30}, {25, 40}, {45, 30}});
    EXPECT_FALSE(g.core.straightMotions(g.q, g.stats));
    EXPECT_EQ(g.q.links[0].next, Check::Invalid);
    EXPECT_EQ(g.q.links[1].next, Check::Unknown);
}

TEST(PlannerStages, ConnectTakesTheVerticesWithinTheRadiusElseTheNearest)
{
    Fixture f(mapWithBox(0, 0, 0, 0), {{7, 27}, {25, 45}});
    f.core.connect(f.q, kDelta, 3, f.stats);
    // (7, 27): (5, 25) and (9, 25) at 4, (13, 25) at 8 > Delta
    ASSERT_EQ(f.q.links[0].attachments.size(), 2u);
    for (const Attachment &a : f.q.links[0].attachments)
    {
        EXPECT_NEAR(a.length, 4, 1e-12);
        EXPECT_EQ(a.check, Check::Unknown);  // checked lazily
    }
    // (25, 45): nothing within Delta (20 away): the 3 nearest, nearest first
    ASSERT_EQ(f.q.links[1].attachments.size(), 3u);
    EXPECT_NEAR(f.q.links[1].attachments[0].length, 20, 1e-12);
    EXPECT_LE(f.q.links[1].attachments[0].length, f.q.links[1].attachments[2].length);
}

TEST(PlannerStages, ValidateMarksTheCutEdgeAndTheNextSearchAvoidsIt)
{
    // the box cuts the chain between x = 21 and x = 29 (edges 21-25 and 25-29, vertex 25)
    Fixture f(mapWithBox(23, 20, 28, 30), {{5, 27}, {45, 27}});
    ASSERT_FALSE(f.core.straightMotions(f.q, f.stats));
    f.core.connect(f.q, kDelta, 20, f.stats);
    const TaskPath p = f.core.search(f.q, f.stats);
    ASSERT_TRUE(p.found);
    EXPECT_FALSE(f.core.validate(p, f.q, false, f.stats));
    EXPECT_GT(f.core.invalidEdges() + f.core.invalidVertices(), 0u);
    // nothing else connects the two ends; every candidate is still usable, so no widening
    const TaskPath again = f.core.search(f.q, f.stats);
    EXPECT_FALSE(again.found);
    EXPECT_FALSE(f.core.widen(f.q, 20));
    EXPECT_EQ(f.stats.searches, 2u);
}

TEST(PlannerStages, WidenAddsTheNearestOnceWhenEveryCandidateIsInvalid)
{
    Fixture f(mapWithBox(0, 0, 0, 0), {{5, 27}, {45, 27}});
    f.core.connect(f.q, kDelta, 4, f.stats);
    const std::size_t before = f.q.links[0].attachments.size();
    for (Attachment &a : f.q.links[0].attachments)
        a.check = Check::Invalid;
    EXPECT_TRUE(f.core.widen(f.q, 4));
    EXPECT_GT(f.q.links[0].attachments.size(), before);
    EXPECT_FALSE(f.core.widen(f.q, 4));  // once per waypoint
}

TEST(PlannerStages, RepairJoinsACutAndAFailedRepairKeepsNoSamples)
{
    BoltPlannerOptions o;
    {
        Fixture f(mapWithBox(23, 20, 28, 30), {{5, 27}, {45, 27}});
        f.core.straightMotions(f.q, f.stats);
        f.core.connect(f.q, kDelta, 20, f.stats);
        TaskPath p = f.core.search(f.q, f.stats);
        ASSERT_FALSE(f.core.validate(p, f.q, false, f.stats));
        ASSERT_FALSE(f.core.search(f.q, f.stats).found);
        Rng rng(1, 0);
        EXPECT_EQ(f.core.repair(f.q, o, kDelta, rng, never, f.stats), RepairOutcome::Joined);
        EXPECT_GT(f.stats.repairVertices, 0u);
        EXPECT_GT(f.core.frozen().numVertices(), f.core.frozen().numBaseVertices());
        // search and validate now succeed through the repair states
        bool valid = false;
        for (int round = 0; round < 50 && !valid; ++round)
        {
            p = f.core.search(f.q, f.stats);
            ASSERT_TRUE(p.found);
            valid = f.core.validate(p, f.q, false, f.stats);
        }
        EXPECT_TRUE(valid);
        const Path states = f.core.statesOf(p, f.q);
        for (std::size_t k = 0; k + 1 < states.size(); ++k)
            EXPECT_TRUE(f.space->checkMotion(states[k].data(), states[k + 1].data()));
    }
    {
        // a wall across the whole map: no repair can join the two sides
        Fixture f(mapWithBox(23, 0, 28, 50), {{5, 27}, {45, 27}});
        f.core.straightMotions(f.q, f.stats);
        f.core.connect(f.q, kDelta, 20, f.stats);
        const TaskPath p = f.core.search(f.q, f.stats);
        ASSERT_FALSE(f.core.validate(p, f.q, false, f.stats));
        o.maxRepairSamples = 300;
        Rng rng(1, 0);
        EXPECT_EQ(f.core.repair(f.q, o, kDelta, rng, never, f.stats), RepairOutcome::Exhausted);
        EXPECT_EQ(f.q.draws, 300u);
        EXPECT_EQ(f.core.frozen().numVertices(), f.core.frozen().numBaseVertices());
        EXPECT_EQ(f.stats.repairVertices, 0u);
        // a stop request ends it at once
        Rng rng2(2, 0);
        o.maxRepairSamples = 1000000;
        EXPECT_EQ(f.core.repair(f.q, o, kDelta, rng2, always, f.stats), RepairOutcome::Stopped);
    }
}

TEST(PlannerStages, SmoothingKeepsEveryViaPointAndIsNeverLonger)
{
    // the box cuts the chain and the straight motion to the via point, which lies past it on the
    // chain's line: the raw path runs along the chain and around the box through repair states
    Fixture f(mapWithBox(23, 20, 28, 30), {{5, 27}, {35, 25}, {45, 27}});
    ASSERT_FALSE(f.core.straightMotions(f.q, f.stats));
    f.core.connect(f.q, kDelta, 20, f.stats);
    TaskPath p;
    BoltPlannerOptions o;
    Rng rng(1, 0);
    for (int round = 0; round < 100; ++round)
    {
        p = f.core.search(f.q, f.stats);
        if (p.found && f.core.validate(p, f.q, false, f.stats))
            break;
        if (!p.found && !f.core.widen(f.q, 20))
        {
            ASSERT_EQ(f.core.repair(f.q, o, kDelta, rng, never, f.stats), RepairOutcome::Joined);
        }
    }
    ASSERT_TRUE(p.found);
    const Path raw = f.core.statesOf(p, f.q);
    const Path smooth = f.core.smooth(p, raw, true, 2, 7, 0);
    EXPECT_EQ(smooth.front(), f.q.waypoints[0]);
    EXPECT_EQ(smooth.back(), f.q.waypoints[2]);
    EXPECT_NE(std::find(smooth.begin(), smooth.end(), f.q.waypoints[1]), smooth.end());
    EXPECT_LE(pathLength(smooth), pathLength(raw) + 1e-9);
    for (std::size_t k = 0; k + 1 < smooth.size(); ++k)
        EXPECT_TRUE(f.space->checkMotion(smooth[k].data(), smooth[k + 1].data()));
    EXPECT_EQ(smooth, f.core.smooth(p, raw, true, 2, 7, 0));  // the same seed, the same path
    EXPECT_EQ(f.core.smooth(p, raw, false, 2, 7, 0), raw);    // simplify off: the raw states
}
