#include "bolt/checkpoint/checkpointed_build.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "bolt/storage/tile_spool_file.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/storage/checkpoint_log.hpp"
#include "bolt/util/atomic_file.hpp"
#include "bolt/util/clock.hpp"

namespace bolt
{
double checkpointDelay(double interval, double writeSeconds, double maxOverhead)
{
    if (!(maxOverhead > 0))
        return interval;
    return std::max(interval, writeSeconds / maxOverhead);
}

double predictWriteSeconds(double bytes, double lastBytes, double lastSeconds)
{
    const double rate = lastBytes > 0 && lastSeconds > 0 ? lastBytes / lastSeconds : 100e6;
    return bytes / rate;
}

bool appendLogRecord(double logBytes, double snapshotBytes, double logFraction, double secondsSinceFull,
                     double fullSeconds, double maxOverhead)
{
    if (logBytes < logFraction * snapshotBytes)
        return true;
    if (logBytes >= snapshotBytes)
        return false;
    return maxOverhead > 0 && secondsSinceFull < fullSeconds / maxOverhead;
}

double checkpointBytes(std::size_t dimension, std::size_t vertices, std::size_t edges)
{
    return static_cast<double>(vertices) * static_cast<double>(8 * dimension + 1) + 32.0 * static_cast<double>(edges);
}

std::string tileSpoolPath(const std::string &out)
{
    return out + ".tiles";
}

struct CheckpointedBuild::Impl
{
    SpannerBuilder &builder;
    CheckpointedBuildOptions opt;
    CheckpointedBuildHooks hooks;
    CheckpointInfo info;  ///< of the last checkpoint written (full or a log record)
    std::unique_ptr<TileSpoolFile> spool;
    /// The log that follows the last full checkpoint (the builder records its delta from the last
    /// checkpoint); null: the next checkpoint is a full one.
    std::unique_ptr<CheckpointLog> log;
    /// No log yet, but the builder records its delta from OUT as resumed (logAfter): the log is
    /// created with the first record.
    bool logPending = false;
    CheckpointInfo logAfter;
    Status writeError = Status::ok();
    double lastWrite = 0;  ///< monotonic time of the last write's end (full or record)
    double lastFullWrite = 0, lastFullSeconds = 0, lastFullBytes = 0;  ///< the last full checkpoint
    double lastRecordSeconds = 0, lastRecordBytes = 0;                 ///< the last log record
    double snapshotBytes = 0;  ///< OUT's size at the last full checkpoint (the log's fold point)
    double markBytes = 0;      ///< currentBytes() at the last checkpoint (a record holds the growth since)
    pid_t writer = -1;         ///< the forked writer in flight
    double writerStart = 0;
    CheckpointInfo forked;  ///< what the forked writer writes
    bool stopped = false;   ///< stopRequested said so

    Impl(SpannerBuilder &b, CheckpointedBuildOptions o, CheckpointedBuildHooks h)
        : builder(b), opt(std::move(o)), hooks(std::move(h))
    {
    }

    void warn(BuildWarning w, const std::string &path) const
    {
        if (hooks.onWarning)
            hooks.onWarning(w, path);
    }
    double currentBytes() const
    {
        const Roadmap &g = builder.roadmap();
        return checkpointBytes(g.dimension(), g.numVertices(), g.numEdges());
    }
    const char *runningPhase() const { return builder.latticeDone() ? "sampling" : "tiles"; }
    std::string logPath() const { return checkpointLogPath(opt.out); }
    double outBytes() const
    {
        std::error_code ec;
        const auto n = std::filesystem::file_size(opt.out, ec);
        return ec ? 0.0 : static_cast<double>(n);
    }

