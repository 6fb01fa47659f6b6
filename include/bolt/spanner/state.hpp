#pragma once
// A spanner build's state as data (no algorithm): the counters, the quality criterion's interface
// data and the position of the build, everything a checkpoint stores beside the roadmap
// (bolt/storage/checkpoint_file.hpp). Header-only, so that storage reads and writes it without
// depending on the builder (bolt/spanner/builder.hpp).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/util/hash.hpp"

namespace bolt
{
/// What one sample did to the roadmap.
enum class SampleOutcome : std::uint8_t
{
    Nothing = 0,
    CoverageVertex,
    ConnectivityVertex,
    ConnectivityDirectEdge,  ///< Bolt: components joined without a new vertex
    InterfaceEdge,
    InterfaceVertex,
    QualityEdge,
    QualityPath,
    RepresentativeCoverage,  ///< a near sample nobody sees became a coverage vertex
    Count
};

enum class BuildStatus
{
    Complete,       ///< M consecutive failures reached
    BudgetReached,  ///< stopped on max_samples or max_seconds
    Interrupted     ///< the stop callback asked to stop
};

struct BuildStats
{
    BuildStatus status = BuildStatus::Complete;
    std::uint64_t samples = 0;           ///< random samples processed
    std::uint64_t latticePoints = 0;     ///< lattice points examined
    std::uint64_t latticeVertices = 0;   ///< valid ones (added unless lattice.thin drops them)
    std::uint64_t latticeEdges = 0;      ///< lattice-neighbour edges added
    std::uint64_t latticeMotions = 0;    ///< motion checks of the tile phase
    std::uint64_t tilesTotal = 0;        ///< tiles of the lattice
    std::uint64_t tilesDone = 0;         ///< tiles merged
    std::uint64_t qualityEnabledAt = 0;  ///< sample index at which quality started (0 = from start)
    std::uint64_t consecutiveFailures = 0;
    std::uint64_t clearedEdges = 0;
    /// Checks the sequential commit of a parallel sampling phase made itself because its sample's
    /// pre-check (run against the roadmap before the batch) had not: this process only, not
    /// checkpointed.
    std::uint64_t commitChecks = 0;
    /// Coverage guards whose sample had a vertex within Delta that it does not see (the guard
    /// is there for visibility, not distance): this process only, not checkpointed.
    std::uint64_t hiddenCoverage = 0;
    std::array<std::uint64_t, static_cast<std::size_t>(SampleOutcome::Count)> outcomes{};
    double latticeSeconds = 0, samplingSeconds = 0;
};

/// Interface data of vertex v for its neighbour pair (r, r'), r < r' (SPARS2's "pair points"),
/// one record's copied out: pointA near v on the interface with r and sigmaA on r's side,
/// likewise B for r'. The four points are one array of 4 x dim values (pointA, sigmaA, pointB,
/// sigmaB; a side not set is zeros, as a checkpoint file lays them out), empty until a side is set.
struct InterfaceData
{
    bool hasA = false, hasB = false;
    double d = 0;  ///< |sigmaA - sigmaB| when both are set
    std::vector<double> values;

