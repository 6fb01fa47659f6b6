#include "bolt/run/commands.hpp"

#include "bolt/cluster/mpi_session.hpp"
#include "internal/cluster_command.hpp"

#include "bolt/parallel/tbb_executor.hpp"

#include <chrono>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bolt/eval/verify.hpp"
#include "bolt/render/render.hpp"
#include "bolt/run/job.hpp"
#include "bolt/run/progress.hpp"
#include "bolt/run/signals.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/checkpoint/checkpointed_build.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/storage/checkpoint_log.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/atomic_file.hpp"
#include "bolt/util/clock.hpp"
#include "bolt/util/file_lock.hpp"
#include "bolt/util/hash.hpp"
#include "internal/build_setup.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
namespace
{
constexpr auto bad = detail::badInput;

/// Vertices of each stored type, indexed by VertexType.
std::array<std::size_t, kNumStoredVertexTypes> countTypes(const Roadmap &g)
{
    std::array<std::size_t, kNumStoredVertexTypes> counts{};
    for (VertexId v = 0; v < g.numVertices(); ++v)
        ++counts[static_cast<std::size_t>(g.type(v))];
    return counts;
}

std::size_t typeCount(const Roadmap &g, VertexType type)
{
    return countTypes(g)[static_cast<std::size_t>(type)];
}

std::string typeCounts(const Roadmap &g)
{
    const auto counts = countTypes(g);
    std::ostringstream s;
    bool first = true;
    for (int t = 0; t < kNumStoredVertexTypes; ++t)
        if (counts[t])
        {
            s << (first ? "" : ", ") << vertexTypeName(static_cast<VertexType>(t)) << " " << counts[t];
            first = false;
        }
    return s.str();
}

nlohmann::json typeCountsJson(const Roadmap &g)
{
    const auto counts = countTypes(g);
    nlohmann::json j = nlohmann::json::object();
    for (int t = 0; t < kNumStoredVertexTypes; ++t)
        j[vertexTypeName(static_cast<VertexType>(t))] = counts[static_cast<std::size_t>(t)];
    return j;
}

using detail::Built;
using detail::checkOutput;
using detail::prepareBuild;

Result<Built> buildFromJob(const std::string &jobPath, std::optional<std::uint64_t> seed,
                           std::optional<int> threads = std::nullopt)
{
    auto b = prepareBuild(jobPath, seed, threads);
    if (b)
        b->stats = b->builder->build();
    return b;
}

using detail::metadataOf;

/// What the progress display shows of a build now.
ProgressSnapshot progressSnapshot(const SpannerBuilder &builder, std::uint64_t maxFailures)
{
    const BuildStats &st = builder.stats();
    ProgressSnapshot p;
    p.phase = builder.latticeDone() ? "sampling" : "tiles";
    p.tilesDone = st.tilesDone;
    p.tilesTotal = st.tilesTotal;
    // a spooled tile phase holds its vertices and edges in the spool, not the roadmap
    p.vertices = std::max<std::uint64_t>(builder.roadmap().numVertices(), st.latticeVertices);
    p.edges = std::max<std::uint64_t>(builder.roadmap().numEdges(), st.latticeEdges);
    p.samples = st.samples;
    p.failures = st.consecutiveFailures;
    p.maxFailures = maxFailures;
    p.elapsed = st.latticeSeconds + st.samplingSeconds;
    return p;
}

/// Loads a roadmap and the job's space, and checks they belong together.
struct Loaded
{
    RoadmapFile file;
    Job job;
    std::shared_ptr<MapSpace> space;
};
Result<Loaded> loadWithJob(const std::string &file, const std::string &jobPath)
{
    auto rf = readRoadmapFile(file);
    if (!rf)
        return rf.status();
    auto job = loadJob(jobPath);
    if (!job)
        return job.status();
    auto space = makeSpace(*job);
    if (!space)
        return space.status();
    if (rf->roadmap.dimension() != (*space)->dimension())
        return Status::error(file, "/roadmap@dimension",
                             std::to_string(rf->roadmap.dimension()) + " does not match space.dimension " +
                                 std::to_string((*space)->dimension()) + " of " + jobPath);
    return Loaded{std::move(*rf), std::move(*job), *space};
}

void printVerify(const VerifyStats &s, bool json, std::ostream &out)
{
    if (json)
    {
        nlohmann::json j{{"queries", s.queries},
                         {"solved", s.solved},
                         {"success_rate", s.queries ? double(s.solved) / s.queries : 0.0},
                         {"within_bound", s.withinBound},
                         {"stretch", s.stretch},
                         {"additive", s.additive},
                         {"mean_raw_ratio", s.meanRawRatio},
                         {"mean_smoothed_ratio", s.meanSmoothedRatio},
                         {"worst_raw_ratio", s.worstRawRatio},
                         {"mean_astar_us", s.meanSearchSeconds * 1e6}};
        out << j.dump(2) << "\n";
        return;
    }
    out << std::fixed << std::setprecision(4);
    out << "queries " << s.queries << ", solved " << s.solved << " ("
        << 100.0 * s.solved / std::max<std::size_t>(1, s.queries) << " %), within t*opt+4*Delta " << s.withinBound
        << "\n";
    out << "path length / optimal: raw mean " << s.meanRawRatio << ", smoothed mean " << s.meanSmoothedRatio
        << ", worst raw " << s.worstRawRatio << " (t = " << s.stretch << ")\n";
    out << "A* mean " << std::setprecision(2) << s.meanSearchSeconds * 1e6 << " us\n";
}

void printBuild(const Built &b, const std::string &outPath, const std::string &hash, bool json, std::ostream &out)
{
    const Roadmap &g = b.builder->roadmap();
    const auto &d = b.builder->derived();
    if (json)
    {
        nlohmann::json outcomes = nlohmann::json::object();
        for (std::size_t i = 1; i < b.stats.outcomes.size(); ++i)
            outcomes[sampleOutcomeName(static_cast<SampleOutcome>(i))] = b.stats.outcomes[i];
        nlohmann::json j{{"job", b.job.path},
                         {"out", outPath},
                         {"algorithm", algorithmName(b.job.params.algorithm)},
                         {"status", buildStatusName(b.stats.status)},
                         {"vertices", g.numVertices()},
                         {"edges", g.numEdges()},
                         {"components", g.numComponents()},
                         {"vertex_types", typeCountsJson(g)},
                         {"samples", b.stats.samples},
                         {"lattice",
                          {{"points", b.stats.latticePoints},
                           {"valid", b.stats.latticeVertices},
                           {"vertices", typeCount(g, VertexType::Lattice)},
                           {"thin", d.latticeThin},
                           {"pattern", latticePatternName(d.latticeBodyCentred)},
                           {"edges", b.stats.latticeEdges},
                           {"motions", b.stats.latticeMotions},
                           {"tiles_done", b.stats.tilesDone},
                           {"tiles_total", b.stats.tilesTotal},
                           {"seconds", b.stats.latticeSeconds}}},
                         {"sampling_seconds", b.stats.samplingSeconds},
                         {"threads", b.executor->concurrency()},
                         {"outcomes", outcomes},
                         {"cleared_edges", b.stats.clearedEdges},
                         {"commit_checks", b.stats.commitChecks},
                         {"delta", d.delta},
                         {"dense_delta", d.denseDelta},
                         {"stretch", d.stretch},
                         {"interface_stretch", d.interfaceStretch},
                         {"quality_stretch", d.qualityStretch},
                         {"hidden_coverage", b.stats.hiddenCoverage},
                         {"lattice_step", d.latticeStep},
                         {"seconds", b.stats.latticeSeconds + b.stats.samplingSeconds},
                         {"content_hash", hash}};
        if (const ClusterStats &cs = b.builder->clusterStats(); cs.ranks > 1)
            j["cluster"] = detail::clusterJson(cs);
        out << j.dump(2) << "\n";
        return;
    }
    out << std::fixed << std::setprecision(3);
    out << b.job.name << ": " << algorithmName(b.job.params.algorithm) << ", " << buildStatusName(b.stats.status)
        << " after " << b.stats.samples << " samples in " << (b.stats.latticeSeconds + b.stats.samplingSeconds)
        << " s\n";
    out << "  " << g.numVertices() << " vertices (" << typeCounts(g) << "), " << g.numEdges() << " edges, "
        << g.numComponents() << " component(s)\n";
    out << "  Delta " << d.delta << ", delta " << d.denseDelta << ", beta " << d.latticeStep << ", t " << d.stretch
        << ", interface stretch " << d.interfaceStretch << ", quality stretch " << d.qualityStretch << ", seed "
        << b.job.params.seed << "\n";
    if (b.stats.tilesTotal)
        out << "  lattice: " << b.stats.tilesDone << " of " << b.stats.tilesTotal << " tiles, " << b.stats.latticePoints
            << (d.latticeBodyCentred ? " body-centred" : "") << " points, " << b.stats.latticeVertices << " valid, "
            << (d.latticeThin > 0 ? std::to_string(typeCount(g, VertexType::Lattice)) + " kept (thin " +
                                        std::to_string(d.latticeThin) + " Delta), "
                                  : std::string())
            << b.stats.latticeEdges << " edges in " << b.stats.latticeSeconds << " s; sampling "
            << b.stats.samplingSeconds << " s; " << b.executor->concurrency() << " thread(s)\n";
    out << "  wrote " << outPath << " (content hash " << hash << ")\n";
}
}  // namespace

