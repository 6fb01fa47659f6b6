// Every NearestNeighbors backend returns exactly the brute-force answer: the same ids, the same
// distances bit for bit, the same order (distance, then id), the radius inclusive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/util/l1.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

namespace
{
double l1(const double *p, const double *q, std::size_t d)
{
    double s = 0.0;
    for (std::size_t i = 0; i < d; ++i)
        s += std::fabs(p[i] - q[i]);
    return s;
}

/// The reference: the first n vertices of g, scanned.
std::vector<Neighbor> bruteRadius(const Roadmap &g, std::size_t n, const double *q, double r)
{
    std::vector<Neighbor> out;
    for (VertexId v = 0; v < n; ++v)
    {
        const double s = l1(g.state(v), q, g.dimension());
        if (s <= r)
            out.push_back({s, v});
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Neighbor> bruteK(const Roadmap &g, std::size_t n, const double *q, std::size_t k)
{
    std::vector<Neighbor> out;
    for (VertexId v = 0; v < n; ++v)
        out.push_back({l1(g.state(v), q, g.dimension()), v});
    std::sort(out.begin(), out.end());
    out.resize(std::min(k, out.size()));
    return out;
}

void expectSame(const std::vector<Neighbor> &got, const std::vector<Neighbor> &want, const char *what)
{
    ASSERT_EQ(got.size(), want.size()) << what;
    for (std::size_t i = 0; i < got.size(); ++i)
    {
        EXPECT_EQ(got[i].id, want[i].id) << what << " at " << i;
        EXPECT_EQ(got[i].distance, want[i].distance) << what << " at " << i;  // bit for bit
    }
}

std::vector<NearestBackend> backendsFor(std::size_t d)
{
    std::vector<NearestBackend> b = {NearestBackend::Auto, NearestBackend::BruteForce, NearestBackend::KdTree,
                                     NearestBackend::KdTreeDynamic};
    if (d <= 3)
        b.push_back(NearestBackend::Grid);
    return b;
}

/// Small blocks and leaves, so that a few hundred points exercise many blocks and merges, and
/// Auto switches to the kd-tree early.
NearestOptions smallOptions(NearestBackend b)
{
    NearestOptions o;
    o.backend = b;
    o.kdTailSize = 8;
    o.kdLeafSize = 3;
    o.autoKdMinSize = 40;
    o.autoGridMaxSize = 100;
    return o;
}

/// Checks radius and k queries of `nn` (holding the first n vertices of g) against brute force.
void checkQueries(const NearestNeighbors &nn, const Roadmap &g, std::size_t n, const std::vector<double> &q,
                  double radius, const char *what)
{
    expectSame(nn.withinRadius(g, q.data(), radius), bruteRadius(g, n, q.data(), radius), what);
    for (std::size_t k : {std::size_t(0), std::size_t(1), std::size_t(7), n, n + 5})
        expectSame(nn.nearestK(g, q.data(), k), bruteK(g, n, q.data(), k), what);
}
}  // namespace

TEST(NearestBackends, RandomPointsInterleavedAddsAndQueries)
{
    for (std::size_t d : {2u, 3u, 6u, 12u})
        for (NearestBackend b : backendsFor(d))
        {
            SCOPED_TRACE(std::string(nearestBackendName(b)) + " d=" + std::to_string(d));
            Rng rng(11 + d, 0);
            const double lo = -M_PI, hi = M_PI;
            const double radius = 0.1 * std::sqrt(static_cast<double>(d)) * (hi - lo) * (d > 3 ? 3.0 : 1.0);
            Roadmap g(d);
            NearestNeighbors nn(std::vector<double>(d, lo), std::vector<double>(d, hi), radius, smallOptions(b));
            std::vector<double> q(d);
            for (int i = 0; i < 400; ++i)
            {
                for (auto &x : q)
                    x = rng.uniform(lo, hi);
                nn.add(g, g.addVertex(q.data(), VertexType::Coverage));
                if (i % 13 == 0)
                {
                    for (auto &x : q)
                        x = rng.uniform(lo, hi);
                    checkQueries(nn, g, g.numVertices(), q, radius, "random");
                    // a radius exactly equal to some vertex's distance: that vertex is included
                    const auto v = static_cast<VertexId>(rng.below(g.numVertices()));
                    const double r = l1(g.state(v), q.data(), d);
                    const auto got = nn.withinRadius(g, q.data(), r);
                    expectSame(got, bruteRadius(g, g.numVertices(), q.data(), r), "on the radius");
                    EXPECT_TRUE(std::any_of(got.begin(), got.end(), [&](const Neighbor &x) { return x.id == v; }));
                }
            }
            if (b == NearestBackend::Auto)
                EXPECT_EQ(nn.backend(), NearestBackend::KdTree);  // from the grid (d <= 3) or the scan
            else
                EXPECT_EQ(nn.backend(), b);
        }
}

TEST(NearestBackends, LatticeDuplicatesTiesAndPointsOnTheRadius)
{
    // Coordinates are multiples of 0.25, so distances are exact and many vertices lie exactly
    // on the radius or at equal distances; every point appears twice (the copy has a larger id).
    for (std::size_t d : {2u, 3u, 6u, 12u})
        for (NearestBackend b : backendsFor(d))
        {
            SCOPED_TRACE(std::string(nearestBackendName(b)) + " d=" + std::to_string(d));
            Rng rng(3 + d, 0);
            Roadmap g(d);
            NearestNeighbors nn(std::vector<double>(d, -2.0), std::vector<double>(d, 2.0), 1.0, smallOptions(b));
            std::vector<double> p(d);
            const std::size_t perAxis = d <= 3 ? 9 : 3;  // -1, -0.75, ... or -0.25, 0, 0.25
            std::size_t total = 1;
            for (std::size_t i = 0; i < d; ++i)
                total *= perAxis;
            total = std::min<std::size_t>(total, 300);
            for (std::size_t lin = 0; lin < total; ++lin)
            {
                std::size_t rest = lin;
                for (std::size_t i = 0; i < d; ++i)
                {
                    p[i] = 0.25 * (static_cast<double>(rest % perAxis) - static_cast<double>(perAxis / 2));
                    rest /= perAxis;
                }
                nn.add(g, g.addVertex(p.data(), VertexType::Lattice));
                nn.add(g, g.addVertex(p.data(), VertexType::Lattice));
                if (lin % 17 == 0)
                    for (double r : {0.0, 0.25, 0.5, 0.75, 1.0})
                    {
                        // queries on lattice points, between them, and at a random vertex
                        for (std::size_t i = 0; i < d; ++i)
                            p[i] = 0.25 * static_cast<double>(static_cast<long>(rng.below(perAxis)) -
                                                              static_cast<long>(perAxis / 2));
                        checkQueries(nn, g, g.numVertices(), p, r, "lattice point");
                        for (std::size_t i = 0; i < d; ++i)
                            p[i] += 0.125;
                        checkQueries(nn, g, g.numVertices(), p, r, "between lattice points");
                        const double *s = g.state(static_cast<VertexId>(rng.below(g.numVertices())));
                        checkQueries(nn, g, g.numVertices(), std::vector<double>(s, s + d), r, "a vertex");
                    }
            }
        }
}

TEST(NearestBackends, OnlyIndexedVerticesAreReported)
{
    // Temporary query vertices live in the roadmap but not in the index.
    for (NearestBackend b : backendsFor(6))
    {
        Roadmap g(6);
        NearestNeighbors nn(std::vector<double>(6, 0.0), std::vector<double>(6, 1.0), 0.5, smallOptions(b));
        const std::vector<double> q(6, 0.5);
        EXPECT_TRUE(nn.withinRadius(g, q.data(), 10.0).empty());
        EXPECT_TRUE(nn.nearestK(g, q.data(), 3).empty());
        Rng rng(1, 0);
        std::vector<double> p(6);
        for (int i = 0; i < 100; ++i)
        {
            for (auto &x : p)
                x = rng.uniform01();
            nn.add(g, g.addVertex(p.data(), VertexType::Coverage));
        }
        g.addVertex(q.data(), VertexType::Query);
        const auto near = nn.withinRadius(g, q.data(), 10.0);
        EXPECT_EQ(near.size(), 100u);
        EXPECT_EQ(nn.nearestK(g, q.data(), 1000).size(), 100u);
        expectSame(nn.nearestK(g, q.data(), 1000), bruteK(g, 100, q.data(), 1000), nearestBackendName(b));
    }
}

TEST(NearestBackends, AutoSwitchesToTheKdTreeAtItsSize)
{
    NearestOptions o;
    o.autoKdMinSize = 100;
    Roadmap g(6);
    NearestNeighbors nn(std::vector<double>(6, 0.0), std::vector<double>(6, 1.0), 0.3, o);
    Rng rng(2, 0);
    std::vector<double> p(6);
    for (int i = 0; i < 150; ++i)
    {
        EXPECT_EQ(nn.backend(), i < 100 ? NearestBackend::BruteForce : NearestBackend::KdTree) << i;
        for (auto &x : p)
            x = rng.uniform01();
        nn.add(g, g.addVertex(p.data(), VertexType::Coverage));
        checkQueries(nn, g, g.numVertices(), p, 0.4, "auto");
    }
    // above the highest kd-tree dimension Auto keeps scanning
    o.autoKdMaxDimension = 5;
    NearestNeighbors scan(std::vector<double>(6, 0.0), std::vector<double>(6, 1.0), 0.3, o);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        scan.add(g, v);
    EXPECT_EQ(scan.backend(), NearestBackend::BruteForce);
    // 2-D: the grid, then the kd-tree
    o = NearestOptions{};
    o.autoGridMaxSize = 60;
    Roadmap g2(2);
    NearestNeighbors grid(std::vector<double>(2, 0.0), std::vector<double>(2, 1.0), 0.1, o);
    for (int i = 0; i < 80; ++i)
    {
        EXPECT_EQ(grid.backend(), i < 60 ? NearestBackend::Grid : NearestBackend::KdTree) << i;
        p[0] = rng.uniform01();
        p[1] = rng.uniform01();
        grid.add(g2, g2.addVertex(p.data(), VertexType::Coverage));
        checkQueries(grid, g2, g2.numVertices(), std::vector<double>(p.begin(), p.begin() + 2), 0.2, "auto 2-D");
    }
    // no grid possible (cell size 0): the scan, then the kd-tree
    o.autoKdMinSize = 30;
    NearestNeighbors noGrid(std::vector<double>(2, 0.0), std::vector<double>(2, 1.0), 0.0, o);
    EXPECT_EQ(noGrid.backend(), NearestBackend::BruteForce);
    for (VertexId v = 0; v < 30; ++v)
        noGrid.add(g2, v);
    EXPECT_EQ(noGrid.backend(), NearestBackend::KdTree);
}

TEST(NearestBackends, PreconditionsThrow)
{
    NearestOptions o;
    o.backend = NearestBackend::Grid;
    EXPECT_THROW(NearestNeighbors(std::vector<double>(4, 0.0), std::vector<double>(4, 1.0), 0.1, o),
                 std::invalid_argument);
    EXPECT_THROW(NearestNeighbors(std::vector<double>(2, 0.0), std::vector<double>(2, 1.0), 0.0, o),
                 std::invalid_argument);
    EXPECT_THROW(NearestNeighbors(std::vector<double>(2, 0.0), std::vector<double>(3, 1.0), 0.1),
                 std::invalid_argument);
    Roadmap g(2);
    const double p[2] = {0.5, 0.5};
    g.addVertex(p, VertexType::Coverage);
    g.addVertex(p, VertexType::Coverage);
    NearestNeighbors nn(std::vector<double>(2, 0.0), std::vector<double>(2, 1.0), 0.1);
    EXPECT_THROW(nn.add(g, 1), std::logic_error);
}

TEST(NearestNeighbors, AddAllEndsAsOneAddPerVertex)
{
    // Restoring a checkpoint indexes a whole roadmap at once: same backend switches, same
    // answers as the build's one-by-one adds (kd blocks built once instead of merged).
    for (std::size_t d : {2u, 6u})
    {
        Rng rng(11, d);
        Roadmap g(d);
        std::vector<double> q(d);
        for (int i = 0; i < 7000; ++i)
        {
            for (auto &x : q)
                x = rng.uniform(0, 10);
            g.addVertex(q.data(), VertexType::Coverage);
        }
        NearestOptions opt;
        opt.kdTailSize = 16;  // many blocks
        opt.autoGridMaxSize = 1000;
        std::vector<double> lo(d, 0.0), hi(d, 10.0);
        NearestNeighbors one(lo, hi, 1.0, opt), partly(lo, hi, 1.0, opt), bulk(lo, hi, 1.0, opt);
        for (VertexId v = 0; v < g.numVertices(); ++v)
            one.add(g, v);
        for (VertexId v = 0; v < 1500; ++v)
            partly.add(g, v);
        partly.addAll(g);
        bulk.addAll(g);
        EXPECT_EQ(bulk.size(), one.size());
        EXPECT_EQ(bulk.backend(), one.backend());
        EXPECT_EQ(partly.backend(), one.backend());
        for (int k = 0; k < 200; ++k)
        {
            for (auto &x : q)
                x = rng.uniform(0, 10);
            const double r = d == 2 ? 0.8 : 5.0;
            const auto want = one.withinRadius(g, q.data(), r);
            ASSERT_EQ(bulk.withinRadius(g, q.data(), r), want);
            ASSERT_EQ(partly.withinRadius(g, q.data(), r), want);
            ASSERT_EQ(bulk.nearestK(g, q.data(), 7), one.nearestK(g, q.data(), 7));
        }
    }
}

// Continuous joints: on a metric with circle columns every backend equals a scan with the
// torus distance, queries at the seam included.
TEST(NearestBackends, CircleColumnsEqualTheTorusScan)
{
    for (std::size_t d : {2u, 3u, 6u})
    {
        std::vector<std::uint8_t> w(d, 0);
        for (std::size_t i = 0; i < d; i += 2)
            w[i] = 1;
        const L1Metric metric(d, w);
        Roadmap g(metric);
        Rng rng(11 + d, 0);
        std::vector<double> q(d);
        for (int v = 0; v < 700; ++v)
        {
            for (std::size_t i = 0; i < d; ++i)
                q[i] = rng.uniform(-kPi, kPi);
            g.addVertex(q.data(), VertexType::Coverage);
        }
        std::vector<NearestBackend> backends = {NearestBackend::BruteForce, NearestBackend::KdTree,
                                                NearestBackend::KdTreeDynamic, NearestBackend::Auto};
        if (d <= 3)
            backends.push_back(NearestBackend::Grid);
        for (NearestBackend b : backends)
        {
            NearestNeighbors nn(std::vector<double>(d, -kPi), std::vector<double>(d, kPi), 0.4, smallOptions(b));
            nn.addAll(g);
            for (int k = 0; k < 60; ++k)
            {
                for (std::size_t i = 0; i < d; ++i)
                    q[i] = rng.uniform(-kPi, kPi);
                if (k % 2 == 0)
                    q[0] = (k % 4 == 0 ? 1 : -1) * (kPi - 0.05 * rng.uniform01());  // at the seam
                const double r = 0.3 + 0.3 * d * rng.uniform01();
                std::vector<Neighbor> want;
                for (VertexId v = 0; v < g.numVertices(); ++v)
                {
                    const double s = metric.distance(g.state(v), q.data());
                    if (s <= r)
                        want.push_back({s, v});
                }
                std::sort(want.begin(), want.end());
                const std::vector<Neighbor> got = nn.withinRadius(g, q.data(), r);
                ASSERT_EQ(got, want) << "d " << d << " backend " << nearestBackendName(b) << " query " << k;
                std::vector<Neighbor> all;
                for (VertexId v = 0; v < g.numVertices(); ++v)
                    all.push_back({metric.distance(g.state(v), q.data()), v});
                std::sort(all.begin(), all.end());
                for (std::size_t kk : {std::size_t(1), std::size_t(9), std::size_t(800)})
                {
                    std::vector<Neighbor> wantK(all.begin(), all.begin() + static_cast<long>(std::min(kk, all.size())));
                    ASSERT_EQ(nn.nearestK(g, q.data(), kk), wantK)
                        << "d " << d << " backend " << nearestBackendName(b) << " k " << kk;
                }
            }
        }
    }
}

// One search for many nearby points (the spanner's quality criterion): the neighbours within r
// of a point p within s of a centre c, taken from the neighbours within R > r + s of c, are
// withinRadius's answer for p exactly, on plain and circle metrics, p on the ball's rim too.
TEST(NearestNeighbors, WithinRadiusAmongANeighbourhoodEqualsTheSearch)
{
    for (std::size_t d : {2u, 6u, 12u})
        for (bool circles : {false, true})
        {
            std::vector<std::uint8_t> w(d, 0);
            if (circles)
                for (std::size_t i = 0; i < d; i += 2)
                    w[i] = 1;
            const L1Metric metric(d, w);
            Roadmap g(metric);
            Rng rng(5 + d + (circles ? 100 : 0), 0);
            std::vector<double> x(d);
            for (int v = 0; v < 3000; ++v)
            {
                for (std::size_t i = 0; i < d; ++i)
                    x[i] = rng.uniform(-kPi, kPi);
                g.addVertex(x.data(), VertexType::Coverage);
            }
            NearestNeighbors nn(std::vector<double>(d, -kPi), std::vector<double>(d, kPi), 0.5);
            nn.addAll(g);
            const double r = 1.25 * static_cast<double>(d), spread = 0.1 * r;  // a few % of the points within r
            std::size_t found = 0;
            for (int k = 0; k < 40; ++k)
            {
                std::vector<double> c(d), p(d);
                for (std::size_t i = 0; i < d; ++i)
                    c[i] = rng.uniform(-kPi, kPi);
                if (circles)
                    c[0] = kPi - 0.01;  // p may cross the seam
                const std::vector<Neighbor> around = nn.withinRadius(g, c.data(), r + spread + 1e-9 * (1 + r));
                for (int j = 0; j < 12; ++j)
                {
                    // p = c moved by `spread` in L1 (on the rim when j is even), circle columns wrapped
                    double left = spread * (j % 2 == 0 ? 1.0 : rng.uniform01());
                    for (std::size_t i = 0; i < d; ++i)
                    {
                        const double step = i + 1 == d ? left : left * rng.uniform01();
                        left -= step;
                        p[i] = c[i] + (rng.uniform01() < 0.5 ? -step : step);
                        if (metric.wraps(i))
                            p[i] = wrapAngle(p[i]);
                        else
                            p[i] = std::clamp(p[i], -kPi, kPi);
                    }
                    const std::vector<Neighbor> want = nn.withinRadius(g, p.data(), r);
                    ASSERT_EQ(withinRadiusAmong(g, around, p.data(), r), want)
                        << "d " << d << " circles " << circles << " centre " << k << " point " << j;
                    found += want.size();
                }
            }
            EXPECT_GT(found, 40u) << "d " << d;  // the neighbourhoods are not all empty
            // A list without the answer's vertices gives a different answer (the test can fail).
            std::vector<double> c(d, 0.0);
            std::vector<Neighbor> around = nn.withinRadius(g, c.data(), r + spread);
            ASSERT_FALSE(around.empty());
            const std::vector<Neighbor> want = nn.withinRadius(g, c.data(), r);
            if (!want.empty())
            {
                around.erase(std::find(around.begin(), around.end(), want.front()));
                EXPECT_NE(withinRadiusAmong(g, around, c.data(), r), want);
            }
        }
}
