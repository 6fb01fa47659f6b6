#pragma once
// The spanner builder: SPARS2 (A. Dobson and K. Bekris, "Improving sparse roadmap spanners",
// ICRA 2013; the OMPL SPARStwo structure of coverage, connectivity, interface and quality
// criteria with representatives and interface data) plus the six changes of Bolt
// (D. Coleman and N. Correll, "Sparser Sparse Roadmaps"). Every change is a switch
// (BoltSwitches). Where we deviate from either, it says so here:
//  - Quality paths in SPARS2 grew without bound (the paper's "bug in the quality path
//    smoothing"): once a quality path bridges the pair (r, r') it counts as their edge, and the
//    path reuses the vertex v instead of adding a copy of it.
//  - A representative sample is only used when one of the tries found a valid, visible state.
//  - Clearing edges (Bolt) only clears an edge while the rest of the graph still joins its
//    ends within t times its length (see clearEdgesNear); components are never split.
//  - The L1 relaxation applies to interface edges as well as quality edges (the paper's
//    modified Connected Interfaces theorem).
// Samples come from per-sample streams Rng(seed, k), so sample k is the same whatever else
// happens; the build is deterministic for a seed.
//
// Parallelism (both phases give the same roadmap for any thread count):
//  - Lattice: the lattice is cut into tiles (bolt/lattice); tiles are checked in parallel
//    (Executor::orderedStream, a bounded number in flight) and merged one by one in tile order.
//  - Sampling: a batch of `sampleBatch` samples is drawn and pre-checked in parallel against
//    the roadmap as it was at the start of the batch (validity, neighbours within Delta and
//    their visibility, the motions between visible vertices that the connectivity and interface
//    criteria check, the near samples of the quality criterion and their representatives);
//    then the samples are committed one by one in sample order with the criteria applied to the
//    current roadmap, while the other threads draw the next batch (Executor::overlap). Checks are pure functions of the
//    states, so a commit reuses every pre-computed answer it asks for again and computes the rest (e.g. against a
//    vertex added earlier in the batch): the decisions are exactly those of a sequential build.
//  - Ranks (bolt/spanner/cluster.hpp): the same two pipelines with other processes as well as
//    threads doing the checks; the merge and the commits stay on rank 0, in the same order.
//  - Visibility is computed lazily, with the same decisions as checking every neighbour: when
//    all neighbours within Delta are in one component, only the nearest visible one (and
//    whether the two nearest are visible) can matter.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <string>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/lattice/lattice.hpp"
#include "bolt/lattice/tile.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/spanner/cluster.hpp"
#include "bolt/spanner/interface_store.hpp"
#include "bolt/spanner/params.hpp"
#include "bolt/spanner/state.hpp"

namespace bolt
{
class Rng;

class ByteReader;
class Executor;
class TileSpool;

class SpannerBuilder
{
public:
    /// The space must outlive the builder. Throws std::invalid_argument on bad params.
    SpannerBuilder(const CSpace &space, SpannerParams params);
    ~SpannerBuilder();

    const SpannerParams &params() const { return params_; }
    const CSpace &space() const { return space_; }
    const DerivedParams &derived() const { return derived_; }
    const Roadmap &roadmap() const { return g_; }
    const NearestNeighbors &nearest() const { return nn_; }
    const BuildStats &stats() const { return stats_; }

    /// Where the parallel parts run (not owned; must outlive the builder's calls). Null or
    /// never set: on the calling thread. The roadmap does not depend on it.
    void setExecutor(const Executor *executor) { executor_ = executor; }
    /// When this run began, for params.maxSeconds (a command sets its own start, so that loading
    /// the robot and the checkpoint counts too).
    void setRunStart(std::chrono::steady_clock::time_point start) { runStart_ = start; }
    /// Out-of-core tile phase (not owned; must outlive the builder's calls): tile results are
    /// appended to `spool` as they come in order, not merged, so the phase's memory stays flat;
    /// when the last tile is in, the spool is merged in tile order, giving the same roadmap as
    /// merging directly. Set it before the tile phase starts, or, on a builder restored from a
    /// spooled state, to the spool holding its state's tiles. Throws std::logic_error otherwise.
    void setTileSpool(TileSpool *spool);
    /// Tiles in the spool and not yet in the roadmap.
    std::uint64_t spooledTiles() const { return spooledTiles_; }

