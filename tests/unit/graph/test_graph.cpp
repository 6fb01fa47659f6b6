#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

namespace
{
/// Plain Dijkstra over the edge list, as an independent reference for A*.
double dijkstra(const Roadmap &g, VertexId a, VertexId b)
{
    std::vector<double> dist(g.numVertices(), 1e300);
    using Item = std::pair<double, VertexId>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    dist[a] = 0;
    pq.push({0, a});
    while (!pq.empty())
    {
        auto [d, u] = pq.top();
        pq.pop();
        if (d > dist[u])
            continue;
        for (VertexId w : g.neighbors(u))
            if (d + g.distance(u, w) < dist[w])
            {
                dist[w] = d + g.distance(u, w);
                pq.push({dist[w], w});
            }
    }
    return dist[b] >= 1e299 ? std::numeric_limits<double>::infinity() : dist[b];
}
/// n random vertices in [0, side]^dim, then `changes` random pairs, each removed with probability
/// `removeShare` and added otherwise: neighbour lists with holes and out of id order.
Roadmap churnedRoadmap(std::uint64_t seed, std::size_t dim, double side, int n, int changes, double removeShare)
{
    Rng rng(seed, 0);
    Roadmap g(dim);
    std::vector<double> q(dim);
    for (int i = 0; i < n; ++i)
    {
        for (double &x : q)
            x = rng.uniform(0, side);
        g.addVertex(q.data(), VertexType::Coverage);
    }
    for (int k = 0; k < changes; ++k)
    {
        const auto a = static_cast<VertexId>(rng.below(n)), b = static_cast<VertexId>(rng.below(n));
        if (rng.uniform(0, 1) < removeShare)
            g.removeEdge(a, b);
        else
            g.addEdge(a, b);
    }
    return g;
}
}  // namespace

TEST(Roadmap, EdgesAreUndirectedUniqueAndWeightedByL1)
{
    Roadmap g(2);
    const double a[2] = {0, 0}, b[2] = {3, 4}, c[2] = {3, 0};
    g.addVertex(a, VertexType::Coverage);
    g.addVertex(b, VertexType::Coverage);
    g.addVertex(c, VertexType::Lattice);
    EXPECT_TRUE(g.addEdge(0, 1));
    EXPECT_FALSE(g.addEdge(1, 0));
    EXPECT_FALSE(g.addEdge(2, 2));
    EXPECT_TRUE(g.hasEdge(1, 0));
    ASSERT_EQ(g.numEdges(), 1u);
    EXPECT_DOUBLE_EQ(g.edges()[0].weight, 7.0);
    EXPECT_EQ(g.type(2), VertexType::Lattice);
}

TEST(Roadmap, ComponentsFollowEdgeRemoval)
{
    Roadmap g(1);
    for (int i = 0; i < 6; ++i)
    {
        const double x = i;
        g.addVertex(&x, VertexType::Coverage);
    }
    for (VertexId i = 0; i + 1 < 6; ++i)
        g.addEdge(i, i + 1);
    EXPECT_EQ(g.numComponents(), 1u);
    EXPECT_TRUE(g.sameComponent(0, 5));
    g.removeEdge(2, 3);
    EXPECT_FALSE(g.sameComponent(0, 5));  // the defect of the original: stale components
    EXPECT_TRUE(g.sameComponent(0, 2));
    EXPECT_EQ(g.numComponents(), 2u);
    g.addEdge(0, 5);
    EXPECT_TRUE(g.sameComponent(2, 3));
    // temporary query vertices leave components as they were
    const double x = 10;
    const VertexId q = g.addVertex(&x, VertexType::Query);
    g.addEdge(q, 1);
    g.popVertex();
    EXPECT_EQ(g.numVertices(), 6u);
    EXPECT_EQ(g.numComponents(), 1u);
}

