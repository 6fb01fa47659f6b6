// A full checkpoint of a large synthetic roadmap, timed (issue 16: the full-size figures an
// incremental checkpoint is measured against): V vertices uniform in [-pi, pi]^d, each joined to
// the K vertices before it (V x K edges), then writeCheckpointFile and readCheckpointFile (which
// verifies both hashes and rebuilds the roadmap, as a resume does), with the peak RSS.
// Usage: bolt_bench_big_checkpoint OUT.h5 [VERTICES] [EDGES_PER_VERTEX] [DIM]   (JSON on stdout)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/util/rng.hpp"

namespace
{
double since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double peakRssGb()
{
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return static_cast<double>(r.ru_maxrss) * 1024 / 1e9;
}
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::fprintf(stderr, "usage: bolt_bench_big_checkpoint OUT.h5 [VERTICES] [EDGES_PER_VERTEX] [DIM]\n");
        return 2;
    }
    const std::string out = argv[1];
    const std::size_t n = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 10000000;
    const std::size_t k = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 5;
    const std::size_t d = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 6;
    auto t0 = std::chrono::steady_clock::now();
    bolt::Roadmap g(d);
    g.reserve(n);
    bolt::Rng rng(1, 0);
    std::vector<double> q(d);
    for (std::size_t v = 0; v < n; ++v)
    {
        for (double &x : q)
            x = rng.uniform(-3.141592653589793, 3.141592653589793);
        const auto id = g.addVertex(q.data(), bolt::VertexType::Coverage);
        for (std::size_t j = 1; j <= k && j <= v; ++j)
            g.addNewEdge(static_cast<bolt::VertexId>(v - j), id);
    }
    const double buildSeconds = since(t0);
    const double rssBuilt = peakRssGb();

    bolt::RoadmapMetadata meta;
    meta.algorithm = "bolt";
    meta.spaceKind = "synthetic";
    meta.delta = 0.1;
    meta.stretch = 3;
    bolt::CheckpointInfo info;
    info.buildHash = "bench_big_checkpoint";
    info.phase = "sampling";
    info.writes = 1;
    bolt::SpannerState state;
    state.latticeDone = true;
    state.nextSample = n;
    t0 = std::chrono::steady_clock::now();
    if (const bolt::Status st = bolt::writeCheckpointFile(out, g, meta, info, state); !st)
    {
        std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", st.toString().c_str());
        return 1;
    }
    const double writeSeconds = since(t0);
    const double rssWritten = peakRssGb();
    const auto bytes = std::filesystem::file_size(out);
    const std::string hash = bolt::roadmapContentHash(g);
    const std::size_t edges = g.numEdges();
    g = bolt::Roadmap(d);  // the resume below starts without the roadmap in memory, as a new process would
    t0 = std::chrono::steady_clock::now();
    auto back = bolt::readCheckpointFile(out);
    const double readSeconds = since(t0);
    if (!back)
    {
        std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", back.status().toString().c_str());
        return 1;
    }
    const bool same = back->file.contentHash == hash && back->file.roadmap.numEdges() == edges;
    std::printf(
        "{\"dimension\": %zu, \"vertices\": %zu, \"edges\": %zu, \"build_seconds\": %.3f, "
        "\"write_seconds\": %.3f, \"file_bytes\": %llu, \"read_seconds\": %.3f, \"same_hash\": %s, "
        "\"peak_rss_gb_built\": %.3f, \"peak_rss_gb_written\": %.3f, \"peak_rss_gb_read\": %.3f}\n",
        d, n, edges, buildSeconds, writeSeconds, static_cast<unsigned long long>(bytes), readSeconds,
        same ? "true" : "false", rssBuilt, rssWritten, peakRssGb());
    return same ? 0 : 1;
}
