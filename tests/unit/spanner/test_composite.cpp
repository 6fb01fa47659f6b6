// The composite planner (spanner/composite.hpp) on two discs in a plane: each part is one disc
// alone (every state free), the full space is both discs with disc-disc collision, so only the
// product search sees the parts meet.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../test_support.hpp"
#include "bolt/spanner/composite.hpp"
#include "bolt/spanner/query.hpp"

using namespace bolt;
using bolt::test::FnSpace;

namespace
{
/// An 11 x 11 grid roadmap over [0, 10]^2, 4-connected; `gapAtX`: no edges across x = gapAtX + 0.5.
Roadmap grid(int gapAtX = -1)
{
    Roadmap g(2);
    for (int y = 0; y <= 10; ++y)
        for (int x = 0; x <= 10; ++x)
        {
            const double q[2] = {static_cast<double>(x), static_cast<double>(y)};
            g.addVertex(q, VertexType::Coverage);
        }
    auto id = [](int x, int y) { return static_cast<VertexId>(y * 11 + x); };
    for (int y = 0; y <= 10; ++y)
        for (int x = 0; x <= 10; ++x)
        {
            if (x < 10 && x != gapAtX)
                g.addEdge(id(x, y), id(x + 1, y));
            if (y < 10)
                g.addEdge(id(x, y), id(x, y + 1));
        }
    return g;
}

struct Discs
{
    FnSpace part{{0, 0}, {10, 10}, [](const double *) { return true; }};
    // Full state (x1, y1, x2, y2): the discs (squares of side 1) must not overlap.
    FnSpace full{{0, 0, 0, 0}, {10, 10, 10, 10}, [](const double *q) {
                     return std::max(std::abs(q[0] - q[2]), std::abs(q[1] - q[3])) >= 1.0;
                 }};
    Roadmap a = grid(), b = grid();
    std::vector<CompositePart> parts() { return {{&a, &part, {0, 1}, 1.5}, {&b, &part, {2, 3}, 1.5}}; }
};

bool pathValid(const CSpace &s, const std::vector<std::vector<double>> &p)
{
    for (std::size_t k = 1; k < p.size(); ++k)
        if (!s.checkMotion(p[k - 1].data(), p[k].data()))
            return false;
    return !p.empty();
}
}  // namespace

TEST(Composite, PartsThatNeverMeetFollowTheirOwnShortestPaths)
{
    Discs d;
    CompositePlanner planner(d.full, d.parts());
    // Disc 1 along the top row, disc 2 along the bottom row: no conflict.
    const double start[4] = {1, 9, 9, 1}, goal[4] = {9, 9, 1, 1};
    const CompositeResult r = planner.plan(start, goal, 5.0);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_DOUBLE_EQ(r.rawLength, 16.0);  // each disc 8 along its row
    EXPECT_EQ(r.stats.invalidEdges, 0u);
    EXPECT_EQ(r.rawPath.size(), 2u);  // the straight motion: checked first, valid
    EXPECT_TRUE(pathValid(d.full, r.rawPath));
    EXPECT_TRUE(pathValid(d.full, r.path));
    EXPECT_EQ(r.path.front(), std::vector<double>(start, start + 4));
    EXPECT_EQ(r.path.back(), std::vector<double>(goal, goal + 4));
    EXPECT_LE(r.length, r.rawLength + 1e-12);
}

TEST(Composite, DiscsThatSwapPlacesGetOutOfEachOthersWay)
{
    Discs d;
    CompositePlanner planner(d.full, d.parts());
    // The discs swap places along one row: the parts' own shortest paths collide head on.
    const double start[4] = {2, 5, 8, 5}, goal[4] = {8, 5, 2, 5};
    const CompositeResult r = planner.plan(start, goal, 10.0);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_GT(r.stats.invalidEdges, 0u);  // the product search found where they meet
    EXPECT_TRUE(pathValid(d.full, r.rawPath));
    EXPECT_TRUE(pathValid(d.full, r.path));
    // One disc steps one row aside and back: 2 longer than the conflict-free 12.
    EXPECT_DOUBLE_EQ(r.rawLength, 14.0);
    // Deterministic.
    const CompositeResult again = planner.plan(start, goal, 10.0);
    EXPECT_EQ(again.rawPath, r.rawPath);
    EXPECT_EQ(again.path, r.path);
}

