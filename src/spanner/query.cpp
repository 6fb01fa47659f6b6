#include "bolt/spanner/query.hpp"

#include <chrono>

namespace bolt
{
namespace
{
std::vector<VertexId> visibleVertices(const Roadmap &g, const NearestNeighbors &nn, const CSpace &space,
                                      const double *q, const QueryOptions &o)
{
    std::vector<VertexId> out;
    for (const Neighbor &nb : connectCandidates(
             [&](double r, std::size_t k) { return k ? nn.nearestK(g, q, k) : nn.withinRadius(g, q, r); },
             o.connectRadius, o.fallbackK, [&](const Neighbor &nb) { return space.checkMotion(q, g.state(nb.id)); }))
        out.push_back(nb.id);
    return out;
}
}  // namespace

QueryResult solveQuery(Roadmap &g, const NearestNeighbors &nn, const CSpace &space, const double *start,
                       const double *goal, const QueryOptions &options)
{
    QueryResult r;
    if (!space.isValid(start))
    {
        r.failure = "start state is invalid";
        return r;
    }
    if (!space.isValid(goal))
    {
        r.failure = "goal state is invalid";
        return r;
    }
    const auto fromStart = visibleVertices(g, nn, space, start, options);
    const auto fromGoal = visibleVertices(g, nn, space, goal, options);
    if (fromStart.empty())
    {
        r.failure = "start sees no roadmap vertex";
        return r;
    }
    if (fromGoal.empty())
    {
        r.failure = "goal sees no roadmap vertex";
        return r;
    }
    const VertexId s = g.addVertex(start, VertexType::Query);
    const VertexId t = g.addVertex(goal, VertexType::Query);
    for (VertexId v : fromStart)
        g.addEdge(s, v);
    for (VertexId v : fromGoal)
        g.addEdge(t, v);
    if (space.checkMotion(start, goal))
        g.addEdge(s, t);
    const auto t0 = std::chrono::steady_clock::now();
    const PathResult p = g.shortestPath(s, t);
    r.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (p.found)
    {
        r.solved = true;
        r.rawLength = p.length;
        for (VertexId v : p.vertices)
        {
            r.path.emplace_back(g.state(v), g.state(v) + g.dimension());
            if (v != s && v != t)
                r.roadmapVertices.push_back(v);
        }
    }
    else
        r.failure = "start and goal are not connected in the roadmap";
    g.popVertex();
    g.popVertex();
    if (r.solved && options.smooth)
    {
        r.smoothed = shortcutPath(space, r.path);
        r.smoothedLength = pathLength(space, r.smoothed);
    }
    else
        r.smoothedLength = r.rawLength;
    return r;
}
}  // namespace bolt