    /// Both phases to the end (or a budget). `shouldStop` is polled between tiles and samples.
    /// A tile spool that fails throws std::runtime_error (runLattice reports it as a value).
    BuildStats build(const std::function<bool()> &shouldStop = {});
    /// Lattice pre-sampling through tiles (no-op unless the lattice switch is on). Stops early on
    /// max_tiles, max_seconds or shouldStop (status budget reached / interrupted; a stop asked for
    /// after the last tile leaves the phase done and the status interrupted). An error is the
    /// tile spool's (a failed append or read back, naming the file and the record); the builder
    /// must then not be written or continued.
    Status runLattice(const std::function<bool()> &shouldStop = {});
    /// The lattice of this build (spacing, offset and counts from the parameters).
    Lattice lattice() const;
    /// Its tiles (tile size from the parameters, or automatic).
    TileGrid tiles() const;
    /// Adds one checked tile: its valid points as lattice vertices, and its valid lattice edges
    /// when lattice_edges is on. Tiles must come in enumeration order (lower ends first).
    void mergeTile(const TileResult &tile) { mergeTile(tile, true); }
    /// Random sampling until M consecutive failures, a budget, or shouldStop.
    void runSampling(const std::function<bool()> &shouldStop = {});
    /// True once every tile is merged (or the lattice is off): the next phase is sampling.
    bool latticeDone() const { return latticeDone_; }

    /// The state to save with the roadmap. Call it between units of work, e.g. from the
    /// shouldStop callback (the builder's state is consistent there, and its stats' times
    /// are up to date).
    SpannerState state() const;
    /// Continues from a saved state on a fresh builder (made with the same space and params).
    /// `g` is the roadmap saved with it, its edges added in insertion order
    /// (Roadmap::edgesInInsertionOrder). Throws std::invalid_argument when the builder is not
    /// fresh or the two do not fit together.
    void restore(Roadmap g, SpannerState s);

    /// Incremental checkpoints (bolt/storage/checkpoint_log.hpp): from here on the builder records
    /// what it changes (new vertices, edge changes in order, the vertices whose interface data
    /// changed, bridged pairs, lattice ids), a few bytes per change. Call between units of work.
    void beginDelta();
    /// Stops recording and drops what was recorded.
    void endDelta();
    bool recordingDelta() const { return tracking_ != nullptr; }
    /// What changed since beginDelta or the last takeDelta, and a new mark here (recording goes on).
    /// Applied to the state at the mark (applyDelta), it gives the state now. Call between units
    /// of work.
    SpannerDelta takeDelta();
    /// Replays a delta taken from this build at the state this builder is in now (after restore
    /// and the deltas before it). Throws std::invalid_argument when it does not fit (the builder
    /// must then be discarded).
    void applyDelta(SpannerDelta delta);

    /// A build over ranks (bolt/spanner/cluster.hpp), set on rank 0 before it runs (not owned;
    /// must outlive the builder's calls); the other ranks call serve(). Null: this process alone.
    void setCluster(Peers *peers, ClusterOptions options);
    const ClusterStats &clusterStats() const { return cstats_; }
    /// A worker asked to stop (a stop signal reached it): the caller's stop callback should say
    /// so, and the build stops at the next boundary as for a signal to this process.
    bool clusterStopRequested() const { return remoteStop_; }
    /// Not ok once a worker was lost (its rank and why): the caller should stop at the next
    /// boundary, checkpoint, and end the job (the lost rank may never answer again).
    const Status &clusterFault() const { return fault_; }
    struct ServeResult
    {
        int exitCode = 0;  ///< rank 0's kTagFinish code
        Status error;      ///< not ok: rank 0 fell silent for leaderTimeout seconds, or a garbled message
    };
    /// A worker rank's whole part in a build (on a builder made like rank 0's, never run): checks
    /// the tiles and pre-checks the samples rank 0 hands out until rank 0's kTagFinish.
    /// stopRequested is polled between units; when it says so, rank 0 is asked to stop (once).
    ServeResult serve(Peers &peers, const std::function<bool()> &stopRequested, double leaderTimeout);

