#include "bolt/graph/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "bolt/util/l1.hpp"
#include "internal/adjacency.hpp"
#include "internal/astar.hpp"

namespace bolt
{
struct Roadmap::Impl
{
    detail::Adjacency adj;
    std::size_t edges = 0;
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

Roadmap::Roadmap(std::size_t dimension) : Roadmap(L1Metric(dimension)) {}
Roadmap::Roadmap(L1Metric metric)
    : dim_(metric.dimension()), metric_(std::move(metric)), impl_(std::make_unique<Impl>())
{
    if (dim_ == 0)
        throw std::invalid_argument("Roadmap: dimension must be positive");
}
Roadmap::~Roadmap() = default;
Roadmap::Roadmap(const Roadmap &o)
    : dim_(o.dim_),
      metric_(o.metric_),
      states_(o.states_),
      types_(o.types_),
      impl_(std::make_unique<Impl>(*o.impl_)),
      components_(o.components_),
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
    return impl_->edges;
}

VertexId Roadmap::addVertex(const double *q, VertexType type)
{
    const auto id = static_cast<VertexId>(types_.size());
    states_.insert(states_.end(), q, q + dim_);
    types_.push_back(type);
    impl_->adj.addVertex();
    components_.add();
    return id;
}

void Roadmap::reserve(std::size_t vertices)
{
    states_.reserve(vertices * dim_);
    types_.reserve(vertices);
    components_.reserve(vertices);
    impl_->adj.reserveVertices(vertices);
}

void Roadmap::popVertex()
{
    if (types_.empty())
        return;
    const auto v = static_cast<VertexId>(types_.size() - 1);
    auto &adj = impl_->adj;
    const bool hadEdges = adj.degree(v) > 0;
    const std::uint32_t *nb = adj.neighbors(v);
    for (std::uint32_t i = 0; i < adj.degree(v); ++i)
        adj.erase(nb[i], v);
    impl_->edges -= adj.degree(v);
    adj.popVertex();
    states_.resize(states_.size() - dim_);
    types_.pop_back();
    components_.pop();
    if (hadEdges)
        componentsDirty_ = true;
}

double Roadmap::distance(VertexId a, VertexId b) const
{
    return metric_.distance(state(a), state(b));
}

bool Roadmap::addEdge(VertexId u, VertexId v)
{
    if (u == v || hasEdge(u, v))
        return false;
    addNewEdge(u, v);
    return true;
}

void Roadmap::reserveDegrees(const std::vector<std::uint32_t> &degree)
{
    for (std::size_t v = 0; v < degree.size() && v < numVertices(); ++v)
        impl_->adj.reserve(static_cast<std::uint32_t>(v), degree[v]);
}

void Roadmap::addNewEdge(VertexId u, VertexId v)
{
    impl_->adj.append(u, v);
    impl_->adj.append(v, u);
    ++impl_->edges;
    if (!componentsDirty_)
        components_.unite(u, v);
}

bool Roadmap::hasEdge(VertexId u, VertexId v) const
{
    // Scan the shorter adjacency list: roadmap degrees are small (a lattice vertex has at most
    // 2 d lattice edges), and a separate hash index of edges cost ~45 B per edge.
    const auto &adj = impl_->adj;
    if (adj.degree(u) > adj.degree(v))
        std::swap(u, v);
    const std::uint32_t *nb = adj.neighbors(u);
    return std::find(nb, nb + adj.degree(u), v) != nb + adj.degree(u);
}

bool Roadmap::removeEdge(VertexId u, VertexId v)
{
    if (!removeEdgeKeepingComponents(u, v))
        return false;
    componentsDirty_ = true;
    return true;
}

bool Roadmap::removeEdgeKeepingComponents(VertexId u, VertexId v)
{
    if (u == v || !impl_->adj.erase(u, v))
        return false;
    impl_->adj.erase(v, u);
    --impl_->edges;
    return true;
}

std::vector<VertexId> Roadmap::neighbors(VertexId v) const
{
    const std::uint32_t *nb = impl_->adj.neighbors(v);
    return std::vector<VertexId>(nb, nb + impl_->adj.degree(v));
}

std::pair<const VertexId *, const VertexId *> Roadmap::neighborRange(VertexId v) const
{
    const std::uint32_t *nb = impl_->adj.neighbors(v);
    return {nb, nb + impl_->adj.degree(v)};
}

std::size_t Roadmap::degree(VertexId v) const
{
    return impl_->adj.degree(v);
}

namespace
{
/// Calls emit(u, w) for every edge once, in an order in which every edge comes after the edges
/// before it in both its ends' lists, so adding the edges in this order rebuilds every list
/// exactly (the adjacency keeps no global edge order, only each vertex's insertion order). An
/// edge is emitted when it is first in both lists of what is not emitted yet; the true insertion
/// order shows such an edge always exists. A vertex is looked at again only when one of its
/// edges was just emitted: O(V + E) time, 8 bytes per vertex.
/// Number of u's neighbours w with u < w < v: the rank of edge (u, v) among u's edges as
/// Roadmap::appendSortedEdgesOf lists them.
std::size_t upperRank(const detail::Adjacency &adj, VertexId u, VertexId v)
{
    const std::uint32_t *nb = adj.neighbors(u);
    std::size_t r = 0;
    for (std::uint32_t i = 0; i < adj.degree(u); ++i)
        r += nb[i] > u && nb[i] < v;
    return r;
}

template <class Emit>
std::size_t forEachInInsertionOrder(const detail::Adjacency &adj, Emit &&emit)
{
    const std::size_t n = adj.numVertices();
    std::vector<std::uint32_t> head(n, 0);
    std::vector<VertexId> todo;
    todo.reserve(n);
    for (std::size_t v = n; v-- > 0;)
        todo.push_back(static_cast<VertexId>(v));
    std::size_t emitted = 0;
    auto firstIs = [&](VertexId w, VertexId v) { return head[w] < adj.degree(w) && adj.neighbors(w)[head[w]] == v; };
    while (!todo.empty())
    {
        const VertexId v = todo.back();
        todo.pop_back();
        while (head[v] < adj.degree(v))
        {
            const VertexId w = adj.neighbors(v)[head[v]];
            if (!firstIs(w, v))
                break;
            emit(v, w);
            ++emitted;
            ++head[v];
            ++head[w];
            todo.push_back(w);
        }
    }
    return emitted;
}
}  // namespace

std::vector<Edge> Roadmap::edgesInInsertionOrder() const
{
    std::vector<Edge> out;
    out.reserve(numEdges());
    forEachInInsertionOrder(impl_->adj,
                            [&](VertexId v, VertexId w) {
                                out.push_back({std::min(v, w), std::max(v, w), distance(v, w)});
                            });
    if (out.size() != numEdges())
        throw std::logic_error("Roadmap::edgesInInsertionOrder: adjacency lists out of order");
    return out;
}

std::vector<std::uint64_t> Roadmap::insertionRanks() const
{
    const auto &adj = impl_->adj;
    const std::size_t n = numVertices();
    std::vector<std::uint64_t> rowStart(n + 1, 0);  // first sorted row of each vertex's edges
    for (VertexId u = 0; u < n; ++u)
    {
        const std::uint32_t *nb = adj.neighbors(u);
        std::uint64_t up = 0;
        for (std::uint32_t i = 0; i < adj.degree(u); ++i)
            up += nb[i] > u;
        rowStart[u + 1] = rowStart[u] + up;
    }
    std::vector<std::uint64_t> rank(numEdges());
    std::uint64_t k = 0;
    const std::size_t emitted = forEachInInsertionOrder(adj,
                                                        [&](VertexId v, VertexId w)
                                                        {
                                                            const VertexId a = std::min(v, w), b = std::max(v, w);
                                                            rank[rowStart[a] + upperRank(adj, a, b)] = k++;
                                                        });
    if (emitted != numEdges())
        throw std::logic_error("Roadmap::insertionRanks: adjacency lists out of order");
    return rank;
}

std::vector<Edge> Roadmap::edges() const
{
    std::vector<Edge> out;
    out.reserve(numEdges());
    for (VertexId u = 0; u < numVertices(); ++u)
        appendSortedEdgesOf(u, out);
    return out;
}

void Roadmap::appendSortedEdgesOf(VertexId u, std::vector<Edge> &out) const
{
    const auto &adj = impl_->adj;
    const std::uint32_t *nb = adj.neighbors(u);
    const std::size_t first = out.size();
    for (std::uint32_t i = 0; i < adj.degree(u); ++i)
        if (nb[i] > u)
            out.push_back({u, nb[i], distance(u, nb[i])});
    std::sort(out.begin() + static_cast<long>(first), out.end(),
              [](const Edge &a, const Edge &b) { return a.v < b.v; });
}

void Roadmap::recomputeComponents() const
{
    components_.reset();
    const auto &adj = impl_->adj;
    for (VertexId v = 0; v < adj.numVertices(); ++v)
    {
        const std::uint32_t *nb = adj.neighbors(v);
        for (std::uint32_t i = 0; i < adj.degree(v); ++i)
            if (nb[i] > v)
                components_.unite(v, nb[i]);
    }
    componentsDirty_ = false;
}

bool Roadmap::sameComponent(VertexId a, VertexId b) const
{
    if (componentsDirty_)
        recomputeComponents();
    return components_.find(a) == components_.find(b);
}

void Roadmap::settleComponents() const
{
    if (componentsDirty_)
        recomputeComponents();
    components_.compressAll();
}

bool Roadmap::sameComponentReadOnly(VertexId a, VertexId b) const
{
    return components_.findReadOnly(a) == components_.findReadOnly(b);
}

std::size_t Roadmap::numComponents() const
{
    if (componentsDirty_)
        recomputeComponents();
    std::size_t n = 0;
    for (std::size_t i = 0; i < components_.size(); ++i)
        if (components_.find(static_cast<VertexId>(i)) == i)
            ++n;
    return n;
}

std::vector<std::size_t> Roadmap::rootCounts() const
{
    if (componentsDirty_)
        recomputeComponents();
    std::vector<std::size_t> count(components_.size(), 0);
    for (std::size_t i = 0; i < components_.size(); ++i)
        ++count[components_.find(static_cast<VertexId>(i))];
    return count;
}

std::vector<std::size_t> Roadmap::componentSizeOfEach() const
{
    const std::vector<std::size_t> count = rootCounts();
    std::vector<std::size_t> size(count.size());
    for (std::size_t i = 0; i < count.size(); ++i)
        size[i] = count[components_.find(static_cast<VertexId>(i))];
    return size;
}

std::vector<std::size_t> Roadmap::componentSizes() const
{
    const std::vector<std::size_t> count = rootCounts();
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
    // A* with the L1 heuristic (consistent: edges are straight L1 segments), the engine's
    // records per thread (const members may be called from many threads).
    thread_local detail::AStar<> search;
    search.begin(numVertices());
    search.start(a, distance(a, b));
    const auto &adj = impl_->adj;
    const bool found = search.run(b, bound,
                                  [&](VertexId u)
                                  {
                                      const double gu = search.node(u).g;
                                      const std::uint32_t *nb = adj.neighbors(u);
                                      for (std::uint32_t i = 0, deg = adj.degree(u); i < deg; ++i)
                                      {
                                          const VertexId w = nb[i];
                                          search.relax(u, w, gu + distance(u, w), [&] { return distance(w, b); });
                                      }
                                  });
    if (!found)
        return result;
    result.found = true;
    result.length = search.node(b).g;
    search.forEachBack(b, [&](VertexId v) { result.vertices.push_back(v); });
    std::reverse(result.vertices.begin(), result.vertices.end());
    return result;
}
}  // namespace bolt
