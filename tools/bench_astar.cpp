// A* benchmark: FrozenRoadmap::search with the L1 heuristic alone (the baseline) against the same
// search with landmarks (FrozenRoadmap::buildLandmarks), in one process, on the same queries,
// interleaved query by query (the order of the variants rotates), so both see the same machine.
// Only the graph search is timed: no validity or motion checks. A query joins two random points
// (a random vertex of the roadmap, shifted by 0.3 along every axis) to the vertices within the
// roadmap's Delta (L1), as the Bolt planner's candidates. `--evict-kb` streams through that many
// KiB of memory before every search, as the other work of a planner does between two searches
// (a query's collision checks, the other planner of a benchmark). Every variant must return the
// same length for every query ("mismatches": must be 0). The first landmark count runs twice: in
// FrozenRoadmap's spatial vertex layout (the default, as every other variant) and in the
// roadmap's own order ("stored layout"), the same searches over the same ids.
//
//   bolt_bench_astar ROADMAP.h5... [--queries 3000] [--landmarks 8,16] [--per-search 2]
//                    [--evict-kb 1024] [--json FILE]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using Clock = std::chrono::steady_clock;

namespace
{
struct Variant
{
    std::string name;
    std::unique_ptr<FrozenRoadmap> graph;
    double buildSeconds = 0;
    std::vector<double> seconds;
    double expanded = 0;
};

double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

double mean(const std::vector<double> &v)
{
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
}
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"A* on stored roadmaps: L1 heuristic against landmarks, same queries, one process"};
    std::vector<std::string> files;
    std::size_t queries = 3000, perSearch = 2, evictKb = 1024;
    std::vector<std::size_t> landmarks{8, 16};
    std::string jsonOut;
    app.add_option("roadmaps", files, "Roadmap files")->required()->check(CLI::ExistingFile);
    app.add_option("--queries", queries, "Queries per roadmap");
    app.add_option("--landmarks", landmarks, "Landmark counts to compare with L1 alone")->delimiter(',');
    app.add_option("--per-search", perSearch, "Landmarks a search uses");
    app.add_option("--evict-kb", evictKb, "KiB streamed through before every search (0: none)");
    app.add_option("--json", jsonOut, "Results file");
    CLI11_PARSE(app, argc, argv);

    nlohmann::json results = nlohmann::json::array();
    std::vector<char> junk(evictKb * 1024 + 64);
    std::printf(
        "| roadmap | vertices | edges | heuristic | build s | mean µs | p50 µs | p90 µs | expansions | mean vs L1 | "
        "mismatches |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &file : files)
    {
        auto rf = readRoadmapFile(file);
        if (!rf)
        {
            std::fprintf(stderr, "bolt_bench_astar: %s\n", rf.status().toString().c_str());
            return 2;
        }
        const Roadmap &g = rf->roadmap;
        const std::size_t d = g.dimension(), N = g.numVertices();
        if (N == 0)
            continue;
        std::vector<Variant> variants;
        variants.emplace_back();
        variants.back().name = "L1";
        variants.back().graph = std::make_unique<FrozenRoadmap>(g);
        for (std::size_t count : landmarks)
            for (const VertexOrder order : {VertexOrder::Spatial, VertexOrder::Stored})
            {
                if (order == VertexOrder::Stored && count != landmarks.front())
                    continue;
                Variant v;
                v.name = "landmarks " + std::to_string(count) + (order == VertexOrder::Stored ? ", stored layout" : "");
                const auto t0 = Clock::now();
                v.graph = std::make_unique<FrozenRoadmap>(g, order);
                v.graph->buildLandmarks(count, perSearch);
                v.buildSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
                variants.push_back(std::move(v));
            }
        Rng rng(1, 0);
        std::size_t mismatches = 0;
        for (std::size_t q = 0; q < queries; ++q)
        {
            std::vector<std::vector<double>> wps(2);
            std::vector<WaypointLinks> links(2);
            for (std::size_t j = 0; j < 2; ++j)
            {
                const auto v = static_cast<VertexId>(rng.below(N));
                wps[j].assign(g.state(v), g.state(v) + d);
                for (double &x : wps[j])
                    x += 0.3;
                for (VertexId u = 0; u < N; ++u)
                {
                    const double dist = variants[0].graph->distance(wps[j].data(), g.state(u));
                    if (dist <= rf->meta.delta)
                        links[j].attachments.push_back({u, dist, Check::Unknown});
                }
            }
            links[0].next = Check::Invalid;  // a search, not the straight motion
            double length = 0;
            for (std::size_t k0 = 0; k0 < variants.size(); ++k0)
            {
                Variant &v = variants[(k0 + q) % variants.size()];
                for (std::size_t b = 0; b < evictKb * 1024; b += 64)
                    ++junk[b];
                const auto t0 = Clock::now();
                const TaskPath p = v.graph->search(wps, links);
                v.seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
                v.expanded += static_cast<double>(p.expanded);
                const double len = p.found ? p.length : -1;
                if (k0 == 0)
                    length = len;
                else if (std::fabs(len - length) > 1e-9 * (1 + std::fabs(length)))
                    ++mismatches;
            }
        }
        const double base = mean(variants[0].seconds);
        for (const Variant &v : variants)
        {
            const double m = mean(v.seconds);
            std::printf("| %s | %zu | %zu | %s | %.3f | %.2f | %.2f | %.2f | %.1f | %.2fx | %zu |\n", file.c_str(), N,
                        g.numEdges(), v.name.c_str(), v.buildSeconds, 1e6 * m, 1e6 * quantile(v.seconds, 0.5),
                        1e6 * quantile(v.seconds, 0.9), v.expanded / static_cast<double>(queries), m / base,
                        mismatches);
            results.push_back({{"roadmap", file},
                               {"vertices", N},
                               {"edges", g.numEdges()},
                               {"heuristic", v.name},
                               {"build_seconds", v.buildSeconds},
                               {"mean_us", 1e6 * m},
                               {"p50_us", 1e6 * quantile(v.seconds, 0.5)},
                               {"p90_us", 1e6 * quantile(v.seconds, 0.9)},
                               {"expansions", v.expanded / static_cast<double>(queries)},
                               {"mean_vs_l1", m / base},
                               {"mismatches", mismatches}});
        }
        std::fflush(stdout);
    }
    if (!jsonOut.empty())
        std::ofstream(jsonOut) << results.dump(2) << "\n";
    return 0;
}
