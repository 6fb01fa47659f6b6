// The Bolt planner (omplbridge/bolt_planner.hpp): on every paper map its queries succeed and give
// the same roadmap path length as A* on the stored graph (solveQuery); after 1-5 random boxes are
// added to a map, repaired paths are collision-free at a fine resolution or failures are reported
// as an OMPL status; a 3-step task passes through every via point; it runs inside
// ompl::tools::Benchmark next to RRTConnect.
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "../test_support.hpp"
#include "bolt/eval/reference.hpp"
#include "bolt/eval/verify.hpp"
#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/omplbridge/bolt_planner.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/space/added_obstacles.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/spanner/query.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
struct MapRoadmap
{
    std::shared_ptr<const GridMap> map;
    std::shared_ptr<MapSpace> space;
    Roadmap roadmap{2};
    double delta = 0;
};

/// A Bolt roadmap of paper map `level` (2-D), built once per test binary.
const MapRoadmap &paperRoadmap(int level)
{
    static std::map<int, MapRoadmap> cache;
    auto it = cache.find(level);
    if (it != cache.end())
        return it->second;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    MapRoadmap r;
    auto m = loadGridMap(bolt::test::paperMap(level));
    EXPECT_TRUE(m.isOk());
    r.map = std::make_shared<const GridMap>(*m);
    r.space = std::make_shared<MapSpace>(r.map, 2, 1.0);
    SpannerParams p;
    p.maxFailures = 3000;
    p.coverageFailures = 1000;
    SpannerBuilder b(*r.space, p);
    b.build();
    r.roadmap = b.roadmap();
    r.delta = b.derived().delta;
    return cache.emplace(level, std::move(r)).first->second;
}

std::vector<double> validState(const CSpace &space, Rng &rng)
{
    std::vector<double> q(space.dimension());
    do
        space.sampleUniform(rng, q.data());
    while (!space.isValid(q.data()));
    return q;
}

/// A start and a goal joined by a path in `space` (the maps have closed pockets).
std::pair<std::vector<double>, std::vector<double>> feasibleQuery(const CSpace &space, const GridReference &ref,
                                                                  Rng &rng)
{
    for (;;)
    {
        auto a = validState(space, rng), b = validState(space, rng);
        if (std::isfinite(ref.shortestLength(a.data(), b.data())))
            return {a, b};
    }
}

/// Clearance of the fine check: the planner checks motions every 0.25 cells, so between two
/// checked points a segment may come up to 1 - sqrt(1 - 0.125^2) = 0.008 cells closer to an
/// obstacle corner than the clearance of 1.
constexpr double kFineClearance = 0.99;

/// Every segment valid every 0.02 cells.
bool fineValid(const GridMap &map, const std::vector<std::vector<double>> &path)
{
    MapSpace fine(std::make_shared<const GridMap>(map), 2, kFineClearance, 0.02);
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
        if (!fine.checkMotion(path[k].data(), path[k + 1].data()))
            return false;
    return !path.empty();
}

std::vector<CellBox> randomBoxes(Rng &rng, const GridMap &map, int count)
{
    std::vector<CellBox> boxes;
    for (int k = 0; k < count; ++k)
    {
        const int w = 2 + static_cast<int>(rng.below(5)), h = 2 + static_cast<int>(rng.below(5));
        const int x = static_cast<int>(rng.below(static_cast<std::uint64_t>(map.width - w)));
        const int y = static_cast<int>(rng.below(static_cast<std::uint64_t>(map.height - h)));
        boxes.push_back({x, y, x + w - 1, y + h - 1});
    }
    return boxes;
}
}  // namespace

/// A chain of vertices x = 5, 9, ..., 45 along y = 25, each joined to the next.
static Roadmap chainAlongY25()
{
    Roadmap chain(2);
    for (int x = 5; x <= 45; x += 4)
    {
        const double q[2] = {static_cast<double>(x), 25.0};
        chain.addVertex(q, VertexType::Coverage);
        if (chain.numVertices() > 1)
            chain.addEdge(static_cast<VertexId>(chain.numVertices() - 2),
                          static_cast<VertexId>(chain.numVertices() - 1));
    }
    return chain;
}

