#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "../test_support.hpp"
#include "bolt/lattice/lattice.hpp"
#include "bolt/lattice/tile.hpp"
#include "bolt/parallel/tbb_executor.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using bolt::test::FnSpace;

namespace
{
/// A box [0, 10]^d with a ball obstacle (L2 radius r at the centre); motions checked every 0.05.
FnSpace ballSpace(std::size_t d, double r)
{
    return FnSpace(
        std::vector<double>(d, 0.0), std::vector<double>(d, 10.0),
        [d, r](const double *q)
        {
            double s = 0;
            for (std::size_t i = 0; i < d; ++i)
                s += (q[i] - 5.0) * (q[i] - 5.0);
            return std::sqrt(s) > r;
        },
        0.05);
}

using EdgeSet = std::multiset<std::pair<std::uint64_t, std::uint64_t>>;

EdgeSet edgesOf(const TileGrid &grid, const std::vector<TileResult> &tiles)
{
    EdgeSet e;
    for (const TileResult &t : tiles)
        for (std::size_t k = 0; k < t.points.size(); ++k)
            for (std::size_t a = 0; a < grid.lattice().dimension(); ++a)
                if (t.lowerEdges[k] & (1u << a))
                    e.emplace(t.points[k] - grid.lattice().strides()[a], t.points[k]);
    return e;
}
}  // namespace

TEST(Lattice, IndexPointAndLinearIndexRoundTrip)
{
    Lattice lat({-1.0, 0.0, 2.0}, {1.0, 3.0, 2.5}, {0.5, 1.0, 0.2});
    EXPECT_EQ(lat.counts(), (std::vector<std::uint64_t>{5, 4, 3}));
    EXPECT_EQ(lat.size(), 60u);
    // Centred: 2.5 - 2.0 = 0.5 holds 3 points 0.2 apart (0.4), starting 0.05 above the bound.
    EXPECT_NEAR(lat.origin()[2], 2.05, 1e-12);
    std::vector<std::uint64_t> idx(3);
    std::vector<double> q(3), q2(3);
    for (std::uint64_t lin = 0; lin < lat.size(); ++lin)
    {
        lat.index(lin, idx.data());
        EXPECT_EQ(lat.linearIndex(idx.data()), lin);
        lat.point(idx.data(), q.data());
        lat.pointAt(lin, q2.data());
        EXPECT_EQ(q, q2);
    }
    lat.index(7, idx.data());  // joint 0 fastest: 7 = 2 + 1 * 5
    EXPECT_EQ(idx, (std::vector<std::uint64_t>{2, 1, 0}));
}

