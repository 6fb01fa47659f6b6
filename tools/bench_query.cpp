// Query benchmark (issue 6). In one process, on the paper's maps:
// 1. Query time on the Bolt and the SPARS2 roadmap of each map (built here from
//    jobs/paper/levelN-Dd.yaml and levelN-Dd-spars2.yaml, D = 2 by default, --dims 2,3), the same feasible random
//    queries for both: the Bolt planner's whole solve (connect, A*, lazy checks, PathSimplifier), p50/p95.
// 2. Repair: environments with 1-5 random boxes (2-6 cells a side) added to each map; in each,
//    feasible queries (start and goal joined in the changed map by the 0.25-cell grid reference)
//    solved by the Bolt planner on the Bolt roadmap (lazy checks + repair; cleared before each
//    query: no knowledge carried over; also reported: a second Bolt planner that keeps its lazy
//    checks and repair samples across the queries of an environment) and by OMPL's RRTConnect from scratch (default
//    settings, a fresh planner per query), both with the same time limit and the same PathSimplifier steps. Paths are
//    re-checked every 0.02 cells (clearance 0.99, see the planner tests).
//
// The repair part is also reported for the "hard" queries alone: those whose straight motion
// from start to goal is invalid in the changed map (with uniform random queries on these small
// maps most are not, and both planners then answer in microseconds).
//
//   bolt_bench_query [--levels 1,2,3,4,5] [--dims 2] [--queries 200] [--envs 10] [--env-queries 20]
//                    [--box-min 2] [--box-max 6] [--check-around] [--time-limit 1] [--seed 1] [--jobs DIR] [--cache
//                    DIR] [--json FILE]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bolt/eval/reference.hpp"
#include "bolt/omplbridge/baselines.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/run/job.hpp"
#include "bolt/space/added_obstacles.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"
#include "bench_stats.hpp"

using namespace bolt;
using bench::quantile;

