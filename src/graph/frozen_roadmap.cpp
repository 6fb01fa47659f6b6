#include "bolt/graph/frozen_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace bolt
{
FrozenRoadmap::FrozenRoadmap(const Roadmap &g)
    : dim_(g.dimension()), baseVertices_(g.numVertices()), states_(g.states())
{
    const std::vector<Edge> edges = g.edges();
    baseEdges_ = edges.size();
    if (baseVertices_ >= std::numeric_limits<VertexId>::max() || baseEdges_ >= kNoEdge)
        throw std::invalid_argument("FrozenRoadmap: too many vertices or edges");
    offsets_.assign(baseVertices_ + 1, 0);
    for (const Edge &e : edges)
    {
        ++offsets_[e.u + 1];
        ++offsets_[e.v + 1];
    }
    for (std::size_t v = 0; v < baseVertices_; ++v)
        offsets_[v + 1] += offsets_[v];
    targets_.resize(2 * baseEdges_);
    edgeIds_.resize(2 * baseEdges_);
    std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
        const Edge &e = edges[k];
        edgeU_.push_back(e.u);
        edgeV_.push_back(e.v);
        edgeW_.push_back(e.weight);
        targets_[fill[e.u]] = e.v;
        edgeIds_[fill[e.u]++] = static_cast<EdgeId>(k);
        targets_[fill[e.v]] = e.u;
        edgeIds_[fill[e.v]++] = static_cast<EdgeId>(k);
    }
    checkE_.assign(baseEdges_, Check::Unknown);
    checkV_.assign(baseVertices_, Check::Unknown);
    extra_.resize(baseVertices_);
}

double FrozenRoadmap::distance(const double *a, const double *b) const
{
    double s = 0;
    for (std::size_t i = 0; i < dim_; ++i)
        s += std::fabs(a[i] - b[i]);
    return s;
}

VertexId FrozenRoadmap::addVertex(const double *q)
{
    const auto v = static_cast<VertexId>(numVertices());
    states_.insert(states_.end(), q, q + dim_);
    checkV_.push_back(Check::Unknown);
    extra_.emplace_back();
    return v;
}

EdgeId FrozenRoadmap::addEdge(VertexId u, VertexId v)
{
    const auto e = static_cast<EdgeId>(numEdges());
    edgeU_.push_back(std::min(u, v));
    edgeV_.push_back(std::max(u, v));
    edgeW_.push_back(distance(state(u), state(v)));
    checkE_.push_back(Check::Unknown);
    extra_[u].emplace_back(v, e);
    extra_[v].emplace_back(u, e);
    return e;
}

void FrozenRoadmap::reset()
{
    states_.resize(baseVertices_ * dim_);
    edgeU_.resize(baseEdges_);
    edgeV_.resize(baseEdges_);
    edgeW_.resize(baseEdges_);
    checkE_.assign(baseEdges_, Check::Unknown);
    checkV_.assign(baseVertices_, Check::Unknown);
    extra_.resize(baseVertices_);
    for (auto &x : extra_)
        x.clear();
}

void FrozenRoadmap::truncate(std::size_t vertices, std::size_t edges)
{
    vertices = std::max(vertices, baseVertices_);
    edges = std::max(edges, baseEdges_);
    for (std::size_t e = edges; e < numEdges(); ++e)
        for (VertexId v : {edgeU_[e], edgeV_[e]})
            if (v < vertices)
                while (!extra_[v].empty() && extra_[v].back().second >= edges)
                    extra_[v].pop_back();  // overlay edges are appended in id order
    if (vertices < numVertices())
    {
        states_.resize(vertices * dim_);
        checkV_.resize(vertices);
        extra_.resize(vertices);
    }
    if (edges < numEdges())
    {
        edgeU_.resize(edges);
        edgeV_.resize(edges);
        edgeW_.resize(edges);
        checkE_.resize(edges);
    }
}