TEST(FrozenRoadmap, CsrHoldsEveryEdgeAndSearchMatchesRoadmapAStar)
{
    const MapRoadmap &r = paperRoadmap(3);
    FrozenRoadmap f(r.roadmap);
    ASSERT_EQ(f.numVertices(), r.roadmap.numVertices());
    ASSERT_EQ(f.numEdges(), r.roadmap.numEdges());
    std::size_t degrees = 0;
    for (VertexId v = 0; v < f.numVertices(); ++v)
        f.forEachEdge(v,
                      [&](VertexId w, EdgeId e)
                      {
                          EXPECT_TRUE(r.roadmap.hasEdge(v, w));
                          EXPECT_EQ(f.edgeWeight(e), r.roadmap.distance(v, w));
                          ++degrees;
                      });
    EXPECT_EQ(degrees, 2 * r.roadmap.numEdges());
    for (VertexId a = 0; a < f.numVertices(); a += 17)
    {
        const VertexId b = static_cast<VertexId>(f.numVertices() - 1 - a);
        const std::vector<std::vector<double>> wps{{r.roadmap.state(a), r.roadmap.state(a) + 2},
                                                   {r.roadmap.state(b), r.roadmap.state(b) + 2}};
        std::vector<WaypointLinks> links(2);
        links[0].attachments = {{a, 0.0, Check::Valid}};
        links[1].attachments = {{b, 0.0, Check::Valid}};
        links[0].next = Check::Invalid;
        const TaskPath p = f.search(wps, links);
        const double expected = r.roadmap.shortestPathLength(a, b);
        ASSERT_EQ(p.found, std::isfinite(expected)) << a << " " << b;
        if (p.found)
        {
            EXPECT_NEAR(p.length, expected, 1e-9 * (1 + expected));
        }
    }
}

TEST(BoltPlanner, QueriesOnEveryPaperMapSucceedAndMatchAStarOnTheStoredGraph)
{
    for (int level = 1; level <= 5; ++level)
    {
        SCOPED_TRACE("level" + std::to_string(level));
        const MapRoadmap &r = paperRoadmap(level);
        auto nn = buildNearest(r.roadmap, *r.space, r.delta);
        Roadmap g = r.roadmap;
        RoadmapPlanner planner(*r.space, r.roadmap, r.delta);
        Rng rng(11, static_cast<std::uint64_t>(level));
        GridReference grid(*r.space);
        int compared = 0;
        for (int k = 0; k < 30; ++k)
        {
            const auto [a, b] = feasibleQuery(*r.space, grid, rng);
            QueryOptions o;
            o.connectRadius = r.delta;
            o.smooth = false;
            const QueryResult ref = solveQuery(g, nn, *r.space, a.data(), b.data(), o);
            const PlanResult p = planner.plan({a, b}, 5.0);
            ASSERT_TRUE(p.solved) << p.status << ": " << p.failure;
            EXPECT_TRUE(fineValid(*r.map, p.path));
            EXPECT_EQ(p.path.front(), a);
            EXPECT_EQ(p.path.back(), b);
            EXPECT_EQ(p.stats.invalidatedEdges, 0u);
            EXPECT_LE(p.stats.length, p.stats.rawLength + 1e-9);
            if (ref.solved)
            {
                EXPECT_NEAR(p.stats.rawLength, ref.rawLength, 1e-9 * (1 + ref.rawLength));
                ++compared;
            }
        }
        EXPECT_GE(compared, 28);  // solveQuery has no repair: a start may see no vertex
    }
}

TEST(BoltPlanner, RepairedPathsAfterAddedBoxesAreCollisionFreeOrReportedFailures)
{
    std::size_t feasible = 0, solved = 0, invalidated = 0, repaired = 0;
    for (int level = 1; level <= 5; ++level)
    {
        const MapRoadmap &r = paperRoadmap(level);
        for (int trial = 0; trial < 3; ++trial)
        {
            SCOPED_TRACE("level" + std::to_string(level) + " trial " + std::to_string(trial));
            Rng rng(23, static_cast<std::uint64_t>(level * 10 + trial));
            const GridMap changed = withBoxes(*r.map, randomBoxes(rng, *r.map, 1 + trial * 2));
            MapSpace env(std::make_shared<const GridMap>(changed), 2, 1.0);
            GridReference ref(env);
            RoadmapPlanner planner(env, r.roadmap, r.delta);
            for (int k = 0; k < 8; ++k)
            {
                const auto a = validState(env, rng), b = validState(env, rng);
                const bool possible = std::isfinite(ref.shortestLength(a.data(), b.data()));
                const PlanResult p = planner.plan({a, b}, 2.0);
                invalidated += p.stats.invalidatedEdges;
                repaired += p.stats.repairVertices > 0;
                if (p.solved)
                {
                    EXPECT_TRUE(possible);
                    EXPECT_TRUE(fineValid(changed, p.path)) << "query " << k;
                    EXPECT_EQ(p.path.front(), a);
                    EXPECT_EQ(p.path.back(), b);
                    ++solved;
                }
                else
                {
                    EXPECT_FALSE(p.failure.empty());
                    EXPECT_NE(p.status, "Exact solution");
                }
                feasible += possible;
            }
        }
    }
    EXPECT_GT(invalidated, 0u);  // the boxes did cut the roadmaps
    RecordProperty("repaired", static_cast<int>(repaired));
    EXPECT_GE(solved, feasible * 9 / 10) << solved << " of " << feasible << " feasible queries";
}