namespace
{
struct Built
{
    std::shared_ptr<MapSpace> space;
    Roadmap roadmap{2};
    double delta = 0;
};

/// Builds the job's roadmap, or reads it from `cache` (a folder; empty: no cache) when a file
/// there was built from the same job bytes (/roadmap@job_hash), and writes it there after a build.
Built buildJob(const std::string &path, const std::string &cache)
{
    auto job = loadJob(path);
    if (!job)
        throw std::runtime_error(job.status().toString());
    auto space = makeSpace(*job);
    if (!space)
        throw std::runtime_error(space.status().toString());
    const std::string file = cache.empty() ? "" : cache + "/" + job->name + ".h5";
    if (!file.empty())
        if (auto rf = readRoadmapFile(file); rf && rf->meta.jobHash == job->hash)
            return {*space, rf->roadmap, rf->meta.delta};
    SpannerBuilder b(**space, job->params);
    b.build();
    if (!file.empty())
    {
        RoadmapMetadata m;
        m.algorithm = algorithmName(job->params.algorithm);
        m.delta = b.derived().delta;
        m.jobHash = job->hash;
        m.lower = (*space)->lower();
        m.upper = (*space)->upper();
        if (const Status w = writeRoadmapFile(file, b.roadmap(), m); !w)
            std::cerr << "bolt_bench_query: cannot cache: " << w.toString() << "\n";
    }
    return {*space, b.roadmap(), b.derived().delta};
}

std::vector<double> validState(const CSpace &space, Rng &rng)
{
    std::vector<double> q(space.dimension());
    do
        space.sampleUniform(rng, q.data());
    while (!space.isValid(q.data()));
    return q;
}

bool fineValid(const GridMap &map, const std::vector<std::vector<double>> &path)
{
    MapSpace fine(std::make_shared<const GridMap>(map), static_cast<int>(path.empty() ? 2 : path[0].size()), 0.99,
                  0.02);
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
        if (!fine.checkMotion(path[k].data(), path[k + 1].data()))
            return false;
    return !path.empty();
}

struct Tally
{
    std::vector<double> ms;         // solved queries only
    std::vector<double> phases[7];  // µs: connect, search, validate, repair, simplify; A* rounds, expansions
    std::size_t solved = 0, invalid = 0, n = 0;
    void add(const PlanResult &r, const GridMap &map)
    {
        ++n;
        if (!r.solved)
            return;
        ++solved;
        ms.push_back(r.stats.totalSeconds * 1e3);
        const double p[7] = {r.stats.connectSeconds * 1e6,         r.stats.searchSeconds * 1e6,
                             r.stats.validateSeconds * 1e6,        r.stats.repairSeconds * 1e6,
                             r.stats.simplifySeconds * 1e6,        static_cast<double>(r.stats.searches),
                             static_cast<double>(r.stats.expanded)};
        for (int k = 0; k < 7; ++k)
            phases[k].push_back(p[k]);
        if (!fineValid(map, r.path))
            ++invalid;
    }
};

std::string fmt(double v, int digits = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Bolt query benchmark: query times, repair vs RRTConnect (docs/BENCHMARKS.md)", "bolt_bench_query"};
    std::vector<int> levels{1, 2, 3, 4, 5}, dims{2};
    std::size_t queries = 200, envs = 10, envQueries = 20;
    double timeLimit = 1.0;
    int boxMin = 2, boxMax = 6;
    BoltPlannerOptions boltOptions;
    bool checkAround = false;
    std::uint64_t seed = 1;
    std::string jobs = "jobs/paper", jsonOut = "bench/query.json", cache;
    app.add_option("--levels", levels, "Map levels");
    app.add_option("--dims", dims, "Dimensions (2, 3; 3-D roadmaps take about a minute each to build)");
    app.add_option("--queries", queries, "Queries per map for the timing part");
    app.add_option("--envs", envs, "Environments with added boxes per map (box count 1 + k % 5)");
    app.add_option("--env-queries", envQueries, "Feasible queries per environment");
    app.add_option("--box-min", boxMin, "Smallest box side, cells")->check(CLI::Range(1, 40));
    app.add_option("--box-max", boxMax, "Largest box side, cells")->check(CLI::Range(1, 40));
    app.add_flag("--check-around", checkAround, "Bolt: BoltPlannerOptions::checkAround on");
    app.add_option("--landmarks", boltOptions.landmarks,
                   "Bolt: A* landmarks (BoltPlannerOptions::landmarks; 0: L1 only)");
    app.add_option("--time-limit", timeLimit, "Seconds per query, both planners");
    app.add_option("--seed", seed, "Seed of queries and boxes (and OMPL's RNG)");
    app.add_option("--jobs", jobs, "Folder with levelN-Dd.yaml and levelN-Dd-spars2.yaml");
    app.add_option("--json", jsonOut, "Results file");
    app.add_option("--cache", cache, "Folder to keep the built roadmaps in (reused when built from the same job)");
    CLI11_PARSE(app, argc, argv);
    if (boxMax < boxMin)
        boxMax = boxMin;
    boltOptions.checkAround = checkAround;
    setOmplSeed(seed);
    silenceOmpl();

    nlohmann::json results{{"command", ""}, {"maps", nlohmann::json::array()}};
    for (int k = 0; k < argc; ++k)
        results["command"] = results["command"].get<std::string>() + (k ? " " : "") + argv[k];
    std::cout
        << "## Query time (no added obstacles), ms per solve\n\n"
        << "| map | roadmap | vertices | edges | solved | p50 | p95 | A* p50 µs |\n|---|---|---|---|---|---|---|---|\n";
    std::string repairTable =
        "| map | queries | Bolt solved | RRTConnect solved | Bolt / RRTConnect solved | Bolt p50 ms | Bolt p95 ms | "
        "RRTConnect p50 ms | RRTConnect p95 ms | Bolt repaired | invalid paths (Bolt / RRT) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
    Tally allBolt, allRrt, allHardBolt, allHardRrt, allKept, allHardKept;
    std::size_t allKeptBoth = 0;
    std::string keptTable =
        "| map | solved | of RRTConnect's solved | p50 ms | p95 ms | hard p50 ms | hard p95 ms | invalid "
        "paths |\n|---|---|---|---|---|---|---|---|\n";
    std::string phaseTable =
        "| map | connect | A* | lazy checks | repair | simplify | A* rounds | A* expansions "
        "|\n|---|---|---|---|---|---|---|---|\n";
    std::string hardPhaseTable =
        "| map | Bolt connect | Bolt A* | Bolt lazy checks | Bolt repair | Bolt simplify | Bolt A* rounds | Bolt A* "
        "expansions | Bolt total | RRTConnect solve | RRTConnect simplify | RRTConnect total "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::size_t allBoth = 0, allRepaired = 0, allHardBoth = 0;
    std::string hardTable =
        "| map | hard queries | Bolt solved | RRTConnect solved | Bolt / RRTConnect solved | Bolt p50 ms | "
        "Bolt p95 ms | RRTConnect p50 ms | RRTConnect p95 ms |\n|---|---|---|---|---|---|---|---|---|\n";
    for (int dim : dims)
        for (int level : levels)
        {
            const std::string name = "level" + std::to_string(level) + "-" + std::to_string(dim) + "d";
            const Built bolt = buildJob(jobs + "/" + name + ".yaml", cache);
            const Built spars = buildJob(jobs + "/" + name + "-spars2.yaml", cache);
            const GridMap &map = bolt.space->map();
            nlohmann::json m{{"map", name}};
            // 1. query times
            {
                GridReference ref(*bolt.space);
                Rng rng(seed, 1000 + static_cast<std::uint64_t>(level + 10 * dim));
                std::vector<std::pair<std::vector<double>, std::vector<double>>> qs;
                while (qs.size() < queries)
                {
                    auto a = validState(*bolt.space, rng), b = validState(*bolt.space, rng);
                    if (std::isfinite(ref.shortestLength(a.data(), b.data())))
                        qs.emplace_back(a, b);
                }
                for (const Built *r : {&bolt, &spars})
                {
                    RoadmapPlanner planner(*r->space, r->roadmap, r->delta, boltOptions);
                    std::vector<double> ms, astar;
                    std::size_t solved = 0;
                    for (const auto &[a, b] : qs)
                    {
                        const PlanResult p = planner.plan({a, b}, timeLimit);
                        solved += p.solved;
                        ms.push_back(p.stats.totalSeconds * 1e3);
                        astar.push_back(p.stats.searchSeconds * 1e6);
                    }
                    const std::string label = r == &bolt ? "Bolt" : "SPARS2";
                    std::cout << "| " << name << " | " << label << " | " << r->roadmap.numVertices() << " | "
                              << r->roadmap.numEdges() << " | " << solved << "/" << qs.size() << " | "
                              << fmt(quantile(ms, 0.5)) << " | " << fmt(quantile(ms, 0.95)) << " | "
                              << fmt(quantile(astar, 0.5), 1) << " |\n";
                    m[label == "Bolt" ? "bolt" : "spars2"] = {{"vertices", r->roadmap.numVertices()},
                                                              {"edges", r->roadmap.numEdges()},
                                                              {"solved", solved},
                                                              {"queries", qs.size()},
                                                              {"p50_ms", quantile(ms, 0.5)},
                                                              {"p95_ms", quantile(ms, 0.95)},
                                                              {"astar_p50_us", quantile(astar, 0.5)}};
                }
            }
            // 2. repair against RRTConnect
            Tally tb, tr, hb, hr;  // all queries; hard ones (straight motion invalid)
            Tally tk, hk;          // the planner that keeps its checks and repair samples
            std::size_t keptBoth = 0;
            std::size_t both = 0, repaired = 0, hardBoth = 0;
            for (std::size_t e = 0; e < envs; ++e)
            {
                Rng rng(seed, static_cast<std::uint64_t>(level + 10 * dim) * 100000 + e);
                std::vector<CellBox> boxes;
                const int count = 1 + static_cast<int>(e % 5);
                for (int k = 0; k < count; ++k)
                {
                    const auto span = static_cast<std::uint64_t>(boxMax - boxMin + 1);
                    const int w = boxMin + static_cast<int>(rng.below(span)),
                              h = boxMin + static_cast<int>(rng.below(span));
                    const int x = static_cast<int>(rng.below(static_cast<std::uint64_t>(map.width - w)));
                    const int y = static_cast<int>(rng.below(static_cast<std::uint64_t>(map.height - h)));
                    boxes.push_back({x, y, x + w - 1, y + h - 1});
                }
                const GridMap changed = withBoxes(map, boxes);
                MapSpace env(std::make_shared<const GridMap>(changed), dim, bolt.space->clearance(),
                             bolt.space->motionResolution());
                GridReference ref(env);
                RoadmapPlanner planner(env, bolt.roadmap, bolt.delta, boltOptions);
                RoadmapPlanner kept(env, bolt.roadmap, bolt.delta, boltOptions);  // never cleared in this environment
                RrtConnectBaseline rrt(env);
                // The queries first: the grid reference's Dijkstra sweeps megabytes, and run between
                // the solves it would leave every planner's memory cold for each query.
                std::vector<std::pair<std::vector<double>, std::vector<double>>> envQs;
                while (envQs.size() < envQueries)
                {
                    std::vector<double> a = validState(env, rng), b = validState(env, rng);
                    if (std::isfinite(ref.shortestLength(a.data(), b.data())))
                        envQs.emplace_back(std::move(a), std::move(b));
                }
                // Solve all of them, then check and tally: the fine re-check builds its own
                // clearance grid, and run between the solves it too evicted the planners' data.
                std::vector<std::array<PlanResult, 3>> solved;
                for (const auto &[a, b] : envQs)
                {
                    planner.clear();
                    PlanResult pb = planner.plan({a, b}, timeLimit);
                    PlanResult pr = rrt.plan(a, b, timeLimit);
                    PlanResult pk = kept.plan({a, b}, timeLimit);
                    solved.push_back({std::move(pb), std::move(pr), std::move(pk)});
                }
                for (std::size_t q = 0; q < envQs.size(); ++q)
                {
                    const auto &[a, b] = envQs[q];
                    const auto &[pb, pr, pk] = solved[q];
                    tk.add(pk, changed);
                    keptBoth += pk.solved && pr.solved;
                    tb.add(pb, changed);
                    tr.add(pr, changed);
                    both += pb.solved && pr.solved;
                    if (!env.checkMotion(a.data(), b.data()))
                    {
                        hb.add(pb, changed);
                        hk.add(pk, changed);
                        hr.add(pr, changed);
                        hardBoth += pb.solved && pr.solved;
                    }
                    repaired += pb.solved && pb.stats.repairVertices > 0;
                }
            }
            repairTable +=
                "| " + name + " | " + std::to_string(tb.n) + " | " + std::to_string(tb.solved) + " | " +
                std::to_string(tr.solved) + " | " + fmt(100.0 * both / std::max<std::size_t>(1, tr.solved), 1) +
                " % | " + fmt(quantile(tb.ms, 0.5)) + " | " + fmt(quantile(tb.ms, 0.95)) + " | " +
                fmt(quantile(tr.ms, 0.5)) + " | " + fmt(quantile(tr.ms, 0.95)) + " | " + std::to_string(repaired) +
                " | " + std::to_string(tb.invalid) + " / " + std::to_string(tr.invalid) + " |\n";
            hardTable += "| " + name + " | " + std::to_string(hb.n) + " | " + std::to_string(hb.solved) + " | " +
                         std::to_string(hr.solved) + " | " +
                         fmt(100.0 * hardBoth / std::max<std::size_t>(1, hr.solved), 1) + " % | " +
                         fmt(quantile(hb.ms, 0.5)) + " | " + fmt(quantile(hb.ms, 0.95)) + " | " +
                         fmt(quantile(hr.ms, 0.5)) + " | " + fmt(quantile(hr.ms, 0.95)) + " |\n";
            allHardBolt.ms.insert(allHardBolt.ms.end(), hb.ms.begin(), hb.ms.end());
            allHardRrt.ms.insert(allHardRrt.ms.end(), hr.ms.begin(), hr.ms.end());
            allHardBolt.solved += hb.solved;
            allHardRrt.solved += hr.solved;
            allHardBolt.n += hb.n;
            allHardBoth += hardBoth;
            m["repair_hard"] = {{"queries", hb.n},
                                {"bolt_solved", hb.solved},
                                {"rrtconnect_solved", hr.solved},
                                {"both_solved", hardBoth},
                                {"bolt_p50_ms", quantile(hb.ms, 0.5)},
                                {"bolt_p95_ms", quantile(hb.ms, 0.95)},
                                {"rrtconnect_p50_ms", quantile(hr.ms, 0.5)},
                                {"rrtconnect_p95_ms", quantile(hr.ms, 0.95)}};
            m["repair"] = {{"queries", tb.n},
                           {"bolt_solved", tb.solved},
                           {"rrtconnect_solved", tr.solved},
                           {"both_solved", both},
                           {"bolt_repaired", repaired},
                           {"bolt_p50_ms", quantile(tb.ms, 0.5)},
                           {"bolt_p95_ms", quantile(tb.ms, 0.95)},
                           {"rrtconnect_p50_ms", quantile(tr.ms, 0.5)},
                           {"rrtconnect_p95_ms", quantile(tr.ms, 0.95)},
                           {"bolt_invalid_paths", tb.invalid},
                           {"rrtconnect_invalid_paths", tr.invalid}};
            phaseTable += "| " + name + " |";
            for (const auto &ph : tb.phases)
                phaseTable += " " + fmt(quantile(ph, 0.5), 1) + " / " + fmt(quantile(ph, 0.95), 1) + " |";
            phaseTable += "\n";
            hardPhaseTable += "| " + name + " |";
            for (const auto &ph : hb.phases)
                hardPhaseTable += " " + fmt(quantile(ph, 0.5), 1) + " |";
            {
                std::vector<double> bt, rs, rt;
                for (double x : hb.ms)
                    bt.push_back(x * 1e3);
                for (std::size_t k = 0; k < hr.ms.size(); ++k)
                {
                    rt.push_back(hr.ms[k] * 1e3);
                    rs.push_back(hr.ms[k] * 1e3 - hr.phases[4][k]);
                }
                hardPhaseTable += " " + fmt(quantile(bt, 0.5), 1) + " | " + fmt(quantile(rs, 0.5), 1) + " | " +
                                  fmt(quantile(hr.phases[4], 0.5), 1) + " | " + fmt(quantile(rt, 0.5), 1) + " |\n";
            }
            keptTable += "| " + name + " | " + std::to_string(tk.solved) + "/" + std::to_string(tk.n) + " | " +
                         fmt(100.0 * keptBoth / std::max<std::size_t>(1, tr.solved), 1) + " % | " +
                         fmt(quantile(tk.ms, 0.5)) + " | " + fmt(quantile(tk.ms, 0.95)) + " | " +
                         fmt(quantile(hk.ms, 0.5)) + " | " + fmt(quantile(hk.ms, 0.95)) + " | " +
                         std::to_string(tk.invalid) + " |\n";
            m["repair_kept"] = {{"bolt_solved", tk.solved},
                                {"both_solved", keptBoth},
                                {"bolt_p50_ms", quantile(tk.ms, 0.5)},
                                {"bolt_p95_ms", quantile(tk.ms, 0.95)},
                                {"hard_bolt_p50_ms", quantile(hk.ms, 0.5)},
                                {"hard_bolt_p95_ms", quantile(hk.ms, 0.95)},
                                {"bolt_invalid_paths", tk.invalid}};
            allKept.ms.insert(allKept.ms.end(), tk.ms.begin(), tk.ms.end());
            allHardKept.ms.insert(allHardKept.ms.end(), hk.ms.begin(), hk.ms.end());
            allKept.solved += tk.solved;
            allKept.n += tk.n;
            allKept.invalid += tk.invalid;
            allKeptBoth += keptBoth;
            results["maps"].push_back(m);
            allBolt.ms.insert(allBolt.ms.end(), tb.ms.begin(), tb.ms.end());
            allRrt.ms.insert(allRrt.ms.end(), tr.ms.begin(), tr.ms.end());
            allBolt.solved += tb.solved;
            allRrt.solved += tr.solved;
            allBolt.n += tb.n;
            allBolt.invalid += tb.invalid;
            allRrt.invalid += tr.invalid;
            allBoth += both;
            allRepaired += repaired;
        }
    repairTable +=
        "| **all** | " + std::to_string(allBolt.n) + " | " + std::to_string(allBolt.solved) + " | " +
        std::to_string(allRrt.solved) + " | " + fmt(100.0 * allBoth / std::max<std::size_t>(1, allRrt.solved), 1) +
        " % | " + fmt(quantile(allBolt.ms, 0.5)) + " | " + fmt(quantile(allBolt.ms, 0.95)) + " | " +
        fmt(quantile(allRrt.ms, 0.5)) + " | " + fmt(quantile(allRrt.ms, 0.95)) + " | " + std::to_string(allRepaired) +
        " | " + std::to_string(allBolt.invalid) + " / " + std::to_string(allRrt.invalid) + " |\n";
    std::cout << "\n## Repair after 1-5 added boxes vs RRTConnect from scratch (time limit " << timeLimit
              << " s; times of solved queries)\n\n"
              << repairTable;
    hardTable += "| **all** | " + std::to_string(allHardBolt.n) + " | " + std::to_string(allHardBolt.solved) + " | " +
                 std::to_string(allHardRrt.solved) + " | " +
                 fmt(100.0 * allHardBoth / std::max<std::size_t>(1, allHardRrt.solved), 1) + " % | " +
                 fmt(quantile(allHardBolt.ms, 0.5)) + " | " + fmt(quantile(allHardBolt.ms, 0.95)) + " | " +
                 fmt(quantile(allHardRrt.ms, 0.5)) + " | " + fmt(quantile(allHardRrt.ms, 0.95)) + " |\n";
    std::cout << "\nHard queries only (straight start-goal motion invalid in the changed map):\n\n" << hardTable;
    keptTable += "| **all** | " + std::to_string(allKept.solved) + "/" + std::to_string(allKept.n) + " | " +
                 fmt(100.0 * allKeptBoth / std::max<std::size_t>(1, allRrt.solved), 1) + " % | " +
                 fmt(quantile(allKept.ms, 0.5)) + " | " + fmt(quantile(allKept.ms, 0.95)) + " | " +
                 fmt(quantile(allHardKept.ms, 0.5)) + " | " + fmt(quantile(allHardKept.ms, 0.95)) + " | " +
                 std::to_string(allKept.invalid) + " |\n";
    std::cout << "\nBolt keeping its lazy checks and repair samples across the queries of an environment (the "
                 "first query of each is cold):\n\n"
              << keptTable;
    std::cout << "\nBolt's solve by phase (repair part, solved queries), p50 / p95 µs (A* rounds: count):\n\n"
              << phaseTable;
    std::cout << "\nHard queries by phase, p50 µs (RRTConnect solve = its total minus its PathSimplifier steps):\n\n"
              << hardPhaseTable;
    const double share = 100.0 * allBoth / std::max<std::size_t>(1, allRrt.solved);
    const bool faster = quantile(allBolt.ms, 0.5) < quantile(allRrt.ms, 0.5);
    const double hardShare = 100.0 * allHardBoth / std::max<std::size_t>(1, allHardRrt.solved);
    const bool hardFaster = quantile(allHardBolt.ms, 0.5) < quantile(allHardRrt.ms, 0.5);
    std::cout << "\ngoal (>= 95 % of RRTConnect's solved queries, lower median time): all queries " << fmt(share, 1)
              << " %, median " << fmt(quantile(allBolt.ms, 0.5)) << " vs " << fmt(quantile(allRrt.ms, 0.5))
              << " ms: " << (share >= 95.0 && faster ? "met" : "missed") << "; hard queries " << fmt(hardShare, 1)
              << " %, median " << fmt(quantile(allHardBolt.ms, 0.5)) << " vs " << fmt(quantile(allHardRrt.ms, 0.5))
              << " ms: " << (hardShare >= 95.0 && hardFaster ? "met" : "missed") << "\n";
    results["all"] = {{"queries", allBolt.n},
                      {"bolt_solved", allBolt.solved},
                      {"rrtconnect_solved", allRrt.solved},
                      {"both_solved", allBoth},
                      {"bolt_p50_ms", quantile(allBolt.ms, 0.5)},
                      {"rrtconnect_p50_ms", quantile(allRrt.ms, 0.5)},
                      {"goal_met", share >= 95.0 && faster},
                      {"hard_queries", allHardBolt.n},
                      {"hard_bolt_solved", allHardBolt.solved},
                      {"hard_rrtconnect_solved", allHardRrt.solved},
                      {"hard_both_solved", allHardBoth},
                      {"hard_bolt_p50_ms", quantile(allHardBolt.ms, 0.5)},
                      {"hard_rrtconnect_p50_ms", quantile(allHardRrt.ms, 0.5)},
                      {"hard_goal_met", hardShare >= 95.0 && hardFaster},
                      {"kept_bolt_solved", allKept.solved},
                      {"kept_both_solved", allKeptBoth},
                      {"kept_bolt_p50_ms", quantile(allKept.ms, 0.5)},
                      {"kept_hard_bolt_p50_ms", quantile(allHardKept.ms, 0.5)}};
    std::ofstream(jsonOut) << results.dump(2) << "\n";
    return 0;
}
