// Shortcutter benchmark: Bolt's shortcutter (bolt/space/shortcut.hpp) against OMPL's
// PathSimplifier (reduceVertices, shortcutPath, reduceVertices: what the Bolt planner smoothed
// with before), in one process, on the same raw paths. On one roadmap and its job (a map or a
// robot job): random valid query pairs whose straight motion is blocked (drawn uniformly in the
// bounds with the given seed, independently of the roadmap), each planned by the Bolt planner
// without smoothing; every raw path found is then smoothed by each smoother, each seeded per
// query, all through the same OMPL SpaceInformation's motion validator (as in the
// planner; each made once, outside the timing), timed, and re-checked segment by segment in path
// order with the space's own checkMotion (the raw paths too: the planner checked some of their
// edges in the other direction, and a discretized check may differ between the two). Printed (and
// --json): per smoother the mean smoothed / raw length, the mean length against OMPL's, the
// time p50 / p95 / mean, and paths that fail the re-check (must be 0). A third smoother is
// Bolt's shortcutter as the Bolt planner runs it since 2026-12-24: motions between states known
// valid through CSpaceMotionValidator::checkMotionBetweenValid; its paths must equal the second's.
// The three run in a rotating order.
//
//   bolt_bench_shortcut ROADMAP.h5 JOB.yaml [--queries 200] [--rounds 1] [--time-limit 5]
//                       [--seed 11] [--json FILE]
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/omplbridge/baselines.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/run/job.hpp"
#include "bolt/space/shortcut.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"
#include "bench_stats.hpp"

using namespace bolt;
using bench::mean;
using bench::quantile;
using Clock = std::chrono::steady_clock;

namespace
{
struct Tally
{
    std::vector<double> ratioToRaw, ratioToOmpl, ms;
    std::size_t invalid = 0;
};
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Bolt's shortcutter against OMPL's PathSimplifier on the Bolt planner's raw paths"};
    std::string roadmapPath, jobPath, jsonPath;
    std::size_t queries = 200, rounds = 1;
    double timeLimit = 5;
    std::uint64_t seed = 11;
    app.add_option("roadmap", roadmapPath, "Roadmap file")->required();
    app.add_option("job", jobPath, "Its job file (the space)")->required();
    app.add_option("--queries", queries, "Blocked query pairs drawn");
    app.add_option("--rounds", rounds, "ShortcutOptions::rounds of Bolt's shortcutter");
    app.add_option("--time-limit", timeLimit, "Seconds per Bolt planner solve");
    app.add_option("--seed", seed, "Seed of the query pairs and of both smoothers");
    app.add_option("--json", jsonPath, "Write the results here");
    CLI11_PARSE(app, argc, argv);
    silenceOmpl();

    auto job = loadJob(jobPath);
    if (!job)
    {
        std::cerr << job.status().toString() << "\n";
        return 2;
    }
    std::shared_ptr<CSpace> space;
    if (job->robot)
    {
        auto arm = makeArm(*job);
        if (!arm)
        {
            std::cerr << arm.status().toString() << "\n";
            return 2;
        }
        space = arm->space;
    }
    else
    {
        auto map = makeSpace(*job);
        if (!map)
        {
            std::cerr << map.status().toString() << "\n";
            return 2;
        }
        space = *map;
    }
    auto rf = readRoadmapFile(roadmapPath);
    if (!rf)
    {
        std::cerr << rf.status().toString() << "\n";
        return 2;
    }
    BoltPlannerOptions options;
    options.simplify = false;
    RoadmapPlanner planner(*space, rf->roadmap, rf->meta.delta, options);

