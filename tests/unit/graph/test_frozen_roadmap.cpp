// FrozenRoadmap's layered A* (graph/frozen_roadmap.hpp), with and without landmarks: on random
// geometric graphs with several components, random invalid edges, vertices and attachments, via
// points and overlay shortcuts, every search returns the length of an independent layered
// Dijkstra; landmarks expand fewer nodes, prove two components apart at once, and are not used
// once an overlay edge exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <utility>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

namespace
{
constexpr std::size_t kDim = 3;

double l1(const double *a, const double *b)
{
    double s = 0;
    for (std::size_t i = 0; i < kDim; ++i)
        s += std::fabs(a[i] - b[i]);
    return s;
}

/// `clusters` blobs of `perCluster` points in [0, 10]^3 (cluster c shifted by 30 c along x, so
/// blobs never meet), each point joined to the others within L1 radius `radius`. Each blob has
/// a wall 4 <= x - 30 c <= 6 with a gap at y >= 8 (no points there), so roadmap paths across it
/// are much longer than their L1 distance, as around obstacles.
Roadmap randomGraph(std::uint64_t seed, std::size_t clusters, std::size_t perCluster, double radius, bool walls = true)
{
    Roadmap g(kDim);
    Rng rng(seed, 0);
    for (std::size_t c = 0; c < clusters; ++c)
        for (std::size_t k = 0; k < perCluster;)
        {
            double q[kDim];
            for (double &x : q)
                x = rng.uniform(0, 10);
            if (walls && q[0] >= 4 && q[0] <= 6 && q[1] < 8)
                continue;
            q[0] += 30.0 * static_cast<double>(c);
            g.addVertex(q, VertexType::Coverage);
            ++k;
        }
    for (VertexId u = 0; u < g.numVertices(); ++u)
        for (VertexId v = u + 1; v < g.numVertices(); ++v)
            if (g.distance(u, v) <= radius)
                g.addEdge(u, v);
    return g;
}

/// Attachments of q: the vertices within `radius`, each Unknown, or Invalid with probability 0.1.
WaypointLinks attachmentsOf(const FrozenRoadmap &f, const std::vector<double> &q, double radius, Rng &rng)
{
    WaypointLinks w;
    for (VertexId v = 0; v < f.numVertices(); ++v)
    {
        const double d = l1(q.data(), f.state(v));
        if (d <= radius)
            w.attachments.push_back({v, d, rng.uniform01() < 0.1 ? Check::Invalid : Check::Unknown});
    }
    w.next = rng.uniform01() < 0.3 ? Check::Unknown : Check::Invalid;
    return w;
}

/// Dijkstra over the layered task graph the search is documented to use: node (layer l, vertex v)
/// or waypoint j; w_l joins its usable attachments in layer l, a layer-l vertex joins w_{l+1} when
/// it is one of w_{l+1}'s usable attachments, w_l joins w_{l+1} directly unless that motion is
/// Invalid; edges and vertices that are Invalid are not used.
double layeredDijkstra(const FrozenRoadmap &f, const std::vector<std::vector<double>> &wps,
                       const std::vector<WaypointLinks> &links)
{
    const std::size_t K = wps.size() - 1, N = f.numVertices();
    // node ids: layer * N + v for graph vertices, K * N + j for waypoint j
    std::vector<double> dist(K * N + wps.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    auto push = [&](std::size_t node, double d)
    {
        if (d < dist[node])
        {
            dist[node] = d;
            pq.push({d, node});
        }
    };
    push(K * N, 0.0);
    while (!pq.empty())
    {
        const auto d = pq.top().first;  // not a structured binding: a lambda below captures it (C++17)
        const auto u = pq.top().second;
        pq.pop();
        if (d > dist[u])
            continue;
        if (u >= K * N)
        {
            const std::size_t j = u - K * N;
            if (j == K)
                return d;
            for (const Attachment &a : links[j].attachments)
                if (a.check != Check::Invalid && f.vertexCheck(a.vertex) != Check::Invalid)
                    push(j * N + a.vertex, d + a.length);
            if (links[j].next != Check::Invalid)
                push(K * N + j + 1, d + l1(wps[j].data(), wps[j + 1].data()));
            continue;
        }
        const std::size_t layer = u / N;
        const auto v = static_cast<VertexId>(u % N);
        f.forEachEdge(v,
                      [&](VertexId w, EdgeId e)
                      {
                          if (f.edgeCheck(e) != Check::Invalid && f.vertexCheck(w) != Check::Invalid)
                              push(layer * N + w, d + f.edgeWeight(e));
                      });
        for (const Attachment &a : links[layer + 1].attachments)
            if (a.vertex == v && a.check != Check::Invalid)
                push(K * N + layer + 1, d + a.length);
    }
    return std::numeric_limits<double>::infinity();
}

std::vector<double> randomPoint(Rng &rng, std::size_t clusters)
{
    std::vector<double> q(kDim);
    for (double &x : q)
        x = rng.uniform(0, 10);
    q[0] += 30.0 * static_cast<double>(rng.below(clusters));
    return q;
}

/// A random task of 1-3 steps: its waypoints (in `clusters` blobs) and their attachments within
/// `radius` in f.
void randomTask(const FrozenRoadmap &f, std::size_t clusters, double radius, Rng &rng,
                std::vector<std::vector<double>> &wps, std::vector<WaypointLinks> &links)
{
    const std::size_t K = 1 + rng.below(3);
    wps.clear();
    links.clear();
    for (std::size_t j = 0; j <= K; ++j)
    {
        wps.push_back(randomPoint(rng, clusters));
        links.push_back(attachmentsOf(f, wps.back(), radius, rng));
    }
}

/// Random invalid edges (15 %) and vertices (5 %), the same in every copy.
void invalidateSome(std::vector<FrozenRoadmap *> copies, Rng &rng)
{
    for (EdgeId e = 0; e < copies[0]->numEdges(); ++e)
        if (rng.uniform01() < 0.15)
            for (FrozenRoadmap *f : copies)
                f->setEdgeCheck(e, Check::Invalid);
    for (VertexId v = 0; v < copies[0]->numVertices(); ++v)
        if (rng.uniform01() < 0.05)
            for (FrozenRoadmap *f : copies)
                f->setVertexCheck(v, Check::Invalid);
}

struct Tally
{
    std::size_t queries = 0, found = 0, expandedPlain = 0, expandedLandmarks = 0;
};

/// Random tasks (1-3 layers) on `plain` and `withLandmarks`: both lengths equal the layered
/// Dijkstra's.
Tally compareSearches(FrozenRoadmap &plain, FrozenRoadmap &withLandmarks, std::size_t clusters, Rng &rng)
{
    Tally t;
    for (int q = 0; q < 150; ++q)
    {
        std::vector<std::vector<double>> wps;
        std::vector<WaypointLinks> links;
        randomTask(plain, clusters, 2.5, rng, wps, links);
        const double expected = layeredDijkstra(plain, wps, links);
        const TaskPath a = plain.search(wps, links), b = withLandmarks.search(wps, links);
        EXPECT_EQ(a.found, std::isfinite(expected)) << "query " << q;
        EXPECT_EQ(b.found, std::isfinite(expected)) << "query " << q;
        if (a.found && b.found)
        {
            EXPECT_NEAR(a.length, expected, 1e-9 * (1 + expected)) << "query " << q;
            EXPECT_NEAR(b.length, expected, 1e-9 * (1 + expected)) << "query " << q;
            ++t.found;
        }
        ++t.queries;
        t.expandedPlain += a.expanded;
        t.expandedLandmarks += b.expanded;
    }
    return t;
}
}  // namespace

TEST(FrozenRoadmap, LandmarkSearchIsShortestUnderInvalidationAndViaPoints)
{
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Roadmap g = randomGraph(seed, 3, 150, 2.6);
        FrozenRoadmap plain(g), withLandmarks(g);
        withLandmarks.buildLandmarks(8);
        ASSERT_EQ(withLandmarks.numLandmarks(), 8u);
        ASSERT_EQ(plain.numLandmarks(), 0u);
        Rng rng(seed, 1);
        const Tally clean = compareSearches(plain, withLandmarks, 3, rng);
        invalidateSome({&plain, &withLandmarks}, rng);
        const Tally cut = compareSearches(plain, withLandmarks, 3, rng);
        EXPECT_GE(clean.found, 10u);
        EXPECT_GE(cut.found, 10u);
        // The bound is only worth having if it prunes: the three blobs are components, and a
        // landmark in each shows a query across them hopeless at once.
        EXPECT_LT(clean.expandedLandmarks * 2, clean.expandedPlain);
        EXPECT_LT(cut.expandedLandmarks * 2, cut.expandedPlain);
    }
}