TEST(BoltPlanner, RepairReconnectsACutChain)
{
    // An empty 50 x 50 map and a roadmap that is one chain along y = 25; a box across its middle
    // leaves no roadmap path and no straight motion: only repair samples can join the two ends.
    auto blank = bolt::test::mapFromArt(std::vector<std::string>(50, std::string(50, '.')));
    const Roadmap chain = chainAlongY25();
    const GridMap cut = withBoxes(*blank, {{23, 20, 27, 30}});
    MapSpace env(std::make_shared<const GridMap>(cut), 2, 1.0);
    RoadmapPlanner planner(env, chain, 6.93);
    const PlanResult p = planner.plan({{5, 25}, {45, 25}}, 5.0);
    ASSERT_TRUE(p.solved) << p.failure;
    EXPECT_GT(p.stats.invalidatedEdges + p.stats.invalidatedVertices, 0u);
    EXPECT_GT(p.stats.repairVertices, 0u);
    RecordProperty("repair_draws", static_cast<int>(p.stats.repairDraws));
    std::cerr << "repair: " << p.stats.repairDraws << " draws, " << p.stats.repairVertices << " kept\n";
    EXPECT_TRUE(fineValid(cut, p.path));
    EXPECT_TRUE(fineValid(cut, p.rawPath));
    // the repair samples stay for the next query (no new repair needed)
    const PlanResult again = planner.plan({{9, 25}, {41, 25}}, 5.0);
    ASSERT_TRUE(again.solved);
    EXPECT_EQ(again.stats.repairDraws, 0u);
    EXPECT_EQ(again.stats.invalidatedEdges, 0u);  // the checks of the first query are kept too
    EXPECT_TRUE(fineValid(cut, again.path));
}

TEST(BoltPlanner, ThreeStepTaskPassesThroughEveryViaPoint)
{
    const MapRoadmap &r = paperRoadmap(3);
    RoadmapPlanner planner(*r.space, r.roadmap, r.delta);
    Rng rng(5, 0);
    GridReference grid(*r.space);
    for (int k = 0; k < 5; ++k)
    {
        std::vector<std::vector<double>> wps;
        while (wps.size() < 4)
        {
            auto q = validState(*r.space, rng);
            if (wps.empty() || std::isfinite(grid.shortestLength(wps.back().data(), q.data())))
                wps.push_back(q);
        }
        const PlanResult p = planner.plan(wps, 5.0);
        ASSERT_TRUE(p.solved) << p.failure;
        EXPECT_TRUE(fineValid(*r.map, p.path));
        // every via point on the path, in order
        std::size_t next = 0;
        for (const auto &q : p.path)
            if (next < wps.size() && q == wps[next])
                ++next;
        EXPECT_EQ(next, wps.size());
        // one A* over the 3 layers is as short as the 3 steps planned one by one
        double sum = 0;
        for (int i = 0; i < 3; ++i)
        {
            const PlanResult s = planner.plan({wps[i], wps[i + 1]}, 5.0);
            ASSERT_TRUE(s.solved);
            sum += s.stats.rawLength;
        }
        EXPECT_NEAR(p.stats.rawLength, sum, 1e-9 * (1 + sum));
    }
}

