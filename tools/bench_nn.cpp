// Nearest-neighbour benchmark (issue 4). In one process, on the same points and queries, it
// times: our NearestNeighbors forced to each backend (brute force, grid for d <= 3, the
// nanoflann kd-tree with doubling blocks, nanoflann's dynamic adaptor, and Auto), and OMPL's
// GNAT through omplbridge's GnatIndex. Every backend is built the way the spanner builder builds
// it, one add() per vertex, and checked against brute force: "wrong" counts queries whose answer
// differs (ids, distances or order). Times are CPU time of the benchmark's thread.
//
// Static workloads: joint bounds [-pi, pi]^d; points uniform at random or the first N points of
// a cell-centred lattice with m points per axis (m^d >= N, axis 0 varying fastest, as Bolt's
// lattice pre-sampling enumerates); queries uniform in the points' bounding box. Queries:
// radius Delta = 0.1 * L2 extent of the box, Delta / 2, and the k = 10 nearest.
// Interleaved workload: the index grows from empty to N, with `--interleave-queries` radius-Delta
// queries at random points before each add (the builder's pattern).
//
//   bolt_bench_nn [--quick] [--dims 6,12] [--sizes 10000,100000,1000000] [--sets uniform,lattice]
//                 [--interleaved-size N] [--no-gnat] [--json FILE]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/omplbridge/gnat_index.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;
using Clock = std::chrono::steady_clock;

namespace
{
double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of this thread: other processes share the machine's cores, and time-sharing them
/// would otherwise count against whichever backend happened to run.
double cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// One structure under test, over the vertices of a roadmap.
class Index
{
public:
    virtual ~Index() = default;
    virtual void add(const Roadmap &g, VertexId v) = 0;
    virtual std::vector<Neighbor> within(const Roadmap &g, const double *q, double r) const = 0;
    virtual std::vector<Neighbor> nearest(const Roadmap &g, const double *q, std::size_t k) const = 0;
};

class Ours : public Index
{
public:
    Ours(std::size_t d, double cell, NearestOptions o)
        : nn_(std::vector<double>(d, -M_PI), std::vector<double>(d, M_PI), cell, o)
    {
    }
    void add(const Roadmap &g, VertexId v) override { nn_.add(g, v); }
    std::vector<Neighbor> within(const Roadmap &g, const double *q, double r) const override
    {
        return nn_.withinRadius(g, q, r);
    }
    std::vector<Neighbor> nearest(const Roadmap &g, const double *q, std::size_t k) const override
    {
        return nn_.nearestK(g, q, k);
    }

private:
    NearestNeighbors nn_;
};

class Gnat : public Index
{
public:
    explicit Gnat(std::size_t d) : gnat_(d) {}
    void add(const Roadmap &g, VertexId v) override { gnat_.add(g.state(v)); }
    std::vector<Neighbor> within(const Roadmap &, const double *q, double r) const override
    {
        return gnat_.withinRadius(q, r);
    }
    std::vector<Neighbor> nearest(const Roadmap &, const double *q, std::size_t k) const override
    {
        return gnat_.nearestK(q, k);
    }

private:
    GnatIndex gnat_;
};

struct BackendSpec
{
    std::string name;
    std::function<std::unique_ptr<Index>(std::size_t d, double cell)> make;
};

std::vector<BackendSpec> backends(const NearestOptions &base, bool gnat)
{
    auto ours = [base](NearestBackend b)
    {
        return [base, b](std::size_t d, double cell) -> std::unique_ptr<Index>
        {
            NearestOptions o = base;
            o.backend = b;
            return std::make_unique<Ours>(d, cell, o);
        };
    };
    std::vector<BackendSpec> out = {{"brute_force", ours(NearestBackend::BruteForce)},
                                    {"grid", ours(NearestBackend::Grid)},
                                    {"kdtree", ours(NearestBackend::KdTree)},
                                    {"kdtree_dynamic", ours(NearestBackend::KdTreeDynamic)},
                                    {"auto", ours(NearestBackend::Auto)}};
    if (gnat)
        out.push_back(
            {"gnat", [](std::size_t d, double) -> std::unique_ptr<Index> { return std::make_unique<Gnat>(d); }});
    return out;
}

void fillRoadmap(Roadmap &g, const std::string &set, std::size_t n, std::uint64_t seed)
{
    const std::size_t d = g.dimension();
    std::vector<double> q(d);
    if (set == "uniform")
    {
        Rng rng(seed, 1);
        for (std::size_t s = 0; s < n; ++s)
        {
            for (auto &x : q)
                x = rng.uniform(-M_PI, M_PI);
            g.addVertex(q.data(), VertexType::Coverage);
        }
        return;
    }
    // lattice: smallest m with m^d >= n, cell-centred, first n points, axis 0 fastest
    std::size_t m = 1;
    for (;; ++m)
    {
        double total = 1;
        for (std::size_t i = 0; i < d; ++i)
            total *= static_cast<double>(m);
        if (total >= static_cast<double>(n))
            break;
    }
    const double h = 2 * M_PI / static_cast<double>(m);
    std::vector<std::size_t> idx(d, 0);
    for (std::size_t s = 0; s < n; ++s)
    {
        for (std::size_t i = 0; i < d; ++i)
            q[i] = -M_PI + (static_cast<double>(idx[i]) + 0.5) * h;
        g.addVertex(q.data(), VertexType::Lattice);
        for (std::size_t i = 0; i < d && ++idx[i] == m; ++i)
            idx[i] = 0;
    }
}

std::vector<double> queriesInBox(const Roadmap &g, std::size_t count, std::uint64_t seed)
{
    const std::size_t d = g.dimension();
    std::vector<double> lo(d, 1e300), hi(d, -1e300);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        for (std::size_t i = 0; i < d; ++i)
        {
            lo[i] = std::min(lo[i], g.state(v)[i]);
            hi[i] = std::max(hi[i], g.state(v)[i]);
        }
    Rng rng(seed, 2);
    std::vector<double> qs(count * d);
    for (std::size_t s = 0; s < count; ++s)
        for (std::size_t i = 0; i < d; ++i)
            qs[s * d + i] = rng.uniform(lo[i], hi[i]);
    return qs;
}

bool same(const std::vector<Neighbor> &a, const std::vector<Neighbor> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].id != b[i].id || a[i].distance != b[i].distance)
            return false;
    return true;
}