TEST(FrozenRoadmap, LandmarksShowTwoComponentsApartAtOnce)
{
    // Two blobs without walls, dense enough for each to be one component but for a few strays.
    const Roadmap g = randomGraph(7, 2, 300, 3.5, false);
    FrozenRoadmap plain(g), withLandmarks(g);
    withLandmarks.buildLandmarks(2);
    // the two large components get the landmarks, not the strays
    const auto &lm = withLandmarks.landmarkVertices();
    ASSERT_EQ(lm.size(), 2u);
    EXPECT_NE(g.state(lm[0])[0] > 20, g.state(lm[1])[0] > 20);
    Rng rng(7, 2);
    std::vector<std::vector<double>> wps{{5, 5, 5}, {35, 5, 5}};
    std::vector<WaypointLinks> links{attachmentsOf(plain, wps[0], 2.5, rng), attachmentsOf(plain, wps[1], 2.5, rng)};
    for (auto &w : links)
        for (Attachment &a : w.attachments)
            a.check = Check::Unknown;
    links[0].next = Check::Invalid;
    ASSERT_FALSE(links[0].attachments.empty());
    ASSERT_FALSE(links[1].attachments.empty());
    const TaskPath a = plain.search(wps, links), b = withLandmarks.search(wps, links);
    EXPECT_FALSE(a.found);
    EXPECT_FALSE(b.found);
    EXPECT_GT(a.expanded, 100u);  // the whole first blob
    EXPECT_EQ(b.expanded, 1u);    // the start only: every attachment is out of reach
}

