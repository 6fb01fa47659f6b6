// A build stopped anywhere between two units of work and continued from its saved state (a
// fresh builder, the roadmap replayed in insertion order) ends with exactly the roadmap of the
// uninterrupted build: the in-process half of checkpoint/resume (the file half is in
// tests/unit/storage/test_checkpoint_file.cpp, the CLI half in tests/integration/resume.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "../test_support.hpp"
#include "bolt/storage/tile_spool_file.hpp"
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

/// The roadmap as a checkpoint restores it: vertices, then edges in insertion order.
Roadmap replay(const Roadmap &g)
{
    Roadmap h(g.dimension());
    for (VertexId v = 0; v < g.numVertices(); ++v)
        h.addVertex(g.state(v), g.type(v));
    for (const Edge &e : g.edgesInInsertionOrder())
        h.addEdge(e.u, e.v);
    return h;
}

SpannerParams paramsFor(Algorithm a)
{
    SpannerParams p;
    p.algorithm = a;
    p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
    p.maxFailures = 600;
    p.coverageFailures = 300;
    p.tileSize = {4};  // many small tiles, so that stops fall inside the tile phase too
    p.sampleBatch = 16;
    return p;
}

/// Builds in legs of `everyCalls` stop-callback calls, each leg on a fresh builder restored
/// from the previous one's state. Returns the final builder's roadmap hash and sample count.
std::pair<std::string, std::uint64_t> buildInLegs(const CSpace &space, const SpannerParams &p, unsigned everyCalls,
                                                  const Executor *ex, int &legs)
{
    auto b = std::make_unique<SpannerBuilder>(space, p);
    b->setExecutor(ex);
    legs = 0;
    while (true)
    {
        unsigned calls = 0;
        const BuildStats st = b->build([&] { return ++calls >= everyCalls; });
        if (st.status != BuildStatus::Interrupted)
            break;
        ++legs;
        auto next = std::make_unique<SpannerBuilder>(space, p);
        next->setExecutor(ex);
        next->restore(replay(b->roadmap()), b->state());
        b = std::move(next);
    }
    return {roadmapContentHash(b->roadmap()), b->stats().samples};
}
}  // namespace

TEST(Resume, StoppedAndRestoredBuildsEndWithTheUninterruptedRoadmap)
{
    auto space = paperSpace(3, 3);
    TbbExecutor two(2);
    for (int variant = 0; variant < 3; ++variant)
    {
        const Algorithm a = variant == 2 ? Algorithm::Spars2 : Algorithm::Bolt;
        SpannerParams p = paramsFor(a);
        p.switches.latticeEdges = variant == 1;  // lattice edges cross tile boundaries
        SpannerBuilder whole(*space, p);
        whole.build();
        ASSERT_EQ(whole.stats().status, BuildStatus::Complete);
        const std::string want = roadmapContentHash(whole.roadmap());
        // Serial and two threads, stops at different places.
        for (const auto &[every, ex] : {std::pair<unsigned, const Executor *>{7u, nullptr}, {23u, &two}})
        {
            int legs = 0;
            const auto [hash, samples] = buildInLegs(*space, p, every, ex, legs);
            EXPECT_EQ(hash, want) << algorithmName(a) << ", stop every " << every << " calls";
            EXPECT_EQ(samples, whole.stats().samples);
            EXPECT_GT(legs, 5);
        }
    }
}

