// Issue 6 on an arm: the Bolt planner (RoadmapPlanner) answers queries on a roadmap of robots/arm6
// built with self collision only, in a scene with an obstacle the roadmap was not built with.
// Every returned path segment, smoothed and raw, is re-checked at 0.002 rad against an ArmSpace of
// the same scene with the obstacle 1.5 cm thinner on every side: no collision. The planner checks
// motions every 0.01 rad (no joint moves more than that between two checked states), so a point
// of the arm moves at most about 2.7 cm between them (the sum of its distances from the six joint
// axes, at most 2.7 m, times 0.01) and a contact the checks miss goes less than half of that deep;
// with the full obstacle the re-check failed about one run in fifteen (at the job's 0.05 rad: a
// sweep between checked states can cut a corner of the post).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
const std::string kArm6 = bolt::test::sourceDir() + "/robots/arm6/arm6";

ArmSpec arm6Spec(const std::string &scene, double resolution = 0.05)
{
    ArmSpec s;
    s.urdf = kArm6 + ".urdf";
    s.srdf = kArm6 + ".srdf";
    s.group = "arm";
    s.scene = scene;
    s.resolution = resolution;
    return s;
}

/// The build of jobs/arm6/arm6-small.yaml with a quarter of its sample budget (about 1 s).
SpannerParams smallArmParams()
{
    SpannerParams p;
    p.switches.latticeEdges = true;
    p.deltaFraction = 0.15;
    p.maxFailures = 300;
    p.coverageFailures = 150;
    p.latticeSpacing.assign(6, 1.5);
    p.tileSize = {2};
    p.maxSamples = 5000;
    p.seed = 1;
    return p;
}

/// Index of the first segment of `path` that the fine space finds invalid, or -1.
int firstInvalidSegment(const ArmSpace &fine, const std::vector<std::vector<double>> &path)
{
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        if (!fine.checkMotion(path[i].data(), path[i + 1].data()))
            return static_cast<int>(i);
    return -1;
}
}  // namespace

TEST(ArmQuery, PathsInAnAddedSceneAreCollisionFreeAtFineResolution)
{
    auto built = loadArm(arm6Spec(""));
    ASSERT_TRUE(built.isOk()) << built.status().toString();
    SpannerBuilder builder(*built->space, smallArmParams());
    builder.build();
    const Roadmap &g = builder.roadmap();
    const double delta = builder.derived().delta;
    ASSERT_GT(g.numVertices(), 1000u);

    // A 10 x 10 x 50 cm post 0.6 m from the base, where the stretched arm points at pan 0.
    bolt::test::TempDir tmp;
    const std::string scene = tmp.file(
        "post.xml", "<scene><box name=\"post\" size=\"0.1 0.1 0.5\"><origin xyz=\"-0.6 0 0.25\"/></box></scene>\n");
    auto current = loadArm(arm6Spec(scene, 0.01));
    ASSERT_TRUE(current.isOk()) << current.status().toString();
    // the same post 1.5 cm thinner on every side (and lower at the top), checked every 0.002 rad
    const std::string thinner =
        tmp.file("post-thin.xml",
                 "<scene><box name=\"post\" size=\"0.07 0.07 0.485\"><origin xyz=\"-0.6 0 0.2425\"/></box></scene>\n");
    auto thin = loadArm(arm6Spec(thinner, 0.002));
    ASSERT_TRUE(thin.isOk()) << thin.status().toString();
    ArmSpaceOptions fineOptions;
    fineOptions.resolution = 0.002;
    const ArmSpace fine(thin->world, fineOptions);

    BoltPlannerOptions options;
    options.maxRepairSamples = 300;
    RoadmapPlanner planner(*current->space, g, delta, options);

    // The swing of the stretched arm through pan 0: free without the post, blocked with it; the
    // roadmap's lattice vertices on the way are in the post, found lazily.
    const std::vector<double> start{-2.5, 0, 0, -1.5708, 0, 0}, goal{2.5, 0, 0, -1.5708, 0, 0};
    ASSERT_TRUE(built->space->checkMotion(start.data(), goal.data()));
    ASSERT_TRUE(fine.isValid(start.data()) && fine.isValid(goal.data()));
    ASSERT_FALSE(fine.checkMotion(start.data(), goal.data()));
    const PlanResult swing = planner.plan({start, goal}, 10.0);
    ASSERT_TRUE(swing.solved) << swing.failure;
    EXPECT_GT(swing.stats.invalidatedVertices + swing.stats.invalidatedEdges, 0u);
    EXPECT_EQ(swing.path.front(), start);
    EXPECT_EQ(swing.path.back(), goal);
    EXPECT_EQ(firstInvalidSegment(fine, swing.path), -1);
    EXPECT_EQ(firstInvalidSegment(fine, swing.rawPath), -1);

    // Random valid pairs in the scene: every solved path (smoothed and raw) is free at 0.002 rad.
    Rng rng(11, 0);
    std::vector<double> a(6), b(6);
    int solved = 0, queries = 0, segments = 0;
    while (queries < 20)
    {
        fine.sampleUniform(rng, a.data());
        fine.sampleUniform(rng, b.data());
        if (!fine.isValid(a.data()) || !fine.isValid(b.data()))
            continue;
        ++queries;
        const PlanResult r = planner.plan({a, b}, 10.0);
        if (!r.solved)
        {
            EXPECT_FALSE(r.failure.empty());
            continue;
        }
        ++solved;
        segments += static_cast<int>(r.path.size() + r.rawPath.size()) - 2;
        EXPECT_EQ(r.path.front(), a);
        EXPECT_EQ(r.path.back(), b);
        EXPECT_EQ(firstInvalidSegment(fine, r.path), -1) << "query " << queries;
        EXPECT_EQ(firstInvalidSegment(fine, r.rawPath), -1) << "query " << queries;
    }
    std::printf(
        "roadmap %zu vertices, Delta %.3f; swing: %zu edges and %zu vertices invalidated, length %.3f; "
        "random: %d of %d solved, %d segments checked at 0.002 rad\n",
        g.numVertices(), delta, swing.stats.invalidatedEdges, swing.stats.invalidatedVertices, swing.stats.length,
        solved, queries, segments);
    EXPECT_GE(solved, 10);
}
