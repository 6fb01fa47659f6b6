#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "bolt/eval/verify.hpp"
#include "bolt/parallel/tbb_executor.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;

namespace
{
std::shared_ptr<MapSpace> paperSpace(int level, int dim)
{
    auto map = loadGridMap(bolt::test::paperMap(level));
    EXPECT_TRUE(map.isOk());
    return std::make_shared<MapSpace>(std::make_shared<const GridMap>(*map), dim, 1.0);
}
}  // namespace

TEST(Build, SameSeedGivesABitIdenticalRoadmap)
{
    auto space = paperSpace(3, 2);
    for (Algorithm a : {Algorithm::Bolt, Algorithm::Spars2})
    {
        SpannerParams p;
        p.algorithm = a;
        p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
        p.maxFailures = 2000;
        p.coverageFailures = 1000;
        SpannerBuilder b1(*space, p), b2(*space, p);
        b1.build();
        b2.build();
        EXPECT_EQ(roadmapContentHash(b1.roadmap()), roadmapContentHash(b2.roadmap()));
        p.seed = 2;
        SpannerBuilder b3(*space, p);
        b3.build();
        EXPECT_NE(roadmapContentHash(b1.roadmap()), roadmapContentHash(b3.roadmap()));
    }
}

TEST(Build, BudgetStopsTheBuildAndSaysSo)
{
    auto space = paperSpace(3, 2);
    SpannerParams p;
    p.maxSamples = 100;
    SpannerBuilder b(*space, p);
    const auto st = b.build();
    EXPECT_EQ(st.status, BuildStatus::BudgetReached);
    EXPECT_EQ(st.samples, 100u);
    SpannerParams q;
    q.maxFailures = 500;
    q.coverageFailures = 200;
    SpannerBuilder c(*space, q);
    EXPECT_EQ(c.build().status, BuildStatus::Complete);
    EXPECT_GE(c.stats().consecutiveFailures, 500u);
}

TEST(Build, LatticeCoversAnObstacleFreeSpaceAlone)
{
    // The paper: without obstacles the random phase adds no vertex beyond the lattice.
    auto space = paperSpace(1, 2);
    SpannerParams p;
    p.maxFailures = 3000;
    p.coverageFailures = 1000;
    SpannerBuilder b(*space, p);
    b.build();
    const auto counts = b.latticeCounts();
    EXPECT_EQ(counts[0], 8u);  // floor(49 / 6.86) + 1
    std::size_t lattice = 0;
    for (VertexId v = 0; v < b.roadmap().numVertices(); ++v)
        lattice += b.roadmap().type(v) == VertexType::Lattice;
    EXPECT_EQ(lattice, 63u);  // 64 points, the one on the obstacle cell (0,0) is invalid
    EXPECT_EQ(b.roadmap().numVertices(), lattice);
}

// The spanner property: every query within t * optimal + 4 Delta, on level1 - level3 at the
// paper's M = 15000, against the independent grid reference.
class SpannerProperty : public ::testing::TestWithParam<int>
{
};

TEST_P(SpannerProperty, EveryQueryWithinTheStretchBound)
{
    auto space = paperSpace(GetParam(), 2);
    SpannerParams p;  // Bolt, the paper's parameters
    SpannerBuilder b(*space, p);
    ASSERT_EQ(b.build().status, BuildStatus::Complete);
    GridReference ref(*space);
    const auto queries = makeQueries(*space, ref, 300, 11);
    ASSERT_EQ(queries.size(), 300u);
    Roadmap g = b.roadmap();
    auto nn = buildNearest(g, *space, b.derived().delta);
    const auto s = verifyRoadmap(g, nn, *space, b.derived().delta, b.derived().stretch, queries);
    EXPECT_EQ(s.solved, s.queries);
    EXPECT_EQ(s.withinBound, s.solved);
    EXPECT_LT(s.meanRawRatio, 1.2);
    EXPECT_GE(s.meanRawRatio, 0.99);  // never (much) shorter than the optimum
}
INSTANTIATE_TEST_SUITE_P(PaperMaps, SpannerProperty, ::testing::Values(1, 2, 3));