namespace
{
Result<ProgressMode> progressMode(const std::string &flag)
{
    if (flag == "bar" || (flag == "auto" && ::isatty(STDERR_FILENO)))
        return ProgressMode::Bar;
    if (flag == "lines" || flag == "auto")
        return ProgressMode::Lines;
    if (flag == "none")
        return ProgressMode::None;
    return Status::error("--progress", "value", "must be auto, bar, lines or none");
}

CheckpointedBuildOptions buildOptions(const BuildCommand &c, const Built &b)
{
    CheckpointedBuildOptions o;
    o.out = c.out;
    o.identity = buildIdentity(b);
    o.metadata = metadataOf(b);
    o.maxFailures = b.job.params.maxFailures;
    o.coverageFailures = b.job.params.coverageFailures;
    o.fresh = c.fresh;
    o.interval = c.checkpointInterval ? *c.checkpointInterval : b.job.run.checkpointInterval;
    o.maxOverhead = c.checkpointMaxOverhead ? *c.checkpointMaxOverhead : b.job.run.checkpointMaxOverhead;
    o.backgroundWrites = c.backgroundWrites;
    o.logFraction = b.job.run.checkpointLogFraction;
    o.spoolTiles = b.job.run.spoolTiles;
    return o;
}

/// What the build shows on the way: progress, resume and checkpoint events, warnings; and what
/// stops it (signals) and what a forked writer must do first (drop the lock, die with the build).
CheckpointedBuildHooks buildHooks(const Built &b, ProgressReporter &progress, const StopSignals &signals,
                                  OutputLock &lock, std::ostream &err)
{
    CheckpointedBuildHooks h;
    const SpannerBuilder &builder = *b.builder;
    const std::uint64_t maxFailures = b.job.params.maxFailures;
    h.atBoundary = [&builder, &progress, maxFailures]
    { progress.update(progressSnapshot(builder, maxFailures), monotonicSeconds()); };
    h.stopRequested = [&signals] { return signals.requested(); };
    h.onWarning = [&err](BuildWarning w, const std::string &path)
    {
        if (w == BuildWarning::SpoolContinued)
            err << "bolt: warning: continuing the tile phase through " << path
                << " (lattice.spool was on when it began)\n";
        else
            err << "bolt: warning: lattice.spool ignored: the tile phase of " << path << " began without a spool\n";
    };
    h.onResume = [&progress](const ResumeEvent &e)
    {
        char secs[96];
        std::snprintf(secs, sizeof secs, "read %.2f s, restored %.2f s", e.readSeconds, e.restoreSeconds);
        std::string logNote;
        if (e.logRecords > 0 || e.logTornBytes > 0)
            logNote = ", " + std::to_string(e.logRecords) + " incremental checkpoints replayed" +
                      (e.logTornBytes > 0 ? " (a torn last one of " + std::to_string(e.logTornBytes) +
                                                " bytes dropped: its work is done again)"
                                          : std::string());
        progress.event({{"event", "resume"},
                        {"path", e.path},
                        {"phase", e.phase},
                        {"tiles_done", e.tilesDone},
                        {"samples", e.samples},
                        {"vertices", e.vertices},
                        {"log_records", e.logRecords},
                        {"log_torn_bytes", e.logTornBytes},
                        {"read_s", e.readSeconds},
                        {"restore_s", e.restoreSeconds}},
                       "bolt: resuming " + e.path + " (" + e.phase + ", " + std::to_string(e.tilesDone) + " tiles, " +
                           std::to_string(e.samples) + " samples, " + std::to_string(e.vertices) + " vertices; " +
                           secs + logNote + ")",
                       true);
    };
    h.onCheckpoint = [&progress](const CheckpointEvent &e)
    {
        char human[192];
        std::snprintf(human, sizeof human, "bolt: checkpoint %llu %s %s%s (%.2f s, %.1f MB)",
                      static_cast<unsigned long long>(e.writes), e.incremental ? "appended to" : "written to",
                      e.path.c_str(), e.background ? " in the background" : "", e.seconds,
                      static_cast<double>(e.bytes) / 1e6);
        nlohmann::json j{{"event", "checkpoint"}, {"path", e.path},   {"writes", e.writes}, {"seconds", e.seconds},
                         {"bytes", e.bytes},      {"phase", e.phase}, {"status", e.status}};
        if (e.background)
            j["background"] = true;
        if (e.incremental)
            j["incremental"] = true;
        progress.event(j, human);
    };
    h.inWriterChild = [&lock](int parent)
    {
        lock.closeInChild();  // the build's lock is the parent's alone
        return StopSignals::becomeWriterChild(parent);
    };
    return h;
}
}  // namespace

