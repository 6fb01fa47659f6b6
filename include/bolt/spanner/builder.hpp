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
#include "bolt/space/cspace.hpp"
#include "bolt/spanner/params.hpp"

namespace bolt
{
class Rng;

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
const char *sampleOutcomeName(SampleOutcome o);

enum class BuildStatus
{
    Complete,       ///< M consecutive failures reached
    BudgetReached,  ///< stopped on max_samples or max_seconds
    Interrupted     ///< the stop callback asked to stop
};
const char *buildStatusName(BuildStatus s);

struct BuildStats
{
    BuildStatus status = BuildStatus::Complete;
    std::uint64_t samples = 0;           ///< random samples processed
    std::uint64_t latticePoints = 0;     ///< lattice points examined
    std::uint64_t latticeVertices = 0;   ///< valid ones added
    std::uint64_t qualityEnabledAt = 0;  ///< sample index at which quality started (0 = from start)
    std::uint64_t consecutiveFailures = 0;
    std::uint64_t clearedEdges = 0;
    std::array<std::uint64_t, static_cast<std::size_t>(SampleOutcome::Count)> outcomes{};
    double latticeSeconds = 0, samplingSeconds = 0;
};

/// Interface data of vertex v for its neighbour pair (r, r'), r < r' (SPARS2's "pair points"):
/// pointA near v on the interface with r and sigmaA on r's side, likewise B for r'.
struct InterfaceData
{
    bool hasA = false, hasB = false;
    std::vector<double> pointA, sigmaA, pointB, sigmaB;
    double d = 0;  ///< |sigmaA - sigmaB| when both are set
};

class SpannerBuilder
{
public:
    /// The space must outlive the builder. Throws std::invalid_argument on bad params.
    SpannerBuilder(const CSpace &space, SpannerParams params);
    ~SpannerBuilder();

    const SpannerParams &params() const { return params_; }
    const DerivedParams &derived() const { return derived_; }
    const Roadmap &roadmap() const { return g_; }
    const NearestNeighbors &nearest() const { return nn_; }
    const BuildStats &stats() const { return stats_; }

    /// Both phases to the end (or a budget). `shouldStop` is polled between samples.
    BuildStats build(const std::function<bool()> &shouldStop = {});
    /// Lattice pre-sampling (no-op unless the lattice switch is on).
    void runLattice();
    /// Random sampling until M consecutive failures, a budget, or shouldStop.
    void runSampling(const std::function<bool()> &shouldStop = {});

    /// Applies the criteria to one valid sample; rng supplies its near samples.
    SampleOutcome processSample(const double *q, Rng &rng);
    bool qualityEnabled() const { return qualityOn_; }
    void setQualityEnabled(bool on) { qualityOn_ = on; }

    // Building blocks, public for tests on hand-built graphs.
    VertexId addVertex(const double *q, VertexType type);
    bool connect(VertexId a, VertexId b) { return g_.addEdge(a, b); }
    const InterfaceData *interfaceData(VertexId v, VertexId r, VertexId rp) const;
    /// Lattice geometry: points per axis and the first point (centred in the bounds).
    std::vector<std::size_t> latticeCounts() const;
    std::vector<double> latticeOrigin() const;

private:
    struct Neighborhood
    {
        std::vector<Neighbor> graph;     ///< within Delta, sorted
        std::vector<VertexId> visible;   ///< of those, visible from q, same order
    };
    Neighborhood findNeighborhood(const double *q) const;
    bool checkCoverage(const double *q, const Neighborhood &n);
    bool checkConnectivity(const double *q, const Neighborhood &n, SampleOutcome &out);
    bool checkInterface(const double *q, const Neighborhood &n, SampleOutcome &out);
    bool checkQuality(const double *q, const Neighborhood &n, Rng &rng, SampleOutcome &out);

    /// Nearest vertex within Delta visible from s, or none.
    bool findRepresentative(const double *s, VertexId &rep) const;
    void updatePairPoints(VertexId rep, const double *q, VertexId r, const double *s);
    void distanceCheck(VertexId rep, const double *q, VertexId r, const double *s, VertexId rp);
    std::vector<VertexId> computeVPP(VertexId v, VertexId vp) const;
    std::vector<VertexId> computeX(VertexId v, VertexId vp, VertexId vpp) const;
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
    InterfaceData &data(VertexId v, VertexId r, VertexId rp);

    const CSpace &space_;
    SpannerParams params_;
    DerivedParams derived_;
    Roadmap g_;
    NearestNeighbors nn_;
    /// Per vertex: its interface data keyed by pairKey(r, r').
    std::vector<std::unordered_map<std::uint64_t, InterfaceData>> iface_;
    std::unordered_set<std::uint64_t> bridged_;
    BuildStats stats_;
    bool qualityOn_ = true;
    bool latticeDone_ = false;
    std::uint64_t nextSample_ = 0;
    unsigned nearSamples_ = 0;
};
}  // namespace bolt
