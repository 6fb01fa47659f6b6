#pragma once
// Nearest-neighbour queries over a roadmap's vertices in the L1 metric.
//
// Every backend returns exactly the same vector: the vertices whose L1 distance s to q,
// computed as the plain sum of |p_i - q_i| in index order, satisfies s <= radius, sorted by
// (s, vertex id). Roadmap content hashes depend on this. The kd-tree backends ask nanoflann for
// a superset (radius * (1 + 1e-9) plus a tiny absolute slack) and then filter and sort with
// that same sum, so nanoflann's own rounding never decides membership or order.
//
// Backends (NearestBackend):
// - BruteForce: scans every vertex.
// - Grid: a uniform bucket grid over the bounds (d <= 3).
// - KdTree: nanoflann static kd-trees over blocks of consecutive vertex ids whose sizes are
//   kdTailSize * 2^i (the logarithmic method of Bentley and Saxe), plus a scanned tail of
//   fewer than kdTailSize vertices. A full tail becomes a block; equal neighbouring blocks are
//   merged and rebuilt, so each vertex is rebuilt into O(log n) trees in total.
// - KdTreeDynamic: nanoflann's KDTreeSingleIndexDynamicAdaptor (the same method with blocks
//   of 1, 2, 4, ... points). Kept for comparison: KdTree was faster on 86 % of the 252
//   measured workloads (median by 4.5 %, up to 1.35x on small high-dimensional sets), slower
//   by more than 5 % only on 6 (at most 14 %, 4-D below 2000 points), and builds faster.
//
// Auto (the default), from tools/bench_nn on this project's machine (docs/BENCHMARKS.md,
// "Nearest neighbours"; points in [-pi, pi]^d, radius Delta = 0.1 * L2 extent of the box):
// - d <= 3 and the grid fits (cell size > 0, at most 2^22 cells): Grid while the index holds
//   fewer than autoGridMaxSize (50000) vertices, then KdTree. 3-D, radius Delta/2: the grid
//   took 0.54 us at 3e3 uniform points against 1.33 us for the kd-tree, 7.6 against 6.6 us at
//   5e4, 718 against 257 us at 1e6 (2-D: within 1.5x either way); k-nearest in the grid is a
//   scan (the kd-tree's is 2-300x faster).
// - 4 <= d <= autoKdMaxDimension (16): BruteForce below autoKdMinSize (512) vertices, then
//   KdTree. Speedup of the kd-tree over the scan, uniform points, radius Delta: 2.0x at 500
//   points and 8.2x at 16000 (6-D), 1.4x and 4.8x (12-D), 1.1x and 3.6x (16-D); at 1e6
//   points 10-11x (6-D) and 9-11x (12-D), radius Delta/2 36-45x, lattice points 60-320x.
//   k = 10 nearest: 9-10x at 6-D, but at 12-D no faster than the scan (0.9-1.3x).
// - otherwise (d > 16, or no grid for d <= 3 below autoKdMinSize) BruteForce.
// All switches happen once, inside add(); answers never depend on the backend.
//
// Continuous joints: on a roadmap whose metric has circle columns (Roadmap::metric()), distances
// are the torus's (bolt/util/l1.hpp). The grid and kd-tree backends are asked for q and for its
// copies shifted by one turn in each circle column whose radius ball crosses -pi or pi, and the
// union is filtered with that distance; k-nearest asks the plain kd-tree for k candidates and
// then for everything within the largest of their torus distances.
//
// Memory: the kd-tree backends read the roadmap's own coordinates (each call is given g) and
// keep only ids and splits: about 11 (6-D) to 14 (12-D) bytes per vertex (bolt_bench_memory).
//
// Thread safety: const members may be called from many threads while no thread calls add().
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "bolt/graph/roadmap.hpp"

