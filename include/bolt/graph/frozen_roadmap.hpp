#pragma once
// A roadmap frozen for queries: the stored graph as compressed sparse rows (offsets, targets,
// edge ids; built once), plus an overlay of vertices and edges added later (the Bolt planner's
// repair samples), a per-edge and per-vertex check state for lazy validation, and a layered A*
// for multi-step tasks.
//
// Multi-step tasks (Coleman & Correll, "Sparser Sparse Roadmaps": one copy of the roadmap per
// discrete step): a search over waypoints w_0 (start), w_1 ... w_{K-1} (mode switches, the via
// points), w_K (goal) runs on K layers, each a copy of the graph. Layer l joins w_l to w_{l+1};
// the only way from layer l to layer l+1 is through w_{l+1}. The layers are virtual (search
// nodes are (layer, vertex) pairs), so no copy is made. Every layer shares the edge and vertex
// check states: the steps share one environment here (a step whose collision geometry differs,
// e.g. a grasped object, would need per-layer checks; not needed for via points).
//
// Waypoints are not graph vertices: a search gets, for each waypoint, its attachments (graph
// vertices it may reach by a straight motion, with the L1 length and the motion's check state)
// and the check state of the straight motion to the next waypoint. Like edges, attachments are
// used unless Invalid, so they too can be validated lazily.
//
// Vertex ids are the stored roadmap's, in and out (overlay vertices follow them). Inside, the
// stored vertices may be laid out in another order (VertexOrder::Spatial): a search is bound by
// memory latency, one neighbour's record, checks, state, adjacency and landmark row after
// another, and a layout that keeps vertices near in the joint space near in memory lets those
// loads share cache lines and pages. Searches give the same lengths in either layout; among
// paths of exactly equal length they may pick another.
//
// Not thread-safe: the search keeps its buffers in the object.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "bolt/graph/roadmap.hpp"

namespace bolt
{
using EdgeId = std::uint32_t;

/// Lazy validation state of an edge or a vertex against the current environment.
enum class Check : std::uint8_t
{
    Unknown = 0,
    Valid = 1,
    Invalid = 2
};

struct Attachment
{
    VertexId vertex;
    double length;  ///< L1 length of the motion
    Check check = Check::Unknown;
};

struct WaypointLinks
{
    std::vector<Attachment> attachments;
    Check next = Check::Unknown;  ///< the straight motion to the next waypoint
};

/// One element of a task path: a graph vertex or a waypoint, and how it was reached.
struct TaskPathStep
{
    bool isWaypoint = false;
    std::size_t index = 0;  ///< vertex id, or waypoint index
    std::size_t layer = 0;  ///< the step (0 ... K-1) this element belongs to; a via point w_l
                            ///< (0 < l < K) is listed once, with layer l (it starts that step)
    /// Edge from the previous element when both are graph vertices, else kNoEdge.
    EdgeId edge = std::numeric_limits<EdgeId>::max();
    /// Reached from the previous element through links[linkWaypoint].attachments[linkIndex]
    /// (a waypoint to or from a vertex); -1 when not.
    long linkWaypoint = -1;
    std::size_t linkIndex = 0;
    /// Reached by the straight motion from the previous waypoint (links[index - 1].next).
    bool direct = false;
};
constexpr EdgeId kNoEdge = std::numeric_limits<EdgeId>::max();

struct TaskPath
{
    bool found = false;
    double length = std::numeric_limits<double>::infinity();
    std::vector<TaskPathStep> steps;  ///< from w_0 to w_K
    std::size_t expanded = 0;         ///< search nodes expanded (closed), found or not
};

/// How FrozenRoadmap lays out the stored vertices in memory (ids are the roadmap's either way).
enum class VertexOrder
{
    Stored,  ///< the roadmap's order
    /// Leaves of a k-d split of the states (median of the widest coordinate, ties by id, down to
    /// a few vertices), left to right: vertices near in the joint space are near in memory.
    Spatial
};

class FrozenRoadmap
{
public:
    explicit FrozenRoadmap(const Roadmap &g, VertexOrder order = VertexOrder::Spatial);
    ~FrozenRoadmap();
    FrozenRoadmap(FrozenRoadmap &&) noexcept;
    FrozenRoadmap &operator=(FrozenRoadmap &&) noexcept;

    std::size_t dimension() const { return dim_; }
    std::size_t numVertices() const { return checkV_.size(); }
    std::size_t numBaseVertices() const { return baseVertices_; }
    std::size_t numEdges() const { return edgeU_.size(); }
    std::size_t numBaseEdges() const { return baseEdges_; }
    const double *state(VertexId v) const { return at(in(v)); }
    double distance(const double *a, const double *b) const;
    /// The stored vertices' ids in the order they are laid out in memory (see VertexOrder).
    std::vector<VertexId> layout() const;
    /// The roadmap's metric (circle columns of continuous joints included).
    const L1Metric &metric() const { return metric_; }

    /// Overlay: a vertex (state copied) and an edge with its L1 length. Overlay edges start Unknown.
    VertexId addVertex(const double *q);
    EdgeId addEdge(VertexId u, VertexId v);
    /// Drops every overlay vertex and edge and sets every check back to Unknown.
    void reset();
    /// Sets the check of every stored vertex and edge to `c` (one pass over each array: a
    /// trusted roadmap's Valid for every query of a planner, without a call per vertex).
    void setStoredChecks(Check c);
    /// Drops the overlay vertices with ids >= `vertices` and the overlay edges with ids >= `edges`
    /// (both at least the stored counts; every dropped vertex's edges must be dropped too).
    void truncate(std::size_t vertices, std::size_t edges);

