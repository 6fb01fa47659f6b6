// Each criterion on a small hand-built graph in an open (or walled) 50x50 map:
// Delta = 0.1 * 49 sqrt(2) = 6.93 in 2-D.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using bolt::test::mapFromArt;

namespace
{
std::vector<std::string> openArt()
{
    return std::vector<std::string>(50, std::string(50, '.'));
}

SpannerParams mode(Algorithm a)
{
    SpannerParams p;
    p.algorithm = a;
    p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
    p.switches.lattice = false;  // hand-built graphs only
    p.switches.delayedQuality = false;
    return p;
}

struct Fixture
{
    std::shared_ptr<MapSpace> space;
    std::unique_ptr<SpannerBuilder> b;
    Fixture(const std::vector<std::string> &art, SpannerParams p)
    {
        space = std::make_shared<MapSpace>(mapFromArt(art), 2, 1.0);
        b = std::make_unique<SpannerBuilder>(*space, p);
    }
    VertexId add(double x, double y)
    {
        const double q[2] = {x, y};
        return b->addVertex(q, VertexType::Coverage);
    }
    SampleOutcome sample(double x, double y)
    {
        const double q[2] = {x, y};
        Rng rng(1, 0);
        return b->processSample(q, rng);
    }
};
}  // namespace

TEST(Criteria, CoverageAddsASampleNobodySees)
{
    Fixture f(openArt(), mode(Algorithm::Spars2));
    EXPECT_EQ(f.sample(10, 10), SampleOutcome::CoverageVertex);
    EXPECT_EQ(f.b->roadmap().numVertices(), 1u);
    // within Delta and visible: not coverage
    EXPECT_NE(f.sample(12, 12), SampleOutcome::CoverageVertex);
    // beyond Delta (L1 distance 8 > 6.93): coverage again
    EXPECT_EQ(f.sample(14, 14), SampleOutcome::CoverageVertex);
    EXPECT_EQ(f.b->stats().hiddenCoverage, 0u);
}

TEST(Criteria, CoverageCountsTheGuardsThatAVertexWithinDeltaDoesNotSee)
{
    auto art = openArt();
    art[10][13] = '#';  // between (10, 10) and (16, 10): 6 apart, within Delta, not visible
    Fixture f(art, mode(Algorithm::Spars2));
    f.add(10, 10);
    EXPECT_EQ(f.sample(16, 10), SampleOutcome::CoverageVertex);
    EXPECT_EQ(f.b->stats().hiddenCoverage, 1u);
    EXPECT_EQ(f.sample(30, 30), SampleOutcome::CoverageVertex);  // nothing within Delta
    EXPECT_EQ(f.b->stats().hiddenCoverage, 1u);
}

TEST(Criteria, ConnectivityAddsAVertexJoiningTwoComponents)
{
    Fixture f(openArt(), mode(Algorithm::Spars2));
    const VertexId a = f.add(10, 10), b = f.add(16, 10);
    EXPECT_EQ(f.sample(13, 10.5), SampleOutcome::ConnectivityVertex);
    const Roadmap &g = f.b->roadmap();
    ASSERT_EQ(g.numVertices(), 3u);
    EXPECT_TRUE(g.hasEdge(2, a));
    EXPECT_TRUE(g.hasEdge(2, b));
    EXPECT_TRUE(g.sameComponent(a, b));
}

TEST(Criteria, BoltJoinsComponentsByADirectEdgeWhenItCan)
{
    Fixture f(openArt(), mode(Algorithm::Bolt));
    const VertexId a = f.add(10, 10), b = f.add(16, 10);
    EXPECT_EQ(f.sample(13, 10.5), SampleOutcome::ConnectivityDirectEdge);
    EXPECT_EQ(f.b->roadmap().numVertices(), 2u);
    EXPECT_TRUE(f.b->roadmap().hasEdge(a, b));
}

TEST(Criteria, BoltFallsBackToAVertexWhenTheDirectEdgeIsBlocked)
{
    auto art = openArt();
    art[10][13] = '#';  // blocks the segment (10,10)-(16,10)
    Fixture f(art, mode(Algorithm::Bolt));
    const VertexId a = f.add(10, 10), b = f.add(16, 10);
    EXPECT_EQ(f.sample(13, 13), SampleOutcome::ConnectivityVertex);
    EXPECT_EQ(f.b->roadmap().numVertices(), 3u);
    EXPECT_FALSE(f.b->roadmap().hasEdge(a, b));
    EXPECT_TRUE(f.b->roadmap().sameComponent(a, b));
}