namespace
{
/// rank 0 of a build over ranks (null: this process alone), and how the build ended for them.
struct Ranks
{
    MpiSession *mpi = nullptr;
    bool lost = false;  ///< a worker was lost: end every rank at once (it may never answer)
};

int leadBuild(const BuildCommand &c, Ranks &ranks, std::ostream &out, std::ostream &err)
{
    const auto runStart = std::chrono::steady_clock::now();  // budget.max_seconds counts from here
    if (const Status st = checkOutput(c.out); !st)
        return bad(err, st);
    // One writer per file (a job submitted twice, two ranks misconfigured): held until we exit.
    auto lock = OutputLock::acquire(c.out, "bolt build " + c.job);
    if (!lock)
        return bad(err, lock.status());
    auto prepared = prepareBuild(c.job, c.seed, c.threads);
    if (!prepared)
        return bad(err, prepared.status());
    Built &b = *prepared;
    b.builder->setRunStart(runStart);
    const auto mode = progressMode(c.progress);
    if (!mode)
        return bad(err, mode.status());
    if (ranks.mpi)
    {
        ClusterOptions co;
        co.workerTimeout = b.job.parallel.workerTimeout;
        if (const Status st = detail::collectHellos(ranks.mpi->peers(), buildIdentity(b), b.job.parallel.leaderTimeout,
                                                    co.workerThreads);
            !st)
            return bad(err, st);
        b.builder->setCluster(&ranks.mpi->peers(), co);
    }
    ProgressReporter progress(err, *mode, *mode == ProgressMode::Bar ? 0.5 : b.job.run.progressInterval);
    StopSignals signals;
    if (ranks.mpi)  // a stop signal may mean a rank died: do not wait for its half-sent message
        ranks.mpi->peers().setInterrupt([&signals] { return signals.requested(); });
    CheckpointedBuildHooks hooks = buildHooks(b, progress, signals, *lock, err);
    const SpannerBuilder &builder = *b.builder;
    hooks.stopRequested = [&signals, &builder]
    { return signals.requested() || builder.clusterStopRequested() || !builder.clusterFault(); };
    CheckpointedBuild build(*b.builder, buildOptions(c, b), std::move(hooks));
    const BuildReport r = build.run();
    ranks.lost = !builder.clusterFault();
    if (ranks.mpi)
        ranks.mpi->peers().setInterrupt({});  // (it refers to `signals`, which ends here)
    if (r.outcome == BuildReport::Outcome::Refused)
        return bad(err, r.error);
    b.stats = r.stats;
    progress.update(progressSnapshot(*b.builder, b.job.params.maxFailures), monotonicSeconds(), true);
    progress.finish();
    if (r.outcome == BuildReport::Outcome::Failed)
    {
        err << "bolt: error: " << r.error.toString() << "\n";
        return kExitFailure;
    }
    if (r.outcome == BuildReport::Outcome::Interrupted)
    {
        std::string why = "stopped by " + std::string(StopSignals::name(signals.signal()));
        if (!builder.clusterFault())
            why = "stopped: " + builder.clusterFault().toString();
        else if (!signals.requested() && builder.clusterStopRequested())
            why = "stopped: a worker rank got a stop signal";
        err << "bolt: " << why << " after " << r.stats.tilesDone << " tiles and " << r.stats.samples
            << " samples; checkpoint " << c.out
            << (std::filesystem::exists(checkpointLogPath(c.out)) ? " with " + checkpointLogPath(c.out) : std::string())
            << " written: run the same command to resume\n";
        return kExitInterrupted;
    }
    if (r.outcome == BuildReport::Outcome::AlreadyDone)
        err << "bolt: " << c.out << " is already " << buildStatusName(r.stats.status)
            << " for this job; nothing to do\n";
    printBuild(b, c.out, r.contentHash, c.json, out);
    return kExitOk;
}
}  // namespace