TEST(Resume, StateRoundTripsInterfaceDataBridgesAndLatticeIds)
{
    auto space = paperSpace(3, 2);
    SpannerParams p = paramsFor(Algorithm::Spars2);
    SpannerBuilder b(*space, p);
    unsigned calls = 0;
    b.build([&] { return ++calls >= 12; });
    const SpannerState s = b.state();
    EXPECT_FALSE(s.interfaces.empty());
    for (std::size_t i = 1; i < s.interfaces.size(); ++i)
    {
        const auto &x = s.interfaces.records[i - 1], &y = s.interfaces.records[i];
        EXPECT_TRUE(x.v < y.v || (x.v == y.v && (x.r < y.r || (x.r == y.r && x.rp < y.rp))));
    }
    SpannerBuilder c(*space, p);
    c.restore(replay(b.roadmap()), s);
    const SpannerState t = c.state();
    ASSERT_EQ(t.interfaces.size(), s.interfaces.size());
    for (std::size_t i = 0; i < s.interfaces.size(); ++i)
    {
        EXPECT_EQ(t.interfaces.records[i].v, s.interfaces.records[i].v);
        EXPECT_EQ(t.interfaces.data(t.interfaces.records[i]).values, s.interfaces.data(s.interfaces.records[i]).values);
    }
    // One sample's pair points are one side for every r' they update: shared in the build, and
    // again once restored.
    const InterfaceStore &bs = b.interfaces(), &cs = c.interfaces();
    EXPECT_EQ(bs.records(), s.interfaces.size());
    EXPECT_LT(bs.liveSides(), 2 * bs.records());
    EXPECT_LE(cs.liveSides(), bs.liveSides());
    EXPECT_EQ(s.interfaces.numSides(), bs.liveSides());  // each side once in the state too
    EXPECT_EQ(t.bridged, s.bridged);
    EXPECT_EQ(t.nextSample, s.nextSample);
    EXPECT_EQ(t.stats.samples, s.stats.samples);

    // Stopped inside the tile phase: the lattice ids travel too.
    SpannerParams q = paramsFor(Algorithm::Bolt);
    q.tileSize = {2};
    q.switches.latticeEdges = true;
    SpannerBuilder l(*space, q);
    calls = 0;
    l.build([&] { return ++calls >= 4; });
    ASSERT_FALSE(l.latticeDone()) << l.stats().tilesTotal << " tiles";
    EXPECT_GT(l.stats().latticeVertices, 0u);
    EXPECT_EQ(l.state().latticeIds.size(), l.stats().latticeVertices);
}

TEST(Resume, RestoreRefusesABuilderInUseOrAStateThatDoesNotFit)
{
    auto space = paperSpace(3, 2);
    SpannerParams p = paramsFor(Algorithm::Spars2);
    SpannerBuilder b(*space, p);
    unsigned calls = 0;
    b.build([&] { return ++calls >= 5; });
    SpannerBuilder used(*space, p);
    calls = 0;
    used.build([&] { return ++calls >= 2; });
    ASSERT_GT(used.stats().samples, 0u);
    EXPECT_THROW(used.restore(replay(b.roadmap()), b.state()), std::invalid_argument);
    SpannerState bad = b.state();
    bad.bridged.push_back((std::uint64_t(1) << 32) | 1000000u);
    SpannerBuilder fresh(*space, p);
    EXPECT_THROW(fresh.restore(replay(b.roadmap()), bad), std::invalid_argument);
    SpannerBuilder other(*space, p);
    EXPECT_THROW(other.restore(Roadmap(3), b.state()), std::invalid_argument);
    // Records in any order restore as sorted ones; two of one pair are refused.
    SpannerState shuffled = b.state();
    ASSERT_GT(shuffled.interfaces.size(), 1u);
    std::reverse(shuffled.interfaces.records.begin(), shuffled.interfaces.records.end());
    SpannerBuilder reordered(*space, p);
    reordered.restore(replay(b.roadmap()), shuffled);
    EXPECT_EQ(reordered.state().interfaces.size(), b.state().interfaces.size());
    SpannerState twice = b.state();
    twice.interfaces.records.push_back(twice.interfaces.records.front());
    SpannerBuilder dup(*space, p);
    EXPECT_THROW(dup.restore(replay(b.roadmap()), twice), std::invalid_argument);
}

