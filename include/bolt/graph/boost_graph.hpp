#pragma once
// Boost.Graph's concepts over the roadmap's own compact storage (no copy): with this header a
// Roadmap is an undirected IncidenceGraph, AdjacencyGraph and VertexListGraph, so Boost's
// algorithms (breadth_first_search, dijkstra_shortest_paths, connected_components, ...) run on
// it. Vertex descriptors are VertexId (their own index: pass boost::identity_property_map() as
// the vertex index map), edges are (source, target) pairs, and roadmapWeights(g) is the edge
// weight map (the L1 length, as Roadmap::edges() reports it). Valid while the roadmap is not
// written. Opt-in: the rest of Bolt does not include Boost.
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/transform_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>

#include "bolt/graph/roadmap.hpp"

namespace bolt
{
/// An edge as Boost sees it: from source to target (an undirected edge appears once from each
/// end); equal to the same edge seen from the other end.
struct RoadmapEdge
{
    VertexId source = 0, target = 0;
    bool operator==(const RoadmapEdge &o) const
    {
        return (source == o.source && target == o.target) || (source == o.target && target == o.source);
    }
    bool operator!=(const RoadmapEdge &o) const { return !(*this == o); }
};

namespace detail
{
/// Turns a neighbour of `from` into the edge from it.
struct EdgeFrom
{
    VertexId from = 0;
    RoadmapEdge operator()(VertexId to) const { return {from, to}; }
};
/// The L1 length of an edge of `g`.
struct EdgeLength
{
    const Roadmap *g = nullptr;
    double operator()(const RoadmapEdge &e) const { return g->distance(e.source, e.target); }
};
}  // namespace detail
}  // namespace bolt

namespace boost
{
template <>
struct graph_traits<bolt::Roadmap>
{
    using vertex_descriptor = bolt::VertexId;
    using edge_descriptor = bolt::RoadmapEdge;
    using directed_category = undirected_tag;
    using edge_parallel_category = disallow_parallel_edge_tag;
    struct traversal_category : incidence_graph_tag, adjacency_graph_tag, vertex_list_graph_tag
    {
    };
    using vertices_size_type = std::size_t;
    using edges_size_type = std::size_t;
    using degree_size_type = std::size_t;
    using vertex_iterator = counting_iterator<bolt::VertexId>;
    using adjacency_iterator = const bolt::VertexId *;
    using out_edge_iterator =
        transform_iterator<bolt::detail::EdgeFrom, const bolt::VertexId *, bolt::RoadmapEdge, bolt::RoadmapEdge>;
    using in_edge_iterator = void;
    using edge_iterator = void;
    static vertex_descriptor null_vertex() { return std::numeric_limits<bolt::VertexId>::max(); }
};
}  // namespace boost

namespace bolt
{
// The concepts' functions, found by argument-dependent lookup.
inline std::pair<boost::graph_traits<Roadmap>::vertex_iterator, boost::graph_traits<Roadmap>::vertex_iterator> vertices(
    const Roadmap &g)
{
    using It = boost::graph_traits<Roadmap>::vertex_iterator;
    return {It(0), It(static_cast<VertexId>(g.numVertices()))};
}
inline std::size_t num_vertices(const Roadmap &g)
{
    return g.numVertices();
}
inline std::pair<boost::graph_traits<Roadmap>::out_edge_iterator, boost::graph_traits<Roadmap>::out_edge_iterator>
out_edges(VertexId v, const Roadmap &g)
{
    using It = boost::graph_traits<Roadmap>::out_edge_iterator;
    const auto [first, last] = g.neighborRange(v);
    return {It(first, detail::EdgeFrom{v}), It(last, detail::EdgeFrom{v})};
}
inline std::size_t out_degree(VertexId v, const Roadmap &g)
{
    return g.degree(v);
}
inline std::size_t degree(VertexId v, const Roadmap &g)
{
    return g.degree(v);
}
inline std::pair<const VertexId *, const VertexId *> adjacent_vertices(VertexId v, const Roadmap &g)
{
    return g.neighborRange(v);
}
inline VertexId source(const RoadmapEdge &e, const Roadmap &)
{
    return e.source;
}
inline VertexId target(const RoadmapEdge &e, const Roadmap &)
{
    return e.target;
}
/// The edge weight map: the L1 length of each edge.
inline boost::function_property_map<detail::EdgeLength, RoadmapEdge, double> roadmapWeights(const Roadmap &g)
{
    return boost::make_function_property_map<RoadmapEdge, double>(detail::EdgeLength{&g});
}
}  // namespace bolt
