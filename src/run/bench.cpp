#include "bolt/run/bench.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "bolt/eval/verify.hpp"
#include "bolt/omplbridge/spars2_ompl.hpp"
#include "bolt/render/render.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"

namespace bolt
{
namespace
{
struct Scene
{
    int level = 0, dim = 0;
    std::shared_ptr<MapSpace> space;
    std::vector<QueryPair> queries;
    double stretch = 0;  ///< the computed t of the paper, used by every variant but "no computed t"
};

struct RunSpec
{
    std::size_t scene = 0;
    std::string variant;  ///< spars2, bolt, ompl, or bolt-no-<switch>
    SpannerParams params;
    bool ompl = false;
    int seed = 1;
};

struct RunRecord
{
    RunSpec spec;
    std::size_t vertices = 0, edges = 0, components = 0;
    double seconds = 0;
    std::string status;
    std::uint64_t samples = 0;
    VerifyStats verify;
    std::string hash;
};

std::string sceneName(const Scene &s)
{
    return "level" + std::to_string(s.level) + " " + std::to_string(s.dim) + "-D";
}

double mean(const std::vector<double> &v)
{
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? 0 : s / v.size();
}

struct Agg
{
    std::vector<double> v, e, sec, succ, within, raw, smooth, worst, astar, terminated;
    void add(const RunRecord &r)
    {
        v.push_back(r.vertices);
        e.push_back(r.edges);
        sec.push_back(r.seconds);
        succ.push_back(r.verify.queries ? double(r.verify.solved) / r.verify.queries : 0);
        within.push_back(r.verify.solved ? double(r.verify.withinBound) / r.verify.solved : 0);
        raw.push_back(r.verify.meanRawRatio);
        smooth.push_back(r.verify.meanSmoothedRatio);
        worst.push_back(r.verify.worstRawRatio);
        astar.push_back(r.verify.meanSearchSeconds * 1e6);
        terminated.push_back(r.status == "complete" ? 1 : 0);
    }
};

std::string fmt(double x, int prec = 1)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(prec) << x;
    return s.str();
}
}  // namespace