    /// Applies the criteria to one valid sample; rng supplies its near samples.
    SampleOutcome processSample(const double *q, Rng &rng);
    bool qualityEnabled() const { return qualityOn_; }
    void setQualityEnabled(bool on) { qualityOn_ = on; }

    // Building blocks, public for tests on hand-built graphs.
    VertexId addVertex(const double *q, VertexType type);
    bool connect(VertexId a, VertexId b) { return linkEdge(a, b); }
    /// The interface records held now (SPARS2's pair points; their memory, docs/BENCHMARKS.md).
    const InterfaceStore &interfaces() const { return iface_; }
    /// Lattice geometry: points per axis and the first point.
    std::vector<std::size_t> latticeCounts() const;
    std::vector<double> latticeOrigin() const;

private:
    struct Neighborhood
    {
        std::vector<Neighbor> graph;  ///< within Delta, sorted
        /// Of those, visible from q, same order; lazily computed: complete when the neighbours
        /// span two or more components, else only the nearest visible one and, when it is
        /// graph[0], graph[1] if visible (all the criteria can use then).
        std::vector<VertexId> visible;
    };
    struct Memo;
    class MemoSpace;
    struct Prefetched;
    /// The vertices within Delta + denseDelta of a sample q, searched when first asked for: the
    /// Delta neighbourhood of q and of each of its near samples (within denseDelta of q) is
    /// among them, so the quality criterion's 2 d + 1 searches become one (withinRadiusAmong).
    /// For one roadmap: a vertex added since the search starts a new one.
    struct Around
    {
        const double *center = nullptr;
        std::vector<Neighbor> list;
        std::size_t graphSize = 0;  ///< the roadmap's vertices at the search (none yet: 0, nothing to find)
    };
    /// `concurrent`: read the components without writes (pre-checks in parallel). `around`: q's
    /// (or null).
    Neighborhood findNeighborhood(const double *q, const CSpace &checks, Memo *memo, bool concurrent,
                                  Around *around = nullptr) const;
    /// Vertices within Delta of p; a memo that searched p before only extends its list with
    /// the vertices added since; else the list comes from `around` when p is within denseDelta
    /// of its centre (the same list), or from a search.
    std::vector<Neighbor> within(const double *p, Memo *memo, Around *around = nullptr) const;
    std::vector<Neighbor> withinAround(const double *p, Around &around) const;
    /// Draws sample k into out (reads nothing of the roadmap; runs concurrently).
    void draw(std::uint64_t k, Prefetched &out) const;
    /// Pre-checks the drawn sample against the roadmap as it is (const; runs concurrently).
    void prefetch(Prefetched &out) const;
    /// Commits a pre-checked batch in sample order with its memos; false when stopHere said so
    /// (before a sample other than the first: the rest of the batch is not committed).
    bool commitBatch(std::vector<Prefetched> &batch, const std::function<bool()> &stopHere);
    /// The sampling phase on more than one thread (runSampling's loop); stopHere as there.
    void runSamplingBatches(const std::function<bool()> &stopHere);
    struct ClusterLink;
    struct ChunkOut;
    /// The tile phase over ranks (runLattice's pipeline): items [0, count) are tiles first + i;
    /// work and finish as for Executor::orderedStream; results of other ranks land in slots.
    void clusterTiles(std::uint64_t first, std::uint64_t count, std::size_t window, std::vector<TileResult> &slots,
                      const std::function<void(std::uint64_t, std::size_t)> &work,
                      const std::function<bool(std::uint64_t, std::size_t)> &finish);
    /// The sampling phase over ranks (runSampling's loop); stopHere as there.
    void clusterSampling(const std::function<bool()> &stopHere);
    /// Tells the live workers the phase ends (tag) and, when asked, waits for each one's
    /// kTagEndAck (so that the next phase starts with nothing of this one in flight).
    void clusterEndPhase(int tag, bool waitForAcks);
    /// Handles a message rank 0 got that is not a result (stop requests); false: unexpected.
    bool clusterOtherMessage(const PeerMessage &m);
    /// Marks workers lost that hold work and have been silent too long (what: the unit they owe,
    /// e.g. "tile(s)"; null: the answer to the end of a phase).
    void clusterCheckLost(double now, const char *what);
    /// Threads of all ranks together.
    unsigned clusterThreads() const;
    Bytes encodeReplica() const;
    /// The roadmap's changes since the last replica or delta; keepFrom: the first sample whose
    /// chunks the workers still want (the next batch's).
    Bytes encodeDelta(std::uint64_t keepFrom);
    void applyReplica(ByteReader &r);
    /// Applies a delta; returns its keepFrom.
    std::uint64_t applyDelta(ByteReader &r);
    /// Adds / removes an edge of the roadmap, journaled for the workers' replicas when on.
    bool linkEdge(VertexId a, VertexId b);
    void unlinkEdge(VertexId a, VertexId b);
    /// Into the memo: the motions between q's visible vertices that the connectivity or the
    /// interface criterion will check if the roadmap near q does not change first.
    void prefetchEdgeChecks(const Neighborhood &n, const CSpace &checks) const;
    /// One near sample of the quality criterion: a valid state within delta of q that q sees,
    /// or false when every try failed (s then holds the last draw, not to be used).
    bool drawNearSample(Rng &rng, const double *q, double *s, const CSpace &checks) const;
    /// The tile grid of this build, made on first use.
    const TileGrid &tileGrid();
    /// Draws sample k (valid or not) into q; rng is left where processSample continues.
    bool drawSample(Rng &rng, double *q, const CSpace &checks) const;
    void countOutcome(SampleOutcome o);
    bool checkCoverage(const double *q, const Neighborhood &n);
    bool checkConnectivity(const double *q, const Neighborhood &n, SampleOutcome &out);
    bool checkInterface(const double *q, const Neighborhood &n, SampleOutcome &out);
    /// `around`: q's, as findNeighborhood may have searched it.
    bool checkQuality(const double *q, const Neighborhood &n, Rng &rng, SampleOutcome &out, Around &around);

