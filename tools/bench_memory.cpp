// Heap bytes per vertex and per edge of the in-memory roadmap, as the builder holds it
// (Roadmap states, types, adjacency, edge index and components; the builder's per-vertex
// interface-data table; the nearest-neighbour index), measured with mallinfo2 around the
// inserts. A lattice of the given dimension is inserted with its axis edges, like the tile
// phase does. Usage: bolt_bench_memory [DIM] [POINTS_PER_AXIS]
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <unordered_map>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/lattice/lattice.hpp"

int main(int argc, char **argv)
{
    const std::size_t d = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 6;
    const double per = argc > 2 ? std::strtod(argv[2], nullptr) : 10;
    std::vector<double> lo(d, 0.0), hi(d, per - 1.0), spacing(d, 1.0);
    bolt::Lattice lat(lo, hi, spacing);
    auto heap = []
    {
        const auto m = mallinfo2();
        return static_cast<double>(m.uordblks + m.hblkhd);
    };
    const double h0 = heap();
    bolt::Roadmap g(d);
    bolt::NearestNeighbors nn(lo, hi, 1.0);
    std::vector<std::unordered_map<std::uint64_t, int>> iface;  // the builder's table, empty per vertex
    std::vector<double> q(d);
    for (std::uint64_t i = 0; i < lat.size(); ++i)
    {
        lat.pointAt(i, q.data());
        const auto v = g.addVertex(q.data(), bolt::VertexType::Lattice);
        nn.add(g, v);
        iface.emplace_back();
    }
    const double h1 = heap();
    for (std::uint64_t i = 0; i < lat.size(); ++i)
    {
        std::vector<std::uint64_t> idx(d);
        lat.index(i, idx.data());
        for (std::size_t a = 0; a < d; ++a)
            if (idx[a] > 0)
                g.addEdge(static_cast<bolt::VertexId>(i - lat.strides()[a]), static_cast<bolt::VertexId>(i));
    }
    g.sameComponent(0, 1);
    const double h2 = heap();
    const double nv = static_cast<double>(g.numVertices()), ne = static_cast<double>(g.numEdges());
    std::printf("dimension %zu: %.0f vertices, %.0f edges\n", d, nv, ne);
    std::printf("heap bytes per vertex (state, type, adjacency head, components, NN, interface table): %.1f\n",
                (h1 - h0) / nv);
    std::printf("heap bytes per edge (Boost edge list node, two adjacency entries, edge index): %.1f\n",
                (h2 - h1) / ne);
    std::printf("file bytes: %zu per vertex (float64 state + type byte), 24 per edge (2 x uint64 + float64)\n",
                d * 8 + 1);
    return 0;
}
