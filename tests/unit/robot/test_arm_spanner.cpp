// Issue 4: a 3-DOF arm spanner built to termination (Bolt preset), with the spanner property
// checked on 200 queries against shortest paths in a dense PRM* roadmap of the same space.
//
// The space: robots/arm6 with the planning joints shoulder_pan, shoulder_lift and elbow; the
// three wrist joints are not planning joints and stay at the model's passive value, 0 (the
// wrist points straight along the forearm, the "stretched" arm of test_arm_space.cpp). Self
// collision alone leaves most of that space free and most straight motions valid, so a scene
// is added: a floor just below the base and four posts around the arm. Posts and floor cut the
// free space into regions the arm can only reach by lifting over or folding past a post.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bolt/collision/arm_space.hpp"
#include "bolt/eval/prm_reference.hpp"
#include "bolt/eval/verify.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
const std::string kArm6 = bolt::test::sourceDir() + "/robots/arm6/arm6";

Obstacle box(const std::string &name, Eigen::Vector3d size, Eigen::Vector3d centre)
{
    Obstacle o;
    o.name = name;
    o.geometry.type = Geometry::Type::Box;
    o.geometry.size = size;
    o.geometry.origin.translation() = centre;
    return o;
}

/// A 3 m x 3 m floor whose top is 1 cm below the base, and four 12 cm x 12 cm posts, 1 m high,
/// 0.5 m from the base axis at azimuths 0.3 + k pi/2. The arm reaches about 1 m.
Scene floorAndPosts()
{
    Scene s;
    s.obstacles.push_back(box("floor", {3.0, 3.0, 0.1}, {0.0, 0.0, -0.06}));
    for (int k = 0; k < 4; ++k)
    {
        const double a = 0.3 + k * M_PI / 2;
        s.obstacles.push_back(
            box("post" + std::to_string(k), {0.12, 0.12, 1.0}, {0.5 * std::cos(a), 0.5 * std::sin(a), 0.5}));
    }
    return s;
}

std::shared_ptr<ArmSpace> arm3Space(const Scene &scene)
{
    LoadOptions lo;
    lo.planning.joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint"};
    auto m = bolt::test::loadOrDie(kArm6 + ".urdf", lo);
    if (!m)
        return nullptr;
    auto s = loadSrdf(kArm6 + ".srdf", *m);
    EXPECT_TRUE(s.isOk());
    auto w = CollisionWorld::create(m, s->disabled, scene);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    return std::make_shared<ArmSpace>(*w);
}

double invalidFraction(const CSpace &space, int samples)
{
    Rng rng(99, 0);
    std::vector<double> q(space.dimension());
    int invalid = 0;
    for (int i = 0; i < samples; ++i)
    {
        space.sampleUniform(rng, q.data());
        invalid += !space.isValid(q.data());
    }
    return static_cast<double>(invalid) / samples;
}