TEST(Lattice, OffsetPlacesTheFirstPointAndBadInputThrows)
{
    Lattice lat({0.0}, {1.0}, {0.3}, {0.1});
    EXPECT_EQ(lat.counts()[0], 4u);  // 0.1, 0.4, 0.7, 1.0 (the upper limit is part of the range)
    EXPECT_DOUBLE_EQ(lat.origin()[0], 0.1);
    EXPECT_THROW(Lattice({0.0}, {1.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(Lattice({0.0}, {1.0}, {0.1}, {2.0}), std::invalid_argument);
    EXPECT_THROW(Lattice({0.0, 0.0}, {1.0, 1.0}, {0.1}), std::invalid_argument);
    // 2^62 points at most: 64 joints of 3 points is too many.
    EXPECT_THROW(Lattice(std::vector<double>(64, 0.0), std::vector<double>(64, 1.0), std::vector<double>(64, 0.5)),
                 std::invalid_argument);
}

TEST(Lattice, TilesPartitionThePointsWhateverTheTileSize)
{
    Lattice lat({0, 0, 0}, {6, 4, 3}, {1, 1, 1});  // 7 x 5 x 4
    for (std::uint64_t s : {1, 2, 3, 4, 100})
    {
        TileGrid grid(lat, {s});
        std::vector<int> seen(lat.size(), 0);
        std::uint64_t total = 0;
        for (std::uint64_t t = 0; t < grid.numTiles(); ++t)
        {
            const auto pts = grid.points(t);
            EXPECT_EQ(pts.size(), grid.pointsIn(t));
            total += pts.size();
            for (auto p : pts)
                ++seen[p];
        }
        EXPECT_EQ(total, lat.size()) << "tile size " << s;
        for (int c : seen)
            EXPECT_EQ(c, 1) << "tile size " << s;
    }
    EXPECT_THROW(TileGrid(lat, {0}), std::invalid_argument);
    EXPECT_THROW(TileGrid(lat, {1, 2}), std::invalid_argument);
}

TEST(Lattice, EveryEdgeAcrossTileBoundariesAppearsExactlyOnceAndTileSizeDoesNotMatter)
{
    FnSpace space = ballSpace(3, 2.5);
    Lattice lat(space.lower(), space.upper(), {0.9, 1.1, 1.3});
    // Reference: every pair of lattice neighbours whose motion is valid, by brute force.
    EdgeSet expected;
    std::set<std::uint64_t> validPoints;
    std::vector<std::uint64_t> idx(3);
    std::vector<double> a(3), b(3);
    for (std::uint64_t lin = 0; lin < lat.size(); ++lin)
    {
        lat.index(lin, idx.data());
        lat.point(idx.data(), b.data());
        if (space.isValid(b.data()))
            validPoints.insert(lin);
        for (std::size_t ax = 0; ax < 3; ++ax)
            if (idx[ax] > 0)
            {
                lat.pointAt(lin - lat.strides()[ax], a.data());
                if (space.checkMotion(a.data(), b.data()))
                    expected.emplace(lin - lat.strides()[ax], lin);
            }
    }
    ASSERT_GT(expected.size(), 100u);
    ASSERT_LT(validPoints.size(), lat.size());  // the ball removes some
    for (std::vector<std::uint64_t> size : {std::vector<std::uint64_t>{1}, {2}, {3}, {4, 2, 3}, {1000}})
    {
        TileGrid grid(lat, size);
        std::vector<TileResult> tiles;
        std::set<std::uint64_t> points;
        for (std::uint64_t t = 0; t < grid.numTiles(); ++t)
        {
            tiles.push_back(computeTile(space, grid, t, true));
            points.insert(tiles.back().points.begin(), tiles.back().points.end());
        }
        EXPECT_EQ(edgesOf(grid, tiles), expected) << "tile size " << size[0];  // multiset: each once
        EXPECT_EQ(points, validPoints);
    }
}

namespace
{
SpannerParams latticeParams()
{
    SpannerParams p;
    p.switches.latticeEdges = true;
    p.maxFailures = 400;
    p.coverageFailures = 200;
    p.latticeSpacing = {1.7};
    p.tileSize = {2};
    p.sampleBatch = 16;
    return p;
}
}  // namespace

TEST(Lattice, OneAndTwoThreadsGiveTheSameRoadmapInBothPhases)
{
    FnSpace space = ballSpace(3, 2.5);
    SpannerParams p = latticeParams();
    SerialExecutor serial;
    TbbExecutor one(1), two(2);
    std::string hashes[3];
    BuildStats stats[3];
    const Executor *ex[3] = {&serial, &one, &two};
    for (int i = 0; i < 3; ++i)
    {
        SpannerBuilder b(space, p);
        b.setExecutor(ex[i]);
        EXPECT_TRUE(b.runLattice().isOk());
        const std::string latticeHash = roadmapContentHash(b.roadmap());
        if (i > 0)
        {
            EXPECT_EQ(latticeHash, hashes[0].substr(0, 16)) << "lattice phase, executor " << i;
        }
        b.runSampling();
        stats[i] = b.stats();
        hashes[i] = latticeHash + roadmapContentHash(b.roadmap());
        EXPECT_EQ(b.stats().status, BuildStatus::Complete);
        EXPECT_GT(b.stats().tilesTotal, 1u);
        EXPECT_GT(b.stats().samples, b.stats().outcomes[0]);  // some samples added something
    }
    EXPECT_EQ(hashes[1], hashes[0]);
    EXPECT_EQ(hashes[2], hashes[0]);
    EXPECT_EQ(stats[2].samples, stats[0].samples);
    EXPECT_EQ(stats[2].outcomes, stats[0].outcomes);
}

TEST(Lattice, TileSizeDoesNotChangeTheLatticeResult)
{
    FnSpace space = ballSpace(3, 2.5);
    auto latticeOf = [&](std::vector<std::uint64_t> tile)
    {
        SpannerParams p = latticeParams();
        p.tileSize = tile;
        SpannerBuilder b(space, p);
        TbbExecutor two(2);
        b.setExecutor(&two);
        EXPECT_TRUE(b.runLattice().isOk());
        // The lattice as a set of states and of edges between states (ids depend on tile order).
        std::set<std::vector<double>> vertices;
        std::set<std::pair<std::vector<double>, std::vector<double>>> edges;
        const Roadmap &g = b.roadmap();
        auto st = [&](VertexId v) { return std::vector<double>(g.state(v), g.state(v) + 3); };
        for (VertexId v = 0; v < g.numVertices(); ++v)
            vertices.insert(st(v));
        for (const Edge &e : g.edges())
            edges.emplace(std::min(st(e.u), st(e.v)), std::max(st(e.u), st(e.v)));
        return std::make_pair(vertices, edges);
    };
    const auto ref = latticeOf({1000});
    EXPECT_GT(ref.second.size(), 50u);
    for (std::vector<std::uint64_t> t : {std::vector<std::uint64_t>{1}, {2}, {3, 1, 2}})
        EXPECT_EQ(latticeOf(t), ref);
}

TEST(Lattice, TileBudgetEndsTheBuildAsBudgetReached)
{
    FnSpace space = ballSpace(3, 2.5);
    SpannerParams p = latticeParams();
    p.maxTiles = 3;
    SpannerBuilder b(space, p);
    const BuildStats s = b.build();
    EXPECT_EQ(s.status, BuildStatus::BudgetReached);
    EXPECT_EQ(s.tilesDone, 3u);
    EXPECT_GT(s.tilesTotal, 3u);
    EXPECT_EQ(s.samples, 0u);
}

// lattice.thin (issue 13): in high dimensions a valid lattice point joins only when no vertex
// already in the roadmap lies within thin x Delta, decided in tile order.
TEST(Lattice, ThinningKeepsAPackingThatStillCoversEveryValidPoint)
{
    const std::size_t d = 5;
    FnSpace space = ballSpace(d, 2.0);
    SpannerParams p;
    p.latticeSpacing = {1.5};  // 7 points per joint: 16807 points
    p.tileSize = {3};
    ASSERT_LT(p.latticeThin, 0.0);             // auto
    EXPECT_DOUBLE_EQ(latticeThin(p, 5), 0.0);  // the auto pattern at d = 5: body-centred, not thinned
    p.latticePattern = LatticePattern::Cubic;
    EXPECT_DOUBLE_EQ(latticeThin(p, 5), 1.0);
    EXPECT_DOUBLE_EQ(latticeThin(p, 3), 0.0);
    SpannerParams edges = p;
    edges.switches.latticeEdges = true;
    EXPECT_DOUBLE_EQ(latticeThin(edges, 6), 0.0);  // auto never thins a lattice with edges

    auto build = [&](const SpannerParams &q, int threads)
    {
        auto b = std::make_unique<SpannerBuilder>(space, q);
        TbbExecutor ex(threads);
        b->setExecutor(&ex);
        EXPECT_TRUE(b->runLattice().isOk());
        EXPECT_TRUE(b->latticeDone());
        return b;
    };
    const auto full = [&]
    {
        SpannerParams q = p;
        q.latticeThin = 0.0;
        return build(q, 1);
    }();
    const auto thin = build(p, 1);
    const double r = thin->derived().delta;
    ASSERT_DOUBLE_EQ(thin->derived().latticeThin, 1.0);
    const Roadmap &gf = full->roadmap(), &gt = thin->roadmap();
    EXPECT_EQ(gf.numVertices(), full->stats().latticeVertices);
    EXPECT_EQ(thin->stats().latticeVertices, full->stats().latticeVertices);  // the same valid points
    // spacing 1.5 against Delta 2.24: neighbours one step apart see each other, two steps do not,
    // so at most every other point (a checkerboard) survives
    EXPECT_LE(gt.numVertices() * 2, gf.numVertices() + 1);
    EXPECT_GT(gt.numVertices(), 10u);
    for (VertexId a = 0; a < gt.numVertices(); ++a)
        for (VertexId b = a + 1; b < gt.numVertices(); ++b)
            ASSERT_GT(gt.distance(a, b), r) << a << " " << b;
    // every valid lattice point is within r of a kept one (else it would have been kept)
    for (VertexId v = 0; v < gf.numVertices(); ++v)
    {
        double best = 1e300;
        for (VertexId k = 0; k < gt.numVertices(); ++k)
            best = std::min(best, space.distance(gf.state(v), gt.state(k)));
        ASSERT_LE(best, r) << v;
    }
    // the thread count does not change the kept set
    EXPECT_EQ(roadmapContentHash(build(p, 2)->roadmap()), roadmapContentHash(gt));
}

TEST(Lattice, BodyCentredPointsAreTheAllEvenAndAllOddIndices)
{
    EXPECT_EQ(bodyCentredCount({11, 11, 11, 11}), 6u * 6 * 6 * 6 + 5u * 5 * 5 * 5);
    EXPECT_EQ(bodyCentredCount({13, 13, 13, 13, 13, 13}), 117649u + 46656u);  // the UR5 cell's lattice
    EXPECT_EQ(bodyCentredCount({4, 1}), 2u);                                  // no odd index along the second joint
    const std::uint64_t even[3] = {0, 2, 4}, odd[3] = {1, 3, 5}, mixed[3] = {0, 1, 2};
    EXPECT_TRUE(bodyCentredPoint(even, 3));
    EXPECT_TRUE(bodyCentredPoint(odd, 3));
    EXPECT_FALSE(bodyCentredPoint(mixed, 3));
    // one tile's points, checked or not, on an open box
    FnSpace open(std::vector<double>(3, 0.0), std::vector<double>(3, 4.0), [](const double *) { return true; });
    const Lattice lat(open.lower(), open.upper(), std::vector<double>(3, 1.0));
    const TileGrid grid(lat, {3});
    std::uint64_t all = 0;
    for (std::uint64_t t = 0; t < grid.numTiles(); ++t)
    {
        const TileResult r = computeTile(open, grid, t, false, true);
        EXPECT_EQ(r.pointsChecked, r.points.size());
        std::vector<std::uint64_t> idx(3);
        for (std::uint64_t lin : r.points)
        {
            lat.index(lin, idx.data());
            EXPECT_TRUE(bodyCentredPoint(idx.data(), 3)) << lin;
        }
        all += r.points.size();
    }
    EXPECT_EQ(all, bodyCentredCount(lat.counts()));
    EXPECT_THROW(computeTile(open, grid, 0, true, true), std::invalid_argument);
}

TEST(Lattice, BodyCentredLatticeCoversTheBoxAsTheFullOneDoesWithFewerPoints)
{
    // Any point between the lattice's first and last points is within L1 d x spacing / 2 of a
    // body-centred point: the full lattice's covering radius (its cells' centres), with 2^(d-1)
    // times fewer points. Checked on 3000 random points of [0, 10]^4 against every kept point.
    const std::size_t d = 4;
    FnSpace open(std::vector<double>(d, 0.0), std::vector<double>(d, 10.0), [](const double *) { return true; });
    SpannerParams p;
    p.latticeSpacing = {1.0};
    p.tileSize = {4};
    ASSERT_TRUE(latticeBodyCentred(p, static_cast<int>(d)));  // the auto pattern from kHighDimension
    EXPECT_FALSE(latticeBodyCentred(p, 3));
    SpannerParams edges = p;
    edges.switches.latticeEdges = true;
    EXPECT_FALSE(latticeBodyCentred(edges, 6));  // auto keeps the cubic lattice with edges
    auto build = [&](const SpannerParams &q, int threads)
    {
        auto b = std::make_unique<SpannerBuilder>(open, q);
        TbbExecutor ex(threads);
        b->setExecutor(&ex);
        EXPECT_TRUE(b->runLattice().isOk());
        return b;
    };
    const auto centred = build(p, 1);
    ASSERT_TRUE(centred->derived().latticeBodyCentred);
    EXPECT_DOUBLE_EQ(centred->derived().latticeThin, 0.0);
    const Lattice lat = centred->lattice();
    const Roadmap &g = centred->roadmap();
    EXPECT_EQ(g.numVertices(), bodyCentredCount(lat.counts()));
    EXPECT_EQ(centred->stats().latticePoints, g.numVertices());
    SpannerParams cubic = p;
    cubic.latticePattern = LatticePattern::Cubic;
    cubic.latticeThin = 0.0;
    const auto full = build(cubic, 1);
    EXPECT_EQ(full->roadmap().numVertices(), lat.size());
    EXPECT_GT(full->roadmap().numVertices(), 7 * g.numVertices());  // 14641 against 1921
    double radius = 0;
    for (std::size_t i = 0; i < d; ++i)
        radius += lat.spacing()[i] / 2;
    Rng rng(7, 0);
    std::vector<double> q(d);
    double worst = 0;
    for (int k = 0; k < 3000; ++k)
    {
        for (std::size_t i = 0; i < d; ++i)
            q[i] = lat.origin()[i] + rng.uniform01() * static_cast<double>(lat.counts()[i] - 1) * lat.spacing()[i];
        double best = 1e300;
        for (VertexId v = 0; v < g.numVertices(); ++v)
            best = std::min(best, g.distance(g.state(v), q.data()));
        ASSERT_LE(best, radius + 1e-12) << k;
        worst = std::max(worst, best);
    }
    EXPECT_GT(worst, 0.8 * radius);  // and not a much smaller radius: the bound is nearly reached
    EXPECT_EQ(roadmapContentHash(build(p, 2)->roadmap()), roadmapContentHash(g));
}

TEST(Lattice, BodyCentredNeedsLatticeEdgesOff)
{
    SpannerParams p;
    p.latticePattern = LatticePattern::BodyCentred;
    p.switches.latticeEdges = true;
    EXPECT_EQ(p.validate("j.yaml").field(), "latticePattern");
    p.switches.latticeEdges = false;
    EXPECT_TRUE(p.validate("j.yaml").isOk());
}

TEST(Lattice, ThinningNeedsLatticeEdgesOff)
{
    SpannerParams p;
    p.latticeThin = 1.0;
    p.switches.latticeEdges = true;
    EXPECT_EQ(p.validate("j.yaml").field(), "latticeThin");
    p.switches.latticeEdges = false;
    EXPECT_TRUE(p.validate("j.yaml").isOk());
    p.latticeThin = 3.0;
    EXPECT_EQ(p.validate("j.yaml").field(), "latticeThin");
}