namespace bolt
{
struct Neighbor
{
    double distance;
    VertexId id;
    bool operator<(const Neighbor &o) const { return distance < o.distance || (distance == o.distance && id < o.id); }
    bool operator==(const Neighbor &o) const { return distance == o.distance && id == o.id; }
};

enum class NearestBackend
{
    Auto,
    BruteForce,
    Grid,
    KdTree,
    KdTreeDynamic
};
const char *nearestBackendName(NearestBackend b);

namespace detail
{
class KdIndex;
}

struct NearestOptions
{
    /// Which structure answers queries; Auto applies the rule in the header comment. Forcing
    /// Grid where it cannot be built (d > 3, cell size <= 0, more than 2^22 cells) throws.
    NearestBackend backend = NearestBackend::Auto;
    /// Auto, d <= 3: the grid is replaced by the kd-tree once the index holds this many
    /// vertices. Default 50000.
    std::size_t autoGridMaxSize = 50000;
    /// Auto, 4 <= d <= autoKdMaxDimension: the scan is replaced by the kd-tree once the index
    /// holds this many vertices. Default 512.
    std::size_t autoKdMinSize = 512;
    /// Auto: the highest dimension given a kd-tree. Default 16 (the largest measured).
    std::size_t autoKdMaxDimension = 16;
    /// KdTree: vertices scanned before they become a tree block; the smallest block. Default 128.
    std::size_t kdTailSize = 128;
    /// Kd-tree backends: nanoflann's maximum leaf size. Default 16.
    std::size_t kdLeafSize = 16;
};

/// Vertices within L1 `radius` of q (inclusive), sorted by (distance, id); see above.
class NearestNeighbors
{
public:
    NearestNeighbors(std::vector<double> lower, std::vector<double> upper, double cellSize,
                     NearestOptions options = {});
    ~NearestNeighbors();
    NearestNeighbors(NearestNeighbors &&) noexcept;
    NearestNeighbors &operator=(NearestNeighbors &&) noexcept;

    /// Must be called for each vertex of the roadmap, in id order (v == size(); else throws).
    void add(const Roadmap &g, VertexId v);
    /// add() for every vertex of g not indexed yet, faster on big roadmaps (the kd-tree blocks
    /// are built once); the index ends as those add() calls would leave it.
    void addAll(const Roadmap &g);
    /// Every indexed vertex within L1 `radius` of q, sorted; g must hold the indexed vertices
    /// (it may hold more, e.g. temporary query vertices, which are not reported).
    std::vector<Neighbor> withinRadius(const Roadmap &g, const double *q, double radius) const;
    /// The k nearest (k may exceed the size), sorted.
    std::vector<Neighbor> nearestK(const Roadmap &g, const double *q, std::size_t k) const;
    std::size_t size() const { return count_; }
    /// The backend answering queries now (never Auto).
    NearestBackend backend() const { return active_; }

private:
    std::size_t cellIndex(const double *q) const;
    template <typename F>
    void gridCandidates(const double *q, double radius, F &&consider) const;
    void startKdTree(const Roadmap &g, NearestBackend kind);
    double slack(double radius) const;

    std::vector<double> lower_, upper_;
    double cell_;
    NearestOptions options_;
    NearestBackend active_ = NearestBackend::BruteForce;
    std::vector<std::size_t> cellsPerAxis_;
    std::vector<std::vector<VertexId>> buckets_;  // Grid only
    std::unique_ptr<detail::KdIndex> kd_;         // KdTree and KdTreeDynamic only
    double slackAbs_ = 0.0;
    std::size_t count_ = 0;
};

/// The neighbours within `radius` of p among `around`, a withinRadius answer (or any list of
/// distinct vertices): in withinRadius's (distance, id) order, its distances bit for bit. It is
/// withinRadius(g, p, radius) when `around` holds every vertex within `radius` of p, e.g. every
/// vertex within R of a centre c with d(p, c) + radius < R (one search for many nearby points:
/// the spanner's quality criterion asks for the Delta neighbourhoods of a sample's near samples).
std::vector<Neighbor> withinRadiusAmong(const Roadmap &g, const std::vector<Neighbor> &around, const double *p,
                                        double radius);

/// The one connect rule of Bolt's queries (bolt::solveQuery, the Bolt planner, the composite
/// planner): the neighbours within `radius` that `accept` takes, nearest first, at most `limit`;
/// when it takes none there, those among the `k` nearest that it takes (at most `limit`).
/// `near(radius, 0)` lists the neighbours within the radius, `near(radius, k)` the k nearest, both
/// sorted (NearestNeighbors::withinRadius / nearestK, or those plus vertices the index does not
/// hold). `accept(const Neighbor &)` may check the motion (eager) or only what is known (lazy).
template <typename Near, typename Accept>
std::vector<Neighbor> connectCandidates(Near &&near, double radius, std::size_t k, Accept &&accept,
                                        std::size_t limit = std::numeric_limits<std::size_t>::max())
{
    std::vector<Neighbor> out;
    for (int pass = 0; pass < 2 && out.empty(); ++pass)
        for (const Neighbor &nb : near(radius, pass == 0 ? std::size_t{0} : k))
        {
            if (out.size() >= limit)
                break;
            if (accept(nb))
                out.push_back(nb);
        }
    return out;
}
}  // namespace bolt