namespace
{
/// Once a rank's exit code is decided: a launcher's SIGTERM to the ranks still exiting (srun
/// --kill-on-bad-exit sends one when the first rank exits 75) must not turn 75 into 143.
void ignoreLateStopSignals()
{
    for (int sig : {SIGTERM, SIGINT, SIGUSR1, SIGHUP})
        std::signal(sig, SIG_IGN);
}
}  // namespace

int runBuild(const BuildCommand &c, std::ostream &out, std::ostream &err)
{
    auto session = MpiSession::fromEnvironment();
    if (!session)
        return bad(err, session.status());
    Ranks ranks;
    ranks.mpi = session->get();
    if (ranks.mpi && ranks.mpi->peers().rank() != 0)
    {
        const int code = detail::serveBuild(c, ranks.mpi->peers(), err);
        ignoreLateStopSignals();
        return code;
    }
    const int code = leadBuild(c, ranks, out, err);
    if (ranks.mpi)
    {
        ignoreLateStopSignals();
        sendFinish(ranks.mpi->peers(), code);
        if (ranks.lost)
        {
            out.flush();
            err.flush();
            ranks.mpi->abort(code);  // a lost rank would hold up MPI_Finalize forever
        }
    }
    return code;
}

int runStatus(const std::string &file, bool json, std::ostream &out, std::ostream &err)
{
    auto s = readCheckpointSummary(file);
    if (!s)
        return bad(err, s.status());
    const auto &st = s->stats;
    const std::string status = s->meta.buildStatus;
    if (json)
    {
        nlohmann::json j{{"file", file},
                         {"checkpoint", s->hasCheckpoint},
                         {"build_status", status},
                         {"vertices", s->vertices},
                         {"edges", s->edges},
                         {"algorithm", s->meta.algorithm},
                         {"space", s->meta.spaceKind},
                         {"seed", s->meta.seed},
                         {"job_hash", s->meta.jobHash}};
        if (s->hasCheckpoint)
        {
            j["phase"] = s->info.phase;
            j["build_hash"] = s->info.buildHash;
            j["writes"] = s->info.writes;
            j["written_at"] = s->info.writtenAt;
            j["tiles_done"] = st.tilesDone;
            j["tiles_total"] = st.tilesTotal;
            j["spooled_tiles"] = s->spooledTiles;
            j["log_records"] = s->logRecords;
            j["samples"] = st.samples;
            j["failures"] = st.consecutiveFailures;
            j["max_failures"] = s->info.maxFailures;
            j["lattice_seconds"] = st.latticeSeconds;
            j["sampling_seconds"] = st.samplingSeconds;
        }
        out << j.dump(2) << "\n";
        return kExitOk;
    }
    out << file << ": " << (s->hasCheckpoint ? "checkpoint" : "roadmap (no checkpoint)") << ", " << status << "\n";
    out << "  " << s->vertices << " vertices, " << s->edges << " edges; " << s->meta.algorithm << ", seed "
        << s->meta.seed << "\n";
    if (s->hasCheckpoint)
    {
        const auto t = static_cast<std::time_t>(s->info.writtenAt);
        char when[64];
        std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
        out << "  phase " << s->info.phase << ": tiles " << st.tilesDone << "/" << st.tilesTotal << ", samples "
            << st.samples << ", consecutive failures " << st.consecutiveFailures << "/" << s->info.maxFailures << "\n";
        if (s->spooledTiles > 0)
            out << "  tile spool " << tileSpoolPath(file) << ": " << s->spooledTiles << " tiles, " << st.latticeVertices
                << " vertices and " << st.latticeEdges << " edges, merged when the last tile is in\n";
        out << "  build time " << formatDuration(st.latticeSeconds + st.samplingSeconds) << " (tiles "
            << formatDuration(st.latticeSeconds) << ", sampling " << formatDuration(st.samplingSeconds)
            << "); checkpoint " << s->info.writes << " written " << when << "\n";
        if (s->logRecords > 0)
            out << "  checkpoint log " << checkpointLogPath(file) << ": the last " << s->logRecords
                << " checkpoints (incremental; resuming replays them, roadmap readers see the file's own "
                << s->info.writes - s->logRecords << ")\n";
    }
    return kExitOk;
}

