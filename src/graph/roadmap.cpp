#include "bolt/graph/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <boost/graph/adjacency_list.hpp>

namespace bolt
{
namespace
{
using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;
using BVertex = boost::graph_traits<BoostGraph>::vertex_descriptor;

}  // namespace

struct Roadmap::Impl
{
    BoostGraph g;
};

const char *vertexTypeName(VertexType t)
{
    switch (t)
    {
        case VertexType::Lattice:
            return "lattice";
        case VertexType::Coverage:
            return "coverage";
        case VertexType::Connectivity:
            return "connectivity";
        case VertexType::Interface:
            return "interface";
        case VertexType::Quality:
            return "quality";
        case VertexType::Query:
            return "query";
    }
    return "unknown";
}

Roadmap::Roadmap(std::size_t dimension) : dim_(dimension), impl_(std::make_unique<Impl>())
{
    if (dimension == 0)
        throw std::invalid_argument("Roadmap: dimension must be positive");
}
Roadmap::~Roadmap() = default;
Roadmap::Roadmap(const Roadmap &o)
    : dim_(o.dim_),
      states_(o.states_),
      types_(o.types_),
      impl_(std::make_unique<Impl>(*o.impl_)),
      parent_(o.parent_),
      componentsDirty_(o.componentsDirty_)
{
}
Roadmap &Roadmap::operator=(const Roadmap &o)
{
    if (this != &o)
    {
        Roadmap tmp(o);
        *this = std::move(tmp);
    }
    return *this;
}
Roadmap::Roadmap(Roadmap &&) noexcept = default;
Roadmap &Roadmap::operator=(Roadmap &&) noexcept = default;

std::size_t Roadmap::numEdges() const
{
    return boost::num_edges(impl_->g);
}

VertexId Roadmap::addVertex(const double *q, VertexType type)
{
    const auto id = static_cast<VertexId>(types_.size());
    states_.insert(states_.end(), q, q + dim_);
    types_.push_back(type);
    boost::add_vertex(impl_->g);
    parent_.push_back(id);
    return id;
}

void Roadmap::reserve(std::size_t vertices)
{
    states_.reserve(vertices * dim_);
    types_.reserve(vertices);
    parent_.reserve(vertices);
    impl_->g.m_vertices.reserve(vertices);
}

void Roadmap::popVertex()
{
    if (types_.empty())
        return;
    const auto v = static_cast<VertexId>(types_.size() - 1);
    const bool hadEdges = boost::degree(v, impl_->g) > 0;
    boost::clear_vertex(v, impl_->g);
    boost::remove_vertex(v, impl_->g);
    states_.resize(states_.size() - dim_);
    types_.pop_back();
    parent_.pop_back();
    if (hadEdges)
        componentsDirty_ = true;
}

double Roadmap::distance(VertexId a, VertexId b) const
{
    const double *p = state(a), *q = state(b);
    double s = 0.0;
    for (std::size_t i = 0; i < dim_; ++i)
        s += std::fabs(p[i] - q[i]);
    return s;
}

bool Roadmap::addEdge(VertexId u, VertexId v)
{
    if (u == v || hasEdge(u, v))
        return false;
    boost::add_edge(u, v, distance(u, v), impl_->g);
    if (!componentsDirty_)
        unite(u, v);
    return true;
}

void Roadmap::reserveDegrees(const std::vector<std::uint32_t> &degree)
{
    for (std::size_t v = 0; v < degree.size() && v < numVertices(); ++v)
        impl_->g.m_vertices[v].m_out_edges.reserve(degree[v]);
}

void Roadmap::addNewEdge(VertexId u, VertexId v)
{
    boost::add_edge(u, v, distance(u, v), impl_->g);
    if (!componentsDirty_)
        unite(u, v);
}

bool Roadmap::hasEdge(VertexId u, VertexId v) const
{
    // Scan the shorter adjacency list: roadmap degrees are small (a lattice vertex has at most
    // 2 d lattice edges), and a separate hash index of edges cost ~45 B per edge.
    if (boost::out_degree(u, impl_->g) > boost::out_degree(v, impl_->g))
        std::swap(u, v);
    for (auto [it, end] = boost::adjacent_vertices(u, impl_->g); it != end; ++it)
        if (static_cast<VertexId>(*it) == v)
            return true;
    return false;
}

bool Roadmap::removeEdge(VertexId u, VertexId v)
{
    if (!hasEdge(u, v))
        return false;
    boost::remove_edge(u, v, impl_->g);
    componentsDirty_ = true;
    return true;
}

bool Roadmap::removeEdgeKeepingComponents(VertexId u, VertexId v)
{
    if (!hasEdge(u, v))
        return false;
    boost::remove_edge(u, v, impl_->g);
    return true;
}

std::vector<VertexId> Roadmap::neighbors(VertexId v) const
{
    std::vector<VertexId> out;
    out.reserve(boost::degree(v, impl_->g));
    for (auto [it, end] = boost::adjacent_vertices(v, impl_->g); it != end; ++it)
        out.push_back(static_cast<VertexId>(*it));
    return out;
}

std::size_t Roadmap::degree(VertexId v) const
{
    return boost::degree(v, impl_->g);
}

std::vector<Edge> Roadmap::edgesInInsertionOrder() const
{
    // An undirected Boost adjacency_list keeps its edges in one list, appended on add_edge and
    // erased in place on remove_edge: iterating it gives the insertion order of the survivors.
    std::vector<Edge> out;
    out.reserve(numEdges());
    auto weight = boost::get(boost::edge_weight, impl_->g);
    for (auto [it, end] = boost::edges(impl_->g); it != end; ++it)
    {
        auto a = static_cast<VertexId>(boost::source(*it, impl_->g));
        auto b = static_cast<VertexId>(boost::target(*it, impl_->g));
        if (a > b)
            std::swap(a, b);
        out.push_back({a, b, weight[*it]});
    }
    return out;
}

std::vector<Edge> Roadmap::edges() const
{
    const std::vector<Edge> inserted = edgesInInsertionOrder();
    std::vector<Edge> out(inserted.size());
    const std::vector<std::size_t> order = sortedEdgeOrder(inserted, numVertices());
    for (std::size_t i = 0; i < order.size(); ++i)
        out[i] = inserted[order[i]];
    return out;
}

std::vector<std::size_t> sortedEdgeOrder(const std::vector<Edge> &edges, std::size_t numVertices)
{
    // Bucket by u (linear), then sort each bucket by v: buckets are a vertex's degree, small.
    std::vector<std::size_t> start(numVertices + 1, 0);
    for (const Edge &e : edges)
        ++start[e.u + 1];
    for (std::size_t v = 0; v < numVertices; ++v)
        start[v + 1] += start[v];
    std::vector<std::size_t> order(edges.size());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < edges.size(); ++i)
        order[next[edges[i].u]++] = i;
    for (std::size_t v = 0; v < numVertices; ++v)
        std::sort(order.begin() + static_cast<long>(start[v]), order.begin() + static_cast<long>(start[v + 1]),
                  [&](std::size_t a, std::size_t b) { return edges[a].v < edges[b].v; });
    return order;
}