    /// Nearest vertex within Delta visible from s, or none (around: the sample's s is near).
    bool findRepresentative(const double *s, VertexId &rep, const CSpace &checks, Memo *memo, Around *around) const;
    void updatePairPoints(VertexId rep, const double *q, VertexId r, const double *s);
    /// `side`: the (q, s) side this updatePairPoints call stored, made when first set (kNoSide
    /// until then): every r' it sets shares it.
    void distanceCheck(VertexId rep, const double *q, VertexId r, const double *s, VertexId rp, std::uint32_t &side);
    std::vector<VertexId> computeVPP(VertexId v, VertexId vp) const;
    std::vector<VertexId> computeX(VertexId v, VertexId vp, VertexId vpp) const;
    /// True when v's pair (r, r') can never ask for an addition: both of the criterion's graph
    /// tests are on (L1 relaxation, smoothed-path check) and |r v| + |v r'| <= q |r r'|. Its
    /// records are only ever read for r and r' both neighbours of v, when the path r-v-r' is in
    /// the graph, within q times any r-r' connection (each at least |r r'| long), so both tests
    /// would skip: such a record keeps its sides bare (no points), with the same decisions.
    bool settledPair(VertexId v, VertexId r, VertexId rp) const;
    /// Makes the sides of v's settled records bare (those restored with points).
    void bareSettled(VertexId v);
    /// Returns true when something was added.
    bool checkAddPath(VertexId v, SampleOutcome &out);
    bool addQualityPath(VertexId v, VertexId r, VertexId rp, const InterfaceData &d);
    /// True when the graph already has an r-rp path no longer than `length` (L1 relaxation).
    bool graphPathNoLonger(VertexId a, VertexId b, double length) const;

    /// Bolt: clear the redundant edges among the vertices within Delta of the new vertex q.
    void clearEdgesNear(VertexId q);
    /// SPARS2 abandonLists: a new vertex invalidates interface data of vertices near it.
    void abandonInterfaceData(const double *q);
    bool bridged(VertexId a, VertexId b) const;
    bool adjacentOrBridged(VertexId a, VertexId b) const { return g_.hasEdge(a, b) || bridged(a, b); }
    /// v's record for (r, r'), made if missing; marks v's interface data changed.
    InterfaceStore::Slot &slot(VertexId v, VertexId r, VertexId rp);
    /// Sorts records by (v, r, r') (when they are not); throws std::invalid_argument naming
    /// `what` on two records of one pair.
    static void sortInterfaces(InterfaceRecords &records, const char *what);
    /// Replaces the tables of the vertices sorted records name with them (and empties records).
    void assignInterfaces(InterfaceRecords &records);

