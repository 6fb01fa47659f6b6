// bolt: command-line front end. Parses arguments and calls the library (src/run).
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "bolt/run/bench.hpp"
#include "bolt/run/commands.hpp"
#include "robot_commands.hpp"

namespace
{
/// Roadmaps are millions of small heap objects: on this kind of machine (transparent huge pages
/// on "madvise") asking glibc for huge pages halves the time spent in page faults, e.g.
/// resuming a 1.6M-vertex checkpoint 8.8 s -> 5.4 s (docs/BENCHMARKS.md). glibc reads the
/// setting from the environment at start-up only, so bolt re-executes itself once with it set.
/// BOLT_HUGEPAGES=0 turns this off; a failed exec simply continues without it.
void useHugePages(char **argv)
{
    const char *off = std::getenv("BOLT_HUGEPAGES");
    if (off && std::strcmp(off, "0") == 0)
        return;
    const char *old = std::getenv("GLIBC_TUNABLES");
    const std::string have = old ? old : "";
    if (have.find("glibc.malloc.hugetlb") != std::string::npos)
        return;  // set already (by us before the exec, or by the user)
    const std::string want = have.empty() ? "glibc.malloc.hugetlb=1" : have + ":glibc.malloc.hugetlb=1";
    if (::setenv("GLIBC_TUNABLES", want.c_str(), 1) != 0)
        return;
    ::execv("/proc/self/exe", argv);
    ::unsetenv("GLIBC_TUNABLES");  // the exec failed: carry on as we are
    if (old)
        ::setenv("GLIBC_TUNABLES", old, 1);
}

/// The planner flags bolt verify and bolt query share (BoltPlannerOptions::quickWeight and
/// shortcutRounds): each reaches the command only when given.
struct PlannerFlags
{
    double quickWeight = 1;
    std::size_t shortcutRounds = 0;
    CLI::Option *quick = nullptr, *rounds = nullptr;

    void add(CLI::App *app, const std::string &prefix)
    {
        quick = app->add_option("--quick-weight", quickWeight,
                                prefix +
                                    "the planner's quick search weight, >= 1: its path is kept when within the "
                                    "roadmap's stretch bound, else the exact search runs (default 1.5; 1: the "
                                    "exact search alone)");
        rounds = app->add_option("--shortcut-rounds", shortcutRounds,
                                 prefix +
                                     "random shortcut rounds per smoothing (default 0: greedy vertex shortcuts "
                                     "only)");
    }
    template <typename Command>
    void apply(Command &c) const
    {
        if (*quick)
            c.quickWeight = quickWeight;
        if (*rounds)
            c.shortcutRounds = shortcutRounds;
    }
};
}  // namespace