TEST(BoltPlanner, WeightedSearchStaysWithinItsWeight)
{
    // search_weight w: each raw roadmap path at most w times the shortest between the same
    // connections (the unweighted planner's, in the roadmap's own environment: nothing is
    // invalid), in fewer expansions over all queries. Below 1 is refused. No landmarks: with the
    // L1 heuristic alone the weight has the most to change.
    const MapRoadmap &r = paperRoadmap(3);
    BoltPlannerOptions plain, weighted;
    plain.landmarks = weighted.landmarks = 0;
    weighted.searchWeight = 2.0;
    RoadmapPlanner shortest(*r.space, r.roadmap, r.delta, plain), fast(*r.space, r.roadmap, r.delta, weighted);
    Rng rng(31, 0);
    GridReference grid(*r.space);
    std::size_t solved = 0, longer = 0, expandedShortest = 0, expandedFast = 0;
    for (int k = 0; k < 80; ++k)
    {
        std::vector<std::vector<double>> wps{validState(*r.space, rng), validState(*r.space, rng)};
        if (!std::isfinite(grid.shortestLength(wps[0].data(), wps[1].data())))
            continue;
        const PlanResult a = shortest.plan(wps, 5.0), b = fast.plan(wps, 5.0);
        ASSERT_TRUE(a.solved) << a.failure;
        ASSERT_TRUE(b.solved) << b.failure;
        EXPECT_TRUE(fineValid(*r.map, b.path));
        EXPECT_LE(b.stats.rawLength, 2.0 * a.stats.rawLength + 1e-9) << "query " << k;
        EXPECT_GE(b.stats.rawLength, a.stats.rawLength - 1e-9) << "query " << k;
        longer += b.stats.rawLength > a.stats.rawLength + 1e-9;
        expandedShortest += a.stats.expanded;
        expandedFast += b.stats.expanded;
        ++solved;
    }
    EXPECT_GE(solved, 20u);
    EXPECT_LT(expandedFast, expandedShortest);
    EXPECT_GT(longer, 0u);  // the weight does change paths here
    BoltPlannerOptions low;
    low.searchWeight = 0.9;
    EXPECT_FALSE(low.validate());
    EXPECT_NE(low.validate().toString().find("search_weight"), std::string::npos);
    auto si = makeSpaceInformation(*r.space);
    EXPECT_THROW(BoltPlanner(si, r.roadmap, r.delta, low), std::invalid_argument);
}