TEST(Criteria, InterfaceEdgeBetweenTheTwoNearestVisibleVertices)
{
    Fixture f(openArt(), mode(Algorithm::Spars2));
    const VertexId a = f.add(10, 10), b = f.add(16, 10), c = f.add(13, 16);
    f.b->connect(a, c);
    f.b->connect(c, b);
    EXPECT_EQ(f.sample(13, 10.5), SampleOutcome::InterfaceEdge);
    EXPECT_TRUE(f.b->roadmap().hasEdge(a, b));
    // now that the edge exists, the same sample adds nothing
    EXPECT_EQ(f.sample(13, 10.5), SampleOutcome::Nothing);
}

TEST(Criteria, InterfaceVertexWhenTheEdgeIsBlocked)
{
    auto art = openArt();
    art[10][13] = '#';
    Fixture f(art, mode(Algorithm::Spars2));
    const VertexId a = f.add(10, 10), b = f.add(16, 10), c = f.add(13, 30);  // c far away
    f.b->connect(a, c);
    f.b->connect(c, b);
    EXPECT_EQ(f.sample(13, 12.6), SampleOutcome::InterfaceVertex);
    const Roadmap &g = f.b->roadmap();
    ASSERT_EQ(g.numVertices(), 4u);
    EXPECT_EQ(g.type(3), VertexType::Interface);
    EXPECT_TRUE(g.hasEdge(3, a));
    EXPECT_TRUE(g.hasEdge(3, b));
}

TEST(Criteria, L1RelaxationSkipsAnEdgeAsLongAsAGraphPath)
{
    // a (10,10) - c (16,10) - b (16,16) is monotone: |a-c| + |c-b| = 12 = |a-b|.
    for (bool relax : {false, true})
    {
        SpannerParams p = mode(Algorithm::Spars2);
        p.switches.l1Relaxation = relax;
        Fixture f(openArt(), p);
        const VertexId a = f.add(10, 10), b = f.add(16, 16), c = f.add(16, 10);
        f.b->connect(a, c);
        f.b->connect(c, b);
        // nearest two: a and b (6 each), c at 6.2
        const SampleOutcome o = f.sample(12.9, 13.1);
        EXPECT_EQ(o, relax ? SampleOutcome::Nothing : SampleOutcome::InterfaceEdge) << relax;
        EXPECT_EQ(f.b->roadmap().hasEdge(a, b), !relax);
    }
}

TEST(Criteria, InterfaceStretchSkipsAnEdgeWithAGraphPathWithinSTimesIt)
{
    // a (10,10) and b (16,10) are joined through c (13,16): a path of 18, three times |a-b| = 6.
    for (double s : {1.0, 2.5, 3.5})
    {
        SpannerParams p = mode(Algorithm::Spars2);
        p.switches.l1Relaxation = true;
        p.interfaceStretch = s;
        Fixture f(openArt(), p);
        const VertexId a = f.add(10, 10), b = f.add(16, 10), c = f.add(13, 16);
        f.b->connect(a, c);
        f.b->connect(c, b);
        const SampleOutcome o = f.sample(13, 10.5);
        EXPECT_EQ(o, s > 3.0 ? SampleOutcome::Nothing : SampleOutcome::InterfaceEdge) << s;
        EXPECT_EQ(f.b->roadmap().hasEdge(a, b), s < 3.0) << s;
    }
}

TEST(Criteria, InterfaceStretchMeasuresAnInterfaceVertexByItsTwoMotions)
{
    // The edge a-b is blocked; the vertex at q = (13, 12.6) would join them by 5.6 + 5.6 = 11.2,
    // and the graph path through c (13, 30) is 46: 4.1 times that.
    auto art = openArt();
    art[10][13] = '#';
    for (double s : {3.0, 5.0})
    {
        SpannerParams p = mode(Algorithm::Spars2);
        p.switches.l1Relaxation = true;
        p.interfaceStretch = s;
        Fixture f(art, p);
        const VertexId a = f.add(10, 10), b = f.add(16, 10), c = f.add(13, 30);
        f.b->connect(a, c);
        f.b->connect(c, b);
        EXPECT_EQ(f.sample(13, 12.6), s > 4.2 ? SampleOutcome::Nothing : SampleOutcome::InterfaceVertex) << s;
        EXPECT_EQ(f.b->roadmap().numVertices(), s > 4.2 ? 3u : 4u) << s;
    }
}