TEST(Resume, SpooledTilePhaseEndsWithTheRoadmapOfMergingInMemory)
{
    // Tiles go to a spool file and are merged when the last one is in: the same roadmap and
    // stats, serial and on two threads, straight through and stopped/restored in many legs.
    auto space = paperSpace(3, 3);
    TbbExecutor two(2);
    SpannerParams p = paramsFor(Algorithm::Bolt);
    p.switches.latticeEdges = true;
    SpannerBuilder whole(*space, p);
    whole.build();
    const std::string want = roadmapContentHash(whole.roadmap());
    test::TempDir dir;
    for (const Executor *ex : {static_cast<const Executor *>(nullptr), static_cast<const Executor *>(&two)})
    {
        const std::string path = dir.file("s.tiles");
        auto spool = TileSpoolFile::create(path, "id", 3);
        ASSERT_TRUE(spool.isOk());
        SpannerBuilder b(*space, p);
        b.setExecutor(ex);
        b.setTileSpool(spool->get());
        ASSERT_TRUE(b.runLattice().isOk());
        ASSERT_TRUE(b.latticeDone());
        EXPECT_EQ(b.spooledTiles(), 0u);
        EXPECT_EQ((*spool)->size(), whole.stats().tilesDone);
        b.runSampling();
        EXPECT_EQ(roadmapContentHash(b.roadmap()), want);
        EXPECT_EQ(b.stats().latticeVertices, whole.stats().latticeVertices);
        EXPECT_EQ(b.stats().latticeEdges, whole.stats().latticeEdges);
        EXPECT_EQ(b.stats().latticePoints, whole.stats().latticePoints);
        EXPECT_EQ(b.stats().latticeMotions, whole.stats().latticeMotions);
    }
    // In legs: each leg reopens the spool at the count its state holds (as bolt build does).
    const std::string path = dir.file("legs.tiles");
    auto first = TileSpoolFile::create(path, "id", 3);
    ASSERT_TRUE(first.isOk());
    std::unique_ptr<TileSpoolFile> spool = std::move(*first);
    auto b = std::make_unique<SpannerBuilder>(*space, p);
    b->setExecutor(&two);
    b->setTileSpool(spool.get());
    int legs = 0, spooledLegs = 0;
    for (;;)
    {
        unsigned calls = 0;
        // short legs in the tile phase, long ones after (the sampling legs are tested above)
        const BuildStats st = b->build([&] { return ++calls >= (b->latticeDone() ? 400u : 5u); });
        if (st.status != BuildStatus::Interrupted)
            break;
        ++legs;
        const SpannerState state = b->state();
        if (state.spooledTiles > 0)
        {
            ++spooledLegs;
            EXPECT_EQ(b->roadmap().numVertices(), 0u);  // the tiles are in the spool only
        }
        auto next = std::make_unique<SpannerBuilder>(*space, p);
        next->setExecutor(&two);
        next->restore(replay(b->roadmap()), state);
        spool.reset();
        if (state.spooledTiles > 0)
        {
            auto reopened = TileSpoolFile::open(path, "id", 3, state.spooledTiles);
            ASSERT_TRUE(reopened.isOk()) << reopened.status().toString();
            spool = std::move(*reopened);
            next->setTileSpool(spool.get());
        }
        b = std::move(next);
    }
    EXPECT_GT(spooledLegs, 2);
    EXPECT_GT(legs, spooledLegs);
    EXPECT_EQ(roadmapContentHash(b->roadmap()), want);
    // A spooled state needs its spool, and a spool comes before the first tile.
    SpannerBuilder late(*space, p);
    ASSERT_TRUE(late.runLattice([] { return true; }).isOk());
    ASSERT_GT(late.stats().tilesDone, 0u);
    auto other = TileSpoolFile::create(dir.file("late.tiles"), "id", 3);
    ASSERT_TRUE(other.isOk());
    EXPECT_THROW(late.setTileSpool(other->get()), std::logic_error);
    SpannerBuilder restored(*space, p);
    SpannerState spooled;
    spooled.stats.tilesDone = spooled.spooledTiles = 4;
    restored.restore(Roadmap(3), spooled);
    EXPECT_THROW(restored.setTileSpool(nullptr), std::logic_error);       // its tiles are in a spool
    EXPECT_THROW(restored.setTileSpool(other->get()), std::logic_error);  // holding 0 tiles, not 4
}