TEST(Roadmap, InsertionOrderRebuildsEveryNeighbourOrder)
{
    // Checkpoints store edges in insertion order; replaying them must give every vertex the
    // neighbour order it had, removals included (the criteria walk neighbours in that order).
    const Roadmap g = churnedRoadmap(3, 2, 10.0, 60, 400, 0.3);
    const auto order = g.edgesInInsertionOrder();
    ASSERT_EQ(order.size(), g.numEdges());
    Roadmap h(2);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        h.addVertex(g.state(v), g.type(v));
    for (const Edge &e : order)
        ASSERT_TRUE(h.addEdge(e.u, e.v));
    for (VertexId v = 0; v < g.numVertices(); ++v)
        EXPECT_EQ(h.neighbors(v), g.neighbors(v)) << "vertex " << v;
    // The sorted listing alone would not do: some vertex lists its neighbours out of id order.
    bool unsorted = false;
    for (VertexId v = 0; v < g.numVertices(); ++v)
    {
        const auto n = g.neighbors(v);
        unsorted = unsorted || !std::is_sorted(n.begin(), n.end());
    }
    EXPECT_TRUE(unsorted);
}

TEST(Roadmap, InsertionRanksPlaceEachSortedEdgeInTheInsertionOrder)
{
    const Roadmap g = churnedRoadmap(11, 3, 1.0, 80, 900, 0.25);
    const auto sorted = g.edges();
    const auto inserted = g.edgesInInsertionOrder();
    const auto ranks = g.insertionRanks();
    ASSERT_EQ(ranks.size(), sorted.size());
    ASSERT_EQ(inserted.size(), sorted.size());
    std::vector<bool> seen(ranks.size(), false);
    for (std::size_t i = 0; i < sorted.size(); ++i)
    {
        ASSERT_LT(ranks[i], inserted.size());
        EXPECT_FALSE(seen[ranks[i]]);
        seen[ranks[i]] = true;
        EXPECT_EQ(inserted[ranks[i]].u, sorted[i].u);
        EXPECT_EQ(inserted[ranks[i]].v, sorted[i].v);
        if (i > 0)
        {
            EXPECT_TRUE(sorted[i - 1].u < sorted[i].u ||
                        (sorted[i - 1].u == sorted[i].u && sorted[i - 1].v < sorted[i].v));
        }
    }
}

TEST(Roadmap, CompactAdjacencyGrowsShrinksAndPopsVertices)
{
    // One hub with 5000 neighbours (its slot moves through every size class up to 8192 ids),
    // removals from the middle, and temporary vertices popped again.
    Roadmap g(1);
    const double hub = 0;
    g.addVertex(&hub, VertexType::Coverage);
    for (int i = 1; i <= 5000; ++i)
    {
        const double x = i;
        g.addVertex(&x, VertexType::Coverage);
        ASSERT_TRUE(g.addEdge(0, static_cast<VertexId>(i)));
        if (i > 1)
        {
            ASSERT_TRUE(g.addEdge(static_cast<VertexId>(i - 1), static_cast<VertexId>(i)));
        }
    }
    EXPECT_EQ(g.degree(0), 5000u);
    EXPECT_EQ(g.numEdges(), 5000u + 4999u);
    for (VertexId v = 2; v <= 5000; v += 2)
        ASSERT_TRUE(g.removeEdge(0, v));
    EXPECT_FALSE(g.removeEdge(0, 2));
    const auto n0 = g.neighbors(0);
    ASSERT_EQ(n0.size(), 2500u);
    for (std::size_t i = 0; i < n0.size(); ++i)
        EXPECT_EQ(n0[i], static_cast<VertexId>(2 * i + 1));  // insertion order kept
    EXPECT_TRUE(g.hasEdge(3, 0));
    EXPECT_FALSE(g.hasEdge(4, 0));
    EXPECT_EQ(g.numComponents(), 1u);
    const std::size_t edges = g.numEdges();
    for (int k = 0; k < 50; ++k)
    {
        const double x = -1 - k;
        const VertexId q = g.addVertex(&x, VertexType::Query);
        g.addEdge(q, 0);
        g.addEdge(q, 7);
        g.popVertex();
    }
    EXPECT_EQ(g.numVertices(), 5001u);
    EXPECT_EQ(g.numEdges(), edges);
    EXPECT_EQ(g.neighbors(0), n0);
    EXPECT_EQ(g.neighbors(7), (std::vector<VertexId>{0, 6, 8}));
    // A copy is independent of the original.
    Roadmap c = g;
    c.removeEdge(0, 1);
    EXPECT_TRUE(g.hasEdge(0, 1));
    EXPECT_FALSE(c.hasEdge(0, 1));
}

