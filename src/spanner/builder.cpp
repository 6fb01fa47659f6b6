#include "bolt/spanner/builder.hpp"

#include "bolt/lattice/tile_spool.hpp"
#include "bolt/util/status.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>

#include "bolt/spanner/query.hpp"
#include "bolt/util/executor.hpp"
#include "bolt/util/l1.hpp"
#include "bolt/util/rng.hpp"
#include "internal/cluster_link.hpp"
#include "internal/memo.hpp"
#include "internal/pair_key.hpp"

namespace bolt
{
namespace
{
constexpr unsigned kSampleTries = 10000;  // draws for one valid uniform sample

using detail::keyFirst;
using detail::keySecond;
using detail::pairKey;
}  // namespace

SpannerBuilder::SpannerBuilder(const CSpace &space, SpannerParams params)
    : space_(space),
      params_(std::move(params)),
      derived_(deriveParams(params_, static_cast<int>(space.dimension()), space.maximumExtent())),
      g_(space.metric()),
      nn_(space.lower(), space.upper(), derived_.delta),
      iface_(space.dimension())
{
    checks_ = std::make_unique<MemoSpace>(space);
    const Status st = params_.validate("");
    if (!st)
        throw std::invalid_argument("SpannerBuilder: " + st.toString());
    nearSamples_ = params_.nearSamples ? params_.nearSamples : static_cast<unsigned>(2 * space.dimension());
    qualityOn_ = !params_.switches.delayedQuality;
}

SpannerBuilder::~SpannerBuilder() = default;

VertexId SpannerBuilder::addVertex(const double *q, VertexType type)
{
    abandonInterfaceData(q);
    const VertexId v = g_.addVertex(q, type);
    nn_.add(g_, v);
    iface_.addVertex();
    return v;
}

InterfaceStore::Slot &SpannerBuilder::slot(VertexId v, VertexId r, VertexId rp)
{
    if (tracking_)
        markInterfaceChanged(v);
    return iface_.slot(v, pairKey(r, rp));
}

void SpannerBuilder::sortInterfaces(InterfaceRecords &table, const char *what)
{
    std::vector<InterfaceRecord> &records = table.records;
    auto less = [](const InterfaceRecord &a, const InterfaceRecord &b)
    { return std::tie(a.v, a.r, a.rp) < std::tie(b.v, b.r, b.rp); };
    if (!std::is_sorted(records.begin(), records.end(), less))
        std::stable_sort(records.begin(), records.end(), less);
    for (std::size_t i = 1; i < records.size(); ++i)
        if (!less(records[i - 1], records[i]))
            throw std::invalid_argument(std::string(what) + ": two interface records of vertex " +
                                        std::to_string(records[i].v) + " name one pair");
}

void SpannerBuilder::assignInterfaces(InterfaceRecords &table)
{
    const std::vector<InterfaceRecord> &records = table.records;
    for (std::size_t i = 0; i < records.size();)
    {
        std::size_t j = i + 1;
        while (j < records.size() && records[j].v == records[i].v)
            ++j;
        if (tracking_)
            markInterfaceChanged(records[i].v);
        iface_.assign(records[i].v, table, i, j);
        bareSettled(records[i].v);
        i = j;
    }
    table = {};
}

void SpannerBuilder::bareSettled(VertexId v)
{
    // Records of a checkpoint written before bare sides (or by a version 1 log) may hold points
    // for settled pairs: drop them, as distanceCheck would on the next update.
    if (params_.bareSettledInterfaces)
        iface_.bareWhere(v, [&](std::uint64_t key) { return settledPair(v, keyFirst(key), keySecond(key)); });
}

std::string SpannerBuilder::interfacesMisfit(const InterfaceRecords &t, std::size_t n) const
{
    const std::size_t sides = t.numSides();
    if (!t.empty() && (t.dim != space_.dimension() || t.sides.size() % (2 * t.dim) != 0))
        return "the interface sides are not " + std::to_string(space_.dimension()) + "-D points and sigmas";
    for (const InterfaceRecord &rec : t.records)
        if (rec.v >= n || rec.r >= n || rec.rp >= n || rec.r >= rec.rp || (rec.pointsA() && rec.a >= sides) ||
            (rec.pointsB() && rec.b >= sides))
            return "an interface record does not fit the roadmap";
    return {};
}

bool SpannerBuilder::bridged(VertexId a, VertexId b) const
{
    return !bridged_.empty() && bridged_.count(pairKey(a, b)) != 0;
}

Lattice SpannerBuilder::lattice() const
{
    const std::size_t d = space_.dimension();
    std::vector<double> spacing(d, derived_.latticeStep);
    // One entry: every joint; else one per joint.
    auto perJoint = [&](const std::vector<double> &v, const char *key)
    {
        if (v.size() == 1)
            return std::vector<double>(d, v[0]);
        if (!v.empty() && v.size() != d)
            throw std::invalid_argument(std::string("SpannerBuilder: ") + key + " needs one entry or one per joint (" +
                                        std::to_string(d) + ")");
        return v;
    };
    const std::vector<double> given = perJoint(params_.latticeSpacing, "latticeSpacing");
    for (std::size_t i = 0; i < given.size(); ++i)
        if (given[i] > 0.0)
            spacing[i] = given[i];
    return Lattice(space_.lower(), space_.upper(), spacing, perJoint(params_.latticeOffset, "latticeOffset"),
                   space_.metric().wrapFlags());
}

TileGrid SpannerBuilder::tiles() const
{
    const std::size_t d = space_.dimension();
    std::vector<std::uint64_t> size = params_.tileSize;
    if (size.empty())
    {
        auto s = static_cast<std::uint64_t>(std::floor(std::pow(4096.0, 1.0 / static_cast<double>(d)) + 1e-9));
        size.assign(1, std::max<std::uint64_t>(2, s));
    }
    if (size.size() != 1 && size.size() != d)
        throw std::invalid_argument("SpannerBuilder: tileSize needs one entry or one per joint (" + std::to_string(d) +
                                    ")");
    return TileGrid(lattice(), size);
}

const TileGrid &SpannerBuilder::tileGrid()
{
    if (!tilesCache_)
        tilesCache_ = std::make_unique<TileGrid>(tiles());
    return *tilesCache_;
}

std::vector<std::size_t> SpannerBuilder::latticeCounts() const
{
    const Lattice lat = lattice();
    return std::vector<std::size_t>(lat.counts().begin(), lat.counts().end());
}

std::vector<double> SpannerBuilder::latticeOrigin() const
{
    return lattice().origin();
}

SpannerState SpannerBuilder::state() const
{
    SpannerState s = scalarState();
    s.interfaces.dim = space_.dimension();
    s.interfaces.records.reserve(iface_.records());
    s.interfaces.sides.reserve(2 * s.interfaces.dim * iface_.liveSides());
    for (VertexId v = 0; v < iface_.size(); ++v)
        iface_.append(v, s.interfaces);
    s.bridged.assign(bridged_.begin(), bridged_.end());
    std::sort(s.bridged.begin(), s.bridged.end());
    s.latticeIds.assign(latticeIds_.begin(), latticeIds_.end());
    std::sort(s.latticeIds.begin(), s.latticeIds.end());
    return s;
}

void SpannerBuilder::restore(Roadmap g, SpannerState s)
{
    const std::size_t d = space_.dimension();
    if (g_.numVertices() != 0 || nextSample_ != 0 || stats_.tilesDone != 0)
        throw std::invalid_argument("SpannerBuilder::restore: the builder is not fresh");
    if (g.dimension() != d)
        throw std::invalid_argument("SpannerBuilder::restore: the roadmap has dimension " +
                                    std::to_string(g.dimension()) + ", the space " + std::to_string(d));
    if (g.metric() != space_.metric())
        throw std::invalid_argument("SpannerBuilder::restore: the roadmap's continuous columns are not the space's");
    const std::size_t n = g.numVertices();
    if (const std::string why = interfacesMisfit(s.interfaces, n); !why.empty())
        throw std::invalid_argument("SpannerBuilder::restore: " + why);
    sortInterfaces(s.interfaces, "SpannerBuilder::restore");
    for (std::uint64_t key : s.bridged)
        if (keyFirst(key) >= keySecond(key) || keySecond(key) >= n)
            throw std::invalid_argument("SpannerBuilder::restore: a bridged pair does not fit the roadmap");
    for (const auto &[lin, v] : s.latticeIds)
        if (v >= n)
            throw std::invalid_argument("SpannerBuilder::restore: a lattice id does not fit the roadmap");
    if (s.spooledTiles != 0 && (s.spooledTiles != s.stats.tilesDone || s.latticeDone || n != 0))
        throw std::invalid_argument("SpannerBuilder::restore: spooled tiles (" + std::to_string(s.spooledTiles) +
                                    ") do not fit the state");
    g_ = std::move(g);
    nn_.addAll(g_);
    iface_.reset(n);
    assignInterfaces(s.interfaces);
    bridged_ = std::unordered_set<std::uint64_t>(s.bridged.begin(), s.bridged.end());
    latticeIds_ = std::unordered_map<std::uint64_t, VertexId>(s.latticeIds.begin(), s.latticeIds.end());
    setScalarState(s);
}

SpannerState SpannerBuilder::scalarState() const
{
    SpannerState s;
    s.stats = stats_;
    s.qualityOn = qualityOn_;
    s.latticeDone = latticeDone_;
    s.complete = complete_;
    s.nextSample = nextSample_;
    s.spooledTiles = spooledTiles_;
    return s;
}

void SpannerBuilder::setScalarState(const SpannerState &s)
{
    stats_ = s.stats;
    qualityOn_ = s.qualityOn;
    latticeDone_ = s.latticeDone;
    complete_ = s.complete;
    nextSample_ = s.nextSample;
    spooledTiles_ = s.spooledTiles;
}

void SpannerBuilder::setTileSpool(TileSpool *spool)
{
    if (spool && spooledTiles_ != stats_.tilesDone)
        throw std::logic_error("SpannerBuilder::setTileSpool: " + std::to_string(stats_.tilesDone) +
                               " tiles were merged without a spool");
    if (spool && spool->size() != spooledTiles_)
        throw std::logic_error("SpannerBuilder::setTileSpool: the spool holds " + std::to_string(spool->size()) +
                               " tiles, the state " + std::to_string(spooledTiles_));
    if (!spool && spooledTiles_ > 0)
        throw std::logic_error("SpannerBuilder::setTileSpool: the spooled tiles need their spool");
    spool_ = spool;
}

void SpannerBuilder::countTile(const TileResult &tile)
{
    stats_.latticePoints += tile.pointsChecked;
    stats_.latticeMotions += tile.motionsChecked;
    stats_.latticeVertices += tile.points.size();
    if (params_.switches.latticeEdges)
        stats_.latticeEdges += tile.numEdges();  // lattice edges are distinct: every one is added
    ++stats_.tilesDone;
}

void SpannerBuilder::mergeTile(const TileResult &tile, bool count)
{
    const std::size_t d = space_.dimension();
    const Lattice &lat = tileGrid().lattice();
    std::vector<double> q(d);
    // Thinning (lattice.thin): a point joins only when no vertex already in the roadmap lies
    // within thin x Delta. Merging runs in tile order on one thread, so the kept set does not
    // depend on the thread count.
    const double thinRadius = derived_.latticeThin * derived_.delta;
    for (std::size_t k = 0; k < tile.points.size(); ++k)
    {
        const std::uint64_t lin = tile.points[k];
        lat.pointAt(lin, q.data());
        if (thinRadius > 0.0 && !nn_.withinRadius(g_, q.data(), thinRadius).empty())
            continue;
        // Lattice vertices are added as the pre-sampling step does (no criteria, no abandoning:
        // nobody has interface data yet).
        const VertexId v = g_.addVertex(q.data(), VertexType::Lattice);
        nn_.add(g_, v);
        iface_.addVertex();
        if (!params_.switches.latticeEdges)
            continue;
        if (latticeIds_.emplace(lin, v).second && tracking_)
            tracking_->latticeIdsAdded.emplace_back(lin, v);
        const std::uint32_t mask = tile.lowerEdges[k];
        for (std::size_t a = 0; a < d; ++a)
            if (mask & (std::uint32_t(1) << a))
            {
                auto it = latticeIds_.find(lin - lat.strides()[a]);
                if (it == latticeIds_.end())
                    throw std::logic_error("mergeTile: an edge's lower end was not merged (tiles out of order)");
                if (!linkEdge(it->second, v))
                    throw std::logic_error("mergeTile: a lattice edge came twice");
            }
    }
    if (count)
        countTile(tile);
}

bool SpannerBuilder::timeBudgetSpent() const
{
    if (params_.maxSeconds > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart_).count() >= params_.maxSeconds)
        return true;
    return params_.maxTotalSeconds > 0 && stats_.latticeSeconds + stats_.samplingSeconds >= params_.maxTotalSeconds;
}