TEST(Resume, AFailingSpoolEndsTheTilePhaseWithItsError)
{
    // A spool whose disk fills at its fourth tile, and one whose records cannot be read back:
    // runLattice returns the spool's error (file and record) instead of going on.
    struct FailingSpool final : TileSpool
    {
        bool failRead = false;
        std::vector<TileResult> held;
        Status append(const TileResult &t) override
        {
            if (!failRead && held.size() == 3)
                return Status::error("s.tiles", "record 3", "no space left on device");
            held.push_back(t);
            return Status::ok();
        }
        std::uint64_t size() const override { return held.size(); }
        Result<TileResult> read(std::uint64_t i) const override
        {
            if (failRead)
                return Status::error("s.tiles", "record " + std::to_string(i), "damaged (checksum mismatch)");
            return held.at(i);
        }
    };
    auto space = paperSpace(3, 3);
    SpannerParams p = paramsFor(Algorithm::Bolt);
    for (bool failRead : {false, true})
    {
        FailingSpool spool;
        spool.failRead = failRead;
        SpannerBuilder b(*space, p);
        b.setTileSpool(&spool);
        const Status st = b.runLattice();
        ASSERT_FALSE(st.isOk()) << failRead;
        EXPECT_EQ(st.file(), "s.tiles");
        EXPECT_EQ(st.field(), failRead ? "record 0" : "record 3");
        EXPECT_FALSE(b.latticeDone());
        if (!failRead)
        {
            EXPECT_EQ(b.stats().tilesDone, 3u);  // the tile that failed is not counted
        }
    }
}

TEST(Resume, TimeBudgetIsEachRunsWallClockAndTheTotalAddsUp)
{
    // budget.max_seconds is this run's wall clock from its start (a scheduler's allocation): a
    // resumed run gets it afresh; budget.max_total_seconds caps both phases over all runs.
    auto space = paperSpace(3, 3);
    SpannerParams p = paramsFor(Algorithm::Bolt);
    p.maxFailures = 1000000000;  // never complete: only a budget ends these builds
    p.coverageFailures = 1000000000;
    p.maxSeconds = 0.3;
    SpannerBuilder a(*space, p);
    const auto t0 = std::chrono::steady_clock::now();
    a.setRunStart(t0);
    EXPECT_EQ(a.build().status, BuildStatus::BudgetReached);
    EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.3);
    const std::uint64_t progressA = a.stats().tilesDone + a.stats().samples;

    SpannerBuilder b(*space, p);
    b.restore(replay(a.roadmap()), a.state());
    EXPECT_EQ(b.build().status, BuildStatus::BudgetReached);
    EXPECT_GT(b.stats().tilesDone + b.stats().samples, progressA) << "a resumed run got no fresh allowance";
    EXPECT_GT(b.stats().latticeSeconds + b.stats().samplingSeconds, 0.45);  // about 0.3 s a run

    // A run whose start was a second ago has spent its 0.3 s: it stops at the first check (the
    // sampling phase checks the clock every 64 samples).
    SpannerBuilder c(*space, p);
    c.restore(replay(b.roadmap()), b.state());
    c.setRunStart(std::chrono::steady_clock::now() - std::chrono::seconds(1));
    EXPECT_EQ(c.build().status, BuildStatus::BudgetReached);
    EXPECT_LE(c.stats().samples, b.stats().samples + 64);

    // Both phases have taken over 0.45 s over the two runs: a total of 0.4 s is spent.
    SpannerParams q = p;
    q.maxSeconds = 0;
    q.maxTotalSeconds = 0.4;
    SpannerBuilder d(*space, q);
    d.restore(replay(b.roadmap()), b.state());
    EXPECT_EQ(d.build().status, BuildStatus::BudgetReached);
    EXPECT_LE(d.stats().samples, b.stats().samples + 64);
}