TEST(BoltPlanner, QuickSearchKeepsThePromiseOrSearchesAgain)
{
    // The quick search (quick_weight, with a stretch t): a returned raw path is at most
    // t x L1(start, goal) + 4 Delta, the promise from lower bounds alone, and at most the quick
    // weight times the shortest (weighted A*); one that breaks the promise is searched again and
    // the exact planner's path comes back. No landmarks: with the L1 heuristic alone the weight
    // has the most to change. t = 3 keeps most quick paths; t = 1e-9 (a promise of 4 Delta) turns
    // the long ones back.
    const MapRoadmap &r = paperRoadmap(3);
    BoltPlannerOptions exact, quick, strict;
    exact.landmarks = quick.landmarks = strict.landmarks = 0;
    quick.stretch = 3.0;
    quick.quickWeight = strict.quickWeight = 3.0;
    strict.stretch = 1e-9;
    EXPECT_EQ(exact.stretch, 0.0);  // no stretch given: the exact search alone
    RoadmapPlanner shortest(*r.space, r.roadmap, r.delta, exact), fast(*r.space, r.roadmap, r.delta, quick),
        tight(*r.space, r.roadmap, r.delta, strict);
    Rng rng(37, 0);
    GridReference grid(*r.space);
    std::size_t solved = 0, longer = 0, rejected = 0, kept = 0, expandedShortest = 0, expandedFast = 0;
    for (int k = 0; k < 200; ++k)
    {
        std::vector<std::vector<double>> wps{validState(*r.space, rng), validState(*r.space, rng)};
        if (!std::isfinite(grid.shortestLength(wps[0].data(), wps[1].data())))
            continue;
        const PlanResult a = shortest.plan(wps, 5.0), b = fast.plan(wps, 5.0), c = tight.plan(wps, 5.0);
        ASSERT_TRUE(a.solved) << a.failure;
        ASSERT_TRUE(b.solved) << b.failure;
        ASSERT_TRUE(c.solved) << c.failure;
        if (a.stats.searches == 0)
            continue;  // the straight motion: no search
        ++solved;
        const double l1 = r.roadmap.metric().distance(wps[0].data(), wps[1].data());
        EXPECT_FALSE(a.stats.quickRejected);
        EXPECT_TRUE(fineValid(*r.map, b.path));
        EXPECT_GE(b.stats.rawLength, a.stats.rawLength - 1e-9) << "query " << k;
        EXPECT_LE(b.stats.rawLength, 3.0 * a.stats.rawLength + 1e-9) << "query " << k;
        if (b.stats.quickRejected)
            EXPECT_NEAR(b.stats.rawLength, a.stats.rawLength, 1e-9 * (1 + a.stats.rawLength)) << "query " << k;
        else
            EXPECT_LE(b.stats.rawLength, 3.0 * l1 + 4 * r.delta + 1e-9) << "query " << k;
        longer += b.stats.rawLength > a.stats.rawLength + 1e-9;
        expandedShortest += a.stats.expanded;
        expandedFast += b.stats.expanded;
        if (c.stats.quickRejected)
        {
            ++rejected;
            EXPECT_NEAR(c.stats.rawLength, a.stats.rawLength, 1e-9 * (1 + a.stats.rawLength)) << "query " << k;
            EXPECT_GE(c.stats.searches, 2u);
        }
        else
        {
            ++kept;
            EXPECT_LE(c.stats.rawLength, 4 * r.delta + 1e-6) << "query " << k;
        }
    }
    EXPECT_GE(solved, 20u);
    EXPECT_GT(longer, 0u);  // the quick search does change paths here
    EXPECT_LT(expandedFast, expandedShortest);
    EXPECT_GT(rejected, 0u);
    EXPECT_GT(kept, 0u);
    // The OMPL parameters of the same names.
    auto si = makeSpaceInformation(*r.space);
    BoltPlanner planner(si, r.roadmap, r.delta);
    for (const char *name : {"quick_weight", "search_weight", "stretch"})
    {
        EXPECT_TRUE(planner.params().setParam(name, "2.5")) << name;
        EXPECT_EQ(std::stod(planner.params()[name].getValue()), 2.5) << name;
    }
    for (double bad : {0.5, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        BoltPlannerOptions o;
        o.quickWeight = bad;
        EXPECT_NE(o.validate().toString().find("quick_weight"), std::string::npos) << bad;
        BoltPlannerOptions t;
        t.stretch = bad == 0.5 ? -1.0 : bad;
        EXPECT_NE(t.validate().toString().find("stretch"), std::string::npos) << bad;
    }
}

TEST(BoltPlanner, BadInputIsAStatusNotAnExit)
{
    const MapRoadmap &r = paperRoadmap(3);
    RoadmapPlanner planner(*r.space, r.roadmap, r.delta);
    const PlanResult outside = planner.plan({{2, 2}, {60, 47}}, 1.0);
    EXPECT_FALSE(outside.solved);
    EXPECT_EQ(outside.status, "Invalid goal");
    const PlanResult blocked = planner.plan({{6, 2}, {47, 47}}, 1.0);  // (6, 2) is in collision
    EXPECT_EQ(blocked.status, "Invalid start");
    EXPECT_THROW(planner.plan({{2, 2, 2}, {47, 47}}, 1.0), std::invalid_argument);
    auto si = makeSpaceInformation(*r.space);
    EXPECT_THROW(BoltPlanner(si, Roadmap(3), r.delta), std::invalid_argument);
    BoltPlannerOptions o;
    o.connectionK = 0;
    EXPECT_THROW(BoltPlanner(si, r.roadmap, r.delta, o), std::invalid_argument);
}

TEST(OmplSpace, PassesOmplsOwnSanityChecks)
{
    // OMPL planners (and ompl::tools::Benchmark, through printProperties) run these checks; a
    // maximum extent smaller than the largest L1 distance fails them (found by LeakSanitizer:
    // the failed check leaks its states inside OMPL).
    const MapRoadmap &r = paperRoadmap(3);
    auto si = makeSpaceInformation(*r.space);
    EXPECT_NO_THROW(si->getStateSpace()->sanityChecks());
    const auto &b = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    double l1 = 0;
    for (std::size_t i = 0; i < b.low.size(); ++i)
        l1 += b.high[i] - b.low[i];
    EXPECT_DOUBLE_EQ(si->getMaximumExtent(), l1);
}

TEST(BoltPlanner, RunsInsideOmplBenchmarkNextToRrtConnect)
{
    const MapRoadmap &r = paperRoadmap(3);
    Rng rng(3, 0);
    const GridMap changed = withBoxes(*r.map, randomBoxes(rng, *r.map, 3));
    MapSpace env(std::make_shared<const GridMap>(changed), 2, 1.0);
    auto si = makeSpaceInformation(env);
    og::SimpleSetup ss(si);
    ob::ScopedState<> start(si), goal(si);
    const auto a = validState(env, rng);
    std::vector<double> b;
    GridReference ref(env);
    do
        b = validState(env, rng);
    while (env.distance(a.data(), b.data()) < 40 || !std::isfinite(ref.shortestLength(a.data(), b.data())));
    for (int i = 0; i < 2; ++i)
    {
        start[i] = a[i];
        goal[i] = b[i];
    }
    ss.setStartAndGoalStates(start, goal);
    ompl::tools::Benchmark bench(ss, "bolt-vs-rrtconnect");
    bench.addPlanner(std::make_shared<BoltPlanner>(si, r.roadmap, r.delta));
    bench.addPlanner(std::make_shared<og::RRTConnect>(si));
    ompl::tools::Benchmark::Request req(5.0, 4096.0, 2);
    req.displayProgress = false;
    req.saveConsoleOutput = false;
    bench.benchmark(req);
    const auto &exp = bench.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 2u);
    EXPECT_NE(exp.planners[0].name.find("Bolt"), std::string::npos);
    for (const auto &p : exp.planners)
    {
        ASSERT_EQ(p.runs.size(), 2u) << p.name;
        for (const auto &run : p.runs)
        {
            ASSERT_TRUE(run.count("solved BOOLEAN")) << p.name;
            EXPECT_EQ(run.at("solved BOOLEAN"), "1") << p.name;
            EXPECT_TRUE(run.count("time REAL"));
        }
    }
}

