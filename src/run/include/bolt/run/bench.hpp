#pragma once
// The paper's Results section in one run (README "Benchmark"): for each map and dimension,
// `seeds` builds each of our SPARS2 mode, Bolt, and OMPL's own SPARStwo (capped in wall
// time), every roadmap verified on the same query set against the grid reference; plus the
// level3 2-D ablation (Bolt with each change switched off in turn). Writes a JSON results
// file, a Markdown report and PNG plots.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace bolt
{
struct BenchOptions
{
    std::string mapsDir;  ///< folder with level1..5.ppm
    std::vector<int> levels{1, 2, 3, 4, 5};
    std::vector<int> dims{2, 3};
    int seeds = 10;
    std::size_t queries = 1000;
    std::uint64_t maxFailures = 15000;
    std::uint64_t coverageFailures = 5000;
    double omplCapSeconds = 60;
    bool ompl = true;
    bool ablation = true;
    int threads = 2;
    std::string outJson = "bench/results.json";
    std::string outMarkdown = "bench/BENCHMARKS.md";
    std::string plotsDir = "bench";
    std::string command;  ///< the command line, printed in the report
};

int runBench(const BenchOptions &o, std::ostream &out, std::ostream &err);
}  // namespace bolt