int runInfo(const std::string &file, bool json, std::ostream &out, std::ostream &err)
{
    auto rf = readRoadmapFile(file);
    if (!rf)
        return bad(err, rf.status());
    const Roadmap &g = rf->roadmap;
    const auto &m = rf->meta;
    if (json)
    {
        nlohmann::json j{{"file", file},
                         {"format_version", rf->formatVersion},
                         {"dimension", g.dimension()},
                         {"vertices", g.numVertices()},
                         {"edges", g.numEdges()},
                         {"components", g.numComponents()},
                         {"vertex_types", typeCountsJson(g)},
                         {"algorithm", m.algorithm},
                         {"space", m.spaceKind},
                         {"delta", m.delta},
                         {"dense_delta", m.denseDelta},
                         {"stretch", m.stretch},
                         {"lattice_step", m.latticeStep},
                         {"seed", m.seed},
                         {"build_status", m.buildStatus},
                         {"samples", m.samples},
                         {"build_seconds", m.buildSeconds},
                         {"job_hash", m.jobHash},
                         {"joint_names", m.jointNames},
                         {"robot_model", m.robotModel},
                         {"robot_model_hash", m.robotModelHash},
                         {"content_hash", rf->contentHash}};
        if (!m.lower.empty())
        {
            j["lower"] = m.lower;
            j["upper"] = m.upper;
        }
        out << j.dump(2) << "\n";
        return kExitOk;
    }
    out << file << ": format " << rf->formatVersion << ", " << m.algorithm << " roadmap, dimension " << g.dimension()
        << "\n";
    out << "  " << g.numVertices() << " vertices (" << typeCounts(g) << "), " << g.numEdges() << " edges, "
        << g.numComponents() << " component(s)\n";
    out << "  Delta " << m.delta << ", delta " << m.denseDelta << ", t " << m.stretch << ", beta " << m.latticeStep
        << ", seed " << m.seed << "\n";
    out << "  build: " << m.buildStatus << ", " << m.samples << " samples, " << m.buildSeconds << " s\n";
    out << "  content hash " << rf->contentHash << ", job hash " << m.jobHash << "\n";
    if (!m.jointNames.empty())
    {
        out << "  columns:";
        for (const auto &n : m.jointNames)
            out << " " << n;
        out << "\n";
    }
    if (!m.lower.empty())
    {
        out << "  bounds:";
        for (std::size_t k = 0; k < m.lower.size(); ++k)
            out << " [" << m.lower[k] << ", " << m.upper[k] << "]";
        out << "\n";
    }
    if (rf->roadmap.metric().anyWraps())
    {
        out << "  continuous (wrap round at +-pi):";
        for (const std::string &name : detail::continuousColumns(rf->roadmap.metric(), m.jointNames))
            out << " " << name;
        out << "\n";
    }
    if (!m.robotModel.empty())
        out << "  robot model " << m.robotModel << " (hash " << m.robotModelHash << ")\n";
    return kExitOk;
}