    std::size_t dim() const { return values.size() / 4; }
    const double *pointA() const { return values.data(); }
    const double *sigmaA() const { return values.data() + dim(); }
    const double *pointB() const { return values.data() + 2 * dim(); }
    const double *sigmaB() const { return values.data() + 3 * dim(); }
    /// d and the sides given (each 2 x dimension values, point then sigma; null: not set).
    static InterfaceData of(double d, const double *sideA, const double *sideB, std::size_t dimension)
    {
        InterfaceData out;
        out.d = d;
        if (sideA)
            out.set(true, sideA, sideA + dimension, dimension);
        if (sideB)
            out.set(false, sideB, sideB + dimension, dimension);
        return out;
    }
    /// Sets side A (first) or B to (point, sigma), each of `dimension` values.
    void set(bool first, const double *point, const double *sigma, std::size_t dimension)
    {
        if (values.empty())
            values.assign(4 * dimension, 0.0);
        double *p = values.data() + (first ? 0 : 2 * dimension);
        std::copy(point, point + dimension, p);
        std::copy(sigma, sigma + dimension, p + dimension);
        (first ? hasA : hasB) = true;
    }
};

/// A record's side not set (InterfaceRecord::a, b).
constexpr std::uint32_t kNoInterfaceSide = 0xffffffffu;
/// A record's side set without its points (InterfaceRecord::a, b): a "bare" side. The builder
/// keeps no points for a pair (r, r') of v that can never ask for an addition, because the path
/// r-v-r' is already within the quality stretch of any connection the criterion could add
/// (|r v| + |v r'| <= q |r r'|, SpannerBuilder::settledPair); only that the side is set is ever
/// read (SPARS2's computeX), and d is then infinite.
constexpr std::uint32_t kBareInterfaceSide = 0xfffffffeu;

/// One vertex's interface data for one neighbour pair, as a checkpoint holds it: its sides are
/// indices into the InterfaceRecords' sides (kNoInterfaceSide: not set; kBareInterfaceSide: set,
/// no points kept).
struct InterfaceRecord
{
    VertexId v = 0, r = 0, rp = 0;  ///< r < rp
    std::uint32_t a = kNoInterfaceSide, b = kNoInterfaceSide;
    double d = 0;  ///< |sigmaA - sigmaB| when both are set with their points
    bool hasA() const { return a != kNoInterfaceSide; }
    bool hasB() const { return b != kNoInterfaceSide; }
    /// The side is set with its points (an index into the sides).
    bool pointsA() const { return hasA() && a != kBareInterfaceSide; }
    bool pointsB() const { return hasB() && b != kBareInterfaceSide; }
    /// Some side keeps its points: the record's points are stored (checkpoint, log).
    bool keepsPoints() const { return pointsA() || pointsB(); }
};

/// Interface records with their sides stored once: records of one vertex that hold the same
/// (point, sigma) name one side (a build in its quality phase holds tens of millions of records,
/// a few sides each; issue 13), so a checkpoint's state costs what the builder's store does.
struct InterfaceRecords
{
    std::size_t dim = 0;
    std::vector<InterfaceRecord> records;  ///< sorted by (v, r, rp)
    std::vector<double> sides;             ///< 2 x dim per side: point, sigma