TEST(Build, TwoThreadsGiveTheSameRoadmapAsOne)
{
    // Batches pre-checked in parallel, committed in order: the roadmap must not change (both
    // algorithms, so every criterion and the quality samples run through the memo).
    auto space = paperSpace(3, 3);
    for (Algorithm a : {Algorithm::Bolt, Algorithm::Spars2})
    {
        SpannerParams p;
        p.algorithm = a;
        p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
        p.maxFailures = 600;
        p.coverageFailures = 300;
        p.sampleBatch = 24;
        SpannerBuilder serial(*space, p), parallel(*space, p);
        TbbExecutor two(2);
        parallel.setExecutor(&two);
        serial.build();
        parallel.build();
        EXPECT_EQ(roadmapContentHash(parallel.roadmap()), roadmapContentHash(serial.roadmap())) << algorithmName(a);
        EXPECT_EQ(parallel.stats().samples, serial.stats().samples);
        EXPECT_GT(serial.stats().outcomes[static_cast<std::size_t>(SampleOutcome::QualityEdge)] +
                      serial.stats().outcomes[static_cast<std::size_t>(SampleOutcome::QualityPath)],
                  0u);
    }
}

TEST(Build, TheParallelCommitRedoesNoCheckItsPreCheckMade)
{
    // With one sample per batch nothing changes between a sample's pre-check and its commit, so
    // the commit must find every motion it asks for (the visible neighbours, the connectivity
    // criterion's direct edges, the interface criterion's edge) in the pre-check's memo. Quality
    // stays off (it draws near samples whose later checks depend on the commit).
    auto space = paperSpace(3, 3);
    for (unsigned batch : {1u, 24u})
    {
        SpannerParams p;
        p.algorithm = Algorithm::Bolt;
        p.switches = BoltSwitches::allOn();
        p.coverageFailures = 1000000;
        p.maxSamples = 3000;
        p.sampleBatch = batch;
        SpannerBuilder serial(*space, p), parallel(*space, p);
        TbbExecutor two(2);
        parallel.setExecutor(&two);
        serial.build();
        parallel.build();
        EXPECT_EQ(roadmapContentHash(parallel.roadmap()), roadmapContentHash(serial.roadmap())) << batch;
        const auto &o = parallel.stats().outcomes;
        EXPECT_GT(o[static_cast<std::size_t>(SampleOutcome::InterfaceEdge)], 0u);
        EXPECT_GT(o[static_cast<std::size_t>(SampleOutcome::ConnectivityDirectEdge)], 0u);
        if (batch == 1)
            EXPECT_EQ(parallel.stats().commitChecks, 0u);
        else  // later samples of a batch see the roadmap change: some checks are redone
            EXPECT_LT(parallel.stats().commitChecks, parallel.stats().samples);
    }
}

TEST(Build, SettledInterfacePairsKeepNoPointsAndChangeNothing)
{
    // A pair (r, r') of v with |r v| + |v r'| <= q |r r'| can never ask for an addition (the path
    // r-v-r' is within q of any r-r' connection): its records keep bare sides. The roadmap, the
    // records and which of their sides are set must be those of a build that keeps every point.
    auto space = paperSpace(3, 3);
    for (double q : {1.0, 3.0})
    {
        SpannerParams p;  // Bolt
        p.switches.delayedQuality = false;
        p.qualityStretch = q;
        p.maxSamples = 1500;
        SpannerParams keep = p;
        keep.bareSettledInterfaces = false;
        SpannerBuilder bare(*space, p), full(*space, keep);
        bare.build();
        full.build();
        EXPECT_EQ(roadmapContentHash(bare.roadmap()), roadmapContentHash(full.roadmap())) << q;
        const InterfaceStore &a = bare.interfaces(), &b = full.interfaces();
        ASSERT_EQ(a.records(), b.records()) << q;
        ASSERT_GT(a.records(), 100u) << q;
        const Roadmap &g = bare.roadmap();
        std::size_t settled = 0;
        for (VertexId v = 0; v < a.size(); ++v)
        {
            ASSERT_EQ(a.slots(v).size(), b.slots(v).size());
            for (std::size_t i = 0; i < a.slots(v).size(); ++i)
            {
                const InterfaceStore::Slot &x = a.slots(v)[i], &y = b.slots(v)[i];
                ASSERT_EQ(x.key, y.key);
                EXPECT_EQ(x.hasA(), y.hasA());
                EXPECT_EQ(x.hasB(), y.hasB());
                const VertexId r = static_cast<VertexId>(x.key >> 32), rp = static_cast<VertexId>(x.key);
                const bool s = g.distance(r, v) + g.distance(v, rp) <= q * g.distance(r, rp);
                settled += s;
                // Settled: every set side bare. Else: the very points of the full build.
                EXPECT_EQ(x.hasA() && !x.pointsA(), s && x.hasA());
                EXPECT_EQ(x.hasB() && !x.pointsB(), s && x.hasB());
                if (!s)
                {
                    EXPECT_EQ(a.data(x).values, b.data(y).values);
                    EXPECT_EQ(x.d, y.d);
                }
            }
        }
        EXPECT_GT(settled, 0u) << q;
        EXPECT_LT(a.liveSides(), b.liveSides()) << q;
    }
}