namespace
{
void expectSameState(const SpannerBuilder &a, const SpannerBuilder &b, const std::string &where)
{
    EXPECT_EQ(roadmapContentHash(a.roadmap()), roadmapContentHash(b.roadmap())) << where;
    const SpannerState s = a.state(), t = b.state();
    ASSERT_EQ(s.interfaces.size(), t.interfaces.size()) << where;
    for (std::size_t i = 0; i < s.interfaces.size(); ++i)
    {
        const InterfaceRecord &x = s.interfaces.records[i], &y = t.interfaces.records[i];
        EXPECT_TRUE(x.v == y.v && x.r == y.r && x.rp == y.rp && x.hasA() == y.hasA() && x.hasB() == y.hasB() &&
                    x.d == y.d && s.interfaces.data(x).values == t.interfaces.data(y).values)
            << where << ", interface record " << i;
    }
    EXPECT_EQ(s.bridged, t.bridged) << where;
    EXPECT_EQ(s.latticeIds, t.latticeIds) << where;
    EXPECT_EQ(s.nextSample, t.nextSample) << where;
    EXPECT_EQ(s.stats.samples, t.stats.samples) << where;
    EXPECT_EQ(s.stats.tilesDone, t.stats.tilesDone) << where;
    EXPECT_EQ(s.stats.outcomes, t.stats.outcomes) << where;
    EXPECT_EQ(s.latticeDone, t.latticeDone) << where;
    EXPECT_EQ(s.qualityOn, t.qualityOn) << where;
    EXPECT_EQ(s.complete, t.complete) << where;
}
}  // namespace

TEST(Resume, DeltasReplayedOnTheFirstStateGiveEveryLaterState)
{
    // The incremental checkpoint's half in memory: one full state, then a delta per stop; a
    // fresh builder restored from the full state with the deltas replayed is the builder that
    // took them (and the build continued from the replayed one ends with the uninterrupted
    // roadmap, so nothing a decision reads was lost: neighbour order, components, interface data).
    TbbExecutor two(2);
    for (int variant = 0; variant < 3; ++variant)
    {
        auto space = paperSpace(2, 2);  // level 2: quality paths bridge pairs (level 3 has none)
        const Algorithm a = variant == 2 ? Algorithm::Spars2 : Algorithm::Bolt;
        SpannerParams p = paramsFor(a);
        p.switches.latticeEdges = variant == 1;  // lattice ids in the deltas of the tile phase
        if (variant == 1)
            p.tileSize = {2};
        const Executor *ex = variant == 1 ? &two : nullptr;
        SpannerBuilder whole(*space, p);
        whole.setExecutor(ex);
        whole.build();
        const std::string want = roadmapContentHash(whole.roadmap());

        SpannerBuilder first(*space, p);
        first.setExecutor(ex);
        unsigned calls = 0;
        ASSERT_EQ(first.build([&] { return ++calls >= 3; }).status, BuildStatus::Interrupted);
        const Roadmap snapshot = replay(first.roadmap());
        const SpannerState snapshotState = first.state();
        auto restored = [&]
        {
            auto b = std::make_unique<SpannerBuilder>(*space, p);
            b->setExecutor(ex);
            b->restore(replay(snapshot), snapshotState);
            return b;
        };
        std::vector<SpannerDelta> deltas;
        std::unique_ptr<SpannerBuilder> cur = restored();
        cur->beginDelta();
        bool sawInterface = false, sawBridged = false, sawLatticeIds = false, sawRemoval = false;
        while (true)
        {
            calls = 0;
            if (cur->build([&] { return ++calls >= (cur->latticeDone() ? 9u : 2u); }).status !=
                BuildStatus::Interrupted)
                break;
            deltas.push_back(cur->takeDelta());
            const SpannerDelta &d = deltas.back();
            sawInterface |= !d.interfaceVertices.empty();
            sawBridged |= !d.bridged.empty();
            sawLatticeIds |= !d.latticeIdsAdded.empty();
            for (const auto &e : d.edges)
                sawRemoval |= !e.added;
            auto next = restored();
            for (const SpannerDelta &x : deltas)
                next->applyDelta(x);
            expectSameState(*cur, *next,
                            algorithmName(a) + std::string(" after delta ") + std::to_string(deltas.size()));
            next->beginDelta();
            cur = std::move(next);  // go on from the replayed builder
        }
        EXPECT_GT(deltas.size(), 5u);
        EXPECT_EQ(roadmapContentHash(cur->roadmap()), want) << algorithmName(a);
        EXPECT_EQ(cur->stats().samples, whole.stats().samples);
        if (a == Algorithm::Spars2)
        {
            EXPECT_TRUE(sawInterface);
            EXPECT_TRUE(sawBridged);
        }
        if (variant == 1)
        {
            EXPECT_TRUE(sawLatticeIds);
        }
        if (variant == 0)
        {
            EXPECT_TRUE(sawRemoval);  // Bolt clears edges
        }
    }
}