    const std::size_t d = space->dimension();
    Rng rng(seed, 0);
    std::vector<double> a(d), b(d);
    Tally ompl, bolt, known;
    OmplSimplifierBaseline omplSimplifier(*space);
    const MotionCheck motion = omplSimplifier.motionCheck();  // the planner's checks, for both
    // the Bolt planner's since 2026-12-24: motions between states already valid skip their ends
    const MotionCheck between = omplSimplifier.motionCheckBetweenValid();
    std::size_t knownDiffers = 0;
    std::vector<double> rawStates;
    std::size_t drawn = 0, solved = 0, rawInvalid = 0;
    auto recheck = [&](const Path &p)
    {
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
            if (!space->checkMotion(p[i].data(), p[i + 1].data()))
                return false;
        return !p.empty();
    };
    while (drawn < queries)
    {
        space->sampleUniform(rng, a.data());
        space->sampleUniform(rng, b.data());
        if (!space->isValid(a.data()) || !space->isValid(b.data()) || space->checkMotion(a.data(), b.data()))
            continue;
        const std::size_t q = drawn++;
        planner.clear();
        const PlanResult r = planner.plan({a, b}, timeLimit);
        if (!r.solved)
            continue;
        ++solved;
        const Path &raw = r.path;
        rawStates.push_back(static_cast<double>(raw.size()));
        const double rawLen = pathLength(raw);
        rawInvalid += !recheck(raw);
        Path byOmpl, byBolt, byKnown;
        double omplMs = 0, boltMs = 0, knownMs = 0;
        auto runOmpl = [&]
        {
            const auto t = Clock::now();
            byOmpl = omplSimplifier.simplify(raw, static_cast<std::uint32_t>(seed * 1000003 + q));
            omplMs = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
        };
        // Bolt's shortcutter, with `known` (the ends known valid) or without (an empty check)
        auto bolts = [&](const MotionCheck &known, Path &path, double &ms)
        {
            return [&, known]
            {
                ShortcutOptions o;
                o.rounds = rounds;
                o.seed = seed;
                o.stream = q;
                const auto t = Clock::now();
                path = shortcutPath(space->metric(), motion, known, raw, o);
                ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
            };
        };
        const auto runBolt = bolts(MotionCheck{}, byBolt, boltMs), runKnown = bolts(between, byKnown, knownMs);
        // the three in a rotating order
        const std::function<void()> runs[3] = {runOmpl, runBolt, runKnown};
        for (std::size_t k = 0; k < 3; ++k)
            runs[(q + k) % 3]();
        knownDiffers += byKnown != byBolt;
        const double lo = pathLength(byOmpl), lb = pathLength(byBolt);
        ompl.ratioToRaw.push_back(lo / rawLen);
        bolt.ratioToRaw.push_back(lb / rawLen);
        ompl.ratioToOmpl.push_back(1.0);
        bolt.ratioToOmpl.push_back(lb / lo);
        ompl.ms.push_back(omplMs);
        bolt.ms.push_back(boltMs);
        ompl.invalid += !recheck(byOmpl);
        bolt.invalid += !recheck(byBolt);
        const double lk = pathLength(byKnown);
        known.ratioToRaw.push_back(lk / rawLen);
        known.ratioToOmpl.push_back(lk / lo);
        known.ms.push_back(knownMs);
        known.invalid += !recheck(byKnown);
    }

    nlohmann::json out{{"roadmap", roadmapPath},
                       {"job", jobPath},
                       {"queries", drawn},
                       {"solved", solved},
                       {"rounds", rounds},
                       {"raw_states_mean", mean(rawStates)},
                       {"raw_recheck_failed", rawInvalid},
                       {"known_ends_paths_differing", knownDiffers}};
    std::cout << "Blocked pairs " << drawn << ", solved " << solved << ", raw path states mean " << mean(rawStates)
              << ", raw paths failing the re-check " << rawInvalid
              << "\n\n| smoother | smoothed / raw | / OMPL's | ms p50 | ms p95 | ms mean | re-check failed |\n"
              << "|---|---|---|---|---|---|---|\n";
    for (const auto &[name, t] : {std::pair<std::string, const Tally &>{"OMPL PathSimplifier", ompl},
                                  std::pair<std::string, const Tally &>{"Bolt shortcutter", bolt},
                                  std::pair<std::string, const Tally &>{"Bolt shortcutter, ends known valid", known}})
    {
        std::printf("| %s | %.4f | %.4f | %.3f | %.3f | %.3f | %zu |\n", name.c_str(), mean(t.ratioToRaw),
                    mean(t.ratioToOmpl), quantile(t.ms, 0.5), quantile(t.ms, 0.95), mean(t.ms), t.invalid);
        out[name == "Bolt shortcutter"      ? "bolt"
            : name == "OMPL PathSimplifier" ? "ompl"
                                            : "bolt_known_ends"] = {{"ratio_to_raw", mean(t.ratioToRaw)},
                                                                    {"ratio_to_ompl", mean(t.ratioToOmpl)},
                                                                    {"ms_p50", quantile(t.ms, 0.5)},
                                                                    {"ms_p95", quantile(t.ms, 0.95)},
                                                                    {"ms_mean", mean(t.ms)},
                                                                    {"recheck_failed", t.invalid}};
    }
    std::printf("\nBolt / OMPL: length %.4f (mean per path), time %.3f (p50) %.3f (mean)\n", mean(bolt.ratioToOmpl),
                quantile(bolt.ms, 0.5) / quantile(ompl.ms, 0.5), mean(bolt.ms) / mean(ompl.ms));
    std::printf("Bolt with the ends known valid / Bolt: time %.3f (p50) %.3f (mean); paths differing: %zu\n",
                quantile(known.ms, 0.5) / quantile(bolt.ms, 0.5), mean(known.ms) / mean(bolt.ms), knownDiffers);
    if (!jsonPath.empty())
        std::ofstream(jsonPath) << out.dump(2) << "\n";
    return ompl.invalid + bolt.invalid + known.invalid + knownDiffers ? 1 : 0;
}
