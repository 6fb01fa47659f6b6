// The spanner build over ranks (bolt/spanner/cluster.hpp): rank 0's side of both pipelines, the
// workers' serve loop, and the replica of the roadmap the workers pre-check samples against.
#include <algorithm>
#include <chrono>
#include <deque>
#include <stdexcept>
#include <string>

#include "bolt/spanner/builder.hpp"
#include "bolt/util/bytes.hpp"
#include "bolt/util/executor.hpp"
#include "internal/cluster_link.hpp"
#include "internal/memo.hpp"

namespace bolt
{
namespace
{
double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void encodeTile(ByteWriter &w, const TileResult &t, double seconds)
{
    w.put<std::uint64_t>(t.tile);
    w.put<double>(seconds);
    w.put<std::uint64_t>(t.pointsChecked);
    w.put<std::uint64_t>(t.motionsChecked);
    w.putVector(t.points);
    w.putVector(t.lowerEdges);
}

TileResult decodeTile(ByteReader &r, double &seconds)
{
    TileResult t;
    t.tile = r.get<std::uint64_t>("tile number");
    seconds = r.get<double>("tile seconds");
    t.pointsChecked = r.get<std::uint64_t>("tile points checked");
    t.motionsChecked = r.get<std::uint64_t>("tile motions checked");
    t.points = r.getVector<std::uint64_t>("tile points");
    t.lowerEdges = r.getVector<std::uint32_t>("tile edges");
    if (t.points.size() != t.lowerEdges.size())
        throw std::runtime_error("message: a tile's edges do not fit its points");
    r.expectEnd("a tile");
    return t;
}
}  // namespace

void sendFinish(Peers &peers, int exitCode)
{
    for (int r = 1; r < peers.size(); ++r)
    {
        ByteWriter w;
        w.put<std::int32_t>(exitCode);
        peers.send(r, kTagFinish, w.take());
    }
}

void SpannerBuilder::setCluster(Peers *peers, ClusterOptions options)
{
    if (!peers || peers->size() < 2)
    {
        cluster_.reset();
        return;
    }
    if (peers->rank() != 0)
        throw std::logic_error("SpannerBuilder::setCluster: only rank 0 leads (the others serve)");
    cluster_ = std::make_unique<ClusterLink>();
    cluster_->peers = peers;
    cluster_->options = std::move(options);
    cluster_->workers.resize(static_cast<std::size_t>(peers->size()));
    for (int r = 1; r < peers->size(); ++r)
    {
        const auto &t = cluster_->options.workerThreads;
        cluster_->workers[static_cast<std::size_t>(r)].threads =
            static_cast<std::size_t>(r - 1) < t.size() ? std::max(1u, t[static_cast<std::size_t>(r - 1)]) : 1u;
    }
    cstats_ = ClusterStats{};
    cstats_.ranks = peers->size();
}

unsigned SpannerBuilder::clusterThreads() const
{
    unsigned n = executor_ ? std::max(1u, executor_->concurrency()) : 1u;
    if (cluster_)
        for (std::size_t r = 1; r < cluster_->workers.size(); ++r)
            n += cluster_->workers[r].threads;
    return n;
}

bool SpannerBuilder::linkEdge(VertexId a, VertexId b)
{
    const bool added = g_.addEdge(a, b);
    if (added && journaling_)
        journal_.push_back({a, b, 1});
    if (added && tracking_)
        recordEdgeChange(a, b, true);
    return added;
}

void SpannerBuilder::unlinkEdge(VertexId a, VertexId b)
{
    if (!g_.removeEdgeKeepingComponents(a, b))
        return;
    if (journaling_)
        journal_.push_back({a, b, 0});
    if (tracking_)
        recordEdgeChange(a, b, false);
}

bool SpannerBuilder::clusterOtherMessage(const PeerMessage &m)
{
    if (m.tag == kTagStopRequest)
    {
        remoteStop_ = true;
        return true;
    }
    if (m.tag == kTagPeerLost && m.source > 0 && static_cast<std::size_t>(m.source) < cluster_->workers.size())
    {
        cluster_->workers[static_cast<std::size_t>(m.source)].alive = false;
        if (fault_)
            fault_ = Status::error("rank " + std::to_string(m.source), "",
                                   "lost: a message from it broke off half-way (the process died?)");
        return true;
    }
    return false;
}

void SpannerBuilder::clusterCheckLost(double t, const char *what)
{
    ClusterLink &c = *cluster_;
    for (std::size_t r = 1; r < c.workers.size(); ++r)
    {
        auto &w = c.workers[r];
        if (!w.alive || w.holding == 0 || t - w.lastHeard <= c.lostAfter())
            continue;
        w.alive = false;
        const std::string owed = what ? std::to_string(w.holding) + " " + what : std::string("the end of a phase");
        if (fault_)
            fault_ = Status::error("rank " + std::to_string(r), "",
                                   "lost: nothing from it for " + std::to_string(static_cast<int>(t - w.lastHeard)) +
                                       " s (parallel.worker_timeout) while it owed " + owed);
    }
}

namespace
{
/// What rank 0 knows of one unit (a tile, or a chunk of samples) of the current pipeline.
struct Unit
{
    bool ready = false;
    int holder = -1;  ///< the rank it was handed to (0: rank 0 itself), -1: not yet
    double sentAt = 0;
    bool stolen = false;    ///< handed to a worker, then also done by rank 0
    bool answered = false;  ///< its result came from the worker it was handed to
};
}  // namespace

void SpannerBuilder::clusterTiles(std::uint64_t first, std::uint64_t count, std::size_t window,
                                  std::vector<TileResult> &slots,
                                  const std::function<void(std::uint64_t, std::size_t)> &work,
                                  const std::function<bool(std::uint64_t, std::size_t)> &finish)
{
    ClusterLink &c = *cluster_;
    Peers &peers = *c.peers;
    const SerialExecutor serial;
    const Executor &ex = executor_ ? *executor_ : serial;
    const unsigned localThreads = std::max(1u, ex.concurrency());
    std::vector<Unit> units(window);
    std::uint64_t next = 0, merged = 0;  // items handed out: [merged, next)
    auto unitOf = [&](std::uint64_t item) -> Unit & { return units[static_cast<std::size_t>(item % window)]; };
    auto slotOf = [&](std::uint64_t item) { return static_cast<std::size_t>(item % window); };

    auto decodeOne = [&](PeerMessage &m)
    {
        if (m.tag != kTagTileResult)
        {
            clusterOtherMessage(m);
            return;
        }
        auto &w = c.workers[static_cast<std::size_t>(m.source)];
        w.lastHeard = now();
        double seconds = 0;
        TileResult t;
        try
        {
            ByteReader r(m.bytes);
            t = decodeTile(r, seconds);
        }
        catch (const std::runtime_error &e)
        {
            w.alive = false;
            if (fault_)
                fault_ = Status::error("rank " + std::to_string(m.source), "tile result", e.what());
            return;
        }
        if (w.holding > 0)
            --w.holding;
        ++cstats_.tilesRemote;
        cstats_.tileBytes += m.bytes.size();
        cstats_.remoteTileSeconds += seconds;
        c.sawUnit(seconds);
        if (t.tile < first + merged || t.tile >= first + next)
        {
            ++cstats_.tilesDuplicated;  // a tile done here meanwhile, and merged already
            return;
        }
        Unit &u = unitOf(t.tile - first);
        if (u.ready)
        {
            ++cstats_.tilesDuplicated;
            return;
        }
        slots[slotOf(t.tile - first)] = std::move(t);
        u.ready = true;
    };
    auto handle = [&](PeerMessage &m)
    {
        const double t0 = now();
        decodeOne(m);
        cstats_.tileReceiveSeconds += now() - t0;
    };
    auto drain = [&]
    {
        while (auto m = peers.receive(0))
            handle(*m);
    };

    bool go = true;
    while (go && merged < count)
    {
        drain();
        // Hand out tiles in order, up to each worker's credit and the window.
        for (int r = 1; r < peers.size(); ++r)
        {
            auto &w = c.workers[static_cast<std::size_t>(r)];
            if (!w.alive)
                continue;
            ByteWriter msg;
            std::uint64_t n = 0;
            while (w.holding < c.credit(r) && next < count && next < merged + window)
            {
                if (w.holding == 0 && n == 0)
                    w.lastHeard = now();  // an idle worker's silence does not count
                Unit &u = unitOf(next);
                u = Unit{false, r, now(), false};
                msg.put<std::uint64_t>(first + next);
                ++next;
                ++n;
                ++w.holding;
            }
            if (n > 0)
                peers.send(r, kTagTiles, msg.take());
        }
        // Merge what is ready, in order.
        bool merging = false;
        while (go && merged < count && unitOf(merged).ready)
        {
            const double t0 = now();
            go = finish(merged, slotOf(merged));
            const double spent = now() - t0;
            cstats_.mergeSeconds += spent;
            if (spent > 1)  // a checkpoint was written: the workers' silence meanwhile does not count
                for (auto &w : c.workers)
                    w.lastHeard = std::max(w.lastHeard, now() - 1);
            unitOf(merged) = Unit{};
            ++merged;
            merging = true;
        }
        if (!go || merged >= count)
            break;
        if (merging)
            continue;
        // Nothing to merge: check tiles here. The one holding up the merge first when it is
        // overdue (a slow or lost worker), else the next ones not handed out.
        std::vector<std::uint64_t> mine;
        const Unit &head = unitOf(merged);
        if (merged < next && !head.ready && head.holder > 0 && now() - head.sentAt > c.straggleAfter())
            mine.push_back(merged);
        while (mine.size() < localThreads && next < count && next < merged + window)
        {
            unitOf(next) = Unit{false, 0, now(), false};
            mine.push_back(next++);
        }
        if (mine.empty())
        {
            const double t0 = now();
            if (auto m = peers.receive(0.05))
                handle(*m);
            cstats_.waitSeconds += now() - t0;
            drain();
            clusterCheckLost(now(), "tile(s)");
            continue;
        }
        const double t0 = now();
        ex.parallelFor(mine.size(), [&](std::size_t i) { work(mine[i], slotOf(mine[i])); });
        const double spent = now() - t0;
        cstats_.localTileSeconds += spent;
        for (std::uint64_t item : mine)
        {
            Unit &u = unitOf(item);
            if (u.ready)
                ++cstats_.tilesDuplicated;
            u.ready = true;
            ++cstats_.tilesLocal;
            c.sawUnit(spent * static_cast<double>(localThreads) / static_cast<double>(mine.size()));
        }
    }
    // Wait for the workers' answers only when the build goes on to sampling: a stopping build
    // must reach its checkpoint without waiting (a dead rank never answers, and the launcher
    // gives the others only its kill-wait).
    clusterEndPhase(kTagTilesEnd, merged >= count && go);
}

void SpannerBuilder::clusterEndPhase(int tag, bool waitForAcks)
{
    ClusterLink &c = *cluster_;
    Peers &peers = *c.peers;
    std::vector<char> waiting(c.workers.size(), 0);
    for (int r = 1; r < peers.size(); ++r)
        if (c.workers[static_cast<std::size_t>(r)].alive)
        {
            peers.send(r, tag, Bytes{});
            waiting[static_cast<std::size_t>(r)] = 1;
            c.workers[static_cast<std::size_t>(r)].lastHeard = now();
            c.workers[static_cast<std::size_t>(r)].holding = 1;  // the answer
        }
    if (!waitForAcks)
    {
        // Results and answers still in flight are dropped by whoever reads them next (messages
        // of another phase are ignored).
        for (auto &w : c.workers)
            w.holding = 0;
        return;
    }
    for (;;)
    {
        bool any = false;
        for (std::size_t r = 1; r < waiting.size(); ++r)
            any = any || (waiting[r] && c.workers[r].alive);
        if (!any)
            break;
        if (auto m = peers.receive(0.05))
        {
            auto &w = c.workers[static_cast<std::size_t>(m->source)];
            w.lastHeard = now();
            if (m->tag == kTagEndAck)
            {
                waiting[static_cast<std::size_t>(m->source)] = 0;
                w.holding = 0;
            }
            else
                clusterOtherMessage(*m);  // results of units no longer wanted are dropped
        }
        clusterCheckLost(now(), nullptr);
    }
    for (auto &w : c.workers)
        w.holding = 0;
}

Bytes SpannerBuilder::encodeReplica() const
{
    ByteWriter w;
    const std::size_t n = g_.numVertices();
    w.put<std::uint64_t>(n);
    w.putArray(g_.states().data(), n * space_.dimension());
    for (std::size_t v = 0; v < n; ++v)
        w.put<std::uint8_t>(static_cast<std::uint8_t>(g_.type(static_cast<VertexId>(v))));
    const std::vector<Edge> edges = g_.edgesInInsertionOrder();
    w.put<std::uint64_t>(edges.size());
    for (const Edge &e : edges)
    {
        w.put<VertexId>(e.u);
        w.put<VertexId>(e.v);
    }
    w.put<std::uint8_t>(qualityOn_ ? 1 : 0);
    return w.take();
}

Bytes SpannerBuilder::encodeDelta(std::uint64_t keepFrom)
{
    ByteWriter w;
    const std::size_t d = space_.dimension(), n = g_.numVertices();
    w.put<std::uint64_t>(replicaVertices_);
    w.put<std::uint64_t>(n);
    w.putArray(g_.states().data() + replicaVertices_ * d, (n - replicaVertices_) * d);
    for (std::size_t v = replicaVertices_; v < n; ++v)
        w.put<std::uint8_t>(static_cast<std::uint8_t>(g_.type(static_cast<VertexId>(v))));
    w.put<std::uint64_t>(journal_.size());
    for (const EdgeChange &e : journal_)
    {
        w.put<VertexId>(e.a);
        w.put<VertexId>(e.b);
        w.put<std::uint8_t>(e.added);
    }
    w.put<std::uint8_t>(qualityOn_ ? 1 : 0);
    w.put<std::uint64_t>(keepFrom);
    journal_.clear();
    replicaVertices_ = n;
    return w.take();
}

namespace
{
/// Vertices [from, to) of a replica message into g.
void readVertices(ByteReader &r, Roadmap &g, std::size_t from, std::size_t to)
{
    const std::size_t d = g.dimension();
    if (to < from || to - from > r.remaining() / (8 * d + 1))
        throw std::runtime_error("message: cut short while reading replica vertices");
    std::vector<double> states((to - from) * d);
    r.getArray(states.data(), states.size(), "replica states");
    if (from == 0)
        g.reserve(to);  // (not for deltas: an exact reserve per batch would copy the roadmap each time)
    for (std::size_t v = from; v < to; ++v)
    {
        const auto type = r.get<std::uint8_t>("replica vertex type");
        if (type > static_cast<std::uint8_t>(VertexType::Quality))
            throw std::runtime_error("message: a replica vertex has an unknown type");
        g.addVertex(states.data() + (v - from) * d, static_cast<VertexType>(type));
    }
}
}  // namespace

void SpannerBuilder::applyReplica(ByteReader &r)
{
    const auto n = static_cast<std::size_t>(r.get<std::uint64_t>("replica vertices"));
    Roadmap g(space_.metric());
    readVertices(r, g, 0, n);
    const auto m = r.get<std::uint64_t>("replica edges");
    if (m > r.remaining() / (2 * sizeof(VertexId)))
        throw std::runtime_error("message: cut short while reading replica edges");
    for (std::uint64_t i = 0; i < m; ++i)
    {
        const auto a = r.get<VertexId>("replica edge"), b = r.get<VertexId>("replica edge");
        if (a >= n || b >= n || a == b)
            throw std::runtime_error("message: a replica edge has an end that is not a vertex");
        g.addEdge(a, b);
    }
    qualityOn_ = r.get<std::uint8_t>("replica quality switch") != 0;
    r.expectEnd("a replica");
    g_ = std::move(g);
    nn_ = NearestNeighbors(space_.lower(), space_.upper(), derived_.delta);
    nn_.addAll(g_);
    latticeDone_ = true;
    g_.settleComponents();
}

std::uint64_t SpannerBuilder::applyDelta(ByteReader &r)
{
    const auto n0 = static_cast<std::size_t>(r.get<std::uint64_t>("delta first vertex"));
    const auto n1 = static_cast<std::size_t>(r.get<std::uint64_t>("delta vertices"));
    if (n0 != g_.numVertices())
        throw std::runtime_error("message: a roadmap delta does not follow this replica");
    readVertices(r, g_, n0, n1);
    for (std::size_t v = n0; v < n1; ++v)
        nn_.add(g_, static_cast<VertexId>(v));
    const auto k = r.get<std::uint64_t>("delta edge changes");
    if (k > r.remaining() / (2 * sizeof(VertexId) + 1))
        throw std::runtime_error("message: cut short while reading delta edge changes");
    for (std::uint64_t i = 0; i < k; ++i)
    {
        const auto a = r.get<VertexId>("delta edge"), b = r.get<VertexId>("delta edge");
        const bool added = r.get<std::uint8_t>("delta edge change") != 0;
        if (a >= n1 || b >= n1 || a == b)
            throw std::runtime_error("message: a delta edge has an end that is not a vertex");
        if (added)
            g_.addEdge(a, b);
        else
            g_.removeEdgeKeepingComponents(a, b);
    }
    qualityOn_ = r.get<std::uint8_t>("delta quality switch") != 0;
    const auto keepFrom = r.get<std::uint64_t>("delta first sample wanted");
    r.expectEnd("a roadmap delta");
    g_.settleComponents();
    return keepFrom;
}

void SpannerBuilder::clusterSampling(const std::function<bool()> &stopHere)
{
    ClusterLink &c = *cluster_;
    Peers &peers = *c.peers;
    const SerialExecutor serial;
    const Executor &ex = executor_ ? *executor_ : serial;
    const std::size_t d = space_.dimension();
    const std::size_t size = params_.sampleBatch;
    // Chunks small enough that every thread of every rank gets about two per batch: a batch is
    // committed when its last chunk is in, and a rank that is slower than the rest (it applies the
    // roadmap's changes first, or shares its node) should cost at most about one chunk.
    // (Eight per thread, which should balance better, ran slower on the UR5: 1.41x against 1.63x.)
    const std::size_t chunk = std::max<std::size_t>(1, size / (2 * clusterThreads()));
    const std::size_t nChunks = (size + chunk - 1) / chunk;
    // A pipeline two batches deep: while rank 0 commits batch k, the workers pre-check batch
    // k + 1 against a replica one delta old, and rank 0 itself takes chunks of batch k + 1 while it
    // waits for batch k's last ones. A pre-check is a cache of pure answers (a neighbour list
    // remembers the roadmap size it saw and is brought up to date when read), so a stale one costs
    // the commit some misses, never a different decision. (Without the overlap rank 0 waited 2.7 ms
    // a batch for the last chunk and the worker idled through each commit: UR5 1.51x.)
    struct Slot
    {
        std::uint64_t base = 0;
        std::vector<Prefetched> samples;
        std::vector<Unit> units;
        std::size_t next = 0, done = 0;  ///< chunks handed out (to anyone), chunks in
    };
    const std::size_t depth = c.options.pipeline ? 2 : 1;
    std::vector<Slot> slots(depth);
    auto reset = [&](Slot &s, std::uint64_t base)
    {
        s.base = base;
        s.samples.resize(size);
        s.units.assign(nChunks, Unit{});
        s.next = 0;
        s.done = 0;
    };
    for (std::size_t i = 0; i < depth; ++i)
        reset(slots[i], nextSample_ + i * size);
    auto firstOpen = [&](std::size_t from) -> Slot *
    {
        for (std::size_t i = from; i < depth; ++i)
            if (slots[i].next < nChunks)
                return &slots[i];
        return nullptr;
    };
    auto unhanded = [&](std::size_t from)
    {
        std::size_t n = 0;
        for (std::size_t i = from; i < depth; ++i)
            n += nChunks - slots[i].next;
        return n;
    };
    auto chunkRange = [&](std::size_t j) { return std::make_pair(j * chunk, std::min(size, (j + 1) * chunk)); };

    // The roadmap (whole, or a batch's changes) to every live worker; returns the bytes sent.
    auto toWorkers = [&](int tag, const Bytes &bytes)
    {
        std::uint64_t sent = 0;
        for (int r = 1; r < peers.size(); ++r)
            if (c.workers[static_cast<std::size_t>(r)].alive)
            {
                sent += bytes.size();
                peers.send(r, tag, bytes);
            }
        cstats_.sampleBytesOut += sent;
        return sent;
    };
    {
        const double t0 = now();
        cstats_.replicaBytes += toWorkers(kTagReplica, encodeReplica());
        replicaVertices_ = g_.numVertices();
        journal_.clear();
        journaling_ = true;
        cstats_.deltaSeconds += now() - t0;
    }
    for (auto &w : c.workers)
        w.holding = 0;
    auto decodeOne = [&](PeerMessage &m)
    {
        if (m.tag != kTagChunkResult)
        {
            clusterOtherMessage(m);
            return;
        }
        auto &w = c.workers[static_cast<std::size_t>(m.source)];
        w.lastHeard = now();
        try
        {
            ByteReader r(m.bytes);
            const auto firstSample = r.get<std::uint64_t>("chunk first sample");
            const auto n = r.get<std::uint64_t>("chunk samples");
            const double seconds = r.get<double>("chunk seconds");
            ++cstats_.chunksRemote;
            cstats_.sampleBytesIn += m.bytes.size();
            cstats_.remoteChunkSeconds += seconds;
            c.sawUnit(seconds / w.threads);  // its wall time
            Slot *s = nullptr;
            for (Slot &x : slots)
                if (firstSample >= x.base && firstSample < x.base + size && (firstSample - x.base) % chunk == 0)
                    s = &x;
            if (!s)
            {
                ++cstats_.chunksDuplicated;  // of a committed batch, done here meanwhile
                return;
            }
            const std::size_t j = static_cast<std::size_t>((firstSample - s->base) / chunk);
            Unit &u = s->units[j];
            if (u.holder == m.source && !u.answered)
            {
                u.answered = true;
                if (w.holding > 0)
                    --w.holding;
            }
            const auto [lo, hi] = chunkRange(j);
            if (n != hi - lo)
                throw std::runtime_error("message: a chunk result has the wrong number of samples");
            if (u.ready)
            {
                ++cstats_.chunksDuplicated;
                return;
            }
            for (std::size_t i = lo; i < hi; ++i)
                s->samples[i].decode(r, d, g_.numVertices());
            r.expectEnd("a chunk result");
            u.ready = true;
            ++s->done;
        }
        catch (const std::runtime_error &e)
        {
            w.alive = false;
            if (fault_)
                fault_ = Status::error("rank " + std::to_string(m.source), "chunk result", e.what());
        }
    };
    auto drain = [&]
    {
        const double t0 = now();
        while (auto m = peers.receive(0))
            decodeOne(*m);
        cstats_.chunkReceiveSeconds += now() - t0;
    };
    auto handOut = [&]
    {
        for (int r = 1; r < peers.size(); ++r)
        {
            auto &w = c.workers[static_cast<std::size_t>(r)];
            Slot *open = nullptr;
            while (w.alive && w.holding < c.credit(r) && (open = firstOpen(0)))
            {
                Slot &s = *open;
                const std::size_t j = s.next++;
                if (w.holding == 0)
                    w.lastHeard = now();
                s.units[j] = Unit{false, r, now(), false};
                ByteWriter msg;
                msg.put<std::uint64_t>(s.base + chunkRange(j).first);
                msg.put<std::uint64_t>(chunkRange(j).second - chunkRange(j).first);
                peers.send(r, kTagChunk, msg.take());
                ++w.holding;
            }
        }
    };
    g_.settleComponents();
    bool stop = false;
    while (!stop && !stopHere())
    {
        drain();
        if (slots[0].done == nChunks)
        {
            ++cstats_.batches;
            const double t0 = now();
            stop = !commitBatch(slots[0].samples, stopHere);
            cstats_.commitSeconds += now() - t0;
            // Chunks of this batch a worker still holds are dropped by the delta, or come back and
            // are dropped here.
            for (const Unit &u : slots[0].units)
                if (u.holder > 0 && !u.answered)
                {
                    auto &w = c.workers[static_cast<std::size_t>(u.holder)];
                    if (w.holding > 0)
                        --w.holding;
                }
            const std::uint64_t after = slots.back().base + size;
            std::rotate(slots.begin(), slots.begin() + 1, slots.end());
            reset(slots.back(), after);
            if (stop || stopHere())
                break;
            const double t1 = now();
            toWorkers(kTagDelta, encodeDelta(slots[0].base));
            cstats_.deltaSeconds += now() - t1;
            g_.settleComponents();
            clusterCheckLost(now(), "sample chunk(s)");
            continue;
        }
        handOut();
        // A chunk here: the current batch's next one not handed out; else one overdue at a worker
        // (a slow or lost rank; the worker is told, and skips it if it has not begun it); else the
        // next batch's next one. Doing a worker's queued chunk at once instead of waiting for it
        // was tried: on the UR5 it duplicated about one chunk in six and left the worker idle
        // (1.26-1.44x against 1.63x).
        Slot *s = nullptr;
        std::size_t j = nChunks;
        if (slots[0].next < nChunks)
        {
            s = &slots[0];
            j = s->next++;
            s->units[j] = Unit{false, 0, now(), false};
        }
        else
        {
            for (std::size_t k = 0; k < nChunks && !s; ++k)
            {
                Unit &u = slots[0].units[k];
                if (!u.ready && u.holder > 0 && !u.stolen && now() - u.sentAt > c.straggleAfter())
                {
                    s = &slots[0];
                    j = k;
                    u.stolen = true;
                    ByteWriter msg;  // so that the worker skips it if it has not begun it
                    msg.put<std::uint64_t>(s->base + chunkRange(j).first);
                    peers.send(u.holder, kTagChunkCancel, msg.take());
                }
            }
            // Of the next batch, only while more is left than one chunk per worker thread: the
            // last ones stay for the workers, which would otherwise run dry before the next
            // commit. (On the UR5, keeping one chunk per thread for them: 8.6 s; keeping two, as
            // many as they may hold: 9.2 s; keeping none: 9.4-9.8 s, the worker idle at the end.)
            std::size_t reserve = 0;
            for (int r = 1; r < peers.size(); ++r)
                if (c.workers[static_cast<std::size_t>(r)].alive)
                    reserve += std::max(1u, c.workers[static_cast<std::size_t>(r)].threads);
            if (!s && unhanded(1) > reserve && (s = firstOpen(1)))
            {
                j = s->next++;
                s->units[j] = Unit{false, 0, now(), false};
            }
        }
        if (!s)
        {
            const double t0 = now();
            if (auto m = peers.receive(0.05))
                decodeOne(*m);
            cstats_.waitSeconds += now() - t0;
            clusterCheckLost(now(), "sample chunk(s)");
            continue;
        }
        const auto [lo, hi] = chunkRange(j);
        const std::uint64_t base = s->base;
        std::vector<Prefetched> &batch = s->samples;
        // In pieces of a few samples per thread, reading the workers' results and handing out
        // chunks between them: a worker holds at most two chunks, and one that finishes while
        // rank 0 is busy with a whole chunk of its own would wait out the rest of it. (Whole
        // chunks: the worker idled about 0.8 s of the 6.8 s the UR5's 150,000 samples took.)
        const std::size_t piece = std::max<std::size_t>(4, 2 * ex.concurrency());
        double spent = 0;
        for (std::size_t from = lo; from < hi; from += piece)
        {
            const std::size_t to = std::min(hi, from + piece);
            const double t0 = now();
            ex.parallelFor(to - from,
                           [&, from = from](std::size_t i)
                           {
                               draw(base + from + i, batch[from + i]);
                               prefetch(batch[from + i]);
                           });
            spent += now() - t0;
            if (to < hi)
            {
                drain();
                handOut();
            }
        }
        cstats_.localChunkSeconds += spent;
        ++cstats_.chunksLocal;
        c.sawUnit(spent);
        if (s->units[j].ready)
        {
            ++cstats_.chunksDuplicated;
            continue;
        }
        s->units[j].ready = true;
        ++s->done;
    }
    journaling_ = false;
    journal_.clear();
    clusterEndPhase(kTagSamplingEnd, false);  // the last phase: nothing follows that could see stale answers
}

struct SpannerBuilder::ChunkOut
{
    std::uint64_t first = 0, count = 0;
};

SpannerBuilder::ServeResult SpannerBuilder::serve(Peers &peers, const std::function<bool()> &stopRequested,
                                                  double leaderTimeout)
{
    const SerialExecutor serial;
    const Executor &ex = executor_ ? *executor_ : serial;
    const std::size_t threads = std::max(1u, ex.concurrency());
    const TileGrid *grid = params_.switches.lattice ? &tileGrid() : nullptr;
    std::deque<std::uint64_t> tiles;
    std::deque<ChunkOut> chunks;
    bool told = false;
    double heard = now();
    ServeResult out;
    try
    {
        for (;;)
        {
            if (!told && stopRequested && stopRequested())
            {
                peers.send(0, kTagStopRequest, Bytes{});
                told = true;
            }
            const bool busy = !tiles.empty() || !chunks.empty();
            double waitFor = busy ? 0.0 : 0.2;
            while (auto m = peers.receive(waitFor))
            {
                heard = now();
                if (m->source != 0)
                    continue;
                ByteReader r(m->bytes);
                switch (m->tag)
                {
                    case kTagFinish:
                        out.exitCode = r.get<std::int32_t>("exit code");
                        return out;
                    case kTagTiles:
                        while (!r.atEnd())
                        {
                            const auto t = r.get<std::uint64_t>("tile number");
                            if (!grid || t >= grid->numTiles())
                                throw std::runtime_error("message: tile " + std::to_string(t) +
                                                         " is not a tile of this build");
                            tiles.push_back(t);
                        }
                        break;
                    case kTagTilesEnd:
                    case kTagSamplingEnd:
                        tiles.clear();
                        chunks.clear();
                        peers.send(0, kTagEndAck, Bytes{});
                        break;
                    case kTagReplica:
                        applyReplica(r);
                        break;
                    case kTagDelta:
                    {
                        // Chunks of the batch rank 0 has committed are dropped (it has them all);
                        // those of the next batch stay.
                        const std::uint64_t keepFrom = applyDelta(r);
                        chunks.erase(std::remove_if(chunks.begin(), chunks.end(),
                                                    [&](const ChunkOut &c) { return c.first < keepFrom; }),
                                     chunks.end());
                        break;
                    }
                    case kTagChunkCancel:
                    {
                        const auto first = r.get<std::uint64_t>("chunk first sample");
                        chunks.erase(std::remove_if(chunks.begin(), chunks.end(),
                                                    [&](const ChunkOut &c) { return c.first == first; }),
                                     chunks.end());
                        break;
                    }
                    case kTagChunk:
                    {
                        ChunkOut c;
                        c.first = r.get<std::uint64_t>("chunk first sample");
                        c.count = r.get<std::uint64_t>("chunk samples");
                        if (c.count == 0 || c.count > params_.sampleBatch)
                            throw std::runtime_error("message: a chunk of " + std::to_string(c.count) + " samples");
                        chunks.push_back(c);
                        break;
                    }
                    default:
                        throw std::runtime_error("message: unknown tag " + std::to_string(m->tag) + " from rank 0");
                }
                if (!tiles.empty() || !chunks.empty())
                    waitFor = 0.0;  // work came: read what else is there without waiting, then work
            }
            if (!tiles.empty())
            {
                const std::size_t n = std::min(tiles.size(), threads);
                std::vector<TileResult> res(n);
                std::vector<double> secs(n);
                const bool edges = params_.switches.latticeEdges, centred = derived_.latticeBodyCentred;
                ex.parallelFor(n,
                               [&](std::size_t i)
                               {
                                   const double t0 = now();
                                   res[i] = computeTile(space_, *grid, tiles[i], edges, centred);
                                   secs[i] = now() - t0;
                               });
                for (std::size_t i = 0; i < n; ++i)
                {
                    ByteWriter w;
                    encodeTile(w, res[i], secs[i]);
                    peers.send(0, kTagTileResult, w.take());
                    tiles.pop_front();
                }
                continue;
            }
            if (!chunks.empty())
            {
                const ChunkOut c = chunks.front();
                chunks.pop_front();
                std::vector<Prefetched> buf(static_cast<std::size_t>(c.count));
                const double t0 = now();
                ex.parallelFor(buf.size(),
                               [&](std::size_t i)
                               {
                                   draw(c.first + i, buf[i]);
                                   prefetch(buf[i]);
                               });
                ByteWriter w;
                w.put<std::uint64_t>(c.first);
                w.put<std::uint64_t>(c.count);
                w.put<double>((now() - t0) * static_cast<double>(threads));
                for (const Prefetched &p : buf)
                    p.encode(w);
                peers.send(0, kTagChunkResult, w.take());
                continue;
            }
            if (now() - heard > leaderTimeout)
            {
                out.exitCode = 75;
                out.error = Status::error("rank 0", "",
                                          "silent for " + std::to_string(static_cast<int>(leaderTimeout)) +
                                              " s (parallel.leader_timeout): this worker stops");
                return out;
            }
        }
    }
    catch (const std::runtime_error &e)
    {
        out.exitCode = 1;
        out.error = Status::error("rank 0", "", e.what());
    }
    return out;
}
}  // namespace bolt