TEST(BoltPlanner, RepairedThreeStepTasksWithBoxesKeepEveryViaPoint)
{
    const MapRoadmap &r = paperRoadmap(4);
    std::size_t solved = 0, tasks = 0;
    for (int trial = 0; trial < 6; ++trial)
    {
        Rng rng(31, static_cast<std::uint64_t>(trial));
        const GridMap changed = withBoxes(*r.map, randomBoxes(rng, *r.map, 1 + trial % 5));
        MapSpace env(std::make_shared<const GridMap>(changed), 2, 1.0);
        GridReference grid(env);
        RoadmapPlanner planner(env, r.roadmap, r.delta);
        std::vector<std::vector<double>> wps;
        while (wps.size() < 4)
        {
            auto q = validState(env, rng);
            if (wps.empty() || std::isfinite(grid.shortestLength(wps.back().data(), q.data())))
                wps.push_back(q);
        }
        const PlanResult p = planner.plan(wps, 2.0);
        ++tasks;
        if (!p.solved)
            continue;
        ++solved;
        EXPECT_TRUE(fineValid(changed, p.path)) << "trial " << trial;
        std::size_t next = 0;
        for (const auto &q : p.path)
            if (next < wps.size() && q == wps[next])
                ++next;
        EXPECT_EQ(next, wps.size()) << "trial " << trial;
    }
    EXPECT_EQ(solved, tasks);
}

TEST(BoltPlanner, AFailedRepairIsAnAbortAndKeepsNoSamples)
{
    const MapRoadmap &r = paperRoadmap(1);
    // a wall across the map: (2, 2) and (2, 47) can no longer be joined
    const GridMap walled = withBoxes(*r.map, {{0, 24, 49, 26}});
    MapSpace env(std::make_shared<const GridMap>(walled), 2, 1.0);
    auto si = makeSpaceInformation(env);
    BoltPlannerOptions o;
    o.maxRepairSamples = 500;
    auto planner = std::make_shared<BoltPlanner>(si, r.roadmap, r.delta, o);
    planner->setup();
    ob::ScopedState<> start(si), goal(si);
    start[0] = 2;
    start[1] = 2;
    goal[0] = 2;
    goal[1] = 47;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    planner->setProblemDefinition(pdef);
    EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner->lastStats().repairDraws, 500u);
    EXPECT_NE(planner->failure().find("repair"), std::string::npos);
    EXPECT_GT(planner->lastStats().invalidatedEdges, 0u);
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), r.roadmap.numVertices());  // no repair sample kept
    // the time limit is a TIMEOUT
    o.maxRepairSamples = 100000000;
    planner->options() = o;
    EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(0.05)), ob::PlannerStatus::TIMEOUT);
    // after clear() the lazy checks are forgotten: every edge is Unknown again
    planner->clear();
    ob::PlannerData fresh(si);
    planner->getPlannerData(fresh);
    EXPECT_EQ(fresh.numEdges(), 2 * r.roadmap.numEdges());
}