VertexId Roadmap::find(VertexId a) const
{
    while (parent_[a] != a)
    {
        parent_[a] = parent_[parent_[a]];
        a = parent_[a];
    }
    return a;
}

void Roadmap::unite(VertexId a, VertexId b) const
{
    a = find(a);
    b = find(b);
    if (a == b)
        return;
    // Deterministic: the smaller id becomes the root.
    if (a < b)
        parent_[b] = a;
    else
        parent_[a] = b;
}

void Roadmap::recomputeComponents() const
{
    for (std::size_t i = 0; i < parent_.size(); ++i)
        parent_[i] = static_cast<VertexId>(i);
    for (auto [it, end] = boost::edges(impl_->g); it != end; ++it)
        unite(static_cast<VertexId>(boost::source(*it, impl_->g)), static_cast<VertexId>(boost::target(*it, impl_->g)));
    componentsDirty_ = false;
}

bool Roadmap::sameComponent(VertexId a, VertexId b) const
{
    if (componentsDirty_)
        recomputeComponents();
    return find(a) == find(b);
}

void Roadmap::settleComponents() const
{
    if (componentsDirty_)
        recomputeComponents();
    for (std::size_t i = 0; i < parent_.size(); ++i)
        find(static_cast<VertexId>(i));
}

bool Roadmap::sameComponentReadOnly(VertexId a, VertexId b) const
{
    while (parent_[a] != a)
        a = parent_[a];
    while (parent_[b] != b)
        b = parent_[b];
    return a == b;
}

