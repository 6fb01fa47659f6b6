#pragma once
// Roadmap queries: start and goal are joined to the roadmap vertices they can see (those
// within Delta, nearest first; when none is visible there, the `fallbackK` nearest), then
// A* (L1 heuristic) runs on the roadmap. Failure is a value, never an exit.
#include <string>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/space/shortcut.hpp"

namespace bolt
{
struct QueryOptions
{
    double connectRadius = 0;    ///< usually Delta
    std::size_t fallbackK = 20;  ///< nearest vertices tried when none is visible within the radius
    bool smooth = true;          ///< also compute the shortcut-smoothed path
};

struct QueryResult
{
    bool solved = false;
    std::string failure;  ///< why not, when !solved
    double rawLength = 0;
    double smoothedLength = 0;
    double searchSeconds = 0;  ///< A* time only
    std::vector<VertexId> roadmapVertices;
    std::vector<std::vector<double>> path;      ///< start, roadmap states, goal
    std::vector<std::vector<double>> smoothed;  ///< after greedy shortcutting (space/shortcut.hpp)
};

/// g is modified during the call (temporary vertices) and restored before it returns.
QueryResult solveQuery(Roadmap &g, const NearestNeighbors &nn, const CSpace &space, const double *start,
                       const double *goal, const QueryOptions &options);
}  // namespace bolt