int runVerify(const VerifyCommand &c, std::ostream &out, std::ostream &err)
{
    {
        auto job = loadJob(c.job);
        if (!job)
            return bad(err, job.status());
        if (job->robot)
            return detail::runArmVerify(c, *job, out, err);
    }
    for (const auto &[given, flag] : {std::pair{c.blocked.has_value(), "--blocked"},
                                      {c.referenceRuns.has_value(), "--reference-runs"},
                                      {c.coverageSamples.has_value(), "--coverage-samples"},
                                      {c.separationSamples.has_value(), "--separation-samples"},
                                      {c.separationBins.has_value(), "--separation-bins"},
                                      {c.separationPairSamples.has_value(), "--separation-pair-samples"},
                                      {!c.records.empty(), "--records"},
                                      {!c.scene.empty(), "--scene"},
                                      {c.searchWeight.has_value(), "--search-weight"},
                                      {c.quickWeight.has_value(), "--quick-weight"},
                                      {c.shortcutRounds.has_value(), "--shortcut-rounds"}})
        if (given)
            return bad(err, Status::error(c.job, flag, "works on robot jobs only (space.robot)"));
    auto l = loadWithJob(c.file, c.job);
    if (!l)
        return bad(err, l.status());
    GridReference ref(*l->space);
    const std::size_t n = c.queries.value_or(l->job.verify.queries);
    const auto queries = makeQueries(*l->space, ref, n, c.seed.value_or(l->job.verify.seed));
    auto nn = buildNearest(l->file.roadmap, *l->space, l->file.meta.delta);
    const auto s = verifyRoadmap(l->file.roadmap, nn, *l->space, l->file.meta.delta, l->file.meta.stretch, queries);
    printVerify(s, c.json, out);
    return kExitOk;
}