    /// Resume the checkpoint at opt.out and the log records that follow it, or refuse them: a
    /// file we cannot resume is never overwritten without `fresh`. Nothing is written here (a
    /// stale log is removed: it follows an older checkpoint than OUT).
    Status resume(ResumeEvent &event, bool &resumed)
    {
        resumed = false;
        if (opt.fresh || !std::filesystem::exists(opt.out))
            return Status::ok();
        const double tRead = monotonicSeconds();
        auto ck = readCheckpointFile(opt.out);
        auto notResumed = [&](const Status &st, const std::string &also)
        {
            return Status::error(
                st.file(), st.field(),
                st.message() + "; not resumed, " + opt.out + also + " left as it is (--fresh starts over)");
        };
        if (!ck)
            return notResumed(ck.status(), "");
        if (ck->info.buildHash != info.buildHash)
            return Status::error(opt.out, "/checkpoint@build_hash",
                                 "belongs to another build (" + ck->info.buildHash + ", this job is " + info.buildHash +
                                     "); left as it is (--fresh starts over, or pick another --out)");
        info.writes = ck->info.writes;
        info.writtenAt = ck->info.writtenAt;
        info.phase = ck->info.phase;
        const double tRestore = monotonicSeconds();
        try
        {
            builder.restore(std::move(ck->file.roadmap), std::move(ck->state));
        }
        catch (const std::invalid_argument &e)
        {
            return Status::error(opt.out, "/checkpoint", e.what());
        }
        if (const Status st = replayLog(event); !st)
            return notResumed(st, " and " + logPath());
        event.path = opt.out;
        event.phase = info.phase;
        event.samples = builder.stats().samples;
        event.tilesDone = builder.stats().tilesDone;
        event.vertices = builder.roadmap().numVertices();
        event.readSeconds = tRestore - tRead;
        event.restoreSeconds = monotonicSeconds() - tRestore;
        snapshotBytes = outBytes();
        markBytes = currentBytes();
        resumed = true;
        return Status::ok();
    }

    /// After restoring OUT: the records of OUT.log when it follows OUT (then kept open to append
    /// to), else a stale log is removed and a new one started (OUT is the state now: the next
    /// checkpoint can be a record).
    Status replayLog(ResumeEvent &event)
    {
        std::error_code ec;
        const std::string path = logPath();
        if (!std::filesystem::exists(path, ec))
            return startLogAfterResume();
        auto opened = CheckpointLog::open(path);
        if (!opened)
            return opened.status();
        std::unique_ptr<CheckpointLog> l = std::move(*opened);
        const CheckpointLogHeader &h = l->header();
        if (!h.follows(info.buildHash, info.writes, info.writtenAt) || h.dimension != builder.roadmap().dimension())
        {
            l.reset();
            std::filesystem::remove(path, ec);  // follows another checkpoint of this file: nobody counts on it
            return startLogAfterResume();
        }
        CheckpointLogRecord rec;
        for (;;)
        {
            const std::string field = "record " + std::to_string(l->records());
            Result<bool> got = l->next(rec);
            if (!got)
                return got.status();
            if (!*got)
                break;
            try
            {
                builder.applyDelta(std::move(rec.delta));
            }
            catch (const std::invalid_argument &e)
            {
                return Status::error(path, field, e.what());
            }
            info.writes = rec.writes;
            info.writtenAt = rec.writtenAt;
            info.phase = rec.phase;
        }
        event.logRecords = l->records();
        event.logTornBytes = l->tornBytes();
        if (opt.logFraction > 0)
        {
            log = std::move(l);
            builder.beginDelta();
        }
        return Status::ok();
    }

    /// After a resume without a log: OUT is the state now, so the next checkpoint can be a record;
    /// the log is created with it (a resume writes nothing).
    Status startLogAfterResume()
    {
        if (!(opt.logFraction > 0) || info.phase == "done")
            return Status::ok();
        logAfter = info;
        logPending = true;
        builder.beginDelta();
        return Status::ok();
    }

