#pragma once
// A spanner build that checkpoints itself (docs/FORMAT.md "Checkpoint" and "Tile spool"): it
// resumes the checkpoint at its output path or refuses it (a file it cannot resume is never
// overwritten unless asked to start over), keeps the tile spool beside it, writes checkpoints on a
// schedule (by default in a forked child, so the build does not stall for the write), and stops
// cleanly when asked between two units of work. Whatever stops it, the file left behind resumes
// to the roadmap an uninterrupted build gives. `bolt build` is this class plus flag parsing,
// progress display and signals.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Exit code of a forked checkpoint writer that a stop signal ended before it wrote (not a
/// failed write: the build writes its own checkpoint then).
constexpr int kCheckpointWriterStopped = 3;

/// Seconds from one periodic checkpoint to the next: the configured interval, stretched so that
/// writing (a write predicted to take `writeSeconds`) stays within `maxOverhead` of build time.
/// A checkpoint's cost grows with the roadmap (about 2-3 s per million vertices of a 6-DOF
/// lattice roadmap here) while the interval is fixed, so without the stretch a days-long build
/// would spend ever more of its time writing.
double checkpointDelay(double interval, double writeSeconds, double maxOverhead);

/// How long writing `bytes` will take: at the rate the last write achieved (`lastBytes` in
/// `lastSeconds`), or at a conservative 100 MB/s before any write (measured here: ~100 MB/s,
/// hashing and fsync included).
double predictWriteSeconds(double bytes, double lastBytes, double lastSeconds);

/// A checkpoint's size for a roadmap (docs/FORMAT.md: 8 d + 1 bytes per vertex, 32 per edge).
double checkpointBytes(std::size_t dimension, std::size_t vertices, std::size_t edges);

/// Whether the next periodic checkpoint is a record appended to the log (else a full write that
/// folds it into OUT), given the log's bytes, OUT's bytes at the last full write, the
/// options' log fraction and max overhead, the seconds since that write and the seconds a full
/// write is predicted to take. A record while the log is below logFraction x OUT. Past that,
/// a full write, unless it would spend more than maxOverhead of the time since the last one;
/// but never past OUT's own size with a fraction of at most 1: the records since the last fold
/// have then written more bytes than the fold would, so appending on buys nothing, and the log
/// stays within about one OUT (in a quality phase each record rewrote most vertices' interface
/// tables, and a log seen at 25 GB beside an 8.5 GB OUT kept growing: docs/BENCHMARKS.md).
bool appendLogRecord(double logBytes, double snapshotBytes, double logFraction, double secondsSinceFull,
                     double fullSeconds, double maxOverhead);

/// Where the tile spool of the checkpoint `out` lives (docs/FORMAT.md "Tile spool").
std::string tileSpoolPath(const std::string &out);

struct CheckpointedBuildOptions
{
    std::string out;       ///< the checkpoint; the finished roadmap file at the end
    std::string identity;  ///< the build's identity: a checkpoint only resumes the same build
    /// Written with every checkpoint: what the builder does not know (space kind, job, map or
    /// robot identity, joint names, extra attributes). The algorithm, Delta, dense Delta, the
    /// stretch, the lattice step, the seed, the bounds, the counters and the build status are
    /// filled in from the builder at each write.
    RoadmapMetadata metadata;
    std::uint64_t maxFailures = 0, coverageFailures = 0;  ///< for progress displays of the file
    bool fresh = false;                                   ///< start over even when `out` holds a checkpoint
    double interval = 300;      ///< seconds between checkpoints (0: only at the end and on stops)
    double maxOverhead = 0.01;  ///< checkpointDelay's bound on the share of time spent writing
    /// Periodic checkpoints from a forked child (the build goes on meanwhile). Off by default:
    /// after each fork an arm6 build ran slower for minutes (+15.4 % over 30 minutes against
    /// +1.4 % writing in place, docs/BENCHMARKS.md). Phase-end, final and stop checkpoints are
    /// always written in process.
    bool backgroundWrites = false;
    /// Incremental checkpoints (docs/FORMAT.md "Checkpoint log"): a periodic or stop checkpoint is
    /// a record appended to OUT.log (what changed since the checkpoint before it) while the log is
    /// smaller than this fraction of OUT; past it, the next periodic checkpoint is a full one
    /// (folding the log into OUT), unless that would spend more than maxOverhead of the time since
    /// the last full one, and at the latest once the log is as big as OUT (appendLogRecord).
    /// Phase-end and final checkpoints are always full. 0: every checkpoint is full.
    double logFraction = 0.25;
    bool spoolTiles = false;  ///< a tile phase that has not begun goes through OUT.tiles
};