TEST(Resume, ADeltaOnTheWrongStateIsRefused)
{
    auto space = paperSpace(3, 2);
    SpannerParams p = paramsFor(Algorithm::Spars2);
    SpannerBuilder b(*space, p);
    unsigned calls = 0;
    b.build([&] { return ++calls >= 3; });
    b.beginDelta();
    calls = 0;
    b.build([&] { return ++calls >= 5; });
    const SpannerDelta d = b.takeDelta();
    ASSERT_GT(d.types.size(), 0u);
    SpannerBuilder fresh(*space, p);  // not at the delta's first vertex
    EXPECT_THROW(fresh.applyDelta(d), std::invalid_argument);
    SpannerDelta bad = d;
    bad.edgesAfter += 1;
    SpannerBuilder c(*space, p);
    c.restore(replay(b.roadmap()), b.state());
    EXPECT_THROW(c.applyDelta(bad), std::invalid_argument);  // starts at the end state: vertex count differs
    EXPECT_THROW(SpannerBuilder(*space, p).takeDelta(), std::logic_error);
}

TEST(Resume, ADeltaKeepsEveryNeighbourOrderInBothItsForms)
{
    // The tile phase's changes (edges from each new vertex to earlier ones) are not stored but
    // read back from the new vertices' neighbour lists; the first change out of that order turns
    // the list explicit. Either way the replay gives every vertex its neighbours in the same order.
    auto space = paperSpace(3, 2);
    SpannerParams p = paramsFor(Algorithm::Spars2);
    auto orders = [](const Roadmap &g)
    {
        std::vector<std::vector<VertexId>> o;
        for (VertexId v = 0; v < g.numVertices(); ++v)
        {
            const auto nb = g.neighbors(v);
            o.emplace_back(nb.begin(), nb.end());
        }
        return o;
    };
    SpannerBuilder b(*space, p);
    auto at = [&](double x, double y)
    {
        const double q[2] = {x, y};
        return b.addVertex(q, VertexType::Coverage);
    };
    for (int i = 0; i < 4; ++i)
        at(0.1 + 0.2 * i, 0.1);
    b.connect(0, 1);
    b.connect(1, 2);
    const Roadmap base = replay(b.roadmap());
    const SpannerState baseState = b.state();
    b.beginDelta();
    // Compact: each edge's larger end is new, in order of that end.
    at(0.1, 0.3);  // 4
    b.connect(4, 0);
    b.connect(2, 4);
    at(0.3, 0.3);  // 5
    b.connect(5, 4);
    b.connect(1, 5);
    const SpannerDelta compact = b.takeDelta();
    EXPECT_EQ(compact.edges.size(), 4u);
    // Out of order: an edge to an earlier new vertex (it is in the neighbour lists already, and
    // must come last), then one between old vertices, and one that is already there.
    at(0.5, 0.3);  // 6
    b.connect(6, 1);
    at(0.7, 0.3);  // 7
    b.connect(7, 6);
    b.connect(2, 6);
    b.connect(0, 3);
    b.connect(5, 4);  // no change
    b.connect(4, 7);
    const SpannerDelta mixed = b.takeDelta();
    EXPECT_EQ(mixed.edges.size(), 5u);
    if (mixed.edges.size() == 5u)
    {
        EXPECT_TRUE(mixed.edges[2].a == 2 && mixed.edges[2].b == 6);  // in the order it came
    }

    SpannerBuilder c(*space, p);
    c.restore(replay(base), baseState);
    c.applyDelta(compact);
    c.applyDelta(mixed);
    EXPECT_EQ(orders(c.roadmap()), orders(b.roadmap()));
    EXPECT_EQ(c.roadmap().numEdges(), b.roadmap().numEdges());
}