TEST(FrozenRoadmap, OverlayShortcutsTurnLandmarksOff)
{
    // Overlay edges may be shorter than the stored graph's paths between their ends; a landmark
    // bound from the stored graph would then overestimate. Random long overlay edges between and
    // within the blobs, and overlay vertices joined to them: every search stays shortest.
    const Roadmap g = randomGraph(11, 3, 150, 2.6);
    FrozenRoadmap plain(g), withLandmarks(g);
    withLandmarks.buildLandmarks(8);
    Rng rng(11, 3);
    for (int k = 0; k < 40; ++k)
    {
        const auto u = static_cast<VertexId>(rng.below(g.numVertices()));
        const auto v = static_cast<VertexId>(rng.below(g.numVertices()));
        if (u == v)
            continue;
        for (FrozenRoadmap *f : {&plain, &withLandmarks})
            f->addEdge(u, v);
    }
    for (int k = 0; k < 10; ++k)
    {
        const std::vector<double> q = randomPoint(rng, 3);
        const auto u = static_cast<VertexId>(rng.below(g.numVertices()));
        for (FrozenRoadmap *f : {&plain, &withLandmarks})
            f->addEdge(f->addVertex(q.data()), u);
    }
    const Tally t = compareSearches(plain, withLandmarks, 3, rng);
    EXPECT_GT(t.found, 20u);
    EXPECT_EQ(t.expandedLandmarks, t.expandedPlain);  // the same search: L1 only
    // Dropping the overlay brings the landmarks back.
    withLandmarks.truncate(0, 0);
    plain.truncate(0, 0);
    const Tally back = compareSearches(plain, withLandmarks, 3, rng);
    EXPECT_LT(back.expandedLandmarks * 2, back.expandedPlain);
}