int runBench(const BenchOptions &o, std::ostream &out, std::ostream &err)
{
    namespace fs = std::filesystem;
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(std::max(1, o.threads)));
    // Scenes: map x dimension, each with one query set shared by every roadmap.
    std::vector<Scene> scenes;
    for (int level : o.levels)
    {
        const std::string path = (fs::path(o.mapsDir) / ("level" + std::to_string(level) + ".ppm")).string();
        auto map = loadGridMap(path);
        if (!map)
        {
            err << "bolt: error: " << map.status().toString() << "\n";
            return 2;
        }
        auto shared = std::make_shared<const GridMap>(std::move(*map));
        for (int dim : o.dims)
        {
            Scene s;
            s.level = level;
            s.dim = dim;
            s.space = std::make_shared<MapSpace>(shared, dim, 1.0);
            scenes.push_back(std::move(s));
        }
    }
    tbb::parallel_for(std::size_t(0), scenes.size(),
                      [&](std::size_t i)
                      {
                          GridReference ref(*scenes[i].space);
                          scenes[i].queries = makeQueries(*scenes[i].space, ref, o.queries, 7);
                          SpannerParams p;
                          scenes[i].stretch = deriveParams(p, scenes[i].dim, scenes[i].space->maximumExtent()).stretch;
                      });
    // The runs.
    std::vector<RunSpec> runs;
    auto base = [&](Algorithm a, int seed)
    {
        SpannerParams p;
        p.algorithm = a;
        p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
        p.maxFailures = o.maxFailures;
        p.coverageFailures = o.coverageFailures;
        p.seed = static_cast<std::uint64_t>(seed);
        return p;
    };
    const std::vector<std::pair<std::string, bool BoltSwitches::*>> ablations = {
        {"lattice", &BoltSwitches::lattice},
        {"computed_stretch", &BoltSwitches::computedStretch},
        {"delayed_quality", &BoltSwitches::delayedQuality},
        {"clear_edges", &BoltSwitches::clearEdges},
        {"direct_connectivity", &BoltSwitches::directConnectivity},
        {"smoothed_path_check", &BoltSwitches::smoothedPathCheck},
        {"l1_relaxation", &BoltSwitches::l1Relaxation}};
    for (std::size_t si = 0; si < scenes.size(); ++si)
        for (int seed = 1; seed <= o.seeds; ++seed)
        {
            SpannerParams sp = base(Algorithm::Spars2, seed);
            sp.stretch = scenes[si].stretch;  // the paper: the same t for SPARS2 and Bolt
            runs.push_back({si, "spars2", sp, false, seed});
            runs.push_back({si, "bolt", base(Algorithm::Bolt, seed), false, seed});
            if (o.ompl)
                runs.push_back({si, "ompl", sp, true, seed});
            if (o.ablation && scenes[si].level == 3 && scenes[si].dim == 2)
            {
                for (const auto &[name, member] : ablations)
                {
                    SpannerParams p = base(Algorithm::Bolt, seed);
                    p.switches.*member = false;
                    runs.push_back({si, "bolt-no-" + name, p, false, seed});
                }
                SpannerParams p = base(Algorithm::Bolt, seed);
                p.switches.latticeEdges = true;
                runs.push_back({si, "bolt+lattice_edges", p, false, seed});
            }
        }
    // Expensive runs first for load balance: 3-D, then OMPL.
    std::stable_sort(runs.begin(), runs.end(),
                     [&](const RunSpec &a, const RunSpec &b)
                     {
                         const int ka = scenes[a.scene].dim * 2 + a.ompl, kb = scenes[b.scene].dim * 2 + b.ompl;
                         return ka > kb;
                     });
    std::vector<RunRecord> records(runs.size());
    std::mutex io;
    std::size_t done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    tbb::parallel_for(std::size_t(0), runs.size(), std::size_t(1),
                      [&](std::size_t i)
                      {
                          const RunSpec &r = runs[i];
                          const Scene &sc = scenes[r.scene];
                          RunRecord rec;
                          rec.spec = r;
                          Roadmap g(sc.dim);
                          double delta = 0, stretch = 0;
                          if (r.ompl)
                          {
                              OmplSpars2Options oo;
                              oo.sparseDeltaFraction = r.params.deltaFraction;
                              oo.denseDeltaFraction = r.params.deltaFraction * r.params.denseDeltaFraction;
                              oo.stretch = r.params.stretch;
                              oo.maxFailures = static_cast<unsigned>(r.params.maxFailures);
                              oo.timeCapSeconds = o.omplCapSeconds;
                              auto res = runOmplSpars2(*sc.space, oo);
                              g = std::move(res.roadmap);
                              rec.seconds = res.seconds;
                              rec.status = res.terminated ? "complete" : "time cap";
                              delta = r.params.deltaFraction * sc.space->maximumExtent();
                              stretch = r.params.stretch;
                          }
                          else
                          {
                              SpannerBuilder b(*sc.space, r.params);
                              const BuildStats st = b.build();
                              g = b.roadmap();
                              rec.seconds = st.latticeSeconds + st.samplingSeconds;
                              rec.status = buildStatusName(st.status);
                              rec.samples = st.samples;
                              delta = b.derived().delta;
                              stretch = b.derived().stretch;
                              rec.hash = roadmapContentHash(g);
                          }
                          rec.vertices = g.numVertices();
                          rec.edges = g.numEdges();
                          rec.components = g.numComponents();
                          auto nn = buildNearest(g, *sc.space, delta);
                          rec.verify = verifyRoadmap(g, nn, *sc.space, delta, stretch, sc.queries);
                          records[i] = std::move(rec);
                          std::lock_guard<std::mutex> lock(io);
                          ++done;
                          const auto &x = records[i];
                          out << "[" << done << "/" << runs.size() << "] " << sceneName(sc) << " " << r.variant
                              << " seed " << r.seed << ": " << x.vertices << " V, " << x.edges << " E, "
                              << fmt(x.seconds, 2) << " s, " << x.status << ", solved " << x.verify.solved << "/"
                              << x.verify.queries << ", within bound " << x.verify.withinBound << std::endl;
                      });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // JSON results.
    nlohmann::json j;
    j["command"] = o.command;
    j["options"] = {{"seeds", o.seeds},
                    {"queries", o.queries},
                    {"max_failures", o.maxFailures},
                    {"coverage_failures", o.coverageFailures},
                    {"ompl_cap_seconds", o.omplCapSeconds},
                    {"threads", o.threads}};
    j["wall_seconds"] = wall;
    for (const auto &r : records)
    {
        const Scene &sc = scenes[r.spec.scene];
        j["runs"].push_back({{"map", "level" + std::to_string(sc.level)},
                             {"dimension", sc.dim},
                             {"variant", r.spec.variant},
                             {"seed", r.spec.seed},
                             {"vertices", r.vertices},
                             {"edges", r.edges},
                             {"components", r.components},
                             {"seconds", r.seconds},
                             {"status", r.status},
                             {"samples", r.samples},
                             {"queries", r.verify.queries},
                             {"solved", r.verify.solved},
                             {"within_bound", r.verify.withinBound},
                             {"stretch", r.verify.stretch},
                             {"mean_raw_ratio", r.verify.meanRawRatio},
                             {"mean_smoothed_ratio", r.verify.meanSmoothedRatio},
                             {"worst_raw_ratio", r.verify.worstRawRatio},
                             {"mean_astar_us", r.verify.meanSearchSeconds * 1e6},
                             {"content_hash", r.hash}});
    }
    for (const auto &p : {o.outJson, o.outMarkdown})
        if (fs::path(p).has_parent_path())
            fs::create_directories(fs::path(p).parent_path());
    fs::create_directories(o.plotsDir);
    {
        std::ofstream f(o.outJson);
        f << j.dump(1) << "\n";
    }

    // Aggregates per scene and variant.
    std::map<std::pair<std::size_t, std::string>, Agg> agg;
    for (const auto &r : records)
        agg[{r.spec.scene, r.spec.variant}].add(r);
    std::ostringstream md;
    md << "## Spanner: Bolt vs SPARS2 vs OMPL SPARStwo on the paper's maps\n\n";
    md << "Reproduce: `" << o.command << "`\n\n";
    md << "Settings: " << o.seeds << " seeds per map and algorithm, M = " << o.maxFailures
       << ", M_coverage = " << o.coverageFailures << ", Delta = 0.1 x extent, delta = 0.1 Delta, clearance 1 cell, "
       << o.queries
       << " queries per map (the same set for every roadmap), optimal lengths from a 0.25-cell grid Dijkstra; OMPL "
          "SPARStwo capped at "
       << o.omplCapSeconds << " s wall time. Whole run: " << fmt(wall, 0) << " s on " << o.threads << " threads.\n\n";
    md << "| map | algorithm | vertices | edges | build s | terminated | success | within t·opt+4Δ | raw/opt | "
          "smoothed/opt | worst raw/opt | A* µs |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> cats2, cats3;
    std::vector<double> e2, v2, e3, v3, eo2, eo3, vo2, vo3;
    double sumE = 0, sumV = 0, sumQ = 0, sumA = 0;
    int nScenes = 0;
    double minSucc = 1, minWithin = 1;
    for (std::size_t si = 0; si < scenes.size(); ++si)
    {
        for (const char *variant : {"spars2", "bolt", "ompl"})
        {
            auto it = agg.find({si, variant});
            if (it == agg.end())
                continue;
            const Agg &a = it->second;
            md << "| " << sceneName(scenes[si]) << " | "
               << (std::string(variant) == "ompl"   ? "OMPL SPARStwo"
                   : std::string(variant) == "bolt" ? "**Bolt**"
                                                    : "SPARS2 (ours)")
               << " | " << fmt(mean(a.v)) << " | " << fmt(mean(a.e)) << " | " << fmt(mean(a.sec), 2) << " | "
               << fmt(100 * mean(a.terminated), 0) << " % | " << fmt(100 * mean(a.succ), 2) << " % | "
               << fmt(100 * mean(a.within), 2) << " % | " << fmt(mean(a.raw), 4) << " | " << fmt(mean(a.smooth), 4)
               << " | " << fmt(*std::max_element(a.worst.begin(), a.worst.end()), 3) << " | " << fmt(mean(a.astar), 2)
               << " |\n";
            if (std::string(variant) == "bolt")
            {
                minSucc = std::min(minSucc, *std::min_element(a.succ.begin(), a.succ.end()));
                minWithin = std::min(minWithin, *std::min_element(a.within.begin(), a.within.end()));
            }
        }
        auto s = agg.find({si, "spars2"}), b = agg.find({si, "bolt"});
        if (s != agg.end() && b != agg.end())
        {
            const double er = 100 * (1 - mean(b->second.e) / mean(s->second.e));
            const double vr = 100 * (1 - mean(b->second.v) / mean(s->second.v));
            const double qr = 100 * (mean(b->second.smooth) / mean(s->second.smooth) - 1);
            const double ar = 100 * (1 - mean(b->second.astar) / mean(s->second.astar));
            sumE += er;
            sumV += vr;
            sumQ += qr;
            sumA += ar;
            ++nScenes;
            (scenes[si].dim == 2 ? cats2 : cats3).push_back("level" + std::to_string(scenes[si].level));
            (scenes[si].dim == 2 ? e2 : e3).push_back(er);
            (scenes[si].dim == 2 ? v2 : v3).push_back(vr);
            auto om = agg.find({si, "ompl"});
            if (om != agg.end())
            {
                (scenes[si].dim == 2 ? eo2 : eo3).push_back(100 * (1 - mean(b->second.e) / mean(om->second.e)));
                (scenes[si].dim == 2 ? vo2 : vo3).push_back(100 * (1 - mean(b->second.v) / mean(om->second.v)));
            }
        }
    }
    md << "\n### Bolt against our SPARS2 mode, per map (mean over seeds)\n\n";
    md << "| map | edges fewer | vertices fewer | smoothed quality change | A* time change |\n|---|---|---|---|---|\n";
    for (std::size_t si = 0; si < scenes.size(); ++si)
    {
        auto s = agg.find({si, "spars2"}), b = agg.find({si, "bolt"});
        if (s == agg.end() || b == agg.end())
            continue;
        md << "| " << sceneName(scenes[si]) << " | " << fmt(100 * (1 - mean(b->second.e) / mean(s->second.e)))
           << " % | " << fmt(100 * (1 - mean(b->second.v) / mean(s->second.v))) << " % | "
           << fmt(100 * (mean(b->second.smooth) / mean(s->second.smooth) - 1), 2) << " % | "
           << fmt(100 * (mean(b->second.astar) / mean(s->second.astar) - 1)) << " % |\n";
    }
    if (nScenes)
        md << "| **average** | **" << fmt(sumE / nScenes) << " %** | **" << fmt(sumV / nScenes) << " %** | **"
           << fmt(sumQ / nScenes, 2) << " %** | **" << fmt(-sumA / nScenes) << " %** |\n\n"
           << "Bolt, all maps and seeds: lowest success rate " << fmt(100 * minSucc, 2)
           << " %, lowest share within the stretch bound " << fmt(100 * minWithin, 2)
           << " %. Quality change > 0 means Bolt's smoothed paths are longer; A* change < 0 means faster.\n\n";
    // Ablation.
    bool anyAbl = false;
    for (const auto &kv : agg)
        anyAbl = anyAbl || kv.first.second.rfind("bolt-no-", 0) == 0;
    if (anyAbl)
    {
        md << "### Ablation on level3 2-D: Bolt with one change switched off\n\n";
        md << "| variant | vertices | edges | edges vs Bolt | terminated | success | within bound | smoothed/opt "
              "|\n|---|---|---|---|---|---|---|---|\n";
        std::size_t l3 = 0;
        for (std::size_t si = 0; si < scenes.size(); ++si)
            if (scenes[si].level == 3 && scenes[si].dim == 2)
                l3 = si;
        const double boltE = mean(agg[{l3, "bolt"}].e);
        std::vector<std::string> names{"bolt", "spars2"};
        for (const auto &a : ablations)
            names.push_back("bolt-no-" + a.first);
        names.push_back("bolt+lattice_edges");
        for (const auto &n : names)
        {
            auto it = agg.find({l3, n});
            if (it == agg.end())
                continue;
            const Agg &a = it->second;
            md << "| " << n << " | " << fmt(mean(a.v)) << " | " << fmt(mean(a.e)) << " | "
               << fmt(100 * (mean(a.e) / boltE - 1)) << " % | " << fmt(100 * mean(a.terminated), 0) << " % | "
               << fmt(100 * mean(a.succ), 2) << " % | " << fmt(100 * mean(a.within), 2) << " % | "
               << fmt(mean(a.smooth), 4) << " |\n";
        }
        md << "\n\"edges vs Bolt\" > 0: switching that change off costs that many more edges (the paper's per-change "
              "contribution).\n\n";
    }
    md << "Plots:";
    if (!cats2.empty())
        md << " `" << (fs::path(o.plotsDir) / "reduction_2d.png").string() << "`";
    if (!cats3.empty())
        md << " `" << (fs::path(o.plotsDir) / "reduction_3d.png").string() << "`";
    md << "\n";
    {
        std::ofstream f(o.outMarkdown);
        f << md.str();
    }
    if (!cats2.empty())
        renderBarChart(
            (fs::path(o.plotsDir) / "reduction_2d.png").string(),
            "2-D: Bolt's reduction against SPARS2 (ours) and OMPL SPARStwo", "% fewer", cats2,
            {{"edges vs SPARS2", e2}, {"vertices vs SPARS2", v2}, {"edges vs OMPL", eo2}, {"vertices vs OMPL", vo2}});
    if (!cats3.empty())
        renderBarChart(
            (fs::path(o.plotsDir) / "reduction_3d.png").string(),
            "3-D: Bolt's reduction against SPARS2 (ours) and OMPL SPARStwo", "% fewer", cats3,
            {{"edges vs SPARS2", e3}, {"vertices vs SPARS2", v3}, {"edges vs OMPL", eo3}, {"vertices vs OMPL", vo3}});
    out << "wrote " << o.outJson << ", " << o.outMarkdown << " and plots in " << o.plotsDir << " (" << fmt(wall, 0)
        << " s)\n";
    return 0;
}
}  // namespace bolt