/// A checkpoint was resumed (before any work).
struct ResumeEvent
{
    std::string path, phase;
    std::uint64_t tilesDone = 0, samples = 0, vertices = 0;
    std::uint64_t logRecords = 0;                ///< incremental checkpoints replayed from OUT.log
    std::uint64_t logTornBytes = 0;              ///< bytes of a torn last record dropped (a crash during its write)
    double readSeconds = 0, restoreSeconds = 0;  ///< restore: the roadmap's index and the log's records
};

/// A checkpoint was written.
struct CheckpointEvent
{
    std::string path, phase, status;
    std::uint64_t writes = 0;  ///< this build's checkpoints so far, this one included
    std::uint64_t bytes = 0;
    double seconds = 0;
    bool background = false;   ///< written by the forked child
    bool incremental = false;  ///< a record of OUT.log (bytes: the record's), not a full write of OUT
};

/// What a build goes on despite (the caller words it; `path` is the file it is about).
enum class BuildWarning
{
    SpoolContinued,  ///< a spooled tile phase continues through its spool (path) though options.spoolTiles is off
    SpoolIgnored     ///< options.spoolTiles is on but the tile phase of path began without a spool
};

/// The caller's side of a build; every hook is optional.
struct CheckpointedBuildHooks
{
    /// Polled between units of work (a merged tile, every 64 samples): true ends the build with
    /// status Interrupted after a checkpoint.
    std::function<bool()> stopRequested;
    /// Called at the same moments, before stopRequested (progress displays).
    std::function<void()> atBoundary;
    std::function<void(const ResumeEvent &)> onResume;
    std::function<void(const CheckpointEvent &)> onCheckpoint;
    std::function<void(BuildWarning, const std::string &path)> onWarning;
    /// First thing in a forked writer (parentPid: the build): release what the child must not hold,
    /// arrange for it to die with the build. false: the child exits without writing.
    std::function<bool(int parentPid)> inWriterChild;
};

struct BuildReport
{
    enum class Outcome
    {
        Refused,      ///< nothing done: `error` says why (a file it cannot resume, a bad spool)
        Failed,       ///< stopped on `error` (a failed write); the last checkpoint is intact
        Finished,     ///< complete or budget reached, the file written
        AlreadyDone,  ///< the file already held this build's end: nothing to do
        Interrupted   ///< stopRequested: a checkpoint to resume was written
    };
    Outcome outcome = Outcome::Finished;
    Status error = Status::ok();
    BuildStats stats;
    std::uint64_t writes = 0;  ///< checkpoints of this build in the file (all runs)
    /// Of the roadmap written (Finished, AlreadyDone); empty for Interrupted, so that a stop's time
    /// is that of its record, not a pass over the whole roadmap (2.7 s at 10^7 vertices).
    std::string contentHash;
};

class CheckpointedBuild
{
public:
    /// builder: configured (space, parameters, executor) and not yet run; it must outlive this.
    CheckpointedBuild(SpannerBuilder &builder, CheckpointedBuildOptions options, CheckpointedBuildHooks hooks = {});
    ~CheckpointedBuild();
    CheckpointedBuild(const CheckpointedBuild &) = delete;
    CheckpointedBuild &operator=(const CheckpointedBuild &) = delete;

    /// Resumes or refuses, then builds until the end, a budget, a stop request or a failed
    /// write. Errors name the file and the field. Call once.
    BuildReport run();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
