// The OMPL export (omplbridge/planner_data_file.hpp): a roadmap built on a paper map, written as
// a PlannerDataStorage file, loads back into OMPL with every vertex, edge, weight and type, and
// OMPL's own PRM and LazyPRM, started from the loaded PlannerData, solve queries on the map with
// it (paths valid, no longer than the roadmap's own shortest path between the same vertices,
// which needs the real weights: with OMPL's default weight 1 they search for fewest edges).
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <fstream>
#include <memory>

#include "../test_support.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/omplbridge/planner_data_file.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
/// A Bolt roadmap of the paper's level3 map (2-D), stored as HDF5 and exported for OMPL, once.
struct Exported
{
    std::shared_ptr<MapSpace> space;
    RoadmapFile file;
    bolt::test::TempDir dir;
    std::string ompl;

    Exported()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        auto map = loadGridMap(bolt::test::paperMap(3));
        EXPECT_TRUE(map.isOk());
        space = std::make_shared<MapSpace>(std::make_shared<const GridMap>(*map), 2, 1.0);
        SpannerParams p;
        p.maxFailures = 2000;
        p.coverageFailures = 1000;
        SpannerBuilder b(*space, p);
        b.build();
        RoadmapMetadata m;
        m.algorithm = "bolt";
        m.spaceKind = "map2d";
        m.delta = b.derived().delta;
        m.lower = space->lower();
        m.upper = space->upper();
        const std::string h5 = dir.file("r.h5");
        EXPECT_TRUE(writeRoadmapFile(h5, b.roadmap(), m).isOk());
        auto rf = readRoadmapFile(h5);
        EXPECT_TRUE(rf.isOk()) << rf.status().toString();
        file = std::move(*rf);
        ompl = dir.file("r.ompl");
        const Status s = writePlannerDataFile(ompl, file.roadmap, file.meta.lower, file.meta.upper);
        EXPECT_TRUE(s.isOk()) << s.toString();
    }
    static Exported &get()
    {
        static Exported e;
        return e;
    }
};

double l1(const ob::State *s, const double *q, std::size_t d)
{
    const double *x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    double sum = 0;
    for (std::size_t i = 0; i < d; ++i)
        sum += std::fabs(x[i] - q[i]);
    return sum;
}

/// Pairs of roadmap vertices in one component, far apart, in a fixed order.
std::vector<std::pair<VertexId, VertexId>> farPairs(const Roadmap &g, std::size_t count)
{
    std::vector<std::pair<VertexId, VertexId>> out;
    for (VertexId a = 0; a < g.numVertices() && out.size() < count; a += 7)
        for (VertexId b = g.numVertices() - 1; b > a && out.size() < count; b -= 5)
            if (g.distance(a, b) > 50 && g.sameComponent(a, b))
            {
                out.emplace_back(a, b);
                break;
            }
    return out;
}

template <typename Planner>
void solveOnTheRoadmap(const char *name)
{
    auto &e = Exported::get();
    const Roadmap &g = e.file.roadmap;
    auto si = makeSpaceInformation(*e.space);
    ob::PlannerData pd(si);
    ob::PlannerDataStorage().load(e.ompl.c_str(), pd);
    ASSERT_EQ(pd.numVertices(), g.numVertices());
    auto planner = std::make_shared<Planner>(pd);
    // OMPL 1.5's LazyPRM frees its graph's states in clear(), not in its destructor (LeakSanitizer
    // found the 3.5 kB); clear it however the test ends.
    const std::shared_ptr<void> clearAtEnd(nullptr, [&](void *) { planner->clear(); });
    const auto pairs = farPairs(g, 6);
    ASSERT_GE(pairs.size(), 4u);
    for (const auto &[a, b] : pairs)
    {
        SCOPED_TRACE(std::string(name) + " query " + std::to_string(a) + " -> " + std::to_string(b));
        ob::ScopedState<> start(si), goal(si);
        for (std::size_t i = 0; i < g.dimension(); ++i)
        {
            start[i] = g.state(a)[i];
            goal[i] = g.state(b)[i];
        }
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(start, goal);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus st = planner->solve(ob::timedPlannerTerminationCondition(10.0));
        ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
        auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(path->check());
        EXPECT_EQ(l1(path->getState(0), g.state(a), g.dimension()), 0.0);
        EXPECT_EQ(l1(path->getState(path->getStateCount() - 1), g.state(b), g.dimension()), 0.0);
        // The planner's graph holds the roadmap (plus the start and goal, joined at distance 0,
        // and whatever it sampled), so its shortest path is at most the roadmap's.
        const double onRoadmap = g.shortestPathLength(a, b);
        EXPECT_LE(path->length(), onRoadmap + 1e-9) << "roadmap path " << onRoadmap;
    }
}
}  // namespace

TEST(PlannerDataFile, LoadsBackEveryVertexEdgeWeightAndType)
{
    auto &e = Exported::get();
    const Roadmap &g = e.file.roadmap;
    ASSERT_GT(g.numEdges(), 50u);
    auto si = makeSpaceInformation(*e.space);
    ob::PlannerData pd(si);
    ob::PlannerDataStorage().load(e.ompl.c_str(), pd);
    ASSERT_EQ(pd.numVertices(), g.numVertices());
    EXPECT_EQ(pd.numEdges(), 2 * g.numEdges());  // both directions, as OMPL's undirected roadmaps
    for (VertexId v = 0; v < g.numVertices(); ++v)
    {
        EXPECT_EQ(l1(pd.getVertex(v).getState(), g.state(v), g.dimension()), 0.0) << v;
        EXPECT_EQ(pd.getVertex(v).getTag(), static_cast<int>(g.type(v))) << v;
    }
    for (const Edge &edge : g.edges())
    {
        ob::Cost w(-1), back(-1);
        ASSERT_TRUE(pd.getEdgeWeight(edge.u, edge.v, &w)) << edge.u << "-" << edge.v;
        ASSERT_TRUE(pd.getEdgeWeight(edge.v, edge.u, &back));
        EXPECT_EQ(w.value(), edge.weight);
        EXPECT_EQ(back.value(), edge.weight);
        EXPECT_NE(edge.weight, 1.0);
    }
}

TEST(PlannerDataFile, OmplPrmSolvesQueriesOnTheExportedRoadmap)
{
    solveOnTheRoadmap<og::PRM>("PRM");
}

TEST(PlannerDataFile, OmplLazyPrmSolvesQueriesOnTheExportedRoadmap)
{
    solveOnTheRoadmap<og::LazyPRM>("LazyPRM");
}

TEST(PlannerDataFile, FailedWritesLeaveNoFile)
{
    auto &e = Exported::get();
    bolt::test::TempDir dir;
    const std::string missing = dir.file("no/such/folder/r.ompl");
    const Status s = writePlannerDataFile(missing, e.file.roadmap, {}, {});
    EXPECT_FALSE(s.isOk());
    EXPECT_EQ(s.file(), missing);
    EXPECT_EQ(s.field(), "file");
    // A vertex outside the given bounds is refused before anything is written.
    const std::string out = dir.file("r.ompl");
    const std::vector<double> lower{0, 0}, tight{1, 1};
    const Status b = writePlannerDataFile(out, e.file.roadmap, lower, tight);
    EXPECT_EQ(b.field(), "/roadmap/vertices");
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_TRUE(std::filesystem::is_empty(dir.path));
    // Without bounds (files written before /roadmap/lower existed) the export still works.
    EXPECT_TRUE(writePlannerDataFile(out, e.file.roadmap, {}, {}).isOk());
    std::ifstream in(out, std::ios::binary);
    EXPECT_TRUE(in.good());
}