    const CSpace &space_;
    std::unique_ptr<MemoSpace> checks_;  ///< space_ seen through the memo of the sample in commit
    Memo *memo_ = nullptr;               ///< that memo, or null
    const Executor *executor_ = nullptr;
    std::chrono::steady_clock::time_point runStart_ = std::chrono::steady_clock::now();
    /// A time budget is spent: this run's wall clock (maxSeconds), or both phases over all runs
    /// (maxTotalSeconds, from the stats).
    bool timeBudgetSpent() const;
    std::unordered_map<std::uint64_t, VertexId> latticeIds_;  ///< lattice index -> vertex, tile phase only
    TileSpool *spool_ = nullptr;
    std::uint64_t spooledTiles_ = 0;
    /// `count`: add the tile to the stats (false when it was counted as it went to the spool).
    void mergeTile(const TileResult &tile, bool count);
    /// Stats of a tile as merging it adds them.
    void countTile(const TileResult &tile);
    std::unique_ptr<TileGrid> tilesCache_;
    SpannerParams params_;
    DerivedParams derived_;
    Roadmap g_;
    NearestNeighbors nn_;
    /// Per vertex: its interface records (most vertices have none at any time, as a new vertex
    /// nearby drops them).
    InterfaceStore iface_;
    std::unordered_set<std::uint64_t> bridged_;
    BuildStats stats_;
    bool qualityOn_ = true;
    bool latticeDone_ = false;
    std::unique_ptr<ClusterLink> cluster_;  ///< rank 0 of a build over ranks
    ClusterStats cstats_;
    bool remoteStop_ = false;
    Status fault_;
    struct EdgeChange
    {
        VertexId a, b;
        std::uint8_t added;
    };
    struct DeltaTracking
    {
        std::uint64_t firstVertex = 0;
        /// While every edge change since the mark is an addition whose larger end is a new vertex,
        /// in the order of that end (the tile phase, a coverage vertex and its edges), or a removal
        /// of such an edge (it leaves no trace: the rest keep their order), nothing is stored: the
        /// changes are the new vertices' neighbour lists (derivedEdges). The first change that is
        /// not turns the list explicit.
        bool compact = true;
        VertexId compactHi = 0;
        std::vector<SpannerDelta::EdgeChange> edges;  ///< explicit changes (compact false)
        std::vector<VertexId> interfaceVertices;      ///< changed since the mark, in the order first changed
        std::vector<bool> interfaceChanged;           ///< per vertex: in interfaceVertices
        std::vector<SpannerDelta::BridgedChange> bridged;
        bool latticeIdsCleared = false;
        std::vector<std::pair<std::uint64_t, VertexId>> latticeIdsAdded;
    };
    std::unique_ptr<DeltaTracking> tracking_;  ///< null: no delta recorded
    void markInterfaceChanged(VertexId v);
    /// The counters, switches and position of the build (a SpannerState without its tables), and back.
    SpannerState scalarState() const;
    void setScalarState(const SpannerState &s);
    /// Records sized for the roadmap (d, and side indices within sides): the message when not.
    std::string interfacesMisfit(const InterfaceRecords &records, std::size_t n) const;
    void recordEdgeChange(VertexId a, VertexId b, bool added);
    /// The compact form's changes: for each new vertex v in order, an addition (w, v) per neighbour
    /// w < v in v's order; `skip` (a, b) left out (an edge just added out of that order).
    std::vector<SpannerDelta::EdgeChange> derivedEdges(VertexId skipA, VertexId skipB) const;
    bool journaling_ = false;
    std::vector<EdgeChange> journal_;  ///< edge changes since the last delta
    std::size_t replicaVertices_ = 0;  ///< vertices the workers' replicas hold
    bool complete_ = false;
    std::uint64_t nextSample_ = 0;
    unsigned nearSamples_ = 0;
};
}  // namespace bolt
