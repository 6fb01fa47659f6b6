#pragma once
// The roadmap: vertices in one contiguous array of doubles (vertex id = row), an undirected
// weighted edge set on Boost.Graph (kept behind this header), connected components, and
// A* shortest paths with the L1 heuristic. Vertices are never removed; edges may be.
//
// Not thread-safe for writing; const members may be called from many threads only while no
// thread writes (shortestPath* keep per-call buffers).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "bolt/util/l1.hpp"
#include "bolt/util/union_find.hpp"

namespace bolt
{
using VertexId = std::uint32_t;

/// Why a vertex was added (stored in /roadmap/vertex_types).
enum class VertexType : std::uint8_t
{
    Lattice = 0,       ///< Bolt's lattice pre-sampling
    Coverage = 1,      ///< SPARS coverage criterion (no visible vertex within Delta)
    Connectivity = 2,  ///< joins two components
    Interface = 3,     ///< supports an interface that no direct edge could bridge
    Quality = 4,       ///< on a quality (spanner) path
    Query = 5          ///< temporary start/goal vertex of a query (never stored)
};
const char *vertexTypeName(VertexType t);
constexpr int kNumStoredVertexTypes = 5;

struct Edge
{
    VertexId u, v;  ///< u < v
    double weight;
};

struct PathResult
{
    bool found = false;
    double length = std::numeric_limits<double>::infinity();
    std::vector<VertexId> vertices;  ///< from start to goal, both included
};

class Roadmap
{
public:
    /// The plain L1 metric of this dimension.
    explicit Roadmap(std::size_t dimension);
    /// A metric with circle columns (continuous joints; bolt/util/l1.hpp).
    explicit Roadmap(L1Metric metric);
    ~Roadmap();
    Roadmap(const Roadmap &other);
    Roadmap &operator=(const Roadmap &other);
    Roadmap(Roadmap &&) noexcept;
    Roadmap &operator=(Roadmap &&) noexcept;

    std::size_t dimension() const { return dim_; }
    /// The metric of edge weights, the A* heuristic and the nearest-neighbour queries.
    const L1Metric &metric() const { return metric_; }
    std::size_t numVertices() const { return types_.size(); }
    std::size_t numEdges() const;

    VertexId addVertex(const double *q, VertexType type);
    /// Room for this many vertices (a roadmap read from a file).
    void reserve(std::size_t vertices);
    /// Removes the most recently added vertex and its edges (queries' temporary vertices).
    void popVertex();
    const double *state(VertexId v) const { return states_.data() + static_cast<std::size_t>(v) * dim_; }
    VertexType type(VertexId v) const { return types_[v]; }
    const std::vector<double> &states() const { return states_; }

    /// L1 distance between two vertices' states (the metric's).
    double distance(VertexId a, VertexId b) const;
    /// The metric's distance between two states of this dimension.
    double distance(const double *a, const double *b) const { return metric_.distance(a, b); }
    /// Adds u-v with the L1 length as weight; false when it exists already or u == v.
    bool addEdge(VertexId u, VertexId v);
    bool hasEdge(VertexId u, VertexId v) const;
    /// Bulk loading (a roadmap read from a file): room for each vertex's edges, and addEdge
    /// without the look-up, for edges known to be new (u != v, not present).
    void reserveDegrees(const std::vector<std::uint32_t> &degree);
    void addNewEdge(VertexId u, VertexId v);
    /// Removes u-v if present; components are recomputed lazily.
    bool removeEdge(VertexId u, VertexId v);
    /// Removes u-v if present and keeps the components as they are: the caller guarantees that
    /// u and v stay joined (another path), or puts u-v back before anything asks about
    /// components other than a search between u and v. Saves the O(V + E) recomputation that
    /// removeEdge makes the next component query pay (the spanner's edge clearing removes
    /// edges only on those terms).
    bool removeEdgeKeepingComponents(VertexId u, VertexId v);
    /// Neighbours of v in insertion order.
    std::vector<VertexId> neighbors(VertexId v) const;
    /// The same without a copy: [first, second) in the roadmap's own storage, valid until the next
    /// write (bolt/graph/boost_graph.hpp iterates it).
    std::pair<const VertexId *, const VertexId *> neighborRange(VertexId v) const;
    std::size_t degree(VertexId v) const;
    /// Every edge once, u < v, sorted by (u, v).
    std::vector<Edge> edges() const;
    /// Appends u's edges to vertices above it, (u, w) for w > u sorted by w: edges() one vertex
    /// at a time, for writers that stream a big roadmap instead of holding a sorted copy.
    void appendSortedEdgesOf(VertexId u, std::vector<Edge> &out) const;
    /// Every edge once, u < v, in an insertion order: adding them in this order to a roadmap
    /// with the same vertices gives every vertex the same neighbour order (neighbors() lists
    /// edges in insertion order and removals keep the order of the rest), so a restored roadmap
    /// makes the same decisions. It is the order the surviving edges were added in, or one
    /// equivalent to it (the roadmap keeps only each vertex's order; see roadmap.cpp).
    std::vector<Edge> edgesInInsertionOrder() const;
    /// For each edge in edges() order, its position in edgesInInsertionOrder(), without either
    /// list (8 bytes per edge): what checkpoints store as edge_rank.
    std::vector<std::uint64_t> insertionRanks() const;

    bool sameComponent(VertexId a, VertexId b) const;
    std::size_t numComponents() const;
    /// The number of vertices of each connected component, largest first.
    std::vector<std::size_t> componentSizes() const;
    /// For each vertex, the number of vertices of its connected component.
    std::vector<std::size_t> componentSizeOfEach() const;
    /// Settles the lazily kept components (recomputed after removals, paths compressed) so
    /// that sameComponentReadOnly may then be called from many threads while nobody writes.
    void settleComponents() const;
    /// sameComponent without writes; only valid after settleComponents() and before any write.
    bool sameComponentReadOnly(VertexId a, VertexId b) const;

    /// A* from a to b (L1 heuristic, admissible since edges are straight L1 segments).
    /// When the shortest path is longer than `bound` the search may stop early and report
    /// not found.
    PathResult shortestPath(VertexId a, VertexId b, double bound = std::numeric_limits<double>::infinity()) const;
    double shortestPathLength(VertexId a, VertexId b, double bound = std::numeric_limits<double>::infinity()) const
    {
        return shortestPath(a, b, bound).length;
    }

private:
    void recomputeComponents() const;
    /// Per vertex id: the size of the component it is the root of (0 for a non-root).
    std::vector<std::size_t> rootCounts() const;

    struct Impl;
    std::size_t dim_;
    L1Metric metric_;
    std::vector<double> states_;
    std::vector<VertexType> types_;
    std::unique_ptr<Impl> impl_;
    // the components; rebuilt from the graph after an edge removal
    mutable UnionFind components_;
    mutable bool componentsDirty_ = false;
};
}  // namespace bolt