    std::size_t size() const { return records.size(); }
    bool empty() const { return records.empty(); }
    std::size_t numSides() const { return dim ? sides.size() / (2 * dim) : 0; }
    const double *point(std::uint32_t side) const { return sides.data() + 2 * dim * side; }
    const double *sigma(std::uint32_t side) const { return point(side) + dim; }
    /// A new side (point, sigma: dim values each); its index.
    std::uint32_t addSide(const double *point, const double *sigma)
    {
        const auto side = static_cast<std::uint32_t>(numSides());
        sides.insert(sides.end(), point, point + dim);
        sides.insert(sides.end(), sigma, sigma + dim);
        return side;
    }
    /// Record x with its sides' values copied out (a bare side reads as not set).
    InterfaceData data(const InterfaceRecord &x) const
    {
        return InterfaceData::of(x.d, x.pointsA() ? point(x.a) : nullptr, x.pointsB() ? point(x.b) : nullptr, dim);
    }
    /// Appends the record (v, r, r') holding x's sides, each a new side.
    void add(VertexId v, VertexId r, VertexId rp, const InterfaceData &x)
    {
        InterfaceRecord rec{v, r, rp, kNoInterfaceSide, kNoInterfaceSide, x.d};
        if (x.hasA)
            rec.a = addSide(x.pointA(), x.sigmaA());
        if (x.hasB)
            rec.b = addSide(x.pointB(), x.sigmaB());
        records.push_back(rec);
    }
};

/// Hash of a side's 2 x dim values (point, sigma), to the bit (in memory only: the sharer's table).
inline std::uint64_t interfaceSideHash(const double *values, std::size_t dim)
{
    return hashBits(values, 2 * dim);
}

/// Adds sides to a pool (InterfaceRecords, or the builder's InterfaceStore: point(side) and
/// addSide(point, sigma)) so that the records of one vertex holding equal sides (to the bit) name
/// one: for a layout that gives every record its own copy of its sides (a checkpoint file, a log
/// record). Records of a vertex come together; another vertex starts afresh.
template <class Pool>
class InterfaceSideSharer
{
public:
    InterfaceSideSharer(Pool &pool, std::size_t dim) : pool_(pool), dim_(dim) {}
    /// The side of vertex v with these 2 x dim values: one of v's added before, or a new one.
    std::uint32_t side(VertexId v, const double *pointThenSigma)
    {
        if (v != v_)
        {
            seen_.clear();
            v_ = v;
        }
        const std::uint64_t h = interfaceSideHash(pointThenSigma, dim_);
        auto [lo, hi] = seen_.equal_range(h);
        for (auto it = lo; it != hi; ++it)
            if (std::memcmp(pool_.point(it->second), pointThenSigma, 2 * dim_ * sizeof(double)) == 0)
                return it->second;
        const std::uint32_t side = pool_.addSide(pointThenSigma, pointThenSigma + dim_);
        seen_.emplace(h, side);
        return side;
    }

private:
    Pool &pool_;
    std::size_t dim_;
    VertexId v_ = 0xffffffffu;
    std::unordered_multimap<std::uint64_t, std::uint32_t> seen_;
};

/// Everything a builder holds besides its roadmap, so that a build can stop anywhere between two
/// units of work (a merged tile, a committed sample) and continue to exactly the roadmap an
/// uninterrupted build gives (checkpoints, bolt/storage/checkpoint_file.hpp). Random samples
/// come from per-sample streams, so the next sample index is the whole RNG position.
struct SpannerState
{
    BuildStats stats;
    bool qualityOn = true;
    bool latticeDone = false;
    bool complete = false;  ///< sampling reached M consecutive failures: nothing left to do
    std::uint64_t nextSample = 0;
    InterfaceRecords interfaces;
    std::vector<std::uint64_t> bridged;  ///< pairs joined by a quality path, (r << 32) | r', r < r', sorted
    /// Tile phase only: lattice index -> vertex of the lattice points merged so far, sorted.
    std::vector<std::pair<std::uint64_t, VertexId>> latticeIds;
    /// A spooled tile phase (SpannerBuilder::setTileSpool): the tiles done so far are in the
    /// spool, not in the roadmap (then equal to stats.tilesDone; 0 otherwise).
    std::uint64_t spooledTiles = 0;
};

/// What a build changed since a mark (SpannerBuilder::beginDelta): with the state it was marked
/// at, enough to rebuild the state now (SpannerBuilder::applyDelta). An incremental checkpoint
/// (bolt/storage/checkpoint_log.hpp) stores one per record, so that its size follows the growth
/// since the last checkpoint, not the roadmap.
struct SpannerDelta
{
    /// The scalar state now: stats, switches, next sample, spooled tiles (its interfaces,
    /// bridged and latticeIds stay empty: the changes to them are below).
    SpannerState now;
    std::uint64_t firstVertex = 0;  ///< vertices at the mark; the new ones follow
    std::vector<double> coords;     ///< the new vertices' coordinates, d per vertex
    std::vector<VertexType> types;  ///< and their types
    struct EdgeChange
    {
        VertexId a = 0, b = 0;
        bool added = false;  ///< false: removed
    };
    /// Every edge added or removed, in order (an edge removed and put back moves to the end of
    /// its ends' neighbour lists, which a search's tie-breaking sees: the order is kept).
    std::vector<EdgeChange> edges;
    /// Vertices whose interface data changed, sorted: each one's table is replaced by its
    /// records in `interfaces` (none: the table is now empty).
    std::vector<VertexId> interfaceVertices;
    InterfaceRecords interfaces;
    struct BridgedChange
    {
        std::uint64_t key = 0;  ///< (r << 32) | r'
        bool added = false;
    };
    std::vector<BridgedChange> bridged;  ///< in order
    bool latticeIdsCleared = false;      ///< the tile phase ended: the lattice ids are dropped
    std::vector<std::pair<std::uint64_t, VertexId>> latticeIdsAdded;  ///< in order (none once cleared)
    std::uint64_t verticesAfter = 0, edgesAfter = 0;                  ///< the roadmap's size now (a check)
};

inline const char *sampleOutcomeName(SampleOutcome o)
{
    switch (o)
    {
        case SampleOutcome::Nothing:
            return "nothing";
        case SampleOutcome::CoverageVertex:
            return "coverage_vertex";
        case SampleOutcome::ConnectivityVertex:
            return "connectivity_vertex";
        case SampleOutcome::ConnectivityDirectEdge:
            return "connectivity_direct_edge";
        case SampleOutcome::InterfaceEdge:
            return "interface_edge";
        case SampleOutcome::InterfaceVertex:
            return "interface_vertex";
        case SampleOutcome::QualityEdge:
            return "quality_edge";
        case SampleOutcome::QualityPath:
            return "quality_path";
        case SampleOutcome::RepresentativeCoverage:
            return "representative_coverage";
        case SampleOutcome::Count:
            break;
    }
    return "unknown";
}

inline const char *buildStatusName(BuildStatus s)
{
    switch (s)
    {
        case BuildStatus::Complete:
            return "complete";
        case BuildStatus::BudgetReached:
            return "budget reached";
        case BuildStatus::Interrupted:
            return "interrupted";
    }
    return "unknown";
}
}  // namespace bolt