TaskPath FrozenRoadmap::search(const std::vector<std::vector<double>> &waypoints,
                               const std::vector<WaypointLinks> &links)
{
    TaskPath result;
    if (waypoints.size() < 2 || links.size() != waypoints.size())
        throw std::invalid_argument("FrozenRoadmap::search: needs >= 2 waypoints, one link list each");
    const std::size_t K = waypoints.size() - 1;  // layers
    const std::size_t N = numVertices();
    const std::size_t n = N + waypoints.size();  // nodes per layer
    // chain[j]: straight L1 length from w_j through w_{j+1} ... to w_K
    std::vector<double> chain(K + 1, 0.0);
    for (std::size_t j = K; j-- > 0;)
        chain[j] = distance(waypoints[j].data(), waypoints[j + 1].data()) + chain[j + 1];
    Scratch &s = scratch_;
    // graph vertex -> the attachments that reach it, sorted by vertex
    s.reverse.clear();
    for (std::size_t j = 0; j < links.size(); ++j)
        for (std::size_t k = 0; k < links[j].attachments.size(); ++k)
            if (links[j].attachments[k].check != Check::Invalid)
                s.reverse.emplace_back(links[j].attachments[k].vertex, j, k);
    std::sort(s.reverse.begin(), s.reverse.end());

    auto pointOf = [&](std::size_t local) -> const double *
    { return local < N ? state(static_cast<VertexId>(local)) : waypoints[local - N].data(); };
    auto heuristic = [&](std::size_t layer, std::size_t local)
    { return distance(pointOf(local), waypoints[layer + 1].data()) + chain[layer + 1]; };
    // The node of waypoint j entered from layer j - 1: the start of layer j, or the goal.
    auto waypointLayer = [&](std::size_t j) { return j < K ? j : K - 1; };
    auto waypointNode = [&](std::size_t j) { return waypointLayer(j) * n + N + j; };
    const std::size_t startNode = N, goalNode = waypointNode(K);

    const std::size_t total = K * n;
    if (s.nodes.size() < total)
        s.nodes.resize(total);
    if (++s.generation == 0)
    {
        for (Scratch::Node &x : s.nodes)
            x.stamp = 0;
        s.generation = 1;
    }
    const std::uint32_t gen = s.generation;
    // (f, h, node): min-heap on f; among equal f the node nearest its goal (largest g) first,
    // then by node id. With the L1 metric many paths have the same length (every monotone
    // staircase between two points does), and breaking those ties towards the deeper node makes
    // A* follow one of them instead of expanding the whole plateau of equal f.
    auto &heap = s.heap;
    heap.clear();
    // `to` is node layer * n + local; both parts are passed in. A node's search data is one
    // record, so a relax touches one cache line of it instead of six arrays, and its heuristic
    // is computed once per search.
    auto relax = [&](std::size_t from, std::size_t toLayer, std::size_t toLocal, double nd, EdgeId e, long link)
    {
        const std::size_t to = toLayer * n + toLocal;
        Scratch::Node &x = s.nodes[to];
        if (x.stamp == gen && (x.closed || nd >= x.dist))
            return;
        if (x.stamp != gen)
        {
            x.stamp = gen;
            x.h = heuristic(toLayer, toLocal);
        }
        x.dist = nd;
        x.pred = from;
        x.predEdge = e;
        x.predLink = link;
        x.closed = false;
        heap.emplace_back(nd + x.h, x.h, to);
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
    };
    {
        Scratch::Node &x = s.nodes[startNode];
        x.stamp = gen;
        x.h = heuristic(0, N);
        x.dist = 0;
        x.pred = startNode;
        x.predEdge = kNoEdge;
        x.predLink = -1;
        x.closed = false;
        heap.emplace_back(x.h, x.h, startNode);
    }
    bool reached = false;
    while (!heap.empty())
    {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        const double f = std::get<0>(heap.back());
        const std::size_t u = std::get<2>(heap.back());
        heap.pop_back();
        Scratch::Node &xu = s.nodes[u];
        if (xu.closed || f != xu.dist + xu.h)
            continue;  // stale
        if (u == goalNode)
        {
            reached = true;
            break;
        }
        xu.closed = true;
        ++result.expanded;
        const std::size_t layer = u / n, local = u - layer * n;
        const double du = xu.dist;
        if (local >= N)
        {
            // the start of this layer: waypoint `layer`
            const std::size_t j = local - N;
            const auto &att = links[j].attachments;
            for (std::size_t k = 0; k < att.size(); ++k)
                if (att[k].check != Check::Invalid && checkV_[att[k].vertex] != Check::Invalid)
                    relax(u, layer, att[k].vertex, du + att[k].length, kNoEdge, static_cast<long>((j << 32) | k));
            if (links[j].next != Check::Invalid)
                relax(u, waypointLayer(j + 1), N + j + 1,
                      du + distance(waypoints[j].data(), waypoints[j + 1].data()), kNoEdge, -2);
            continue;
        }
        const auto v = static_cast<VertexId>(local);
        forEachEdge(v,
                    [&](VertexId w, EdgeId e)
                    {
                        if (checkE_[e] != Check::Invalid && checkV_[w] != Check::Invalid)
                            relax(u, layer, w, du + edgeW_[e], e, -1);
                    });
        auto it =
            std::lower_bound(s.reverse.begin(), s.reverse.end(), std::make_tuple(v, std::size_t{0}, std::size_t{0}));
        for (; it != s.reverse.end() && std::get<0>(*it) == v; ++it)
        {
            const auto [vv, j, k] = *it;
            if (j == layer + 1)
                relax(u, waypointLayer(j), N + j, du + links[j].attachments[k].length, kNoEdge,
                      static_cast<long>((j << 32) | k));
        }
    }
    if (!reached)
        return result;
    result.found = true;
    result.length = s.nodes[goalNode].dist;
    for (std::size_t x = goalNode;; x = s.nodes[x].pred)
    {
        TaskPathStep st;
        st.layer = x / n;
        const std::size_t local = x % n;
        st.isWaypoint = local >= N;
        st.index = st.isWaypoint ? local - N : local;
        st.edge = s.nodes[x].predEdge;
        const long link = s.nodes[x].predLink;
        st.direct = link == -2;
        if (link >= 0)
        {
            st.linkWaypoint = link >> 32;
            st.linkIndex = static_cast<std::size_t>(link & 0xffffffffL);
        }
        result.steps.push_back(st);
        if (x == startNode)
            break;
    }
    std::reverse(result.steps.begin(), result.steps.end());
    return result;
}
}  // namespace bolt