    /// The tile spool (lattice.spool): the one a restored spooled tile phase counts on (verified
    /// and cut back to its tiles), a new one for a spooled tile phase that has not begun, or none
    /// (a stale OUT.tiles is removed). Errors name OUT.tiles and the field.
    Status setUpSpool()
    {
        const std::string path = tileSpoolPath(opt.out);
        const std::size_t dim = builder.roadmap().dimension();
        const bool spools = opt.spoolTiles && builder.params().switches.lattice && !builder.latticeDone();
        if (const std::uint64_t n = builder.spooledTiles(); n > 0)
        {
            auto sp = TileSpoolFile::open(path, info.buildHash, dim, n);
            if (!sp)
                return Status::error(sp.status().file(), sp.status().field(),
                                     sp.status().message() + "; " + opt.out +
                                         " needs it to resume and is left as it is (--fresh starts over)");
            spool = std::move(*sp);
            if (!opt.spoolTiles)
                warn(BuildWarning::SpoolContinued, path);
        }
        else if (spools && builder.stats().tilesDone > 0)
            warn(BuildWarning::SpoolIgnored, opt.out);
        else if (spools)
        {
            auto sp = TileSpoolFile::create(path, info.buildHash, dim);
            if (!sp)
                return sp.status();
            spool = std::move(*sp);
        }
        std::error_code ec;
        if (!spool && std::filesystem::exists(path, ec))
            std::filesystem::remove(path, ec);  // of an earlier build of this file: nobody counts on it
        builder.setTileSpool(spool.get());
        return Status::ok();
    }