TEST(FrozenRoadmap, LandmarkCountIsCappedByTheVertices)
{
    const Roadmap g = randomGraph(3, 1, 5, 4.0);
    FrozenRoadmap f(g);
    f.buildLandmarks(16);
    EXPECT_LE(f.numLandmarks(), 5u);
    std::vector<VertexId> lm = f.landmarkVertices();
    std::sort(lm.begin(), lm.end());
    EXPECT_EQ(std::adjacent_find(lm.begin(), lm.end()), lm.end());  // distinct
    f.buildLandmarks(0);
    EXPECT_EQ(f.numLandmarks(), 0u);
}

TEST(FrozenRoadmap, EqualLengthPathsAreNotAllExpanded)
{
    // A 40 x 40 grid in the plane (z = 0), 4-connected: between opposite corners every monotone
    // staircase is a shortest L1 path, so every vertex of the grid has the same f. Breaking ties
    // towards the deeper node (least h) follows one staircase: about 80 expansions, not 1600.
    constexpr int kSide = 40;
    Roadmap g(kDim);
    for (int j = 0; j < kSide; ++j)
        for (int i = 0; i < kSide; ++i)
        {
            const double q[kDim] = {static_cast<double>(i), static_cast<double>(j), 0};
            g.addVertex(q, VertexType::Coverage);
        }
    auto id = [](int i, int j) { return static_cast<VertexId>(j * kSide + i); };
    for (int j = 0; j < kSide; ++j)
        for (int i = 0; i < kSide; ++i)
        {
            if (i + 1 < kSide)
                g.addEdge(id(i, j), id(i + 1, j));
            if (j + 1 < kSide)
                g.addEdge(id(i, j), id(i, j + 1));
        }
    FrozenRoadmap f(g);
    const std::vector<std::vector<double>> wps{{-0.5, 0, 0}, {kSide - 0.5, kSide - 1.0, 0}};
    std::vector<WaypointLinks> links(2);
    links[0].attachments = {{id(0, 0), 0.5}};
    links[0].next = Check::Invalid;
    links[1].attachments = {{id(kSide - 1, kSide - 1), 0.5}};
    const TaskPath p = f.search(wps, links);
    ASSERT_TRUE(p.found);
    EXPECT_NEAR(p.length, 1.0 + 2 * (kSide - 1), 1e-9);
    EXPECT_LE(p.expanded, static_cast<std::size_t>(3 * kSide));
    // the same on the mutable roadmap's A*
    const PathResult r = g.shortestPath(id(0, 0), id(kSide - 1, kSide - 1));
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.length, 2.0 * (kSide - 1), 1e-9);
    EXPECT_EQ(r.vertices.size(), static_cast<std::size_t>(2 * kSide - 1));
}

namespace
{
/// A path's steps name ids: each graph-to-graph step's edge joins the two ids, each step from a
/// waypoint to a vertex (or back) is that waypoint's attachment of the vertex, and the lengths
/// add up to the path's.
void expectPathOfIds(const FrozenRoadmap &f, const std::vector<std::vector<double>> &wps,
                     const std::vector<WaypointLinks> &links, const TaskPath &p)
{
    double length = 0;
    for (std::size_t k = 1; k < p.steps.size(); ++k)
    {
        const TaskPathStep &a = p.steps[k - 1], &b = p.steps[k];
        if (!a.isWaypoint && !b.isWaypoint)
        {
            ASSERT_NE(b.edge, kNoEdge);
            auto ends = std::make_pair(f.edgeSource(b.edge), f.edgeTarget(b.edge));
            auto ids = std::make_pair(static_cast<VertexId>(a.index), static_cast<VertexId>(b.index));
            if (ids.first > ids.second)
                std::swap(ids.first, ids.second);
            EXPECT_EQ(ends, ids);  // edgeSource < edgeTarget
            length += f.edgeWeight(b.edge);
        }
        else if (b.direct)
            length += l1(wps[a.index].data(), wps[b.index].data());
        else
        {
            ASSERT_GE(b.linkWaypoint, 0);
            const Attachment &att = links[static_cast<std::size_t>(b.linkWaypoint)].attachments[b.linkIndex];
            EXPECT_EQ(att.vertex, a.isWaypoint ? b.index : a.index);
            length += att.length;
        }
    }
    EXPECT_NEAR(length, p.length, 1e-9 * (1 + p.length));
}
}  // namespace