Status SpannerBuilder::runLattice(const std::function<bool()> &shouldStop)
{
    if (latticeDone_ || !params_.switches.lattice)
    {
        latticeDone_ = true;
        return Status::ok();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double alreadySpent = stats_.latticeSeconds;
    auto elapsed = [&]
    { return alreadySpent + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    const TileGrid &grid = tileGrid();
    stats_.tilesTotal = grid.numTiles();
    const SerialExecutor serial;
    const Executor &ex = executor_ ? *executor_ : serial;
    std::size_t window =
        params_.tilesInFlight ? params_.tilesInFlight : static_cast<std::size_t>(4 * std::max(1u, ex.concurrency()));
    if (cluster_)  // room for every rank's tiles in flight, and for a straggler to fall behind
        window = std::max<std::size_t>(window, 8 * clusterThreads());
    std::vector<TileResult> slots(window);
    const std::uint64_t first = stats_.tilesDone;
    const std::uint64_t last = params_.maxTiles ? std::min(params_.maxTiles, grid.numTiles()) : grid.numTiles();
    const bool edges = params_.switches.latticeEdges;
    Status spoolError = Status::ok();
    bool stopAsked = false;
    const bool centred = derived_.latticeBodyCentred;
    auto work = [&](std::uint64_t i, std::size_t slot)
    { slots[slot] = computeTile(space_, grid, first + i, edges, centred); };
    auto finish = [&](std::uint64_t, std::size_t slot)
    {
        if (spool_)
        {
            spoolError = spool_->append(slots[slot]);
            if (!spoolError)
                return false;  // the tile is not counted: the spool ends at the one before
            countTile(slots[slot]);
            ++spooledTiles_;
        }
        else
            mergeTile(slots[slot]);
        slots[slot] = TileResult{};         // release its memory now
        stats_.latticeSeconds = elapsed();  // current for the callback (progress, checkpoints)
        if (timeBudgetSpent())
            return false;
        stopAsked = shouldStop && shouldStop();
        return !stopAsked;
    };
    const std::uint64_t count = last > first ? last - first : 0;
    if (cluster_)
        clusterTiles(first, count, window, slots, work, finish);
    else
        ex.orderedStream(count, window, work, finish);
    stats_.latticeSeconds = elapsed();
    if (!spoolError)
        return spoolError;
    if (stats_.tilesDone < grid.numTiles())
    {
        const bool budget = (params_.maxTiles && stats_.tilesDone >= params_.maxTiles) || timeBudgetSpent();
        stats_.status = budget ? BuildStatus::BudgetReached : BuildStatus::Interrupted;
        return Status::ok();
    }
    if (spool_)
    {
        // Every tile is in: merge them, in tile order, as the direct path would have (not
        // interruptible: a stop request waits for the end of the merge).
        // A tile that cannot be read back leaves the roadmap half merged: the build must stop
        // without writing it (its last checkpoint and the spool are as they were). No delta is
        // recorded through the merge: the checkpoint after it is a full one.
        endDelta();
        for (std::uint64_t t = 0; t < spooledTiles_; ++t)
        {
            Result<TileResult> tile = spool_->read(t);
            if (!tile)
                return tile.status();
            mergeTile(*tile, false);
        }
        spooledTiles_ = 0;
        spool_ = nullptr;
    }
    latticeDone_ = true;
    latticeIds_ = {};
    if (tracking_)
    {
        tracking_->latticeIdsCleared = true;
        tracking_->latticeIdsAdded.clear();
    }
    if (stopAsked)  // after the last tile: the phase is done, but the build stops before sampling
        stats_.status = BuildStatus::Interrupted;
    return Status::ok();
}

BuildStats SpannerBuilder::build(const std::function<bool()> &shouldStop)
{
    if (const Status st = runLattice(shouldStop); !st)
        throw std::runtime_error("SpannerBuilder::build: " + st.toString());
    if (!latticeDone_)
        return stats_;  // a budget or a stop request ended the tile phase
    runSampling(shouldStop);
    return stats_;
}

bool SpannerBuilder::drawSample(Rng &rng, double *q, const CSpace &checks) const
{
    for (unsigned t = 0; t < kSampleTries; ++t)
    {
        space_.sampleUniform(rng, q);
        if (checks.isValid(q))
            return true;
    }
    return false;
}

void SpannerBuilder::draw(std::uint64_t k, Prefetched &out) const
{
    out.q.assign(space_.dimension(), 0.0);
    out.rng = Rng(params_.seed, k);
    // The commit never asks whether q itself is valid: its draws need no memo.
    out.valid = drawSample(out.rng, out.q.data(), space_);
}

void SpannerBuilder::prefetch(Prefetched &out) const
{
    const std::size_t d = space_.dimension();
    out.memo.clear();
    if (!out.valid)
        return;
    MemoSpace checks(space_);
    checks.setMemo(&out.memo);
    Around around;
    around.center = out.q.data();
    const Neighborhood n = findNeighborhood(out.q.data(), checks, &out.memo, true, qualityOn_ ? &around : nullptr);
    prefetchEdgeChecks(n, checks);
    if (n.visible.empty() || !qualityOn_)
        return;
    // The quality criterion's near samples and their representatives, as checkQuality asks.
    Rng rng = out.rng;
    std::vector<double> s(d);
    for (unsigned i = 0; i < nearSamples_; ++i)
    {
        VertexId r;
        if (drawNearSample(rng, out.q.data(), s.data(), checks))
            findRepresentative(s.data(), r, checks, &out.memo, &around);
    }
}

void SpannerBuilder::prefetchEdgeChecks(const Neighborhood &n, const CSpace &checks) const
{
    // The motions between roadmap vertices that the commit's connectivity or interface criterion
    // checks when nothing near q changes before it: the same ones, in the same order (most of a
    // sample's sequential cost on an arm, where interface edges are the commonest addition).
    const std::vector<VertexId> &vis = n.visible;
    if (vis.size() < 2)
        return;
    // The visible vertices' components as the roadmap has them now: label[i] is the position in
    // vis of the first visible vertex in vis[i]'s component.
    std::vector<std::size_t> label(vis.size());
    bool split = false;
    for (std::size_t i = 0; i < vis.size(); ++i)
    {
        label[i] = i;
        for (std::size_t j = 0; j < i; ++j)
            if (g_.sameComponentReadOnly(vis[j], vis[i]))
            {
                label[i] = label[j];
                break;
            }
        split = split || label[i] != label[0];
    }
    if (split)
    {
        // checkConnectivity's direct-edge loop; an edge it adds merges the two labels.
        if (!params_.switches.directConnectivity)
            return;
        for (std::size_t i = 0; i < vis.size(); ++i)
            for (std::size_t j = i + 1; j < vis.size(); ++j)
                if (label[i] != label[j] && checks.checkMotion(g_.state(vis[i]), g_.state(vis[j])))
                {
                    const std::size_t merged = label[j];
                    for (std::size_t &l : label)
                        if (l == merged)
                            l = label[i];
                }
        return;
    }
    // checkInterface's motion between the two nearest vertices.
    if (n.graph[0].id == vis[0] && n.graph[1].id == vis[1] && !g_.hasEdge(vis[0], vis[1]))
        checks.checkMotion(g_.state(vis[0]), g_.state(vis[1]));
}

bool SpannerBuilder::drawNearSample(Rng &rng, const double *q, double *s, const CSpace &checks) const
{
    for (unsigned t = 0; t < params_.nearSampleTries; ++t)
        if (space_.sampleL1Ball(rng, q, derived_.denseDelta, s) && checks.isValid(s) && checks.checkMotion(q, s))
            return true;
    return false;
}

void SpannerBuilder::countOutcome(SampleOutcome o)
{
    ++stats_.samples;
    ++stats_.outcomes[static_cast<std::size_t>(o)];
    if (o == SampleOutcome::Nothing)
        ++stats_.consecutiveFailures;
    else
        stats_.consecutiveFailures = 0;
}

void SpannerBuilder::runSampling(const std::function<bool()> &shouldStop)
{
    const auto t0 = std::chrono::steady_clock::now();
    const double alreadySpent = stats_.samplingSeconds;
    auto elapsed = [&]
    { return alreadySpent + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    // Called once before every sample: switches the quality criterion on, and says whether the
    // phase ends here (setting the status).
    auto stopHere = [&]
    {
        if (!qualityOn_ && stats_.consecutiveFailures >= params_.coverageFailures)
        {
            qualityOn_ = true;
            stats_.qualityEnabledAt = nextSample_;
            stats_.consecutiveFailures = 0;
        }
        if (qualityOn_ && stats_.consecutiveFailures >= params_.maxFailures)
        {
            stats_.status = BuildStatus::Complete;
            complete_ = true;
            return true;
        }
        if (params_.maxSamples && stats_.samples >= params_.maxSamples)
        {
            stats_.status = BuildStatus::BudgetReached;
            return true;
        }
        if ((stats_.samples & 63) == 0)
        {
            stats_.samplingSeconds = elapsed();  // current for the callback (progress, checkpoints)
            if (timeBudgetSpent())
            {
                stats_.status = BuildStatus::BudgetReached;
                return true;
            }
            if (shouldStop && shouldStop())
            {
                stats_.status = BuildStatus::Interrupted;
                return true;
            }
        }
        return false;
    };
    if (cluster_)
        clusterSampling(stopHere);
    else if (executor_ && executor_->concurrency() > 1)
        runSamplingBatches(stopHere);
    else
    {
        std::vector<double> q(space_.dimension());
        while (!stopHere())
        {
            SampleOutcome o = SampleOutcome::Nothing;
            Rng rng(params_.seed, nextSample_++);
            if (drawSample(rng, q.data(), *checks_))
                o = processSample(q.data(), rng);
            countOutcome(o);
        }
    }
    stats_.commitChecks = checks_->misses();
    stats_.samplingSeconds = elapsed();
}

void SpannerBuilder::runSamplingBatches(const std::function<bool()> &stopHere)
{
    // Batch k is pre-checked in parallel against the roadmap as it is (nothing writes meanwhile),
    // then committed in sample order on this thread while the other threads draw batch k + 1's
    // samples (draws do not read the roadmap). The same decisions as one thread, in the same order.
    const std::size_t size = params_.sampleBatch;
    std::vector<Prefetched> batch(size), drawn(size);  // drawn: the next batch, once a batch ran
    bool first = true, stop = false;
    while (!stop && !stopHere())
    {
        const std::uint64_t base = nextSample_;
        g_.settleComponents();
        executor_->parallelFor(size,
                               [&](std::size_t i)
                               {
                                   if (first)
                                       draw(base + i, batch[i]);
                                   prefetch(batch[i]);
                               });
        first = false;
        auto commit = [&] { stop = !commitBatch(batch, stopHere); };
        executor_->overlap(commit, size, [&](std::size_t i) { draw(base + size + i, drawn[i]); });
        std::swap(batch, drawn);  // a stop ends the loop; otherwise the whole batch was committed
    }
}

bool SpannerBuilder::commitBatch(std::vector<Prefetched> &batch, const std::function<bool()> &stopHere)
{
    for (std::size_t i = 0; i < batch.size(); ++i)
    {
        if (i > 0 && stopHere())
            return false;
        Prefetched &p = batch[i];
        ++nextSample_;
        SampleOutcome o = SampleOutcome::Nothing;
        if (p.valid)
        {
            memo_ = &p.memo;
            checks_->setMemo(memo_);
            o = processSample(p.q.data(), p.rng);
            checks_->setMemo(nullptr);
            memo_ = nullptr;
        }
        countOutcome(o);
    }
    return true;
}

std::vector<Neighbor> SpannerBuilder::withinAround(const double *p, Around &a) const
{
    // A vertex within Delta of p is within Delta + d(p, c) of c; the slack covers the rounding of
    // the three sums (each within about d x 1e-16 of its value).
    const double reach = derived_.delta + derived_.denseDelta;
    double toCenter;
    if (!g_.metric().distanceAtMost(p, a.center, derived_.denseDelta, toCenter))
        return nn_.withinRadius(g_, p, derived_.delta);
    if (a.graphSize != g_.numVertices())
    {
        a.list = nn_.withinRadius(g_, a.center, reach + 1e-9 * (1.0 + reach));
        a.graphSize = g_.numVertices();
    }
    return withinRadiusAmong(g_, a.list, p, derived_.delta);
}

std::vector<Neighbor> SpannerBuilder::within(const double *p, Memo *memo, Around *around) const
{
    auto search = [&] { return around ? withinAround(p, *around) : nn_.withinRadius(g_, p, derived_.delta); };
    if (!memo)
        return search();
    const std::size_t d = space_.dimension();
    for (Memo::Near &e : memo->near)
    {
        if (!std::equal(e.p.begin(), e.p.end(), p))
            continue;
        // Vertices are never removed: the answer now is the old one plus the new vertices within
        // Delta (same distance arithmetic as NearestNeighbors), in (distance, id) order.
        const std::size_t n = g_.numVertices();
        if (e.graphSize < n)
        {
            for (std::size_t v = e.graphSize; v < n; ++v)
            {
                const double *x = g_.state(static_cast<VertexId>(v));
                const double dist = g_.distance(x, p);
                if (dist <= derived_.delta)
                    e.list.push_back({dist, static_cast<VertexId>(v)});
            }
            std::sort(e.list.begin(), e.list.end());
            e.graphSize = n;
        }
        return e.list;
    }
    Memo::Near e;
    e.p.assign(p, p + d);
    e.graphSize = g_.numVertices();
    e.list = search();
    memo->near.push_back(e);
    return e.list;
}

SpannerBuilder::Neighborhood SpannerBuilder::findNeighborhood(const double *q, const CSpace &checks, Memo *memo,
                                                              bool concurrent, Around *around) const
{
    Neighborhood n;
    n.graph = within(q, memo, around);
    auto same = [&](VertexId a, VertexId b)
    { return concurrent ? g_.sameComponentReadOnly(a, b) : g_.sameComponent(a, b); };
    bool oneComponent = true;
    for (std::size_t i = 1; i < n.graph.size() && oneComponent; ++i)
        oneComponent = same(n.graph[0].id, n.graph[i].id);
    if (!oneComponent)
    {
        for (const Neighbor &nb : n.graph)
            if (checks.checkMotion(q, g_.state(nb.id)))
                n.visible.push_back(nb.id);
        return n;
    }
    // One component: connectivity cannot apply; coverage and quality need the nearest visible
    // neighbour, the interface criterion whether the two nearest are visible.
    for (std::size_t i = 0; i < n.graph.size(); ++i)
        if (checks.checkMotion(q, g_.state(n.graph[i].id)))
        {
            n.visible.push_back(n.graph[i].id);
            if (i == 0 && n.graph.size() > 1 && checks.checkMotion(q, g_.state(n.graph[1].id)))
                n.visible.push_back(n.graph[1].id);
            break;
        }
    return n;
}

SampleOutcome SpannerBuilder::processSample(const double *q, Rng &rng)
{
    Around around;
    around.center = q;
    const Neighborhood n = findNeighborhood(q, *checks_, memo_, false, qualityOn_ ? &around : nullptr);
    SampleOutcome out = SampleOutcome::Nothing;
    if (checkCoverage(q, n))
        return SampleOutcome::CoverageVertex;
    if (checkConnectivity(q, n, out))
        return out;
    if (checkInterface(q, n, out))
        return out;
    if (qualityOn_ && !n.visible.empty() && checkQuality(q, n, rng, out, around))
        return out;
    return SampleOutcome::Nothing;
}

bool SpannerBuilder::checkCoverage(const double *q, const Neighborhood &n)
{
    if (!n.visible.empty())
        return false;
    if (!n.graph.empty())
        ++stats_.hiddenCoverage;
    addVertex(q, VertexType::Coverage);  // no edges: nothing near it can become redundant
    return true;
}

bool SpannerBuilder::checkConnectivity(const double *q, const Neighborhood &n, SampleOutcome &out)
{
    const auto &vis = n.visible;
    if (vis.size() < 2)
        return false;
    std::vector<VertexId> links;
    for (std::size_t i = 0; i < vis.size(); ++i)
        for (std::size_t j = i + 1; j < vis.size(); ++j)
            if (!g_.sameComponent(vis[i], vis[j]))
            {
                links.push_back(vis[i]);
                links.push_back(vis[j]);
            }
    if (links.empty())
        return false;
    if (params_.switches.directConnectivity)
    {
        // Bolt: join the components by direct edges between visible neighbours (each is within
        // Delta of q, so the edge is at most 2 Delta long), nearest pairs first.
        for (std::size_t i = 0; i < vis.size(); ++i)
            for (std::size_t j = i + 1; j < vis.size(); ++j)
                if (!g_.sameComponent(vis[i], vis[j]) && checks_->checkMotion(g_.state(vis[i]), g_.state(vis[j])))
                    linkEdge(vis[i], vis[j]);
        bool joined = true;
        for (std::size_t i = 1; i < vis.size() && joined; ++i)
            joined = g_.sameComponent(vis[0], vis[i]);
        if (joined)
        {
            out = SampleOutcome::ConnectivityDirectEdge;
            return true;
        }
    }
    const VertexId v = addVertex(q, VertexType::Connectivity);
    for (VertexId link : links)
        if (!g_.hasEdge(v, link) && !g_.sameComponent(link, v))
            linkEdge(v, link);
    if (params_.switches.clearEdges)
        clearEdgesNear(v);
    out = SampleOutcome::ConnectivityVertex;
    return true;
}

bool SpannerBuilder::checkInterface(const double *q, const Neighborhood &n, SampleOutcome &out)
{
    if (n.visible.size() < 2 || n.graph[0].id != n.visible[0] || n.graph[1].id != n.visible[1])
        return false;
    const VertexId v0 = n.visible[0], v1 = n.visible[1];
    if (g_.hasEdge(v0, v1))
        return false;
    // The L1 relaxation, widened by the interface stretch s (1: a path as short).
    const double s = derived_.interfaceStretch;
    const bool relax = s > 0.0;
    if (checks_->checkMotion(g_.state(v0), g_.state(v1)))
    {
        if (relax && graphPathNoLonger(v0, v1, s * g_.distance(v0, v1)))
            return false;
        linkEdge(v0, v1);
        out = SampleOutcome::InterfaceEdge;
        return true;
    }
    if (relax && graphPathNoLonger(v0, v1, s * (g_.distance(g_.state(v0), q) + g_.distance(q, g_.state(v1)))))
        return false;
    const VertexId v = addVertex(q, VertexType::Interface);
    linkEdge(v, v0);
    linkEdge(v, v1);
    if (params_.switches.clearEdges)
        clearEdgesNear(v);
    out = SampleOutcome::InterfaceVertex;
    return true;
}

bool SpannerBuilder::findRepresentative(const double *s, VertexId &rep, const CSpace &checks, Memo *memo,
                                        Around *around) const
{
    for (const Neighbor &nb : within(s, memo, around))
        if (checks.checkMotion(s, g_.state(nb.id)))
        {
            rep = nb.id;
            return true;
        }
    return false;
}

bool SpannerBuilder::checkQuality(const double *q, const Neighborhood &n, Rng &rng, SampleOutcome &out, Around &around)
{
    const VertexId rep = n.visible[0];
    const std::size_t d = space_.dimension();
    std::map<VertexId, std::vector<double>> closeReps;
    std::vector<double> s(d);
    for (unsigned i = 0; i < nearSamples_; ++i)
    {
        if (!drawNearSample(rng, q, s.data(), *checks_))
            continue;  // every try failed: do not use the last draw
        VertexId r;
        if (!findRepresentative(s.data(), r, *checks_, memo_, &around))
        {
            // Nobody sees s: take the chance to cover it.
            addVertex(s.data(), VertexType::Coverage);
            out = SampleOutcome::RepresentativeCoverage;
            return true;
        }
        if (r != rep && !closeReps.count(r))
            closeReps.emplace(r, s);
    }
    for (const auto &[r, sr] : closeReps)
    {
        updatePairPoints(rep, q, r, sr.data());
        updatePairPoints(r, sr.data(), rep, q);
    }
    bool added = checkAddPath(rep, out);
    for (const auto &entry : closeReps)
        added = checkAddPath(entry.first, out) || added;
    return added;
}

void SpannerBuilder::updatePairPoints(VertexId rep, const double *q, VertexId r, const double *s)
{
    std::uint32_t side = InterfaceStore::kNoSide;
    for (VertexId rp : computeVPP(rep, r))
        distanceCheck(rep, q, r, s, rp, side);
}

void SpannerBuilder::distanceCheck(VertexId rep, const double *q, VertexId r, const double *s, VertexId rp,
                                   std::uint32_t &side)
{
    InterfaceStore::Slot &d = slot(rep, r, rp);
    if (params_.bareSettledInterfaces && settledPair(rep, r, rp))
    {
        iface_.bareSide(d, r < rp);  // only whether r's side is set is ever read (computeX)
        return;
    }
    auto set = [&](bool first)
    {
        if (side == InterfaceStore::kNoSide)
            side = iface_.addSide(q, s);
        iface_.setSide(d, first, side);
        if (d.pointsA() && d.pointsB())
            d.d = g_.distance(iface_.sigma(d.a), iface_.sigma(d.b));
    };
    if (r < rp)  // the A points represent r
    {
        if (!d.pointsA())
            set(true);
        else if (d.pointsB() && g_.distance(q, iface_.point(d.b)) < g_.distance(iface_.point(d.a), iface_.point(d.b)))
            set(true);
    }
    else
    {
        if (!d.pointsB())
            set(false);
        else if (d.pointsA() && g_.distance(q, iface_.point(d.a)) < g_.distance(iface_.point(d.b), iface_.point(d.a)))
            set(false);
    }
}

bool SpannerBuilder::settledPair(VertexId v, VertexId r, VertexId rp) const
{
    if (!params_.switches.l1Relaxation || !params_.switches.smoothedPathCheck)
        return false;
    // graphPathNoLonger's slack (1e-9 relative) covers the rounding of these sums.
    return g_.distance(r, v) + g_.distance(v, rp) <= derived_.qualityStretch * g_.distance(r, rp);
}

std::vector<VertexId> SpannerBuilder::computeVPP(VertexId v, VertexId vp) const
{
    std::vector<VertexId> out;
    for (VertexId c : g_.neighbors(v))
        if (c != vp && !adjacentOrBridged(c, vp))
            out.push_back(c);
    return out;
}

std::vector<VertexId> SpannerBuilder::computeX(VertexId v, VertexId vp, VertexId vpp) const
{
    std::vector<VertexId> out;
    for (VertexId cx : g_.neighbors(vpp))
        if (cx != v && g_.hasEdge(cx, v) && !adjacentOrBridged(cx, vp))
        {
            const InterfaceStore::Slot *d = iface_.find(v, pairKey(vpp, cx));
            if (d && ((vpp < cx && d->hasA()) || (cx < vpp && d->hasB())))
                out.push_back(cx);
        }
    out.push_back(vpp);
    return out;
}

bool SpannerBuilder::graphPathNoLonger(VertexId a, VertexId b, double length) const
{
    const double bound = length * (1.0 + 1e-9) + 1e-9;
    return g_.shortestPath(a, b, bound).found;
}

bool SpannerBuilder::checkAddPath(VertexId v, SampleOutcome &out)
{
    // SPARS2 walks every neighbour pair (r, r') of v, r' in computeVPP(v, r), in adjacency order,
    // and stops after the first r whose pairs violated the spanner property. A pair without
    // both interface points can never violate it (its d is infinite), so we only visit the
    // pairs v has interface data for, in that same order: the same decisions, far fewer
    // look-ups on dense graphs.
    const std::vector<VertexId> rs = g_.neighbors(v);
    auto position = [&](VertexId x) -> long
    {
        for (std::size_t i = 0; i < rs.size(); ++i)
            if (rs[i] == x)
                return static_cast<long>(i);
        return -1;
    };
    std::vector<std::pair<long, long>> pairs;  // (index of r, index of r') in rs
    for (const InterfaceStore::Slot &x : iface_.slots(v))
    {
        if (!x.pointsA() || !x.pointsB())
            continue;
        const long ia = position(keyFirst(x.key)), ib = position(keySecond(x.key));
        if (ia < 0 || ib < 0)
            continue;
        pairs.emplace_back(ia, ib);
        pairs.emplace_back(ib, ia);
    }
    std::sort(pairs.begin(), pairs.end());
    // Every r'' of computeX is a neighbour of v, so rm <= (|r v| + farthest neighbour) / 2:
    // pairs whose t * d exceeds that bound cannot violate, and skip computeX.
    double farthest = 0.0;
    for (VertexId x : rs)
        farthest = std::max(farthest, g_.distance(v, x));
    bool violated = false;
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
        if (violated && pairs[k].first != pairs[k - 1].first)
            break;  // finish the r that violated, as SPARS2 does, then stop
        const VertexId r = rs[static_cast<std::size_t>(pairs[k].first)];
        const VertexId rp = rs[static_cast<std::size_t>(pairs[k].second)];
        if (adjacentOrBridged(r, rp))  // not in computeVPP(v, r), or joined earlier in this loop
            continue;
        const InterfaceStore::Slot *pd = iface_.find(v, pairKey(r, rp));
        if (!pd || !pd->pointsA() || !pd->pointsB())
            continue;
        if (!(0.5 * (g_.distance(r, v) + farthest) > derived_.stretch * pd->d))
            continue;
        double rm = 0.0;
        for (VertexId rpp : computeX(v, r, rp))
            rm = std::max(rm, 0.5 * (g_.distance(r, v) + g_.distance(v, rpp)));
        if (!(rm > derived_.stretch * pd->d))
            continue;
        const InterfaceData d = iface_.data(*pd);  // adding vertices may abandon v's interface data
        if (checks_->checkMotion(g_.state(r), g_.state(rp)))
        {
            // The L1 relaxation, widened by the quality stretch (1: a path as short).
            if (params_.switches.l1Relaxation && graphPathNoLonger(r, rp, derived_.qualityStretch * g_.distance(r, rp)))
                continue;
            linkEdge(r, rp);
            out = SampleOutcome::QualityEdge;
            violated = true;
        }
        else if (addQualityPath(v, r, rp, d))
        {
            out = SampleOutcome::QualityPath;
            violated = true;
        }
    }
    return violated;
}

bool SpannerBuilder::addQualityPath(VertexId v, VertexId r, VertexId rp, const InterfaceData &d)
{
    const std::size_t dim = space_.dimension();
    auto st = [&](VertexId x) { return std::vector<double>(g_.state(x), g_.state(x) + dim); };
    auto row = [&](const double *p) { return std::vector<double>(p, p + dim); };
    std::vector<std::vector<double>> chain;
    if (r < rp)
        chain = {st(r), row(d.sigmaA()), row(d.pointA()), st(v), row(d.pointB()), row(d.sigmaB()), st(rp)};
    else
        chain = {st(r), row(d.sigmaB()), row(d.pointB()), st(v), row(d.pointA()), row(d.sigmaA()), st(rp)};
    const auto path = shortcutPath(*checks_, chain);
    if (path.size() < 2)
        return false;
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        length += g_.distance(path[i].data(), path[i + 1].data());
    if (params_.switches.smoothedPathCheck && graphPathNoLonger(r, rp, derived_.qualityStretch * length))
        return false;
    const std::vector<double> vState = st(v);
    VertexId prior = r;
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
    {
        const VertexId next = path[i] == vState ? v : addVertex(path[i].data(), VertexType::Quality);
        linkEdge(prior, next);
        prior = next;
    }
    linkEdge(prior, rp);
    if (bridged_.insert(pairKey(r, rp)).second && tracking_)
        tracking_->bridged.push_back({pairKey(r, rp), true});
    return true;
}

void SpannerBuilder::clearEdgesNear(VertexId q)
{
    // Bolt clears the edges within Delta of a new vertex so that they are re-created taking the
    // vertex into account. Removing them outright disconnects the roadmap (the connectivity
    // criterion then adds a vertex, which clears again: without direct connectivity the graph
    // grows without bound). So an edge u-w inside the Delta ball of q is cleared only while
    // the rest of the graph, q's new edges included, still joins u and w within t |uw|: the
    // spanner property holds for every pair it held for, and components never split.
    const auto near = nn_.withinRadius(g_, g_.state(q), derived_.delta);
    std::vector<VertexId> ids;
    for (const auto &nb : near)
        if (nb.id != q)
            ids.push_back(nb.id);
    if (ids.size() < 2)
        return;
    std::sort(ids.begin(), ids.end());
    auto inside = [&](VertexId x) { return std::binary_search(ids.begin(), ids.end(), x); };
    std::vector<std::pair<VertexId, VertexId>> candidates;
    for (VertexId u : ids)
        for (VertexId w : g_.neighbors(u))
            if (u < w && inside(w))
                candidates.emplace_back(u, w);
    // Longest first: long edges are the ones a new vertex in between makes redundant.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](const auto &a, const auto &b)
                     { return g_.distance(a.first, a.second) > g_.distance(b.first, b.second); });
    for (const auto &[u, w] : candidates)
    {
        const double len = g_.distance(u, w);
        // Either the search below finds another u-w path, or the edge goes back: the components
        // stay as they are.
        unlinkEdge(u, w);
        if (g_.shortestPath(u, w, derived_.stretch * len * (1.0 + 1e-9)).found)
        {
            ++stats_.clearedEdges;
            if (bridged_.erase(pairKey(u, w)) && tracking_)
                tracking_->bridged.push_back({pairKey(u, w), false});
        }
        else
            linkEdge(u, w);
    }
}

void SpannerBuilder::abandonInterfaceData(const double *q)
{
    for (const auto &nb : nn_.withinRadius(g_, q, derived_.delta))
        if (!iface_.empty(nb.id))
        {
            if (tracking_)
                markInterfaceChanged(nb.id);
            iface_.clear(nb.id);
        }
}
}  // namespace bolt