struct Query
{
    std::string name;
    double radius;  // < 0: k nearest
    std::size_t k;
};

std::vector<std::size_t> parseList(const std::string &s)
{
    std::vector<std::size_t> out;
    std::size_t pos = 0;
    while (pos < s.size())
    {
        const std::size_t comma = s.find(',', pos);
        out.push_back(static_cast<std::size_t>(std::stod(s.substr(pos, comma - pos))));
        pos = comma == std::string::npos ? s.size() : comma + 1;
    }
    return out;
}

std::vector<std::string> parseNames(const std::string &s)
{
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos < s.size())
    {
        const std::size_t comma = s.find(',', pos);
        out.push_back(s.substr(pos, comma - pos));
        pos = comma == std::string::npos ? s.size() : comma + 1;
    }
    return out;
}
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Bolt nearest-neighbour benchmark"};
    bool quick = false, noGnat = false;
    std::string dimsArg = "6,12", sizesArg, setsArg = "uniform,lattice", jsonPath;
    std::size_t interleavedSize = 0, interleaveQueries = 2, queryBudget = 0, numQueries = 0;
    double minSeconds = 0.2;
    std::uint64_t seed = 1;
    NearestOptions base;
    app.add_flag("--quick", quick, "sizes 1e4,1e5, 300 queries, 0.05 s each, interleaved to 1e4");
    app.add_option("--dims", dimsArg, "dimensions, comma separated (default 6,12)");
    app.add_option("--sizes", sizesArg, "point counts (default 1e4,1e5,1e6; --quick 1e4,1e5)");
    app.add_option("--sets", setsArg, "point sets: uniform, lattice (default both)");
    app.add_option("--interleaved-size", interleavedSize,
                   "interleaved workload size, 0 = skip (default 50000; --quick 10000)");
    app.add_option("--interleave-queries", interleaveQueries, "radius queries per add, interleaved (default 2)");
    app.add_option("--queries", numQueries, "queries per kind (default 1000; --quick 300)");
    app.add_option("--query-budget", queryBudget,
                   "brute force answers clamp(budget / (N d), 50, queries) of them (default 1e8; --quick 3e7)");
    app.add_option("--min-seconds", minSeconds, "CPU seconds per backend and query kind (default 0.2; --quick 0.05)");
    app.add_option("--kd-tail", base.kdTailSize, "NearestOptions::kdTailSize (default 512)");
    app.add_option("--kd-leaf", base.kdLeafSize, "NearestOptions::kdLeafSize (default 16)");
    app.add_option("--auto-kd-min", base.autoKdMinSize, "NearestOptions::autoKdMinSize");
    app.add_flag("--no-gnat", noGnat, "skip OMPL's GNAT");
    app.add_option("--seed", seed, "seed (default 1)");
    app.add_option("--json", jsonPath, "write machine-readable results here");
    CLI11_PARSE(app, argc, argv);
    if (sizesArg.empty())
        sizesArg = quick ? "10000,100000" : "10000,100000,1000000";
    if (interleavedSize == 0 && !app.count("--interleaved-size"))
        interleavedSize = quick ? 10000 : 50000;
    if (queryBudget == 0)
        queryBudget = quick ? 30000000 : 100000000;
    if (numQueries == 0)
        numQueries = quick ? 300 : 1000;
    if (quick && !app.count("--min-seconds"))
        minSeconds = 0.05;
    const auto dims = parseList(dimsArg), sizes = parseList(sizesArg);
    const auto sets = parseNames(setsArg);
    const auto specs = backends(base, !noGnat);

    nlohmann::json results;
    results["seed"] = seed;
    results["quick"] = quick;
    results["kd_tail"] = base.kdTailSize;
    results["kd_leaf"] = base.kdLeafSize;
    results["auto_kd_min"] = base.autoKdMinSize;
    results["queries"] = numQueries;
    results["query_budget"] = queryBudget;
    results["min_seconds"] = minSeconds;
    const auto tStart = Clock::now();

    std::printf(
        "Static workloads: build = N add() calls; query = mean CPU time per query; speedup = brute force\n"
        "time / backend time on the same queries; wrong = answers differing from brute force\n");
    std::printf("%3s %-8s %8s %-9s %-15s %9s %11s %9s %9s %6s\n", "d", "points", "N", "query", "backend", "build s",
                "query us", "speedup", "results", "wrong");
    for (std::size_t d : dims)
    {
        const double delta = 0.1 * std::sqrt(static_cast<double>(d)) * 2 * M_PI;
        const std::vector<Query> queries = {{"r=Delta", delta, 0}, {"r=Delta/2", delta / 2, 0}, {"k=10", -1, 10}};
        for (const std::string &set : sets)
            for (std::size_t n : sizes)
            {
                Roadmap g(d);
                fillRoadmap(g, set, n, seed);
                // Every backend answers all numQueries queries, brute force only the first nb (its
                // cost grows with N d); answers are checked, and results counted, on those.
                const std::size_t nb = std::clamp<std::size_t>(queryBudget / (n * d), 50, numQueries);
                const auto qs = queriesInBox(g, numQueries, seed);
                // Build every backend (timed one by one). Then time the queries of each kind in
                // slices of ~20 ms, cycling through the backends until each has spent minSeconds of
                // CPU time and answered each of its queries at least once: the machine's other
                // load (it is shared) then falls on all backends alike, and a slice is long enough
                // to keep a backend's data as warm as in a loop of queries.
                struct Entry
                {
                    std::string name;
                    std::unique_ptr<Index> index;
                    double build;
                    std::size_t nq;
                    std::vector<double> spent;       // CPU seconds per kind
                    std::vector<std::size_t> count;  // queries answered per kind
                    std::vector<std::vector<std::vector<Neighbor>>> answers;
                };
                std::vector<Entry> entries;
                for (const BackendSpec &spec : specs)
                {
                    if (spec.name == "grid" && d > 3)
                        continue;
                    const double t0 = cpuSeconds();
                    std::unique_ptr<Index> index = spec.make(d, delta);
                    for (VertexId v = 0; v < n; ++v)
                        index->add(g, v);
                    const double build = cpuSeconds() - t0;
                    const std::size_t nq = spec.name == "brute_force" ? nb : numQueries;
                    entries.push_back({spec.name, std::move(index), build, nq, std::vector<double>(queries.size()),
                                       std::vector<std::size_t>(queries.size()),
                                       std::vector<std::vector<std::vector<Neighbor>>>(
                                           queries.size(), std::vector<std::vector<Neighbor>>(nq))});
                }
                const auto slice = std::chrono::milliseconds(20);
                for (std::size_t k = 0; k < queries.size(); ++k)
                {
                    const Query &qu = queries[k];
                    for (bool busy = true; busy;)
                    {
                        busy = false;
                        for (Entry &e : entries)
                        {
                            if (e.spent[k] >= minSeconds && e.count[k] >= e.nq)
                                continue;
                            busy = true;
                            const auto wall0 = Clock::now();
                            const double t0 = cpuSeconds();
                            do
                            {
                                const std::size_t s = e.count[k]++ % e.nq;
                                e.answers[k][s] = qu.radius >= 0 ? e.index->within(g, &qs[s * d], qu.radius)
                                                                 : e.index->nearest(g, &qs[s * d], qu.k);
                            } while (Clock::now() - wall0 < slice);
                            e.spent[k] += cpuSeconds() - t0;
                        }
                    }
                }
                const Entry &ref = entries.front();  // brute force
                for (const Entry &e : entries)
                {
                    for (std::size_t k = 0; k < queries.size(); ++k)
                    {
                        const Query &qu = queries[k];
                        std::size_t wrong = 0, found = 0;
                        for (std::size_t s = 0; s < nb; ++s)
                        {
                            wrong += !same(e.answers[k][s], ref.answers[k][s]);
                            found += e.answers[k][s].size();
                        }
                        const double us = e.spent[k] * 1e6 / static_cast<double>(e.count[k]);
                        const double speedup = ref.spent[k] / static_cast<double>(ref.count[k]) * 1e6 / us;
                        const double mean = static_cast<double>(found) / static_cast<double>(nb);
                        std::printf("%3zu %-8s %8zu %-9s %-15s %9.3f %11.2f %8.2fx %9.1f %6zu\n", d, set.c_str(), n,
                                    qu.name.c_str(), e.name.c_str(), e.build, us, speedup, mean, wrong);
                        results["static"].push_back({{"dim", d},
                                                     {"points", set},
                                                     {"n", n},
                                                     {"query", qu.name},
                                                     {"radius", qu.radius},
                                                     {"k", qu.k},
                                                     {"queries_timed", e.count[k]},
                                                     {"queries_checked", nb},
                                                     {"backend", e.name},
                                                     {"build_s", e.build},
                                                     {"query_us", us},
                                                     {"speedup_vs_brute", speedup},
                                                     {"mean_results", mean},
                                                     {"wrong", wrong}});
                    }
                }
                std::fflush(stdout);
            }
    }

    if (interleavedSize > 0)
    {
        std::printf("\nInterleaved: grow to N with %zu radius-Delta queries before each add (total CPU seconds)\n",
                    interleaveQueries);
        std::printf("%3s %8s %-15s %10s %9s %6s\n", "d", "N", "backend", "total s", "speedup", "wrong");
        for (std::size_t d : dims)
        {
            const double delta = 0.1 * std::sqrt(static_cast<double>(d)) * 2 * M_PI;
            Roadmap g(d);
            fillRoadmap(g, "uniform", interleavedSize, seed + 7);
            const std::size_t nq = interleavedSize * interleaveQueries;
            std::vector<double> qs(nq * d);
            Rng rng(seed + 7, 3);
            for (auto &x : qs)
                x = rng.uniform(-M_PI, M_PI);
            // All backends grow side by side, 500 adds (and their queries) at a time each, so
            // that the machine's other load falls on all alike.
            struct Run
            {
                std::string name;
                std::unique_ptr<Index> index;
                double spent = 0.0;
                std::vector<std::size_t> digest;  // per query, a hash of the answer's ids
            };
            std::vector<Run> runs;
            for (const BackendSpec &spec : specs)
                if (!(spec.name == "grid" && d > 3))
                    runs.push_back({spec.name, spec.make(d, delta), 0.0, std::vector<std::size_t>(nq)});
            constexpr std::size_t kChunk = 500;
            for (std::size_t begin = 0; begin < interleavedSize; begin += kChunk)
            {
                const std::size_t end = std::min(begin + kChunk, interleavedSize);
                for (Run &r : runs)
                {
                    const double t0 = cpuSeconds();
                    for (std::size_t v = begin; v < end; ++v)
                    {
                        for (std::size_t j = 0; j < interleaveQueries; ++j)
                        {
                            const std::size_t s = v * interleaveQueries + j;
                            const auto near = r.index->within(g, &qs[s * d], delta);
                            std::size_t h = near.size();
                            for (const Neighbor &nb : near)
                                h = h * 1000003u + nb.id;
                            r.digest[s] = h;
                        }
                        r.index->add(g, static_cast<VertexId>(v));
                    }
                    r.spent += cpuSeconds() - t0;
                }
            }
            const Run &ref = runs.front();  // brute force
            for (const Run &r : runs)
            {
                std::size_t wrong = 0;
                for (std::size_t i = 0; i < nq; ++i)
                    wrong += r.digest[i] != ref.digest[i];
                const double speedup = ref.spent / r.spent;
                std::printf("%3zu %8zu %-15s %10.3f %8.2fx %6zu\n", d, interleavedSize, r.name.c_str(), r.spent,
                            speedup, wrong);
                results["interleaved"].push_back({{"dim", d},
                                                  {"n", interleavedSize},
                                                  {"queries_per_add", interleaveQueries},
                                                  {"backend", r.name},
                                                  {"total_s", r.spent},
                                                  {"speedup_vs_brute", speedup},
                                                  {"wrong", wrong}});
            }
            std::fflush(stdout);
        }
    }
    results["total_s"] = secondsSince(tStart);
    std::printf("\ntotal %.1f s\n", secondsSince(tStart));
    if (!jsonPath.empty())
    {
        std::ofstream f(jsonPath);
        f << results.dump(2) << "\n";
        if (!f)
        {
            std::fprintf(stderr, "cannot write %s\n", jsonPath.c_str());
            return 2;
        }
    }
    return 0;
}