    VertexId edgeSource(EdgeId e) const { return edgeU_[e]; }
    VertexId edgeTarget(EdgeId e) const { return edgeV_[e]; }
    double edgeWeight(EdgeId e) const { return edgeW_[e]; }
    Check edgeCheck(EdgeId e) const { return checkE_[e]; }
    void setEdgeCheck(EdgeId e, Check c) { checkE_[e] = c; }
    Check vertexCheck(VertexId v) const { return checkV_[in(v)]; }
    void setVertexCheck(VertexId v, Check c) { checkV_[in(v)] = c; }

    /// Calls f(neighbour, edge id) or f(neighbour, edge id, L1 length) for every edge of v
    /// (stored, then overlay), whatever its check.
    template <typename F>
    void forEachEdge(VertexId v, F &&f) const
    {
        auto call = [&](VertexId w, EdgeId e, double weight)
        {
            if constexpr (std::is_invocable_v<F &, VertexId, EdgeId, double>)
                f(w, e, weight);
            else
                f(w, e);
        };
        forEachEdgeAt(in(v), [&](VertexId w, EdgeId e, double weight) { call(out(w), e, weight); });
    }

    /// Landmark lower bounds for A* (ALT: Goldberg & Harrelson, "Computing the shortest path: A*
    /// search meets graph theory", SODA 2005): the stored graph's distances from `count`
    /// landmarks chosen farthest-first (count Dijkstra runs; count doubles per vertex). By the
    /// triangle inequality |d(l, v) - d(l, b)| <= d(v, b) in the stored graph, and removing edges
    /// or vertices (Invalid) only makes paths longer, so the bound stays a consistent heuristic
    /// under lazy invalidation; it also shows at once that two components do not meet. Searches
    /// use it only while there is no overlay vertex or edge (an overlay edge may be a shortcut the
    /// stored distances do not know). 0 turns it off.
    /// `perSearch`: the landmarks a search uses (chosen per query, see search()).
    void buildLandmarks(std::size_t count, std::size_t perSearch = 2);
    std::size_t numLandmarks() const { return landmarks_; }
    const std::vector<VertexId> &landmarkVertices() const { return landmarkVertices_; }

    /// Layered A* from w_0 to w_K over edges and vertices not Invalid. Heuristic (consistent):
    /// the L1 distance to the layer's next waypoint, raised to the landmark bound to its
    /// attachments where there are landmarks, plus the straight chain of the remaining ones.
    /// `waypoints` holds K + 1 >= 2 states, `links` one entry per waypoint (the last one's
    /// `next` is ignored). Attachments, `next` motions, edges and vertices that are Invalid are
    /// not used.
    /// `weight` >= 1 inflates the heuristic (weighted A*, Pohl 1970), and nodes are not reopened:
    /// the path found is at most `weight` times the shortest (Likhachev, Gordon & Thrun, "ARA*:
    /// Anytime A* with provable bounds on sub-optimality", NIPS 2003: the bound holds without
    /// re-expansions for a consistent heuristic), for far fewer expansions. 1: the shortest.
    TaskPath search(const std::vector<std::vector<double>> &waypoints, const std::vector<WaypointLinks> &links,
                    double weight = 1.0);

private:
    std::size_t dim_;
    L1Metric metric_;
    std::size_t baseVertices_, baseEdges_;
    /// The layout: inner_[id] is a stored vertex's place, outer_[place] its id (both empty for
    /// VertexOrder::Stored). Overlay vertices are at their id. Everything below that is per
    /// vertex (states, checks, CSR rows and targets, overlay lists, landmark rows) is by place;
    /// edgeU_ and edgeV_ hold ids.
    std::vector<VertexId> inner_, outer_;
    VertexId in(VertexId v) const { return v < inner_.size() ? inner_[v] : v; }
    VertexId out(VertexId i) const { return i < outer_.size() ? outer_[i] : i; }
    const double *at(VertexId i) const { return states_.data() + static_cast<std::size_t>(i) * dim_; }
    /// forEachEdge by place: f(neighbour's place, edge id, L1 length).
    template <typename F>
    void forEachEdgeAt(VertexId i, F &&f) const
    {
        if (i < baseVertices_)
            for (std::size_t k = offsets_[i]; k < offsets_[i + 1]; ++k)
                f(slots_[k].target, slots_[k].edge, slots_[k].weight);
        if (edgeU_.size() != baseEdges_)  // an overlay: not the per-vertex list's cache line otherwise
            for (const auto &[w, e] : extra_[i])
                f(w, e, edgeW_[e]);
    }
    std::vector<double> states_;
    std::vector<std::size_t> offsets_;
    /// One CSR entry: a search reads the neighbour, the edge and its length from one place.
    struct Slot
    {
        VertexId target;
        EdgeId edge;
        double weight;
    };
    std::vector<Slot> slots_;
    std::vector<VertexId> edgeU_, edgeV_;
    std::vector<double> edgeW_;
    std::vector<Check> checkE_, checkV_;
    std::vector<std::vector<std::pair<VertexId, EdgeId>>> extra_;
    std::size_t landmarks_ = 0, landmarksPerSearch_ = 2;
    std::vector<double> landmarkDist_;  ///< [vertex][landmark], stored graph; inf: not reached
    std::vector<VertexId> landmarkVertices_;

    /// Dijkstra over the stored graph (every edge, whatever its check); by place.
    std::vector<double> baseDistancesFrom(VertexId source) const;

    /// The search's buffers (the A* engine's node records, see the .cpp), kept between searches.
    struct Scratch;
    std::unique_ptr<Scratch> scratch_;
};
}  // namespace bolt