TEST(FrozenRoadmap, SpatialLayoutKeepsIdsLengthsAndLandmarks)
{
    // The same roadmap laid out in its own order and spatially: every id has the same state and
    // the same edges in the same order, the landmarks are the same vertices, and under the same
    // invalidation, overlay and truncation every search finds the same length along a path
    // whose steps name ids. The spatial layout is a permutation that puts neighbours in memory
    // nearer in space than the roadmap's order (the blobs' points are in random order).
    const Roadmap g = randomGraph(5, 3, 150, 2.6);
    FrozenRoadmap stored(g, VertexOrder::Stored), spatial(g);
    const std::vector<VertexId> order = spatial.layout();
    ASSERT_EQ(order.size(), g.numVertices());
    std::vector<VertexId> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, stored.layout());  // a permutation
    double spatialSteps = 0, storedSteps = 0;
    for (std::size_t i = 1; i < order.size(); ++i)
    {
        spatialSteps += l1(g.state(order[i - 1]), g.state(order[i]));
        storedSteps += l1(g.state(static_cast<VertexId>(i - 1)), g.state(static_cast<VertexId>(i)));
    }
    EXPECT_LT(spatialSteps * 1.5, storedSteps);  // 2.1x shorter here; a random order: about 1x
    for (VertexId v = 0; v < g.numVertices(); ++v)
    {
        ASSERT_TRUE(std::equal(g.state(v), g.state(v) + kDim, spatial.state(v))) << "vertex " << v;
        std::vector<std::tuple<VertexId, EdgeId, double>> a, b;
        stored.forEachEdge(v, [&](VertexId w, EdgeId e, double x) { a.emplace_back(w, e, x); });
        spatial.forEachEdge(v, [&](VertexId w, EdgeId e, double x) { b.emplace_back(w, e, x); });
        ASSERT_EQ(a, b) << "vertex " << v;
    }
    stored.buildLandmarks(6);
    spatial.buildLandmarks(6);
    EXPECT_EQ(stored.landmarkVertices(), spatial.landmarkVertices());

    Rng rng(5, 4);
    invalidateSome({&stored, &spatial}, rng);
    auto compare = [&](const char *stage)
    {
        SCOPED_TRACE(stage);
        std::size_t found = 0;
        for (int q = 0; q < 100; ++q)
        {
            std::vector<std::vector<double>> wps;
            std::vector<WaypointLinks> links;
            randomTask(stored, 3, 2.5, rng, wps, links);
            const TaskPath a = stored.search(wps, links), b = spatial.search(wps, links);
            ASSERT_EQ(a.found, b.found) << "query " << q;
            if (!a.found)
                continue;
            ++found;
            EXPECT_NEAR(a.length, b.length, 1e-9 * (1 + a.length)) << "query " << q;
            expectPathOfIds(stored, wps, links, a);
            expectPathOfIds(spatial, wps, links, b);
        }
        EXPECT_GE(found, 10u);
    };
    compare("stored graph");
    std::size_t keepVertices = 0, keepEdges = 0;
    for (int k = 0; k < 10; ++k)
    {
        if (k == 4)
            std::tie(keepVertices, keepEdges) = std::make_pair(stored.numVertices(), stored.numEdges());
        const std::vector<double> q = randomPoint(rng, 3);
        const auto u = static_cast<VertexId>(rng.below(g.numVertices()));
        const auto w = static_cast<VertexId>(rng.below(g.numVertices()));
        for (FrozenRoadmap *f : {&stored, &spatial})
        {
            const VertexId x = f->addVertex(q.data());
            f->addEdge(x, u);
            if (w != u)
                f->addEdge(w, x);
        }
    }
    ASSERT_EQ(stored.numEdges(), spatial.numEdges());
    for (EdgeId e = 0; e < stored.numEdges(); ++e)
        ASSERT_EQ(std::make_pair(stored.edgeSource(e), stored.edgeTarget(e)),
                  std::make_pair(spatial.edgeSource(e), spatial.edgeTarget(e)));
    compare("with an overlay");
    for (FrozenRoadmap *f : {&stored, &spatial})
    {
        f->addEdge(static_cast<VertexId>(keepVertices - 1), 0);  // a later edge of a kept vertex
        f->truncate(keepVertices, keepEdges);
        EXPECT_EQ(f->numVertices(), keepVertices);
        EXPECT_EQ(f->numEdges(), keepEdges);
    }
    compare("truncated");
    // reset(): no overlay left in any list, every check Unknown; setStoredChecks sets them all.
    for (FrozenRoadmap *f : {&stored, &spatial})
    {
        f->addEdge(f->addVertex(g.state(0)), 1);
        f->reset();
        ASSERT_EQ(f->numVertices(), g.numVertices());
        ASSERT_EQ(f->numEdges(), g.numEdges());
        // a new overlay elsewhere: vertex 1's list must not bring back the dropped edge
        f->addEdge(f->addVertex(g.state(2)), 2);
        for (VertexId v = 0; v < g.numVertices(); ++v)
        {
            ASSERT_EQ(f->vertexCheck(v), Check::Unknown);
            std::size_t n = 0;
            f->forEachEdge(v, [&](VertexId, EdgeId) { ++n; });
            ASSERT_EQ(n, g.degree(v) + (v == 2)) << "vertex " << v;
        }
        f->reset();
        f->setStoredChecks(Check::Valid);
        for (VertexId v = 0; v < g.numVertices(); ++v)
            ASSERT_EQ(f->vertexCheck(v), Check::Valid);
        for (EdgeId e = 0; e < f->numEdges(); ++e)
            ASSERT_EQ(f->edgeCheck(e), Check::Valid);
        f->setStoredChecks(Check::Unknown);
    }
    invalidateSome({&stored, &spatial}, rng);
    compare("reset");
}