TEST(Roadmap, AStarMatchesDijkstraOnRandomGraphs)
{
    Rng rng(5, 0);
    for (int trial = 0; trial < 20; ++trial)
    {
        Roadmap g(3);
        for (int i = 0; i < 60; ++i)
        {
            double q[3] = {rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10)};
            g.addVertex(q, VertexType::Coverage);
        }
        for (int e = 0; e < 150; ++e)
            g.addEdge(static_cast<VertexId>(rng.below(60)), static_cast<VertexId>(rng.below(60)));
        for (int k = 0; k < 10; ++k)
        {
            const auto a = static_cast<VertexId>(rng.below(60)), b = static_cast<VertexId>(rng.below(60));
            const double ref = dijkstra(g, a, b);
            const PathResult p = g.shortestPath(a, b);
            if (std::isinf(ref))
            {
                EXPECT_FALSE(p.found);
                continue;
            }
            ASSERT_TRUE(p.found);
            EXPECT_NEAR(p.length, ref, 1e-9);
            double sum = 0;
            for (std::size_t i = 0; i + 1 < p.vertices.size(); ++i)
            {
                ASSERT_TRUE(g.hasEdge(p.vertices[i], p.vertices[i + 1]));
                sum += g.distance(p.vertices[i], p.vertices[i + 1]);
            }
            EXPECT_NEAR(sum, ref, 1e-9);
            // a bound below the length stops the search; one above finds it
            EXPECT_FALSE(g.shortestPath(a, b, ref * 0.999 - 1e-6).found);
            EXPECT_TRUE(g.shortestPath(a, b, ref * 1.001 + 1e-9).found);
        }
    }
}

TEST(NearestNeighbors, RadiusQueriesMatchBruteForceAndAreSorted)
{
    Rng rng(9, 0);
    for (std::size_t d : {2u, 3u, 6u})
    {
        Roadmap g(d);
        NearestNeighbors nn(std::vector<double>(d, 0.0), std::vector<double>(d, 50.0), 7.0);
        std::vector<double> q(d);
        for (int i = 0; i < 500; ++i)
        {
            for (auto &x : q)
                x = rng.uniform(0, 50);
            nn.add(g, g.addVertex(q.data(), VertexType::Coverage));
        }
        for (int k = 0; k < 50; ++k)
        {
            for (auto &x : q)
                x = rng.uniform(0, 50);
            const double r = rng.uniform(1, 20);
            const auto got = nn.withinRadius(g, q.data(), r);
            std::vector<Neighbor> want;
            for (VertexId v = 0; v < g.numVertices(); ++v)
            {
                double s = 0;
                for (std::size_t i = 0; i < d; ++i)
                    s += std::fabs(g.state(v)[i] - q[i]);
                if (s <= r)
                    want.push_back({s, v});
            }
            std::sort(want.begin(), want.end());
            ASSERT_EQ(got.size(), want.size());
            for (std::size_t i = 0; i < got.size(); ++i)
                EXPECT_EQ(got[i].id, want[i].id);
            const auto k3 = nn.nearestK(g, q.data(), 3);
            ASSERT_EQ(k3.size(), 3u);
            EXPECT_LE(k3[0].distance, k3[1].distance);
        }
    }
}
