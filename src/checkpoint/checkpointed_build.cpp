#include "bolt/checkpoint/checkpointed_build.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "bolt/storage/tile_spool_file.hpp"
#include "bolt/storage/checkpoint_file.hpp"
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
    CheckpointInfo info;
    std::unique_ptr<TileSpoolFile> spool;
    Status writeError = Status::ok();
    double lastWrite = 0;                             ///< monotonic time of the last write's end
    double lastWriteSeconds = 0, lastWriteBytes = 0;  ///< the last checkpoint (stretches the interval)
    pid_t writer = -1;                                ///< the forked writer in flight
    double writerStart = 0, writerBytes = 0;
    bool stopped = false;  ///< stopRequested said so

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

    /// Resume the checkpoint at opt.out, or refuse it: a file we cannot resume is never
    /// overwritten without `fresh`. Nothing is written here.
    Status resume(ResumeEvent &event, bool &resumed)
    {
        resumed = false;
        if (opt.fresh || !std::filesystem::exists(opt.out))
            return Status::ok();
        const double tRead = monotonicSeconds();
        auto ck = readCheckpointFile(opt.out);
        if (!ck)
            return Status::error(ck.status().file(), ck.status().field(),
                                 ck.status().message() + "; not resumed and left as it is (--fresh starts over)");
        if (ck->info.buildHash != info.buildHash)
            return Status::error(opt.out, "/checkpoint@build_hash",
                                 "belongs to another build (" + ck->info.buildHash + ", this job is " + info.buildHash +
                                     "); left as it is (--fresh starts over, or pick another --out)");
        info.writes = ck->info.writes;
        event.path = opt.out;
        event.phase = ck->info.phase;
        event.samples = ck->state.stats.samples;
        event.tilesDone = ck->state.stats.tilesDone;
        const double tRestore = monotonicSeconds();
        try
        {
            builder.restore(std::move(ck->file.roadmap), std::move(ck->state));
        }
        catch (const std::invalid_argument &e)
        {
            return Status::error(opt.out, "/checkpoint", e.what());
        }
        event.vertices = builder.roadmap().numVertices();
        event.readSeconds = tRestore - tRead;
        event.restoreSeconds = monotonicSeconds() - tRestore;
        resumed = true;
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

    /// Writes the builder as it is now, counting the write in `inf` (the child's copy, or info).
    Status writeNow(const std::string &status, CheckpointInfo &inf) const
    {
        if (spool && builder.spooledTiles() > 0)
            if (const Status st = spool->sync(); !st)
                return st;  // the checkpoint must not count tiles that are not on disk
        RoadmapMetadata meta = metadataNow();
        meta.buildStatus = status;
        const SpannerState state = builder.state();
        inf.phase = checkpointPhase(state);
        ++inf.writes;
        inf.writtenAt = unixSeconds();
        return writeCheckpointFile(opt.out, builder.roadmap(), meta, inf, state);
    }

    void reportCheckpoint(double seconds, double bytesEstimate, const std::string &status, bool background)
    {
        lastWriteSeconds = seconds;
        lastWriteBytes = bytesEstimate;
        if (!hooks.onCheckpoint)
            return;
        std::error_code ec;
        const auto bytes = std::filesystem::file_size(opt.out, ec);
        CheckpointEvent e;
        e.path = opt.out;
        e.phase = info.phase;
        e.status = status;
        e.writes = info.writes;
        e.bytes = ec ? 0 : static_cast<std::uint64_t>(bytes);
        e.seconds = seconds;
        e.background = background;
        hooks.onCheckpoint(e);
    }

    Status writeCheckpoint(const std::string &status)
    {
        const double t0 = monotonicSeconds();
        const Status st = writeNow(status, info);
        lastWrite = monotonicSeconds();
        if (!st)
        {
            --info.writes;
            return st;
        }
        reportCheckpoint(lastWrite - t0, currentBytes(), status, false);
        return st;
    }

    // Periodic checkpoints are written by a forked child from its copy-on-write snapshot of the
    // builder, so the build does not stall for the write (the tile pipeline would drain: +21 %
    // wall time at a 30 s interval on a 1.6M-vertex build, docs/BENCHMARKS.md). The child uses no
    // threads and reports through its exit code; at most one is in flight, and it is reaped
    // before any other write.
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
            return;  // stopped by a signal with the build: nothing written, the build writes its own
        if (r < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            writeError = Status::error(opt.out, "file", "the checkpoint write failed (see above)");
            return;
        }
        ++info.writes;
        reportCheckpoint(monotonicSeconds() - writerStart, writerBytes, "in progress", true);
    }

    Status startWriter()
    {
        const pid_t parent = ::getpid();
        const pid_t pid = ::fork();
        if (pid < 0)
            return writeCheckpoint("in progress");  // no fork: write here
        if (pid == 0)
        {
            if (hooks.inWriterChild && !hooks.inWriterChild(static_cast<int>(parent)))
                ::_exit(1);
            CheckpointInfo mine = info;
            const Status st = writeNow("in progress", mine);
            if (!st)
            {
                const std::string line = "bolt: error: " + st.toString() + "\n";
                [[maybe_unused]] const auto n = ::write(STDERR_FILENO, line.data(), line.size());
            }
            ::_exit(st ? 0 : 1);
        }
        writer = pid;
        writerStart = monotonicSeconds();
        writerBytes = currentBytes();
        info.phase = runningPhase();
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
        const double delay = checkpointDelay(
            opt.interval, predictWriteSeconds(currentBytes(), lastWriteBytes, lastWriteSeconds), opt.maxOverhead);
        if (opt.interval > 0 && writer < 0 && monotonicSeconds() - lastWrite >= delay)
        {
            lastWrite = monotonicSeconds();
            writeError = opt.backgroundWrites ? startWriter() : writeCheckpoint("in progress");
            if (!writeError)
                return true;
        }
        return false;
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
                writeError = writeCheckpoint("in progress");  // end of the tile phase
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
        return info.writes ? "the last checkpoint " + opt.out + " is intact" : "no checkpoint was written";
    }

    BuildReport run()
    {
        BuildReport r;
        info.buildHash = opt.identity;
        info.maxFailures = opt.maxFailures;
        info.coverageFailures = opt.coverageFailures;
        removeStaleTempFiles(opt.out);
        ResumeEvent resumed;
        bool didResume = false;
        if (Status st = resume(resumed, didResume); !st)
            return refuse(r, st);
        if (Status st = setUpSpool(); !st)
            return refuse(r, st);  // before the resume notice: a refusal says one thing
        if (didResume && hooks.onResume)
            hooks.onResume(resumed);
        const std::uint64_t samplesBefore = builder.stats().samples, tilesBefore = builder.stats().tilesDone;
        lastWrite = monotonicSeconds();
        work();
        r.stats = builder.stats();
        if (!writeError)
            return fail(r, Status::error(writeError.file(), writeError.field(),
                                         writeError.message() + "; the build stopped, " + intactNote()));
        const bool unchanged = r.stats.samples == samplesBefore && r.stats.tilesDone == tilesBefore && info.writes > 0;
        if (!unchanged || r.stats.status == BuildStatus::Interrupted)
            if (const Status w = writeCheckpoint(buildStatusName(r.stats.status)); !w)
                return fail(r, Status::error(w.file(), w.field(), w.message() + "; " + intactNote()));
        dropSpoolIfMerged();
        r.writes = info.writes;
        r.contentHash = roadmapContentHash(builder.roadmap());
        if (r.stats.status == BuildStatus::Interrupted)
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