TEST(FrozenRoadmap, WeightedSearchIsWithinItsWeightAndExpandsLess)
{
    // Weighted A* without reopening: every path found is at most w times the shortest (and
    // found exactly when one exists), under invalidation and via points; larger weights expand
    // fewer nodes over the queries. A weight below 1 (or not finite) is refused.
    // One blob with its wall, L1 heuristic alone: paths around the wall are much longer than the
    // heuristic says, where a weight changes what the search finds.
    const Roadmap g = randomGraph(13, 1, 500, 1.9);
    FrozenRoadmap f(g);
    Rng rng(13, 5);
    invalidateSome({&f}, rng);
    std::size_t expanded[3] = {0, 0, 0}, found = 0, longer = 0;
    const double weights[3] = {1.0, 1.5, 3.0};
    for (int q = 0; q < 150; ++q)
    {
        std::vector<std::vector<double>> wps;
        std::vector<WaypointLinks> links;
        randomTask(f, 1, 2.0, rng, wps, links);
        const double expected = layeredDijkstra(f, wps, links);
        for (int i = 0; i < 3; ++i)
        {
            const TaskPath p = f.search(wps, links, weights[i]);
            ASSERT_EQ(p.found, std::isfinite(expected)) << "query " << q << " weight " << weights[i];
            expanded[i] += p.expanded;
            if (!p.found)
                continue;
            expectPathOfIds(f, wps, links, p);
            EXPECT_GE(p.length, expected - 1e-9 * (1 + expected));
            EXPECT_LE(p.length, weights[i] * expected + 1e-9 * (1 + expected)) << "query " << q;
            if (i == 0)
            {
                EXPECT_NEAR(p.length, expected, 1e-9 * (1 + expected));
                ++found;
            }
            longer += p.length > expected + 1e-9 * (1 + expected);
        }
    }
    EXPECT_GE(found, 10u);
    EXPECT_GT(longer, 0u);
    EXPECT_LT(expanded[1], expanded[0]);
    EXPECT_LT(expanded[2], expanded[1]);
    const std::vector<std::vector<double>> wps{{1, 1, 1}, {2, 2, 2}};
    const std::vector<WaypointLinks> links(2);
    EXPECT_THROW(f.search(wps, links, 0.99), std::invalid_argument);
    EXPECT_THROW(f.search(wps, links, std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_THROW(f.search(wps, links, std::nan("")), std::invalid_argument);
}
