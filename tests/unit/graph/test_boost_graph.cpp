// Boost.Graph's own algorithms on the compact roadmap (bolt/graph/boost_graph.hpp): the concept
// checks compile, Dijkstra agrees with Roadmap::shortestPath, connected_components with the
// roadmap's components, and breadth-first search reaches exactly a component.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/graph_concepts.hpp>
#include <functional>
#include <limits>
#include <map>
#include <vector>

#include "bolt/graph/boost_graph.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<Roadmap>));
BOOST_CONCEPT_ASSERT((boost::AdjacencyGraphConcept<Roadmap>));
BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<Roadmap>));

namespace
{
Roadmap randomRoadmap(std::uint64_t seed, int vertices, int edges)
{
    Rng rng(seed, 0);
    Roadmap g(3);
    for (int i = 0; i < vertices; ++i)
    {
        const double q[3] = {rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 10)};
        g.addVertex(q, VertexType::Coverage);
    }
    for (int e = 0; e < edges; ++e)
        g.addEdge(static_cast<VertexId>(rng.below(vertices)), static_cast<VertexId>(rng.below(vertices)));
    for (int e = 0; e < edges / 5; ++e)
        g.removeEdge(static_cast<VertexId>(rng.below(vertices)), static_cast<VertexId>(rng.below(vertices)));
    return g;
}
}  // namespace

TEST(BoostGraph, DijkstraAgreesWithTheRoadmapsAStar)
{
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
    {
        const Roadmap g = randomRoadmap(seed, 120, 260);
        const std::size_t n = g.numVertices();
        std::vector<double> dist(n);
        std::vector<VertexId> pred(n);
        boost::dijkstra_shortest_paths(g, VertexId(0),
                                       boost::weight_map(roadmapWeights(g))
                                           .vertex_index_map(boost::identity_property_map())
                                           .distance_map(dist.data())
                                           .predecessor_map(pred.data()));
        for (VertexId b = 1; b < n; ++b)
        {
            const PathResult p = g.shortestPath(0, b);
            if (!p.found)
            {
                EXPECT_EQ(dist[b], std::numeric_limits<double>::max()) << "seed " << seed << " vertex " << b;
                continue;
            }
            EXPECT_NEAR(dist[b], p.length, 1e-9 * (1 + p.length)) << "seed " << seed << " vertex " << b;
        }
    }
}

TEST(BoostGraph, ConnectedComponentsAndBfsMatchTheRoadmapsComponents)
{
    const Roadmap g = randomRoadmap(9, 200, 170);
    const std::size_t n = g.numVertices();
    std::vector<int> comp(n);
    const int count = boost::connected_components(g, comp.data(),
                                                  boost::vertex_index_map(boost::identity_property_map())
                                                      .color_map(std::vector<boost::default_color_type>(n).data()));
    EXPECT_EQ(static_cast<std::size_t>(count), g.numComponents());
    std::map<int, std::size_t> sizes;
    for (int c : comp)
        ++sizes[c];
    std::vector<std::size_t> bySize;
    for (const auto &[c, k] : sizes)
        bySize.push_back(k);
    std::sort(bySize.begin(), bySize.end(), std::greater<>());
    EXPECT_EQ(bySize, g.componentSizes());
    const std::vector<std::size_t> each = g.componentSizeOfEach();
    ASSERT_EQ(each.size(), n);
    for (VertexId v = 0; v < n; ++v)
        EXPECT_EQ(each[v], sizes[comp[v]]) << "vertex " << v;
    for (VertexId a = 0; a < n; a += 7)
        for (VertexId b = 0; b < n; b += 11)
            EXPECT_EQ(comp[a] == comp[b], g.sameComponent(a, b));
    // Breadth-first search from vertex 0 discovers exactly its component.
    std::vector<boost::default_color_type> color(n);
    std::vector<VertexId> reached;
    struct Recorder : boost::default_bfs_visitor
    {
        std::vector<VertexId> *out;
        void discover_vertex(VertexId v, const Roadmap &) const { out->push_back(v); }
    } rec;
    rec.out = &reached;
    boost::breadth_first_search(
        g, VertexId(0), boost::visitor(rec).vertex_index_map(boost::identity_property_map()).color_map(color.data()));
    std::size_t expected = 0;
    for (VertexId v = 0; v < n; ++v)
        expected += comp[v] == comp[0];
    EXPECT_EQ(reached.size(), expected);
    for (VertexId v : reached)
        EXPECT_EQ(comp[v], comp[0]);
}
