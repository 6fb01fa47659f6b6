#pragma once
// Private to the graph module: the one A* of Bolt. Roadmap::shortestPath (the builder's stretch
// checks, bolt query and verify) and FrozenRoadmap::search (the Bolt planner's layered search
// with landmark bounds) are this search with their own neighbours and heuristic. (The landmarks'
// all-distances Dijkstra keeps its own loop over 8 bytes per vertex, with this open-list key.)
//
// Nodes are dense ids [0, n). Each has one record (g, h, predecessor, a stamp and the caller's
// `Via`: how the node was reached), so a relax touches one cache line. The records live as long
// as the engine and are reset by a generation stamp, not cleared: a search costs what it reaches,
// not n (Boost's astar_search initialises every vertex per call, which dominates on roadmaps of
// millions of vertices, NOTES.md). The stamp also holds the closed flag: a node is open in this
// search when stamp == generation, closed when stamp == generation + 1.
//
// The open list is a binary min-heap of one 128-bit key per entry: the bits of f (a double >= 0
// orders as its bit pattern), then those of h with the node in their low 32 bits. Among equal f
// the node nearest its goal (least h, the deepest) is expanded first: with the L1 metric many
// paths have one length (every monotone staircase between two points does), and breaking those
// ties towards the deeper node follows one of them instead of expanding the whole plateau of
// equal f. h's last 32 mantissa bits only break ties, then the node id. One integer compare per
// heap step instead of a tuple's three-way branches. Entries are not removed when a node is
// reached again by a shorter path; a popped entry whose f is not its node's current g + h is
// stale and skipped (lazy deletion).
//
// The heuristic must be consistent (h(u) <= w(u, v) + h(v)), so a node's g is final when it is
// popped. h = infinity marks a node as out of reach: it is closed without being opened.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace bolt::detail
{
/// An open-list entry: f's bits, then h's with the node in the low 32 bits (see above).
__extension__ typedef unsigned __int128 HeapKey;
inline std::uint64_t bitsOf(double x)
{
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}
/// f and h are >= 0 (lengths), so their bit patterns order as the numbers do.
inline HeapKey heapKey(double f, double h, std::uint32_t node)
{
    return (static_cast<HeapKey>(bitsOf(f)) << 64) | ((bitsOf(h) & ~std::uint64_t{0xffffffff}) | node);
}

/// A `Via` that records nothing (an empty base: no bytes in the node record).
struct NoVia
{
};

template <typename Via = NoVia>
class AStar
{
public:
    using Id = std::uint32_t;
    static constexpr Id kNone = std::numeric_limits<Id>::max();

    struct Node : Via
    {
        double g;             ///< the best path length found so far (final once closed)
        double h;             ///< the heuristic, computed when the node is first reached
        Id pred;              ///< the node it was reached from (itself for the start)
        std::uint32_t stamp;  ///< generation: open; generation + 1: closed; else not reached
    };

    /// Starts a search over node ids [0, n), n < 2^32 - 1: forgets every node of the last one.
    void begin(std::size_t n)
    {
        if (n >= kNone)
            throw std::invalid_argument("A*: too many search nodes (2^32)");
        if (nodes_.size() < n)
            nodes_.resize(n, Node{});
        generation_ += 2;
        if (generation_ == 0 || generation_ + 1 == 0)  // wrapped: forget every old stamp
        {
            for (Node &x : nodes_)
                x.stamp = 0;
            generation_ = 2;
        }
        heap_.clear();
        expanded_ = 0;
    }

    bool reached(Id v) const { return nodes_[v].stamp == generation_ || closed(v); }
    bool closed(Id v) const { return nodes_[v].stamp == generation_ + 1; }
    const Node &node(Id v) const { return nodes_[v]; }
    /// Asks the cache for v's record ahead of a relax(.., v, ..) (a hint: no effect on results).
    void prefetch(Id v) const { __builtin_prefetch(&nodes_[v], 1); }
    /// Nodes expanded (closed and their neighbours relaxed) since begin().
    std::size_t expanded() const { return expanded_; }

    /// The start: reached from itself with g = 0.
    void start(Id s, double h, const Via &via = Via{})
    {
        relax(s, s, 0.0, via, [h] { return h; });
    }

    /// Offers `to` the path through `from` of length g. `heuristic()` is called when `to` is
    /// first reached in this search (its h, kept); infinity closes it unopened.
    template <typename H>
    void relax(Id from, Id to, double g, const Via &via, H &&heuristic)
    {
        Node &x = nodes_[to];
        if (x.stamp == generation_ + 1 || (x.stamp == generation_ && g >= x.g))
            return;
        if (x.stamp != generation_)
        {
            x.h = heuristic();
            if (x.h == std::numeric_limits<double>::infinity())
            {
                x.stamp = generation_ + 1;
                return;
            }
            x.stamp = generation_;
        }
        x.g = g;
        x.pred = from;
        static_cast<Via &>(x) = via;
        heap_.push_back(heapKey(g + x.h, x.h, to));
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
    template <typename H>
    void relax(Id from, Id to, double g, H &&heuristic)
    {
        relax(from, to, g, Via{}, std::forward<H>(heuristic));
    }

    /// Expands open nodes, least f first, until `goal` is popped (true; it is left open, its g
    /// final), or no open node is left or the least f exceeds `bound` (false: no path within
    /// it; every path to the goal through the open nodes is at least f long). `expand(u)` is
    /// called for each node closed, and relaxes its neighbours. `goal` = kNone: run until no
    /// open node is left (Dijkstra when h = 0).
    template <typename Expand>
    bool run(Id goal, double bound, Expand &&expand)
    {
        while (!heap_.empty())
        {
            std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
            const HeapKey top = heap_.back();
            heap_.pop_back();
            const auto u = static_cast<Id>(top);
            Node &x = nodes_[u];
            if (x.stamp != generation_ || static_cast<std::uint64_t>(top >> 64) != bitsOf(x.g + x.h))
                continue;  // stale: closed, or reached by a shorter path since
            if (x.g + x.h > bound)
                return false;
            if (u == goal)
                return true;
            x.stamp = generation_ + 1;
            ++expanded_;
            expand(u);
        }
        return false;
    }

    /// Calls f(node) from `v` back to the start.
    template <typename F>
    void forEachBack(Id v, F &&f) const
    {
        for (;; v = nodes_[v].pred)
        {
            f(v);
            if (nodes_[v].pred == v)
                break;
        }
    }

private:
    std::vector<Node> nodes_;
    std::vector<HeapKey> heap_;
    std::uint32_t generation_ = 0;
    std::size_t expanded_ = 0;
};
}  // namespace bolt::detail
