// `bolt verify` on robot jobs (issue 13): the arm verification of eval/arm_verify.hpp on a
// stored roadmap, in the job's scene or --scene, printed as a table or JSON.
#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bolt/eval/arm_verify.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/atomic_file.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
namespace detail
{
namespace
{
nlohmann::json verifyGroupJson(const ArmVerifyGroup &g)
{
    return {{"queries", g.queries},
            {"solved", g.solved},
            {"success_rate", g.successRate()},
            {"recheck_failed", g.recheckFailed},
            {"with_reference", g.withReference},
            {"solved_with_reference", g.solvedWithReference},
            {"solvable_success_rate", g.solvableSuccessRate()},
            {"within_bound", g.withinBound},
            {"rrt_solved", g.rrtSolved},
            {"mean_raw_ratio", g.meanRawRatio},
            {"mean_smoothed_ratio", g.meanSmoothedRatio},
            {"worst_raw_ratio", g.worstRawRatio},
            {"bolt_p50_ms", g.boltP50 * 1e3},
            {"bolt_p95_ms", g.boltP95 * 1e3},
            {"rrt_p50_ms", g.rrtP50 * 1e3},
            {"rrt_p95_ms", g.rrtP95 * 1e3},
            {"bolt_mean_ms",
             {{"connect", g.meanConnect * 1e3},
              {"search", g.meanSearch * 1e3},
              {"validate", g.meanValidate * 1e3},
              {"repair", g.meanRepair * 1e3},
              {"simplify", g.meanSimplify * 1e3}}},
            {"mean_invalidated_edges", g.meanInvalidatedEdges},
            {"mean_repair_draws", g.meanRepairDraws},
            {"quick_rejected", g.quickRejected},
            {"separated", g.separated},
            {"separated_solved", g.separatedSolved},
            {"unsolved_off_largest_component", g.unsolvedOffLargest},
            {"unseparated_success_rate", g.unseparatedSuccessRate()}};
}

/// The joint's name when the job names it, else its index.
std::string jointLabel(const std::vector<std::string> &names, std::size_t j)
{
    return j < names.size() ? names[j] : "joint " + std::to_string(j);
}

std::vector<std::string> jointLabels(const std::vector<std::string> &names, const std::vector<std::size_t> &joints)
{
    std::vector<std::string> out;
    for (const std::size_t j : joints)
        out.push_back(jointLabel(names, j));
    return out;
}

std::string projectionLabel(const std::vector<std::string> &names, const Projection &p)
{
    std::string s;
    for (const std::string &label : jointLabels(names, p.joints))
        s += (s.empty() ? "" : " x ") + label;
    return s;
}

/// The projections that split the free space, with the pairs each separates first (random set,
/// blocked set).
nlohmann::json separationJson(const ArmVerifyReport &r, const std::vector<std::string> &jointNames)
{
    const SeparationOptions &o = r.pieces.options();
    nlohmann::json bands = nlohmann::json::array(), split = nlohmann::json::array();
    for (const EmptyBand &b : r.pieces.bands())
        bands.push_back({{"joint", jointLabel(jointNames, b.joint)}, {"lo", b.lo}, {"hi", b.hi}});
    const auto &projections = r.pieces.projections();
    for (std::size_t p = 0; p < projections.size(); ++p)
    {
        if (projections[p].pieces < 2)
            continue;
        std::size_t random = 0, blocked = 0;
        for (const ArmQueryRecord &q : r.records)
            if (q.separatingProjection == p)
            {
                random += q.inRandomSet;
                blocked += q.blocked;
            }
        split.push_back({{"joints", jointLabels(jointNames, projections[p].joints)},
                         {"pieces", projections[p].pieces},
                         {"first_to_separate", {{"random", random}, {"blocked", blocked}}}});
    }
    nlohmann::json sets = nlohmann::json::array();
    for (const auto &set : o.sets)
        sets.push_back(jointLabels(jointNames, set));
    return {{"bins", o.bins},
            {"samples_per_bin", o.samplesPerBin},
            {"pair_bins", o.pairBins},
            {"pair_samples", o.pairSamples},
            {"triple_bins", o.tripleBins},
            {"triple_samples", o.tripleSamples},
            {"set_bins", o.setBins},
            {"set_samples", o.setSamples},
            {"sets", sets},
            {"checks", r.pieces.checks()},
            {"seconds", r.separationSeconds},
            {"bands", bands},
            {"split_projections", split}};
}
}  // namespace

nlohmann::json verifyReportJson(const ArmVerifyReport &r, const VerifyCommand &c, bool trusted,
                                std::size_t referenceRuns, const std::vector<std::string> &jointNames)
{
    return {{"file", c.file},
            {"job", c.job},
            {"vertices", r.vertices},
            {"edges", r.edges},
            {"components", r.components},
            {"largest_component", r.largestComponent},
            {"coverage", r.coverage},
            {"coverage_samples", r.coverageSamples},
            {"pairs_drawn", r.pairsDrawn},
            {"delta", r.delta},
            {"stretch", r.stretch},
            {"additive", r.additive},
            {"search_weight", r.searchWeight},
            {"quick_weight", r.quickWeight},
            {"roadmap_trusted", trusted},
            {"reference", "straight motion (unblocked) or best of " + std::to_string(referenceRuns) +
                              " RRTConnect + PathSimplifier runs (blocked)"},
            {"separation", separationJson(r, jointNames)},
            {"random", verifyGroupJson(r.random)},
            {"blocked", verifyGroupJson(r.blocked)}};
}

Status resolveSeparationSets(const Job &job, const std::string &jobPath, const std::vector<std::string> &jointNames,
                             SeparationOptions &o)
{
    o.sets.clear();
    o.setBins = job.verify.separationSetBins;
    o.setSamples = job.verify.separationSetSamples;
    for (const auto &set : job.verify.separationSets)
    {
        std::vector<std::size_t> ids;
        for (const std::string &name : set)
        {
            const auto it = std::find(jointNames.begin(), jointNames.end(), name);
            if (it == jointNames.end())
                return Status::error(jobPath, "verify.separation_sets", "'" + name + "' is not a planning joint");
            ids.push_back(static_cast<std::size_t>(it - jointNames.begin()));
        }
        o.sets.push_back(std::move(ids));
    }
    return Status::ok();
}

Status writeVerifyRecords(const ArmVerifyReport &r, const std::vector<std::string> &jointNames, const std::string &path)
{
    AtomicFile f(path);
    if (const Status st = f.status(); !st)
        return st;
    std::ostream &out = f.stream();
    out << "stream,in_random_set,blocked,solved,recheck_failed,reference_found,reference,raw_length,smoothed_length,"
           "bolt_ms,rrt_runs_solved,separated_by,start_component,goal_component";
    for (const char *end : {"start_", "goal_"})
        for (std::size_t j = 0; j < jointNames.size(); ++j)
            out << "," << end << jointNames[j];
    out << "\n" << std::setprecision(17);
    const auto &projections = r.pieces.projections();
    for (const ArmQueryRecord &q : r.records)
    {
        out << q.stream << "," << q.inRandomSet << "," << q.blocked << "," << q.solved << "," << q.recheckFailed << ","
            << q.referenceFound << "," << q.reference << "," << q.rawLength << "," << q.smoothedLength << ","
            << q.boltSeconds * 1e3 << "," << q.rrtSeconds.size() << ",";
        if (q.separated())
            out << projectionLabel(jointNames, projections[q.separatingProjection]);
        out << "," << q.startComponent << "," << q.goalComponent;
        for (const std::vector<double> *v : {&q.start, &q.goal})
            for (const double x : *v)
                out << "," << x;
        out << "\n";
    }
    return f.commit();
}

std::unique_ptr<ArmSpace> fineRecheck(const LoadedArm &arm)
{
    ArmSpaceOptions fine = arm.space->options();
    fine.resolution /= 5.0;
    return std::make_unique<ArmSpace>(arm.world, fine);
}

void printVerifyText(const ArmVerifyReport &r, const std::string &file, const std::vector<std::string> &jointNames,
                     std::ostream &out)
{
    out << file << ": " << r.vertices << " vertices, " << r.edges << " edges, " << r.components
        << " component(s) (largest " << r.largestComponent << ")\n";
    out << std::fixed << std::setprecision(3);
    out << "  coverage estimate " << 100.0 * r.coverage << " % of " << r.coverageSamples
        << " valid states see a vertex within Delta " << r.delta << "\n";
    out << "  queries: " << r.random.queries << " random, " << r.blocked.queries << " blocked (" << r.pairsDrawn
        << " pairs drawn); stretch bound t " << r.stretch << " x reference + " << r.additive;
    if (r.searchWeight != 1)
        out << ", times the search weight " << r.searchWeight;
    if (r.quickWeight != 1)
        out << "; quick search weight " << r.quickWeight << " (searched again: " << r.random.quickRejected
            << " random, " << r.blocked.quickRejected << " blocked)";
    out << "\n";
    out << "  set      queries  solved   success  of-solvable  recheck-fail  within-bound  raw/ref  smoothed/ref  "
           "bolt p50/p95 ms     rrt p50/p95 ms\n";
    auto row = [&](const char *name, const ArmVerifyGroup &g)
    {
        out << "  " << std::left << std::setw(8) << name << std::right << std::setw(8) << g.queries << std::setw(8)
            << g.solved << std::setw(9) << std::setprecision(2) << 100.0 * g.successRate() << " %" << std::setw(11)
            << 100.0 * g.solvableSuccessRate() << " %" << std::setw(13) << g.recheckFailed << std::setw(8)
            << g.withinBound << "/" << std::left << std::setw(5) << g.withReference << std::right
            << std::setprecision(4) << std::setw(9) << g.meanRawRatio << std::setw(14) << g.meanSmoothedRatio
            << std::setprecision(3) << std::setw(10) << g.boltP50 * 1e3 << "/" << std::left << std::setw(9)
            << g.boltP95 * 1e3 << std::right << std::setw(9) << g.rrtP50 * 1e3 << "/" << g.rrtP95 * 1e3 << "\n";
    };
    row("random", r.random);
    row("blocked", r.blocked);
    if (!r.pieces.enabled())
        return;
    out << "  separated pairs (start and goal in different pieces of the free space's projection onto one, two or "
           "three joints; no planner solves them): "
        << r.random.separated << " random, " << r.blocked.separated << " blocked; success among the others "
        << std::setprecision(2) << 100.0 * r.random.unseparatedSuccessRate() << " % random, "
        << 100.0 * r.blocked.unseparatedSuccessRate() << " % blocked\n";
    if (r.random.separatedSolved + r.blocked.separatedSolved)
        out << "  of them solved by a planner anyway (an empty cell is not): " << r.random.separatedSolved
            << " random, " << r.blocked.separatedSolved << " blocked\n";
    const SeparationOptions &o = r.pieces.options();
    out << "  bands of one joint with no valid state among " << o.samplesPerBin << " draws per bin of " << o.bins
        << ":";
    if (r.pieces.bands().empty())
        out << " none";
    out << std::setprecision(3);
    for (const EmptyBand &b : r.pieces.bands())
        out << " " << jointLabel(jointNames, b.joint) << " [" << b.lo << ", " << b.hi << "]";
    out << "\n  projections split (" << o.pairBins << "^2 cells per pair, " << o.pairSamples << " draws per cell";
    if (o.tripleBins)
        out << "; " << o.tripleBins << "^3 per triple, " << o.tripleSamples << " draws";
    if (!o.sets.empty())
        out << "; the job's " << o.sets.size() << " set(s) at " << o.setBins << " bins per joint, " << o.setSamples
            << " draws";
    out << "):";
    std::size_t shown = 0;
    for (const Projection &p : r.pieces.projections())
        if (p.pieces > 1)
            out << (shown++ ? ", " : " ") << projectionLabel(jointNames, p) << " (" << p.pieces << " pieces)";
    if (!shown)
        out << " none";
    out << "\n";
}

int runArmVerify(const VerifyCommand &c, const Job &job, std::ostream &out, std::ostream &err)
{
    if (c.queries && *c.queries == 0)
        return badInput(err, Status::error("", "--queries", "must be at least 1"));
    if (c.referenceRuns && *c.referenceRuns == 0)
        return badInput(err, Status::error("", "--reference-runs", "must be at least 1"));
    if (job.verify.referenceRuns == 0)
        return badInput(err, Status::error(c.job, "verify.reference_runs", "must be at least 1"));
    if (job.verify.queries == 0 && !c.queries)
        return badInput(err, Status::error(c.job, "verify.queries", "must be at least 1"));
    if (!(c.timeLimit > 0))
        return badInput(err, Status::error("", "--time-limit", "must be a positive number of seconds"));
    if (c.searchWeight && !BoltPlannerOptions::validSearchWeight(*c.searchWeight))
        return badInput(err, Status::error("", "--search-weight", "must be a finite number >= 1"));
    if (c.quickWeight && !BoltPlannerOptions::validSearchWeight(*c.quickWeight))
        return badInput(err, Status::error("", "--quick-weight", "must be a finite number >= 1"));
    ArmVerifyOptions o;
    o.queries = c.queries.value_or(job.verify.queries);
    o.seed = c.seed.value_or(job.verify.seed);
    o.minBlocked = c.blocked.value_or(job.verify.blocked);
    o.referenceRuns = c.referenceRuns.value_or(job.verify.referenceRuns);
    o.coverageSamples = c.coverageSamples.value_or(job.verify.coverageSamples);
    if (c.separationBins && *c.separationBins < 2)
        return badInput(err, Status::error("", "--separation-bins", "must be at least 2"));
    o.separation.samplesPerBin = c.separationSamples.value_or(job.verify.separationSamples);
    o.separation.bins = c.separationBins.value_or(job.verify.separationBins);
    o.separation.pairSamples = c.separationPairSamples.value_or(job.verify.separationPairSamples);
    o.separation.pairBins = job.verify.separationPairBins;
    o.separation.tripleBins = job.verify.separationTripleBins;
    o.separation.tripleSamples = job.verify.separationTripleSamples;
    o.querySeconds = c.timeLimit;
    o.referenceSeconds = c.timeLimit;
    o.planner.searchWeight = c.searchWeight.value_or(1.0);
    if (c.quickWeight)
        o.planner.quickWeight = *c.quickWeight;
    if (c.shortcutRounds)
        o.planner.shortcutRounds = *c.shortcutRounds;
    if (isCompositeRoadmapFile(c.file))
        return runCompositeVerify(c, job, o, out, err);
    auto rf = readRoadmapFile(c.file);
    if (!rf)
        return badInput(err, rf.status());
    auto arm = armInScene(job, c.scene);
    if (!arm)
        return badInput(err, arm.status());
    if (rf->roadmap.dimension() != arm->space->dimension())
        return badInput(err,
                        Status::error(c.file, "/roadmap@dimension",
                                      std::to_string(rf->roadmap.dimension()) + " does not match the " +
                                          std::to_string(arm->space->dimension()) + " planning joints of " + c.job));
    if (const Status names = jointsMatch(*rf, c.file, *arm, c.job); !names)
        return badInput(err, names);
    if (const Status st = resolveSeparationSets(job, c.job, arm->jointNames, o.separation); !st)
        return badInput(err, st);
    if (!(rf->meta.delta > 0))
        return badInput(err, Status::error(c.file, "/roadmap@delta", "must be positive"));

    const auto recheck = fineRecheck(*arm);

    // Built from these very files in this very scene: the stored roadmap is valid as it stands.
    const bool trusted = !rf->meta.robotModelHash.empty() && rf->meta.robotModelHash == arm->modelHash;
    o.planner.trustRoadmap = trusted;
    silenceOmpl();
    setOmplSeed(o.seed);
    const ArmVerifyReport r = verifyArmRoadmap(rf->roadmap, *arm->space, *recheck, rf->meta.delta, rf->meta.stretch, o);
    if (!c.records.empty())
        if (const Status st = writeVerifyRecords(r, arm->jointNames, c.records); !st)
            return badInput(err, st);
    if (c.json)
    {
        const nlohmann::json j = verifyReportJson(r, c, trusted, o.referenceRuns, arm->jointNames);
        out << j.dump(2) << "\n";
    }
    else
    {
        printVerifyText(r, c.file, arm->jointNames, out);
        out << (trusted ? "  the roadmap's model hash matches the job's URDF, SRDF and scene: its edges are not "
                          "re-checked\n"
                        : "  the roadmap was built for other model or scene files: its edges are checked lazily\n");
    }
    return kExitOk;
}
}  // namespace detail
}  // namespace bolt
