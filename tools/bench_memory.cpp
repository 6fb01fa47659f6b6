// Bytes per vertex and per edge of the in-memory roadmap as the builder holds it, each part
// measured on its own around its inserts, two ways: resident memory (/proc/self/statm; the goal's
// measure: what the parts occupy) and heap (mallinfo2: in use plus mmapped blocks, which also
// counts vectors' reserved but never touched capacity; a vector grown by doubling may reserve
// up to twice its size). Blocks above 128 kB are always mmapped here (M_MMAP_THRESHOLD fixed), so
// a freed block leaves the resident count at once.
//   graph      Roadmap: coordinates, types, adjacency heads, union-find (per vertex) and the
//              adjacency entries (per edge)
//   neighbours NearestNeighbors over those vertices (the kd-tree once past its first vertices)
//   interface  the builder's interface store (bolt/spanner/interface_store.hpp) while no vertex
//              has a record; one record with two sides of its own (points and sigmas of d
//              coordinates); and one more record sharing those sides (as the r' of one sample do)
// A lattice of the given dimension is inserted with its axis edges, like the tile phase does.
// Usage: bolt_bench_memory [DIM] [POINTS_PER_AXIS] [--json]
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/lattice/lattice.hpp"
#include "bolt/spanner/interface_store.hpp"

namespace
{
struct Usage
{
    double heap, resident;
};

Usage usage()
{
    const auto m = mallinfo2();
    long pages = 0, resident = 0;
    if (FILE *f = std::fopen("/proc/self/statm", "r"))
    {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        std::fclose(f);
    }
    return {static_cast<double>(m.uordblks + m.hblkhd), static_cast<double>(resident) * sysconf(_SC_PAGESIZE)};
}

struct Part
{
    double heap, resident;
};

Part between(const Usage &a, const Usage &b, double n)
{
    return {(b.heap - a.heap) / n, (b.resident - a.resident) / n};
}
}  // namespace

int main(int argc, char **argv)
{
    const std::size_t d = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 6;
    const double per = argc > 2 ? std::strtod(argv[2], nullptr) : 10;
    const bool json = argc > 3 && std::strcmp(argv[3], "--json") == 0;
    std::vector<double> lo(d, 0.0), hi(d, per - 1.0), spacing(d, 1.0);
    bolt::Lattice lat(lo, hi, spacing);
    std::vector<double> q(d);

    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    const Usage h0 = usage();
    bolt::Roadmap g(d);
    for (std::uint64_t i = 0; i < lat.size(); ++i)
    {
        lat.pointAt(i, q.data());
        g.addVertex(q.data(), bolt::VertexType::Lattice);
    }
    const Usage h1 = usage();
    for (std::uint64_t i = 0; i < lat.size(); ++i)
    {
        std::vector<std::uint64_t> idx(d);
        lat.index(i, idx.data());
        for (std::size_t a = 0; a < d; ++a)
            if (idx[a] > 0)
                g.addEdge(static_cast<bolt::VertexId>(i - lat.strides()[a]), static_cast<bolt::VertexId>(i));
    }
    g.sameComponent(0, 1);
    const Usage h2 = usage();
    bolt::NearestNeighbors nn(lo, hi, 1.0);
    for (bolt::VertexId v = 0; v < g.numVertices(); ++v)
        nn.add(g, v);
    const Usage h3 = usage();
    bolt::InterfaceStore iface(d);
    iface.reset(g.numVertices());
    const Usage h4 = usage();
    // One record each for a tenth of the vertices: a record's own cost, then a second record of
    // each of those vertices holding the same two sides.
    const std::size_t withData = g.numVertices() / 10;
    std::vector<std::uint32_t> sideA(withData), sideB(withData);
    for (std::size_t v = 0; v < withData; ++v)
    {
        const auto id = static_cast<bolt::VertexId>(v);
        bolt::InterfaceStore::Slot &x = iface.slot(id, 1);
        sideA[v] = iface.addSide(q.data(), q.data());
        iface.setSide(x, true, sideA[v]);
        sideB[v] = iface.addSide(q.data(), q.data());
        iface.setSide(x, false, sideB[v]);
    }
    const Usage h5 = usage();
    for (std::size_t v = 0; v < withData; ++v)
    {
        const auto id = static_cast<bolt::VertexId>(v);
        iface.setSide(iface.slot(id, 2), true, sideA[v]);
        iface.setSide(iface.slot(id, 2), false, sideB[v]);
    }
    const Usage h6 = usage();

    const double nv = static_cast<double>(g.numVertices()), ne = static_cast<double>(g.numEdges());
    const Part graphV = between(h0, h1, nv), graphE = between(h1, h2, ne), nnV = between(h2, h3, nv);
    const Part ifaceV = between(h3, h4, nv), record = between(h4, h5, static_cast<double>(withData));
    const Part shared = between(h5, h6, static_cast<double>(withData));
    const double budgetV = 8.0 * static_cast<double>(d) + 32.0;
    const double perVertex = graphV.resident + nnV.resident;
    const bool vertexMet = perVertex <= budgetV, edgeMet = graphE.resident <= 16.0;
    if (json)
    {
        auto part = [](const char *name, const Part &p)
        { std::printf("\"%s\": {\"resident\": %.2f, \"heap\": %.2f}, ", name, p.resident, p.heap); };
        std::printf("{\"dimension\": %zu, \"vertices\": %.0f, \"edges\": %.0f, ", d, nv, ne);
        part("graph_bytes_per_vertex", graphV);
        part("graph_bytes_per_edge", graphE);
        part("neighbour_index_bytes_per_vertex", nnV);
        part("interface_table_bytes_per_vertex", ifaceV);
        part("interface_record_bytes", record);
        part("interface_shared_record_bytes", shared);
        std::printf(
            "\"goal_bytes_per_vertex\": %.0f, \"goal_bytes_per_edge\": 16, \"vertex_goal_met\": %s, "
            "\"edge_goal_met\": %s}\n",
            budgetV, vertexMet ? "true" : "false", edgeMet ? "true" : "false");
        return 0;
    }
    std::printf("dimension %zu: %.0f vertices, %.0f edges (bytes: resident / heap with reserved capacity)\n", d, nv,
                ne);
    std::printf("graph, per vertex (coordinates %zu, type, adjacency head, union-find): %.1f / %.1f\n", 8 * d,
                graphV.resident, graphV.heap);
    std::printf("graph, per edge (an adjacency entry at each end, slot slack): %.1f / %.1f\n", graphE.resident,
                graphE.heap);
    std::printf("neighbour index (kd-tree), per vertex: %.1f / %.1f\n", nnV.resident, nnV.heap);
    std::printf("graph and neighbour index, per vertex: %.1f resident (goal at most 8 d + 32 = %.0f): %s\n", perVertex,
                budgetV, vertexMet ? "met" : "missed");
    std::printf("per edge: %.1f resident (goal at most 16): %s\n", graphE.resident, edgeMet ? "met" : "missed");
    std::printf(
        "interface store, per vertex while empty: %.1f / %.1f; one interface record with its own sides: %.0f / "
        "%.0f; one sharing them: %.0f / %.0f\n",
        ifaceV.resident, ifaceV.heap, record.resident, record.heap, shared.resident, shared.heap);
    std::printf("file bytes: %zu per vertex (float64 state + type byte), 24 per edge (2 x uint64 + float64)\n",
                d * 8 + 1);
    return 0;
}