TEST(BoltPlanner, ATrustedRoadmapIsNotReCheckedButItsConnectionsAre)
{
    // The cut chain again: trusted, the planner takes the stored chain through the box (it was
    // told the environment is the roadmap's); not trusted, it finds the cut. Either way the
    // start and goal connections are checked: a start inside the box fails.
    auto blank = bolt::test::mapFromArt(std::vector<std::string>(50, std::string(50, '.')));
    const Roadmap chain = chainAlongY25();
    const GridMap cut = withBoxes(*blank, {{23, 20, 27, 30}});
    MapSpace env(std::make_shared<const GridMap>(cut), 2, 1.0);
    BoltPlannerOptions trust;
    trust.trustRoadmap = true;
    trust.simplify = false;
    RoadmapPlanner trusted(env, chain, 6.93, trust);
    const PlanResult p = trusted.plan({{5, 26}, {45, 26}}, 5.0);
    ASSERT_TRUE(p.solved) << p.failure;
    EXPECT_EQ(p.stats.invalidatedEdges + p.stats.invalidatedVertices, 0u);
    EXPECT_EQ(p.stats.repairDraws, 0u);
    EXPECT_FALSE(fineValid(cut, p.rawPath));                       // through the box: the stored edges were believed
    EXPECT_FALSE(trusted.plan({{25, 25}, {45, 26}}, 1.0).solved);  // start in the box: still refused
    BoltPlannerOptions lazy = trust;
    lazy.trustRoadmap = false;
    RoadmapPlanner checked(env, chain, 6.93, lazy);
    const PlanResult q = checked.plan({{5, 26}, {45, 26}}, 5.0);
    ASSERT_TRUE(q.solved) << q.failure;
    EXPECT_GT(q.stats.invalidatedEdges + q.stats.invalidatedVertices, 0u);  // the vertex at x = 25 is in the box
    EXPECT_TRUE(fineValid(cut, q.rawPath));
}

TEST(BoltPlanner, TheSameQueryGivesOnePathFiftyTimes)
{
    // The smoothing draws random shortcuts: seeded per solve (seed, solve index), so the same
    // query on a cleared or a fresh planner gives one path, whatever OMPL's process RNG did.
    const MapRoadmap &r = paperRoadmap(3);
    Rng rng(21, 0);
    GridReference grid(*r.space);
    std::vector<std::pair<std::vector<double>, std::vector<double>>> queries;
    while (queries.size() < 3)
    {
        auto q = feasibleQuery(*r.space, grid, rng);
        if (!r.space->checkMotion(q.first.data(), q.second.data()))  // smoothing has work to do
            queries.push_back(std::move(q));
    }
    for (const auto &[a, b] : queries)
    {
        RoadmapPlanner planner(*r.space, r.roadmap, r.delta);
        const PlanResult first = planner.plan({a, b}, 5.0);
        ASSERT_TRUE(first.solved) << first.failure;
        ASSERT_GT(first.rawPath.size(), 2u);
        for (int k = 0; k < 50; ++k)
        {
            planner.clear();
            const PlanResult again = planner.plan({a, b}, 5.0);
            ASSERT_TRUE(again.solved);
            EXPECT_EQ(again.path, first.path) << "run " << k;
            EXPECT_EQ(again.rawPath, first.rawPath) << "run " << k;
        }
        RoadmapPlanner fresh(*r.space, r.roadmap, r.delta);
        EXPECT_EQ(fresh.plan({a, b}, 5.0).path, first.path);
        // Another seed may smooth otherwise, but the roadmap path is the same.
        BoltPlannerOptions o;
        o.seed = 99;
        RoadmapPlanner other(*r.space, r.roadmap, r.delta, o);
        EXPECT_EQ(other.plan({a, b}, 5.0).rawPath, first.rawPath);
    }
}