    void dropSpoolIfMerged()
    {
        if (spool && builder.spooledTiles() == 0)
        {
            const std::string path = spool->path();
            builder.setTileSpool(nullptr);
            spool.reset();
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
    }

    /// The caller's metadata with what the builder knows filled in.
    RoadmapMetadata metadataNow() const
    {
        RoadmapMetadata m = opt.metadata;
        const DerivedParams &d = builder.derived();
        m.algorithm = algorithmName(builder.params().algorithm);
        m.delta = d.delta;
        m.denseDelta = d.denseDelta;
        m.stretch = d.stretch;
        m.latticeStep = d.latticeStep;
        m.seed = builder.params().seed;
        m.lower = builder.space().lower();
        m.upper = builder.space().upper();
        m.samples = builder.stats().samples;
        m.buildSeconds = builder.stats().latticeSeconds + builder.stats().samplingSeconds;
        return m;
    }

    /// The checkpoint must not count tiles that are not on disk.
    Status syncSpool() const
    {
        if (spool && builder.spooledTiles() > 0)
            return spool->sync();
        return Status::ok();
    }

    /// The info of the next checkpoint: one more write, now.
    CheckpointInfo nextInfo() const
    {
        CheckpointInfo i = info;
        ++i.writes;
        i.writtenAt = unixSeconds();
        return i;
    }

    /// Writes the builder as it is now as a full checkpoint `inf` (its phase filled in here).
    Status writeFull(const std::string &status, CheckpointInfo &inf) const
    {
        if (const Status st = syncSpool(); !st)
            return st;
        RoadmapMetadata meta = metadataNow();
        meta.buildStatus = status;
        const SpannerState state = builder.state();
        inf.phase = checkpointPhase(state);
        return writeCheckpointFile(opt.out, builder.roadmap(), meta, inf, state);
    }

    /// After the full checkpoint `inf` of the builder's state now: the log that follows it (none
    /// when incremental checkpoints are off or `last`), and the builder's mark.
    Status followFull(const CheckpointInfo &inf, bool last)
    {
        log.reset();
        logPending = false;
        builder.endDelta();
        std::error_code ec;
        if (last || !(opt.logFraction > 0))
        {
            std::filesystem::remove(logPath(), ec);  // stale now: it follows an older checkpoint
            return Status::ok();
        }
        if (const Status st = createLog(inf); !st)
            return st;
        builder.beginDelta();
        return Status::ok();
    }

    /// A new, empty log that follows the full checkpoint `inf` (replacing any log there).
    Status createLog(const CheckpointInfo &inf)
    {
        CheckpointLogHeader h;
        h.identity = info.buildHash;
        h.dimension = static_cast<std::uint32_t>(builder.roadmap().dimension());
        h.snapshotWrites = inf.writes;
        h.snapshotWrittenAt = inf.writtenAt;
        auto created = CheckpointLog::create(logPath(), h);
        if (!created)
            return created.status();
        log = std::move(*created);
        return Status::ok();
    }

    void report(double seconds, double bytes, const std::string &status, bool background, bool incremental)
    {
        if (!hooks.onCheckpoint)
            return;
        CheckpointEvent e;
        e.path = incremental ? logPath() : opt.out;
        e.phase = info.phase;
        e.status = status;
        e.writes = info.writes;
        e.bytes = static_cast<std::uint64_t>(bytes);
        e.seconds = seconds;
        e.background = background;
        e.incremental = incremental;
        hooks.onCheckpoint(e);
    }

    /// A full checkpoint in this process; `last`: the build's end (no log follows it).
    Status writeFullCheckpoint(const std::string &status, bool last)
    {
        const double t0 = monotonicSeconds();
        CheckpointInfo inf = nextInfo();
        const Status st = writeFull(status, inf);
        lastWrite = monotonicSeconds();
        if (!st)
            return st;
        info = inf;
        return fullWritten(lastWrite - t0, status, false, last);
    }

    /// Bookkeeping after a full checkpoint (info is its info), written `seconds` long.
    Status fullWritten(double seconds, const std::string &status, bool background, bool last)
    {
        lastFullWrite = lastWrite;
        lastFullSeconds = seconds;
        lastFullBytes = currentBytes();
        snapshotBytes = outBytes();
        const Status follow = background ? Status::ok() : followFull(info, last);
        markBytes = currentBytes();
        report(seconds, snapshotBytes, status, background, false);
        return follow;
    }

    /// An incremental checkpoint: what changed since the last one, appended to the log.
    Status writeRecord(const std::string &status)
    {
        const double t0 = monotonicSeconds();
        if (const Status st = syncSpool(); !st)
            return st;
        if (!log)
        {
            if (const Status st = createLog(logAfter); !st)
                return st;
            logPending = false;
        }
        CheckpointLogRecord rec;
        rec.writes = info.writes + 1;
        rec.writtenAt = unixSeconds();
        rec.status = status;
        rec.delta = builder.takeDelta();
        rec.phase = checkpointPhase(rec.delta.now);
        const std::uint64_t before = log->bytes();
        const Status st = log->append(rec);
        lastWrite = monotonicSeconds();
        if (!st)
        {
            log.reset();  // the build stops: OUT and the records before this one are intact
            return st;
        }
        info.writes = rec.writes;
        info.writtenAt = rec.writtenAt;
        info.phase = rec.phase;
        lastRecordSeconds = lastWrite - t0;
        lastRecordBytes = static_cast<double>(log->bytes() - before);
        markBytes = currentBytes();
        report(lastRecordSeconds, lastRecordBytes, status, false, true);
        return Status::ok();
    }

    /// Whether the next periodic checkpoint is a log record (appendLogRecord, when a log follows
    /// the last full checkpoint).
    /// A record can follow: a log (or one to start) and the builder's delta from its last checkpoint.
    bool canAppend() const { return (log || logPending) && builder.recordingDelta(); }

    bool nextIsRecord() const
    {
        if (!canAppend())
            return false;
        if (logPending)
            return true;
        return appendLogRecord(static_cast<double>(log->bytes()), snapshotBytes, opt.logFraction,
                               monotonicSeconds() - lastFullWrite,
                               predictWriteSeconds(currentBytes(), lastFullBytes, lastFullSeconds), opt.maxOverhead);
    }

    // Periodic full checkpoints can be written by a forked child from its copy-on-write snapshot
    // of the builder, so the build does not stall for the write (the tile pipeline would drain:
    // +21 % wall time at a 30 s interval on a 1.6M-vertex build, docs/BENCHMARKS.md). The child
    // uses no threads and reports through its exit code; at most one is in flight, and it is
    // reaped before any other write. The builder's mark is set at the fork, and the log that
    // follows the child's checkpoint is started when the child has written it.
    void reapWriter(bool block)
    {
        if (writer < 0)
            return;
        int status = 0;
        const pid_t r = ::waitpid(writer, &status, block ? 0 : WNOHANG);
        if (r == 0)
            return;  // still writing
        writer = -1;
        if (r > 0 && WIFEXITED(status) && WEXITSTATUS(status) == kCheckpointWriterStopped)
            return;  // stopped by a signal with the build: nothing written, the build writes a full one
        if (r < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            writeError = Status::error(opt.out, "file", "the checkpoint write failed (see above)");
            return;
        }
        info = forked;
        info.phase = runningPhase();
        const double seconds = monotonicSeconds() - writerStart;
        writeError = fullWritten(seconds, "in progress", true, false);
        if (writeError.isOk() && opt.logFraction > 0)
            writeError = createLog(forked);  // the builder was marked at the fork: records start from the child's state
    }

    Status startWriter()
    {
        const pid_t parent = ::getpid();
        forked = nextInfo();
        const pid_t pid = ::fork();
        if (pid < 0)
            return writeFullCheckpoint("in progress", false);  // no fork: write here
        if (pid == 0)
        {
            if (hooks.inWriterChild && !hooks.inWriterChild(static_cast<int>(parent)))
                ::_exit(1);
            CheckpointInfo mine = forked;
            const Status st = writeFull("in progress", mine);
            if (!st)
            {
                const std::string line = "bolt: error: " + st.toString() + "\n";
                [[maybe_unused]] const auto n = ::write(STDERR_FILENO, line.data(), line.size());
            }
            ::_exit(st ? 0 : 1);
        }
        writer = pid;
        writerStart = monotonicSeconds();
        // The log of the last checkpoint ends here; the delta from the child's state starts here.
        log.reset();
        logPending = false;
        if (opt.logFraction > 0)
            builder.beginDelta();
        else
            builder.endDelta();
        markBytes = currentBytes();
        return Status::ok();
    }

    /// Polled between units of work: the state is consistent. true stops the build.
    bool atBoundary()
    {
        if (hooks.atBoundary)
            hooks.atBoundary();
        reapWriter(false);
        if (!writeError)
            return true;  // stop cleanly: the previous checkpoint is intact
        if (hooks.stopRequested && hooks.stopRequested())
        {
            stopped = true;
            return true;
        }
        if (!(opt.interval > 0) || writer >= 0)
            return false;
        const bool record = nextIsRecord();
        const double predicted =
            record ? predictWriteSeconds(std::max(0.0, currentBytes() - markBytes), lastRecordBytes, lastRecordSeconds)
                   : predictWriteSeconds(currentBytes(), lastFullBytes, lastFullSeconds);
        if (monotonicSeconds() - lastWrite < checkpointDelay(opt.interval, predicted, opt.maxOverhead))
            return false;
        lastWrite = monotonicSeconds();
        if (record)
            writeError = writeRecord("in progress");
        else
            writeError = opt.backgroundWrites ? startWriter() : writeFullCheckpoint("in progress", false);
        return !writeError;
    }

    /// The two phases, from wherever the builder is.
    void work()
    {
        auto boundary = [this] { return atBoundary(); };
        const bool wasLatticeDone = builder.latticeDone();
        if (const Status st = builder.runLattice(boundary); !st)
            writeError = st;  // the spool's appends and reads
        if (writeError.isOk() && builder.latticeDone() && !stopped)
        {
            reapWriter(true);
            if (writeError.isOk() && !wasLatticeDone && builder.stats().tilesDone > 0)
                writeError = writeFullCheckpoint("in progress", false);  // end of the tile phase
            if (writeError.isOk())
            {
                dropSpoolIfMerged();  // that checkpoint holds the merged roadmap
                builder.runSampling(boundary);
            }
        }
        reapWriter(true);               // its rename must come before ours
        removeStaleTempFiles(opt.out);  // e.g. of a writer killed with an earlier run
    }

    std::string intactNote() const
    {
        if (!info.writes)
            return "no checkpoint was written";
        return "the last checkpoint " + opt.out + (log ? " (with " + logPath() + ")" : std::string()) + " is intact";
    }

    BuildReport run()
    {
        BuildReport r;
        info.buildHash = opt.identity;
        info.maxFailures = opt.maxFailures;
        info.coverageFailures = opt.coverageFailures;
        removeStaleTempFiles(opt.out);
        removeStaleTempFiles(logPath());
        ResumeEvent resumed;
        bool didResume = false;
        if (Status st = resume(resumed, didResume); !st)
            return refuse(r, st);
        if (Status st = setUpSpool(); !st)
            return refuse(r, st);  // before the resume notice: a refusal says one thing
        if (didResume && hooks.onResume)
            hooks.onResume(resumed);
        const std::uint64_t samplesBefore = builder.stats().samples, tilesBefore = builder.stats().tilesDone;
        lastWrite = lastFullWrite = monotonicSeconds();
        work();
        r.stats = builder.stats();
        if (!writeError)
            return fail(r, Status::error(writeError.file(), writeError.field(),
                                         writeError.message() + "; the build stopped, " + intactNote()));
        // Unchanged: nothing was done since the resume and OUT alone holds the state (records in
        // the log must be folded into the roadmap file).
        const bool unchanged = r.stats.samples == samplesBefore && r.stats.tilesDone == tilesBefore &&
                               info.writes > 0 && !(log && log->records() > 0);
        const bool interrupted = r.stats.status == BuildStatus::Interrupted;
        if (!unchanged || interrupted)
        {
            // A stop appends to the log when there is one (its time does not grow with the
            // roadmap); the end of the build is a full checkpoint, the documented roadmap file.
            const std::string status = buildStatusName(r.stats.status);
            const Status w =
                interrupted && canAppend() ? writeRecord(status) : writeFullCheckpoint(status, !interrupted);
            if (!w)
                return fail(r, Status::error(w.file(), w.field(), w.message() + "; " + intactNote()));
        }
        else if (!interrupted && log)
        {
            // Already done: OUT holds the end; an empty log is of no use.
            log.reset();
            std::error_code ec;
            std::filesystem::remove(logPath(), ec);
        }
        dropSpoolIfMerged();
        r.writes = info.writes;
        if (!interrupted)  // a stop stays bounded by what changed: the hash is a pass over the whole roadmap
            r.contentHash = roadmapContentHash(builder.roadmap());
        if (interrupted)
            r.outcome = BuildReport::Outcome::Interrupted;
        else
            r.outcome = unchanged ? BuildReport::Outcome::AlreadyDone : BuildReport::Outcome::Finished;
        return r;
    }
    BuildReport refuse(BuildReport &r, const Status &st)
    {
        r.outcome = BuildReport::Outcome::Refused;
        r.error = st;
        r.stats = builder.stats();
        return r;
    }
    BuildReport fail(BuildReport &r, const Status &st)
    {
        r.outcome = BuildReport::Outcome::Failed;
        r.error = st;
        r.writes = info.writes;
        return r;
    }
};

CheckpointedBuild::CheckpointedBuild(SpannerBuilder &builder, CheckpointedBuildOptions options,
                                     CheckpointedBuildHooks hooks)
    : impl_(std::make_unique<Impl>(builder, std::move(options), std::move(hooks)))
{
}

CheckpointedBuild::~CheckpointedBuild() = default;

BuildReport CheckpointedBuild::run()
{
    return impl_->run();
}
}  // namespace bolt
