#pragma once
// Queries on a composite roadmap: one roadmap per part of a robot (one per arm, each over its
// own joints and built with the other arms' links left out), searched as their implicit tensor
// product (Shome, Solovey, Dobson, Halperin and Bekris, "dRRT*: Scalable and informed
// asymptotically-optimal multi-robot motion planning", Autonomous Robots 2020; here the part
// roadmaps are Bolt roadmaps and the product is searched by A*, not sampled).
//
// A product vertex is one vertex per part (or the query's start or goal, per part). A product
// edge moves every part along one of its edges or lets it wait, all at once along the straight
// joint-space segment. Its L1 length is the sum of the parts' edge lengths (the metric is
// separable), so the product's shortest path with no conflict between the parts is the parts'
// own shortest paths, in any interleaving.
//
// Search: A* with lazy edge checks (Lazy Weighted A*, Cohen, Phillips and Likhachev, SoCS
// 2014): an open entry is a (vertex, parent) pair; when it is popped its product edge is checked
// in the full space (every pair of the robot, the arm-arm pairs being the ones the parts never
// saw); an invalid edge drops the entry and the vertex may still be reached another way.
// Heuristic: the sum of each part's exact roadmap distance to its goal, found on demand by a
// backward A* per part that is resumed when a distance it has not settled is asked for (Reverse
// Resumable A*, Silver, "Cooperative pathfinding", AIIDE 2005): consistent, and perfect while
// the parts do not meet.
//
// The straight start-goal motion is checked first (in the full space): when valid it is the
// answer, the L1 optimum. The part roadmaps are trusted: their vertices and edges are valid in their parts' spaces (the
// spaces they were built in). Start and goal join each part's roadmap through the visible
// vertices within the part's Delta (nearest first, at most `attachments`; when none is visible
// there, the visible ones among the `connectionK` nearest).
//
// Not thread-safe (buffers are kept in the object). Deterministic: no randomness.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/space/cspace.hpp"

namespace bolt
{
struct CompositePart
{
    const Roadmap *roadmap = nullptr;  ///< must outlive the planner
    const CSpace *space = nullptr;     ///< the part's own checker, dimension columns.size()
    /// The full space's column of each of the part's columns.
    std::vector<std::size_t> columns;
    double delta = 0;  ///< the part roadmap's Delta: the connection radius
};

struct CompositeOptions
{
    /// Visible vertices within Delta a start or goal joins per part, nearest first. Default 8.
    std::size_t attachments = 8;
    /// Nearest vertices tried when none is visible within Delta. Default 20.
    std::size_t connectionK = 20;
    /// Product vertices expanded before the search gives up. Default 200000.
    std::size_t maxExpansions = 200000;
    /// Greedy shortcutting of the path in the full space (spanner/query.hpp shortcutPath).
    bool smooth = true;
    /// Error text naming the field when a value is out of range, else empty.
    std::string validate() const;
};

struct CompositeStats
{
    double totalSeconds = 0;
    double connectSeconds = 0;    ///< attachments of start and goal in every part
    double heuristicSeconds = 0;  ///< the parts' backward searches until the start (later resumes count as search)
    double searchSeconds = 0;     ///< the product A*, its edge checks included
    double checkSeconds = 0;      ///< of which: product edge checks
    double smoothSeconds = 0;
    std::size_t expanded = 0;      ///< product vertices closed
    std::size_t checkedEdges = 0;  ///< product edges checked
    std::size_t invalidEdges = 0;  ///< of which invalid (the parts met)
};

struct CompositeResult
{
    bool solved = false;
    std::string failure;                       ///< why not, when !solved
    std::vector<std::vector<double>> rawPath;  ///< start, product vertices, goal
    std::vector<std::vector<double>> path;     ///< smoothed (rawPath when smoothing is off)
    double rawLength = 0, length = 0;
    CompositeStats stats;
};

class CompositePlanner
{
public:
    /// `full`: the whole robot's checker. Throws std::invalid_argument when a part is null,
    /// the parts' columns do not cover the full space's columns exactly once, a part's space
    /// or roadmap has another dimension, a delta is not positive or the options do not validate.
    CompositePlanner(const CSpace &full, std::vector<CompositePart> parts, CompositeOptions options = {});
    ~CompositePlanner();
    CompositePlanner(const CompositePlanner &) = delete;
    CompositePlanner &operator=(const CompositePlanner &) = delete;

    /// start and goal: full-space states. `seconds`: wall-time limit of the search.
    CompositeResult plan(const double *start, const double *goal, double seconds);

    /// Coverage test: every part's share of q sees (part space) a vertex within its Delta, and
    /// the full-space motion from q to one combination of those vertices (nearest first, at most
    /// `tries`) is valid.
    bool sees(const double *q, std::size_t tries = 9) const;

    std::size_t numParts() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
