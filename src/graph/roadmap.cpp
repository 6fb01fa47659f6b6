#include "bolt/graph/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>

namespace bolt
{
namespace
{
using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;
using BVertex = boost::graph_traits<BoostGraph>::vertex_descriptor;

struct FoundGoal
{
};
struct OverBound
{
};

class L1Heuristic : public boost::astar_heuristic<BoostGraph, double>
{
public:
    L1Heuristic(const Roadmap &g, VertexId goal) : g_(&g), goal_(goal) {}
    double operator()(BVertex v) const { return g_->distance(static_cast<VertexId>(v), goal_); }

private:
    const Roadmap *g_;
    VertexId goal_;
};

class GoalVisitor : public boost::default_astar_visitor
{
public:
    GoalVisitor(VertexId goal, double bound, const std::vector<double> *dist, const Roadmap *g)
      : goal_(goal), bound_(bound), dist_(dist), g_(g)
    {
    }
    void examine_vertex(BVertex u, const BoostGraph &) const
    {
        // The heap pops vertices in order of f = g + h; once f exceeds the bound, so does
        // every path to the goal (the goal included: its f is its path length).
        if ((*dist_)[u] + g_->distance(static_cast<VertexId>(u), goal_) > bound_)
            throw OverBound();
        if (u == goal_)
            throw FoundGoal();
    }

private:
    VertexId goal_;
    double bound_;
    const std::vector<double> *dist_;
    const Roadmap *g_;
};
}  // namespace

struct Roadmap::Impl
{
    BoostGraph g;
    std::unordered_set<std::uint64_t> edgeKeys;  ///< O(1) hasEdge; key = (min << 32) | max

    static std::uint64_t key(VertexId a, VertexId b)
    {
        if (a > b)
            std::swap(a, b);
        return (static_cast<std::uint64_t>(a) << 32) | b;
    }
};

const char *vertexTypeName(VertexType t)
{
    switch (t)
    {
        case VertexType::Lattice: return "lattice";
        case VertexType::Coverage: return "coverage";
        case VertexType::Connectivity: return "connectivity";
        case VertexType::Interface: return "interface";
        case VertexType::Quality: return "quality";
        case VertexType::Query: return "query";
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
  : dim_(o.dim_)
  , states_(o.states_)
  , types_(o.types_)
  , impl_(std::make_unique<Impl>(*o.impl_))
  , parent_(o.parent_)
  , componentsDirty_(o.componentsDirty_)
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

std::size_t Roadmap::numEdges() const { return boost::num_edges(impl_->g); }

VertexId Roadmap::addVertex(const double *q, VertexType type)
{
    const auto id = static_cast<VertexId>(types_.size());
    states_.insert(states_.end(), q, q + dim_);
    types_.push_back(type);
    boost::add_vertex(impl_->g);
    parent_.push_back(id);
    return id;
}

void Roadmap::popVertex()
{
    if (types_.empty())
        return;
    const auto v = static_cast<VertexId>(types_.size() - 1);
    const bool hadEdges = boost::degree(v, impl_->g) > 0;
    for (auto [it, end] = boost::adjacent_vertices(v, impl_->g); it != end; ++it)
        impl_->edgeKeys.erase(Impl::key(v, static_cast<VertexId>(*it)));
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
    impl_->edgeKeys.insert(Impl::key(u, v));
    if (!componentsDirty_)
        unite(u, v);
    return true;
}

bool Roadmap::hasEdge(VertexId u, VertexId v) const
{
    return impl_->edgeKeys.count(Impl::key(u, v)) != 0;
}

bool Roadmap::removeEdge(VertexId u, VertexId v)
{
    if (!hasEdge(u, v))
        return false;
    boost::remove_edge(u, v, impl_->g);
    impl_->edgeKeys.erase(Impl::key(u, v));
    componentsDirty_ = true;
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

std::size_t Roadmap::degree(VertexId v) const { return boost::degree(v, impl_->g); }

std::vector<Edge> Roadmap::edges() const
{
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
    std::sort(out.begin(), out.end(), [](const Edge &x, const Edge &y) { return x.u < y.u || (x.u == y.u && x.v < y.v); });
    return out;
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
    const std::size_t n = numVertices();
    std::vector<BVertex> pred(n);
    std::vector<double> dist(n), cost(n);
    std::vector<boost::default_color_type> color(n);
    const auto index = boost::get(boost::vertex_index, impl_->g);
    try
    {
        boost::astar_search(impl_->g, a, L1Heuristic(*this, b),
                            boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
                                .distance_map(boost::make_iterator_property_map(dist.begin(), index))
                                .rank_map(boost::make_iterator_property_map(cost.begin(), index))
                                .color_map(boost::make_iterator_property_map(color.begin(), index))
                                .visitor(GoalVisitor(b, bound, &dist, this)));
    }
    catch (const FoundGoal &)
    {
        result.found = true;
        result.length = dist[b];
        for (BVertex v = b;; v = pred[v])
        {
            result.vertices.push_back(static_cast<VertexId>(v));
            if (v == a)
                break;
        }
        std::reverse(result.vertices.begin(), result.vertices.end());
    }
    catch (const OverBound &)
    {
    }
    return result;
}
}  // namespace bolt