TEST(Criteria, QualityStretchSkipsAQualityEdgeWithAGraphPathWithinQTimesIt)
{
    // v (20,20) is joined to r (24,21) and r' (24,19), which are not joined: the graph path
    // r - v - r' is 10, five times |r - r'| = 2. Samples next to the point where the three
    // regions meet (22.5, 20) have v as representative and near samples represented by r and
    // r', whose interface points lie within 2 of each other: the quality criterion's midpoint
    // path (5) exceeds t = 1.5 times that, so it asks for the edge r - r'. The quality stretch
    // q skips it when the graph already joins r and r' within q x 2.
    for (double q : {1.0, 4.5, 6.0})
    {
        SpannerParams p = mode(Algorithm::Spars2);
        p.switches.l1Relaxation = true;
        p.stretch = 1.5;
        p.qualityStretch = q;
        Fixture f(openArt(), p);
        const VertexId v = f.add(20, 20), r = f.add(24, 21), rp = f.add(24, 19);
        f.b->connect(v, r);
        f.b->connect(v, rp);
        std::size_t quality = 0;
        for (int k = 0; k < 24 && !f.b->roadmap().hasEdge(r, rp); ++k)
        {
            const SampleOutcome o = f.sample(22.1 + 0.02 * (k % 6), k % 2 ? 20.15 : 19.85);
            quality += o == SampleOutcome::QualityEdge || o == SampleOutcome::QualityPath;
        }
        EXPECT_EQ(f.b->roadmap().hasEdge(r, rp), q < 5.0) << q;
        EXPECT_EQ(quality, q < 5.0 ? 1u : 0u) << q;
        EXPECT_EQ(f.b->roadmap().numVertices(), 3u) << q;
    }
}

TEST(Criteria, EdgeClearingNeverSplitsComponents)
{
    // Build on a cluttered paper map and check the invariant against an independent BFS.
    auto map = loadGridMap(bolt::test::paperMap(5));
    ASSERT_TRUE(map.isOk());
    MapSpace space(std::make_shared<const GridMap>(*map), 2, 1.0);
    SpannerParams p;  // Bolt, clearing on
    p.maxFailures = 2000;
    p.coverageFailures = 1000;
    SpannerBuilder b(space, p);
    b.build();
    EXPECT_GT(b.stats().clearedEdges, 0u);
    const Roadmap &g = b.roadmap();
    std::vector<int> comp(g.numVertices(), -1);
    int n = 0;
    for (VertexId s = 0; s < g.numVertices(); ++s)
    {
        if (comp[s] >= 0)
            continue;
        std::vector<VertexId> stack{s};
        comp[s] = n;
        while (!stack.empty())
        {
            const VertexId u = stack.back();
            stack.pop_back();
            for (VertexId w : g.neighbors(u))
                if (comp[w] < 0)
                {
                    comp[w] = n;
                    stack.push_back(w);
                }
        }
        ++n;
    }
    EXPECT_EQ(static_cast<std::size_t>(n), g.numComponents());
    for (VertexId u = 0; u < g.numVertices(); ++u)
        for (VertexId w = u + 1; w < g.numVertices(); w += 7)
            EXPECT_EQ(g.sameComponent(u, w), comp[u] == comp[w]);
}

TEST(Criteria, QualityCriterionAddsEdgesInSpars2Mode)
{
    auto map = loadGridMap(bolt::test::paperMap(3));
    ASSERT_TRUE(map.isOk());
    MapSpace space(std::make_shared<const GridMap>(*map), 2, 1.0);
    SpannerParams p;
    p.algorithm = Algorithm::Spars2;
    p.switches = BoltSwitches::allOff();
    p.stretch = 1.5;  // a tight stretch makes the quality criterion fire often
    p.maxFailures = 3000;
    SpannerBuilder b(space, p);
    const auto st = b.build();
    const auto quality = st.outcomes[static_cast<int>(SampleOutcome::QualityEdge)] +
                         st.outcomes[static_cast<int>(SampleOutcome::QualityPath)];
    EXPECT_GT(quality, 0u);
}