int runRender(const RenderCommand &c, std::ostream &out, std::ostream &err)
{
    if (c.files.empty())
        return bad(err, Status::error("", "FILE", "at least one roadmap file is needed"));
    const Status outOk = checkOutput(c.out);
    if (!outOk)
        return bad(err, outOk);
    auto job = loadJob(c.job);
    if (!job)
        return bad(err, job.status());
    if (job->robot)
        return detail::runArmRender(c, *job, out, err);
    auto space = makeSpace(*job);
    if (!space)
        return bad(err, space.status());
    std::vector<RoadmapFile> files;
    for (const auto &f : c.files)
    {
        auto rf = readRoadmapFile(f);
        if (!rf)
            return bad(err, rf.status());
        if (rf->roadmap.dimension() < 2)
            return bad(err, Status::error(f, "/roadmap@dimension", "cannot draw a 1-D roadmap"));
        files.push_back(std::move(*rf));
    }
    std::vector<RenderPanel> panels;
    for (const auto &rf : files)
    {
        std::ostringstream t;
        t << (rf.meta.algorithm == "bolt"     ? "Bolt"
              : rf.meta.algorithm == "spars2" ? "SPARS2"
                                              : rf.meta.algorithm)
          << ": " << rf.roadmap.numVertices() << " vertices, " << rf.roadmap.numEdges() << " edges";
        panels.push_back({&rf.roadmap, t.str()});
    }
    const Status s = renderRoadmaps(c.out, (*space)->map(), panels);
    if (!s)
    {
        err << "bolt: error: " << s.toString() << "\n";
        return kExitFailure;
    }
    out << "wrote " << c.out << "\n";
    return kExitOk;
}

int runJob(const std::string &jobPath, const std::string &outDir, std::ostream &out, std::ostream &err)
{
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec)
        return bad(err, Status::error(outDir, "--out-dir", "cannot create folder: " + ec.message()));
    auto b = buildFromJob(jobPath, std::nullopt);
    if (!b)
        return bad(err, b.status());
    const std::string h5 = (std::filesystem::path(outDir) / (b->job.name + ".h5")).string();
    const std::string png = (std::filesystem::path(outDir) / (b->job.name + ".png")).string();
    const Status w = writeRoadmapFile(h5, b->builder->roadmap(), metadataOf(*b));
    if (!w)
    {
        err << "bolt: error: " << w.toString() << "\n";
        return kExitFailure;
    }
    printBuild(*b, h5, roadmapContentHash(b->builder->roadmap()), false, out);
    if (b->arm)
        return kExitOk;  // verification against a dense reference: `bolt verify` (maps) / tests (arms)
    Roadmap g = b->builder->roadmap();
    GridReference ref(*b->space);
    const auto queries = makeQueries(*b->space, ref, b->job.verify.queries, b->job.verify.seed);
    auto nn = buildNearest(g, *b->space, b->builder->derived().delta);
    const auto s = verifyRoadmap(g, nn, *b->space, b->builder->derived().delta, b->builder->derived().stretch, queries);
    printVerify(s, false, out);
    std::ostringstream title;
    title << (b->job.params.algorithm == Algorithm::Bolt ? "Bolt" : "SPARS2") << ": " << g.numVertices()
          << " vertices, " << g.numEdges() << " edges";
    const Status r = renderRoadmaps(png, b->space->map(), {{&g, title.str()}});
    if (!r)
    {
        err << "bolt: error: " << r.toString() << "\n";
        return kExitFailure;
    }
    out << "  picture " << png << "\n";
    return kExitOk;
}
}  // namespace bolt