std::size_t Roadmap::numComponents() const
{
    if (componentsDirty_)
        recomputeComponents();
    std::size_t n = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i)
        if (find(static_cast<VertexId>(i)) == i)
            ++n;
    return n;
}

std::vector<std::size_t> Roadmap::componentSizes() const
{
    if (componentsDirty_)
        recomputeComponents();
    std::vector<std::size_t> count(parent_.size(), 0);
    for (std::size_t i = 0; i < parent_.size(); ++i)
        ++count[find(static_cast<VertexId>(i))];
    std::vector<std::size_t> sizes;
    for (std::size_t c : count)
        if (c)
            sizes.push_back(c);
    std::sort(sizes.begin(), sizes.end(), std::greater<>());
    return sizes;
}

PathResult Roadmap::shortestPath(VertexId a, VertexId b, double bound) const
{
    PathResult result;
    if (a == b && bound >= 0)
    {
        result.found = true;
        result.length = 0.0;
        result.vertices = {a};
        return result;
    }
    if (a == b || !sameComponent(a, b) || distance(a, b) > bound)
        return result;
    // A* with the L1 heuristic (consistent: edges are straight L1 segments). Boost's
    // astar_search initialises every vertex on each call, which dominates on roadmaps of
    // millions of vertices (NOTES.md); this search touches only the vertices it reaches. Its
    // per-vertex buffers are per thread and reset by a generation stamp, not cleared.
    struct Scratch
    {
        std::vector<std::uint32_t> stamp;
        std::vector<double> dist;
        std::vector<VertexId> pred;
        std::vector<bool> closed;
        std::uint32_t generation = 0;
    };
    thread_local Scratch s;
    const std::size_t n = numVertices();
    if (s.stamp.size() < n)
    {
        s.stamp.resize(n, 0);
        s.dist.resize(n);
        s.pred.resize(n);
        s.closed.resize(n);
    }
    if (++s.generation == 0)  // wrapped: forget every old stamp
    {
        std::fill(s.stamp.begin(), s.stamp.end(), 0);
        s.generation = 1;
    }
    const std::uint32_t gen = s.generation;
    using Entry = std::pair<double, VertexId>;  // (f, vertex); min-heap, ties by id
    std::vector<Entry> heap;
    auto touch = [&](VertexId v, double d, VertexId p)
    {
        s.stamp[v] = gen;
        s.dist[v] = d;
        s.pred[v] = p;
        s.closed[v] = false;
    };
    touch(a, 0.0, a);
    heap.emplace_back(distance(a, b), a);
    const auto &graph = impl_->g;
    const auto weight = boost::get(boost::edge_weight, graph);
    while (!heap.empty())
    {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        const auto [f, u] = heap.back();
        heap.pop_back();
        if (s.closed[u] || f != s.dist[u] + distance(u, b))
            continue;  // a stale entry (its vertex was reached by a shorter path since)
        // Every path to the goal through the frontier is at least f long (the goal's f is its
        // path length), so once f exceeds the bound no path within it exists.
        if (f > bound)
            return result;
        if (u == b)
            break;
        s.closed[u] = true;
        for (auto [it, end] = boost::out_edges(u, graph); it != end; ++it)
        {
            const auto w = static_cast<VertexId>(boost::target(*it, graph));
            const double nd = s.dist[u] + weight[*it];
            if (s.stamp[w] != gen)
                touch(w, nd, u);
            else if (s.closed[w] || nd >= s.dist[w])
                continue;
            else
            {
                s.dist[w] = nd;
                s.pred[w] = u;
            }
            heap.emplace_back(nd + distance(w, b), w);
            std::push_heap(heap.begin(), heap.end(), std::greater<>());
        }
    }
    if (s.stamp[b] != gen || !(s.dist[b] <= bound))
        return result;
    result.found = true;
    result.length = s.dist[b];
    for (VertexId v = b;; v = s.pred[v])
    {
        result.vertices.push_back(v);
        if (v == a)
            break;
    }
    std::reverse(result.vertices.begin(), result.vertices.end());
    return result;
}
}  // namespace bolt