TEST(Composite, StartAndGoalOffTheRoadmapJoinItsVisibleVertices)
{
    Discs d;
    CompositePlanner planner(d.full, d.parts());
    // The discs swap ends of the bottom row, off the grid: their straight motions meet, so the
    // roadmaps are used.
    const double start[4] = {0.4, 0.3, 5.6, 0.4}, goal[4] = {5.5, 0.2, 0.3, 0.2};
    ASSERT_FALSE(d.full.checkMotion(start, goal));
    const CompositeResult r = planner.plan(start, goal, 5.0);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_TRUE(pathValid(d.full, r.path));
    EXPECT_GE(r.rawLength + 1e-9, d.full.distance(start, goal));
}

TEST(Composite, APartWhoseEndsAreInDifferentComponentsFails)
{
    Discs d;
    d.a = grid(4);  // no edge between x = 4 and x = 5: a wall there in disc 1's own space
    const FnSpace walled({0, 0}, {10, 10}, [](const double *q) { return q[0] < 4.2 || q[0] > 4.8; });
    const FnSpace fullWalled({0, 0, 0, 0}, {10, 10, 10, 10},
                             [&](const double *q) { return walled.isValid(q) && d.full.isValid(q); });
    auto parts = d.parts();
    parts[0].space = &walled;
    CompositePlanner planner(fullWalled, parts);
    const double start[4] = {1, 9, 9, 1}, goal[4] = {9, 9, 1, 1};
    const CompositeResult r = planner.plan(start, goal, 5.0);
    EXPECT_FALSE(r.solved);
    EXPECT_NE(r.failure.find("different components"), std::string::npos) << r.failure;
}

TEST(Composite, APartThatStaysPutIsOneNode)
{
    Discs d;
    CompositePlanner planner(d.full, d.parts());
    // Disc 2 sits in the middle of disc 1's row: disc 1 must go round it.
    const double start[4] = {2, 5, 5, 5}, goal[4] = {8, 5, 5, 5};
    const CompositeResult r = planner.plan(start, goal, 10.0);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_TRUE(pathValid(d.full, r.rawPath));
    EXPECT_GT(r.stats.invalidEdges, 0u);
    // 6 along and a step of 2 around (disc 1 one row up and back, or disc 2 out and back).
    EXPECT_DOUBLE_EQ(r.rawLength, 8.0);
    EXPECT_EQ(r.rawPath.back(), std::vector<double>(goal, goal + 4));
}

TEST(Composite, CoverageNeedsAVertexWithinDeltaInEveryPart)
{
    Discs d;
    auto parts = d.parts();
    parts[0].delta = parts[1].delta = 0.3;
    CompositePlanner planner(d.full, parts);
    const double onVertices[4] = {1.1, 1.0, 8.0, 8.9};
    EXPECT_TRUE(planner.sees(onVertices));
    const double firstOff[4] = {1.5, 1.5, 8.0, 8.9};  // disc 1 is 1.0 from every vertex
    EXPECT_FALSE(planner.sees(firstOff));
    const double secondOff[4] = {1.0, 1.0, 8.5, 8.5};
    EXPECT_FALSE(planner.sees(secondOff));
}

TEST(Composite, BadPartsAreRefused)
{
    Discs d;
    auto parts = d.parts();
    parts[1].columns = {1, 2};  // column 1 twice, column 3 never
    EXPECT_THROW(CompositePlanner(d.full, parts), std::invalid_argument);
    parts = d.parts();
    parts[0].delta = 0;
    EXPECT_THROW(CompositePlanner(d.full, parts), std::invalid_argument);
    parts = d.parts();
    parts.pop_back();
    EXPECT_THROW(CompositePlanner(d.full, parts), std::invalid_argument);
    CompositeOptions o;
    o.attachments = 0;
    EXPECT_THROW(CompositePlanner(d.full, d.parts(), o), std::invalid_argument);
}