int main(int argc, char **argv)
{
    useHugePages(argv);
    CLI::App app{"Bolt: sparse roadmap spanners (Coleman & Correll, \"Sparser Sparse Roadmaps\")", "bolt"};
    app.require_subcommand(1);
    int code = bolt::kExitOk;

    bolt::BuildCommand build;
    std::uint64_t buildSeed = 0;
    auto *b = app.add_subcommand("build", "Build a roadmap from a job file");
    b->add_option("job", build.job, "Job file (YAML)")->required();
    b->add_option("--out", build.out,
                  "Roadmap and checkpoint file (HDF5); an existing checkpoint of the job is resumed")
        ->required();
    b->add_flag("--fresh", build.fresh, "Start over, replacing whatever --out holds");
    double ckInterval = 0;
    auto *ckOpt =
        b->add_option("--checkpoint-interval", ckInterval,
                      "Seconds between checkpoints (default: the job's checkpoint.interval, 300; 0 = phase ends only)")
            ->check(CLI::NonNegativeNumber);
    double ckOverhead = 0;
    auto *ckOverheadOpt =
        b->add_option("--checkpoint-max-overhead", ckOverhead,
                      "Stretch the interval so writing stays within this fraction of build time (default: the job's "
                      "checkpoint.max_overhead, 0.01)")
            ->check(CLI::Range(1e-6, 1.0));
    bool foregroundCk = false, backgroundCk = false;
    b->add_flag("--foreground-checkpoints", foregroundCk,
                "Write periodic checkpoints on the build's thread (the default)");
    b->add_flag("--background-checkpoints", backgroundCk,
                "Write periodic checkpoints from a forked copy-on-write child while the build goes on (with huge "
                "pages this slowed the build more than writing in place: docs/BENCHMARKS.md)")
        ->excludes("--foreground-checkpoints");
    b->add_option("--progress", build.progress, "auto (bar on a terminal, JSON lines otherwise), bar, lines or none")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
    auto *seedOpt = b->add_option("--seed", buildSeed, "Override the job's seed");
    int buildThreads = 0;
    auto *threadsOpt =
        b->add_option("--threads", buildThreads, "Threads (default: the job's parallel.threads; 0 = all)")
            ->check(CLI::Range(0, 1024));
    b->add_flag("--json", build.json, "Print the summary as JSON");
    b->callback(
        [&]
        {
            if (*seedOpt)
                build.seed = buildSeed;
            if (*threadsOpt)
                build.threads = buildThreads;
            if (*ckOpt)
                build.checkpointInterval = ckInterval;
            build.backgroundWrites = backgroundCk;
            if (*ckOverheadOpt)
                build.checkpointMaxOverhead = ckOverhead;
            code = bolt::runBuild(build, std::cout, std::cerr);
        });

    std::string statusFile;
    bool statusJson = false;
    auto *st = app.add_subcommand("status", "Show the progress stored in a checkpoint (fast: attributes only)");
    st->add_option("file", statusFile, "Checkpoint or roadmap file")->required();
    st->add_flag("--json", statusJson, "JSON output");
    st->callback([&] { code = bolt::runStatus(statusFile, statusJson, std::cout, std::cerr); });

    std::string infoFile;
    bool infoJson = false;
    auto *i = app.add_subcommand("info", "Describe a roadmap file");
    i->add_option("file", infoFile, "Roadmap file")->required();
    i->add_flag("--json", infoJson, "JSON output");
    i->callback([&] { code = bolt::runInfo(infoFile, infoJson, std::cout, std::cerr); });

    bolt::VerifyCommand verify;
    std::size_t nq = 0;
    std::uint64_t vseed = 0;
    auto *v = app.add_subcommand("verify", "Random queries against the optimal reference");
    v->add_option("file", verify.file, "Roadmap file")->required();
    v->add_option("job", verify.job, "Job file the roadmap was built for")->required();
    auto *nqOpt = v->add_option("--queries", nq, "Number of queries (default: the job's verify.queries)");
    auto *vsOpt = v->add_option("--seed", vseed, "Query seed (default: the job's verify.seed)");
    v->add_flag("--json", verify.json, "JSON output");
    std::size_t vblocked = 0, vruns = 0, vcov = 0;
    auto *vbOpt =
        v->add_option("--blocked", vblocked,
                      "Robot jobs: draw pairs until this many have a blocked straight motion (verify.blocked)");
    auto *vrOpt = v->add_option("--reference-runs", vruns,
                                "Robot jobs: RRTConnect + simplify runs per blocked pair (verify.reference_runs)");
    auto *vcOpt = v->add_option("--coverage-samples", vcov,
                                "Robot jobs: states of the coverage estimate (verify.coverage_samples)");
    std::size_t vsepSamples = 0, vsepBins = 0, vsepPair = 0;
    auto *vssOpt = v->add_option("--separation-samples", vsepSamples,
                                 "Robot jobs: draws per bin before a bin of a joint's range is called empty, for the "
                                 "pairs no planner can solve (verify.separation_samples, 1000; 0: none)");
    auto *vsbOpt = v->add_option("--separation-bins", vsepBins,
                                 "Robot jobs: bins per joint of that estimate (verify.separation_bins, 256)");
    auto *vspOpt = v->add_option("--separation-pair-samples", vsepPair,
                                 "Robot jobs: draws per cell of a pair of joints' grid, the same estimate on every "
                                 "pair of joints (verify.separation_pair_samples, 200; 0: single joints only)");
    v->add_option("--time-limit", verify.timeLimit, "Robot jobs: seconds per query and per reference run (2)");
    v->add_option("--scene", verify.scene, "Robot jobs: scene file replacing space.robot.scene");
    v->add_option("--records", verify.records,
                  "Robot jobs: write every query to this CSV (its states, set, outcome, lengths, separation)");
    double vweight = 1;
    auto *vwOpt = v->add_option("--search-weight", vweight,
                                "Robot jobs: the planner's A* heuristic weight, >= 1 (1: shortest roadmap paths; w: "
                                "within w times, the stretch bound w times too)");
    PlannerFlags vplanner;
    vplanner.add(v, "Robot jobs: ");
    v->callback(
        [&]
        {
            vplanner.apply(verify);
            if (*nqOpt)
                verify.queries = nq;
            if (*vsOpt)
                verify.seed = vseed;
            if (*vbOpt)
                verify.blocked = vblocked;
            if (*vwOpt)
                verify.searchWeight = vweight;
            if (*vrOpt)
                verify.referenceRuns = vruns;
            if (*vcOpt)
                verify.coverageSamples = vcov;
            if (*vssOpt)
                verify.separationSamples = vsepSamples;
            if (*vsbOpt)
                verify.separationBins = vsepBins;
            if (*vspOpt)
                verify.separationPairSamples = vsepPair;
            code = bolt::runVerify(verify, std::cout, std::cerr);
        });

    bolt::EstimateCommand estimate;
    int estThreads = 0;
    auto *es = app.add_subcommand("estimate", "Predict a build's lattice, costs, time, memory and coverage");
    es->add_option("job", estimate.job, "Job file")->required();
    es->add_option("--samples", estimate.samples, "States drawn to measure the check costs (4000)");
    es->add_option("--seed", estimate.seed, "Seed of those states (1)");
    auto *etOpt = es->add_option("--threads", estThreads, "Threads the build will use (default: the job's)");
    es->add_flag("--json", estimate.json, "JSON output");
    es->callback(
        [&]
        {
            if (*etOpt)
                estimate.threads = estThreads;
            code = bolt::runEstimate(estimate, std::cout, std::cerr);
        });

    bolt::ComposeCommand compose;
    auto *co = app.add_subcommand("compose", "Pack part roadmaps (one per arm) into one composite roadmap file");
    co->add_option("job", compose.job, "The whole robot's job file")->required();
    co->add_option("parts", compose.parts, "Part roadmap files (at least two)")->required();
    co->add_option("--out", compose.out, "Composite roadmap file to write")->required();
    co->add_flag("--json", compose.json, "JSON output");
    co->callback([&] { code = bolt::runCompose(compose, std::cout, std::cerr); });

    bolt::Spars2OmplCommand spars2;
    auto *sp = app.add_subcommand("spars2-ompl", "OMPL's SPARStwo on a job's space, for comparisons");
    sp->add_option("job", spars2.job, "Job file")->required();
    sp->add_option("--out", spars2.out, "Roadmap file to write")->required();
    sp->add_option("--seconds", spars2.seconds, "Wall-time cap (60)");
    sp->add_flag("--json", spars2.json, "JSON output");
    sp->callback([&] { code = bolt::runSpars2Ompl(spars2, std::cout, std::cerr); });

    bolt::RenderCommand render;
    auto *r = app.add_subcommand("render", "Draw roadmaps over their map (several files: side by side)");
    r->add_option("file", render.files, "Roadmap file(s)")->required();
    r->add_option("--job", render.job, "Job file (for the map)")->required();
    r->add_option("--out", render.out, "PNG to write")->required();
    r->add_option("--pose", render.pose, "Robot jobs: SRDF group_state to draw the links at (default: mid-limits)");
    r->add_option("--link", render.link, "Robot jobs: link whose positions are drawn (default: the tool)");
    r->add_option("--max-edges", render.maxEdges, "Robot jobs: edges drawn at most (200000)");
    r->callback([&] { code = bolt::runRender(render, std::cout, std::cerr); });

    bolt::QueryCommand query;
    std::size_t repairSamples = 0;
    auto *q = app.add_subcommand("query",
                                 "Plan on a stored roadmap (map or arm) with the Bolt planner (lazy checks, repair)");
    q->add_option("file", query.file, "Roadmap file")->required();
    q->add_option("job", query.job, "Job file")->required();
    q->add_option("--from", query.from,
                  "Start, comma-separated (map: x,y[,z]; arm: joint values in the order of /roadmap/joint_names)");
    q->add_option("--to", query.to, "Goal, comma-separated");
    q->add_option("--via", query.via, "Via point (mode switch), comma-separated; repeat for more, in order");
    q->add_option("--queries", query.queries,
                  "Batch file: one query per line, \"x1,y1 [via ...] x2,y2\" (docs/FORMAT.md)");
    q->add_option("--obstacles", query.obstacles, "Map jobs: added box obstacles, YAML/JSON (docs/FORMAT.md)");
    q->add_option("--scene", query.scene,
                  "Robot jobs: the current scene (XML, docs/FORMAT.md \"Scene\"), used instead of space.robot.scene");
    q->add_option("--time-limit", query.timeLimit, "Seconds per query (default 5)");
    auto *repairOpt = q->add_option("--repair-samples", repairSamples, "Repair sample budget per query (default 3000)");
    double searchWeight = 1;
    auto *weightOpt = q->add_option("--search-weight", searchWeight,
                                    "A* heuristic weight, >= 1: paths within that many times the roadmap's shortest, "
                                    "found faster (default 1: the shortest)");
    PlannerFlags qplanner;
    qplanner.add(q, "");
    q->add_flag("--json", query.json, "JSON output (one object per line)");
    q->callback(
        [&]
        {
            qplanner.apply(query);
            if (*repairOpt)
                query.repairSamples = repairSamples;
            if (*weightOpt)
                query.searchWeight = searchWeight;
            code = bolt::runQuery(query, std::cout, std::cerr);
        });

    bolt::ExportCommand exportCmd;
    auto *ex = app.add_subcommand("export", "Write a roadmap as OMPL PlannerData, GraphML or CSV (docs/FORMAT.md)");
    ex->add_option("file", exportCmd.file, "Roadmap file (HDF5)")->required();
    ex->add_option("--format", exportCmd.format, "ompl, graphml or csv")->required();
    ex->add_option("--out", exportCmd.out, "File to write (csv: PREFIX of PREFIX.vertices.csv and PREFIX.edges.csv)")
        ->required();
    ex->add_option("--ompl-space", exportCmd.omplSpace,
                   "ompl: joints (named SO2 / real vector components; default for arm roadmaps) or real (one real "
                   "vector space; default for maps)");
    ex->callback([&] { code = bolt::runExport(exportCmd, std::cout, std::cerr); });

    std::string runJobPath, runOut = "out";
    auto *rj = app.add_subcommand("run", "Build, verify and draw a job (the README's default job)");
    rj->add_option("job", runJobPath, "Job file")->required();
    rj->add_option("--out-dir", runOut, "Folder for the roadmap and the picture (default: out)");
    rj->callback([&] { code = bolt::runJob(runJobPath, runOut, std::cout, std::cerr); });

    bolt::BenchOptions bench;
    bench.mapsDir = "robots/maps/paper";
    bool noOmpl = false, noAblation = false;
    auto *bb = app.add_subcommand("bench", "The paper's Results section: SPARS2 (ours), Bolt and OMPL SPARStwo");
    bb->add_option("--maps", bench.mapsDir, "Folder with level1..5.ppm (default robots/maps/paper)");
    bb->add_option("--levels", bench.levels, "Map levels (default 1 2 3 4 5)");
    bb->add_option("--dims", bench.dims, "Dimensions (default 2 3)");
    bb->add_option("--seeds", bench.seeds, "Seeds per map and algorithm (default 10)");
    bb->add_option("--queries", bench.queries, "Queries per map (default 1000)");
    bb->add_option("--max-failures", bench.maxFailures, "M (default 15000)");
    bb->add_option("--coverage-failures", bench.coverageFailures, "M_coverage (default 5000)");
    bb->add_option("--ompl-cap", bench.omplCapSeconds, "Wall-time cap of each OMPL SPARStwo run, s (default 60)");
    bb->add_flag("--no-ompl", noOmpl, "Skip OMPL SPARStwo");
    bb->add_flag("--no-ablation", noAblation, "Skip the level3 2-D ablation");
    bb->add_option("--threads", bench.threads, "Runs in parallel (default 2)");
    bb->add_option("--json", bench.outJson, "Results file (default bench/results.json)");
    bb->add_option("--markdown", bench.outMarkdown, "Report (default bench/BENCHMARKS.md)");
    bb->add_option("--plots", bench.plotsDir, "Folder for the PNG plots (default bench)");
    bb->callback(
        [&]
        {
            bench.ompl = !noOmpl;
            bench.ablation = !noAblation;
            for (int k = 0; k < argc; ++k)
                bench.command += (k ? " " : "") + std::string(k ? argv[k] : "bolt");
            code = bolt::runBench(bench, std::cout, std::cerr);
        });

    bolt::registerRobotCommands(app);  // robot-info, acm

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::RuntimeError &e)
    {
        return e.get_exit_code();  // a robot command already printed its one-line error
    }
    catch (const CLI::ParseError &e)
    {
        if (e.get_exit_code() == 0)  // --help
            return app.exit(e);
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        std::cerr << "bolt: error: " << what << " (see bolt --help)\n";
        return bolt::kExitBadInput;
    }
    return code;
}