/// Damage that keeps every component connected but lengthens paths: only the edges of a
/// depth-first spanning forest (neighbours in insertion order, roots by increasing id) remain.
Roadmap depthFirstForest(const Roadmap &g)
{
    std::vector<char> seen(g.numVertices(), 0);
    std::vector<std::pair<VertexId, VertexId>> keep;
    for (VertexId root = 0; root < g.numVertices(); ++root)
    {
        if (seen[root])
            continue;
        seen[root] = 1;
        std::vector<std::pair<VertexId, std::size_t>> stack{{root, 0}};
        while (!stack.empty())
        {
            const VertexId u = stack.back().first;
            const auto nb = g.neighbors(u);
            if (stack.back().second >= nb.size())
            {
                stack.pop_back();
                continue;
            }
            const VertexId v = nb[stack.back().second++];
            if (seen[v])
                continue;
            seen[v] = 1;
            keep.emplace_back(std::min(u, v), std::max(u, v));
            stack.push_back({v, 0});
        }
    }
    std::sort(keep.begin(), keep.end());
    Roadmap h = g;
    for (const Edge &e : g.edges())
        if (!std::binary_search(keep.begin(), keep.end(), std::make_pair(e.u, e.v)))
            h.removeEdge(e.u, e.v);
    return h;
}

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TEST(ArmSpanner, Bolt3DofArmIsASpannerOfADensePrmStar)
{
    auto space = arm3Space(floorAndPosts());
    ASSERT_TRUE(space);
    ASSERT_EQ(space->dimension(), 3u);
    const auto &model = space->world().model();
    for (const char *wrist : {"wrist_1_joint", "wrist_2_joint", "wrist_3_joint"})
    {
        const int j = model.findJoint(wrist);
        ASSERT_GE(j, 0);
        EXPECT_EQ(model.joints()[j].variable, -1);
        EXPECT_EQ(model.passiveValue(j), 0.0);
    }

    // Not trivially free: self collision alone, then with the scene.
    auto selfOnly = arm3Space({});
    ASSERT_TRUE(selfOnly);
    const double selfInvalid = invalidFraction(*selfOnly, 5000), invalid = invalidFraction(*space, 5000);
    std::printf("invalid fraction of uniform samples: self collision only %.3f, with floor and posts %.3f\n",
                selfInvalid, invalid);
    EXPECT_GT(selfInvalid, 0.05);
    EXPECT_GT(invalid, 0.3);
    EXPECT_LT(invalid, 0.9);

    // The spanner, Bolt preset, to termination. M and M_coverage are below the paper's
    // 15000 / 5000 so the test stays short.
    SpannerParams p;
    p.algorithm = Algorithm::Bolt;
    p.switches = BoltSwitches::allOn();
    p.maxFailures = 1000;
    p.coverageFailures = 500;
    p.seed = 1;
    auto t0 = std::chrono::steady_clock::now();
    SpannerBuilder builder(*space, p);
    const BuildStats st = builder.build();
    const double buildSeconds = seconds(t0);
    ASSERT_EQ(st.status, BuildStatus::Complete);
    const Roadmap &g = builder.roadmap();
    const double delta = builder.derived().delta, stretch = builder.derived().stretch;
    std::printf(
        "spanner: %.1f s, %llu samples, lattice %llu of %llu points, %zu vertices, %zu edges, %zu components, "
        "Delta %.3f rad, t %.3f, quality from sample %llu, %llu edges cleared\n",
        buildSeconds, static_cast<unsigned long long>(st.samples), static_cast<unsigned long long>(st.latticeVertices),
        static_cast<unsigned long long>(st.latticePoints), g.numVertices(), g.numEdges(), g.numComponents(), delta,
        stretch, static_cast<unsigned long long>(st.qualityEnabledAt),
        static_cast<unsigned long long>(st.clearedEdges));
    std::printf("  outcomes:");
    for (std::size_t o = 1; o < st.outcomes.size(); ++o)
        std::printf(" %s %llu", sampleOutcomeName(static_cast<SampleOutcome>(o)),
                    static_cast<unsigned long long>(st.outcomes[o]));
    std::printf("\n");
    EXPECT_GE(st.consecutiveFailures, p.maxFailures);
    EXPECT_GT(stretch, 1.0);

    // The reference: PRM* with the default n, and 200 query pairs it connects.
    t0 = std::chrono::steady_clock::now();
    PrmReference ref(*space);
    const auto &rs = ref.stats();
    std::printf("PRM*: %.1f s, n %zu, k %zu, %zu of %zu candidate edges valid, %zu components, %.3f of draws invalid\n",
                seconds(t0), rs.vertices, rs.k, rs.edges, rs.candidateEdges, rs.components,
                static_cast<double>(rs.invalidDraws) / static_cast<double>(rs.draws));
    EXPECT_EQ(rs.vertices, ref.options().samples);
    EXPECT_LT(rs.edges, rs.candidateEdges);  // the scene blocks some motions
    t0 = std::chrono::steady_clock::now();
    std::size_t unreachable = 0;
    const auto queries = makeQueries(*space, ref, 200, 7, &unreachable);
    ASSERT_EQ(queries.size(), 200u);
    std::size_t blocked = 0;  // pairs whose straight motion is invalid, so the path must bend
    for (const auto &q : queries)
        blocked += !space->checkMotion(q.start.data(), q.goal.data());
    std::printf(
        "queries: %.1f s, 200 drawn, %zu redrawn (PRM* did not connect them), %zu with the straight motion "
        "blocked\n",
        seconds(t0), unreachable, blocked);
    EXPECT_GE(blocked, 50u);

    // Every query solved, every raw length within t * prm + 4 Delta.
    Roadmap work = g;
    const auto nn = buildNearest(work, *space, delta);
    t0 = std::chrono::steady_clock::now();
    const VerifyStats v = verifyRoadmap(work, nn, *space, delta, stretch, queries);
    const double minRatio = *std::min_element(v.rawRatios.begin(), v.rawRatios.end());
    std::printf(
        "verify: %.2f s, solved %zu/%zu, within bound %zu, raw/PRM* mean %.3f worst %.3f min %.3f, "
        "smoothed/PRM* mean %.3f (bound: t %.3f, additive 4 Delta %.3f)\n",
        seconds(t0), v.solved, v.queries, v.withinBound, v.meanRawRatio, v.worstRawRatio, minRatio, v.meanSmoothedRatio,
        v.stretch, v.additive);
    EXPECT_EQ(v.solved, queries.size());
    EXPECT_EQ(v.withinBound, queries.size());
    // Ratios on real data: some paths bend around the posts longer than PRM*'s.
    ASSERT_EQ(v.rawRatios.size(), queries.size());
    EXPECT_GT(v.worstRawRatio, 1.0);

    // The check can fail: a depth-first spanning forest of the same roadmap still solves every
    // query (same components) but its paths snake, and the bound catches it.
    Roadmap damaged = depthFirstForest(g);
    EXPECT_EQ(damaged.numComponents(), g.numComponents());
    const auto dnn = buildNearest(damaged, *space, delta);
    const VerifyStats dv = verifyRoadmap(damaged, dnn, *space, delta, stretch, queries);
    std::printf(
        "damaged (depth-first forest, %zu of %zu edges): solved %zu, within bound %zu, raw/PRM* mean %.3f "
        "worst %.3f\n",
        damaged.numEdges(), g.numEdges(), dv.solved, dv.withinBound, dv.meanRawRatio, dv.worstRawRatio);
    EXPECT_EQ(dv.solved, queries.size());
    EXPECT_LT(dv.withinBound, dv.solved);
}
