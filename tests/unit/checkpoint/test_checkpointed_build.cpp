// The checkpointed build as a library (bolt/checkpoint/checkpointed_build.hpp): resume or refuse,
// stop requests, checkpoints on a schedule, and the file it leaves resuming to the roadmap of an
// uninterrupted build. The CLI half is tests/integration/resume.sh and friends.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../test_support.hpp"
#include "bolt/checkpoint/checkpointed_build.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/storage/checkpoint_log.hpp"

using namespace bolt;

namespace
{
std::shared_ptr<MapSpace> paperSpace(int level)
{
    auto map = loadGridMap(bolt::test::paperMap(level));
    EXPECT_TRUE(map.isOk());
    return std::make_shared<MapSpace>(std::make_shared<const GridMap>(*map), 2, 1.0);
}

SpannerParams smallParams()
{
    SpannerParams p;
    p.algorithm = Algorithm::Bolt;
    p.switches = BoltSwitches::allOn();
    p.maxFailures = 300;
    p.coverageFailures = 150;
    p.tileSize = {2};  // many small tiles, so that a stop can fall inside the tile phase
    return p;
}

CheckpointedBuildOptions optionsFor(const std::string &out)
{
    CheckpointedBuildOptions o;
    o.out = out;
    o.identity = "test-build-1";
    o.interval = 0;  // checkpoints only at phase ends and stops
    return o;
}

std::string bytesOf(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string uninterruptedHash(const MapSpace &space)
{
    SpannerBuilder b(space, smallParams());
    b.build();
    return roadmapContentHash(b.roadmap());
}
}  // namespace

TEST(CheckpointedBuild, TheIntervalStretchesToBoundTheOverhead)
{
    EXPECT_DOUBLE_EQ(checkpointDelay(300, 0.5, 0.01), 300);    // small roadmap: the interval
    EXPECT_DOUBLE_EQ(checkpointDelay(300, 12.0, 0.01), 1200);  // 12 s writes: 1 % of 1200 s
    EXPECT_DOUBLE_EQ(checkpointDelay(300, 0.0, 0.01), 300);    // nothing written yet
    EXPECT_DOUBLE_EQ(checkpointDelay(0.3, 0.05, 1.0), 0.3);
    // The write is predicted from the roadmap's size, at the last write's rate: the first
    // periodic checkpoint of a fast-growing build is stretched too.
    EXPECT_DOUBLE_EQ(predictWriteSeconds(400e6, 0, 0), 4.0);        // 100 MB/s before any write
    EXPECT_DOUBLE_EQ(predictWriteSeconds(400e6, 100e6, 0.5), 2.0);  // 200 MB/s measured
    EXPECT_DOUBLE_EQ(checkpointBytes(6, 1000, 5000), 1000 * 49.0 + 5000 * 32.0);
    EXPECT_DOUBLE_EQ(checkpointDelay(300, predictWriteSeconds(checkpointBytes(6, 3400000, 18000000), 0, 0), 0.01),
                     (3400000 * 49.0 + 18000000 * 32.0) / 100e6 / 0.01);
}

TEST(CheckpointedBuild, TheLogIsFoldedPastItsFractionOrOnceItOutgrowsTheFile)
{
    // OUT 1000 bytes, log fraction 0.25, a full write predicted at 10 s, 1 % overhead: folding
    // is worth it only 1000 s after the last full write.
    EXPECT_TRUE(appendLogRecord(100, 1000, 0.25, 5, 10, 0.01));      // below the fraction
    EXPECT_TRUE(appendLogRecord(300, 1000, 0.25, 5, 10, 0.01));      // past it, folding too costly yet
    EXPECT_FALSE(appendLogRecord(300, 1000, 0.25, 2000, 10, 0.01));  // past it, and worth folding
    EXPECT_FALSE(appendLogRecord(300, 1000, 0.25, 5, 10, 0));        // no overhead bound: fold
    // As big as OUT: fold whatever the overhead (the records already wrote more than a fold).
    EXPECT_FALSE(appendLogRecord(1000, 1000, 0.25, 5, 10, 0.01));
    EXPECT_FALSE(appendLogRecord(25000, 8500, 0.25, 5, 1e6, 1e-6));
    // A fraction above 1 is the caller's choice of a bigger log: honoured up to it.
    EXPECT_TRUE(appendLogRecord(5000, 1000, 10, 5, 10, 0.01));
    EXPECT_FALSE(appendLogRecord(10000, 1000, 10, 5, 10, 0.01));
    EXPECT_FALSE(appendLogRecord(0, 0, 0.25, 0, 0, 0.01));  // OUT's size unknown (0): fold
}

TEST(CheckpointedBuild, FinishesThenHasNothingToDo)
{
    auto space = paperSpace(3);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    SpannerBuilder first(*space, smallParams());
    const BuildReport r = CheckpointedBuild(first, optionsFor(out)).run();
    ASSERT_EQ(r.outcome, BuildReport::Outcome::Finished) << r.error.toString();
    EXPECT_EQ(r.stats.status, BuildStatus::Complete);
    EXPECT_EQ(r.contentHash, uninterruptedHash(*space));
    EXPECT_GE(r.writes, 2u);  // the tile phase's end and the final one

    SpannerBuilder again(*space, smallParams());
    const BuildReport r2 = CheckpointedBuild(again, optionsFor(out)).run();
    EXPECT_EQ(r2.outcome, BuildReport::Outcome::AlreadyDone) << r2.error.toString();
    EXPECT_EQ(r2.contentHash, r.contentHash);
    EXPECT_EQ(r2.writes, r.writes);  // nothing written
}

TEST(CheckpointedBuild, AStopLeavesACheckpointThatResumesToTheSameRoadmap)
{
    auto space = paperSpace(3);
    bolt::test::TempDir dir;
    for (bool spool : {false, true})  // the tile phase in memory, or through OUT.tiles
    {
        const std::string out = dir.file(spool ? "spooled.h5" : "r.h5");
        CheckpointedBuildOptions o = optionsFor(out);
        o.spoolTiles = spool;
        for (bool inTiles : {true, false})  // stop in the tile phase, resume, stop while sampling
        {
            SpannerBuilder b(*space, smallParams());
            int polls = 0;
            bool resumed = false;
            CheckpointedBuildHooks hooks;
            hooks.stopRequested = [&] { return inTiles ? ++polls > 2 : b.latticeDone() && b.stats().samples > 0; };
            hooks.onResume = [&](const ResumeEvent &e)
            {
                resumed = true;
                EXPECT_EQ(e.phase, "tiles");
            };
            const BuildReport r = CheckpointedBuild(b, o, hooks).run();
            ASSERT_EQ(r.outcome, BuildReport::Outcome::Interrupted) << r.error.toString();
            EXPECT_EQ(r.stats.status, BuildStatus::Interrupted);
            EXPECT_EQ(resumed, !inTiles);
            // The stop in the tile phase is the first checkpoint (a full one); the one while
            // sampling is a record of OUT.log after the phase's end: the summary reads both.
            auto ck = readCheckpointFile(out);
            ASSERT_TRUE(ck.isOk()) << ck.status().toString();
            EXPECT_EQ(ck->state.latticeDone, !inTiles);
            EXPECT_EQ(ck->state.spooledTiles > 0, spool && inTiles);
            EXPECT_EQ(std::filesystem::exists(tileSpoolPath(out)), spool && inTiles);
            EXPECT_EQ(ck->info.buildHash, "test-build-1");
            EXPECT_EQ(ck->file.meta.buildStatus, inTiles ? "interrupted" : "in progress");
            auto sum = readCheckpointSummary(out);
            ASSERT_TRUE(sum.isOk()) << sum.status().toString();
            EXPECT_EQ(sum->meta.buildStatus, "interrupted");
            EXPECT_EQ(sum->logRecords, inTiles ? 0u : 1u);
            EXPECT_EQ(sum->info.writes, r.writes);
            EXPECT_EQ(sum->stats.samples, r.stats.samples);
        }
        SpannerBuilder last(*space, smallParams());
        const BuildReport r = CheckpointedBuild(last, o).run();
        ASSERT_EQ(r.outcome, BuildReport::Outcome::Finished) << r.error.toString();
        EXPECT_EQ(r.contentHash, uninterruptedHash(*space)) << spool;
    }
}

TEST(CheckpointedBuild, PeriodicCheckpointsAreReportedAndResumable)
{
    auto space = paperSpace(3);
    bolt::test::TempDir dir;
    for (bool background : {false, true})
    {
        const std::string out = dir.file(background ? "bg.h5" : "fg.h5");
        CheckpointedBuildOptions o = optionsFor(out);
        o.interval = 1e-6;  // at every boundary that no write is in flight for
        o.maxOverhead = 0;
        o.backgroundWrites = background;
        std::uint64_t events = 0, backgroundEvents = 0;
        CheckpointedBuildHooks hooks;
        hooks.onCheckpoint = [&](const CheckpointEvent &e)
        {
            ++events;
            backgroundEvents += e.background ? 1 : 0;
            EXPECT_EQ(e.path, e.incremental ? checkpointLogPath(out) : out);
            EXPECT_EQ(e.writes, events);
        };
        SpannerBuilder b(*space, smallParams());
        const BuildReport r = CheckpointedBuild(b, o, hooks).run();
        ASSERT_EQ(r.outcome, BuildReport::Outcome::Finished) << r.error.toString();
        EXPECT_EQ(r.writes, events);
        EXPECT_GT(events, 3u);
        EXPECT_EQ(backgroundEvents > 0, background) << backgroundEvents;
        EXPECT_EQ(r.contentHash, uninterruptedHash(*space));
    }
}

TEST(CheckpointedBuild, RefusesAnotherBuildsFileAndLeavesItAsItIs)
{
    auto space = paperSpace(3);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    SpannerBuilder first(*space, smallParams());
    ASSERT_EQ(CheckpointedBuild(first, optionsFor(out)).run().outcome, BuildReport::Outcome::Finished);
    const std::string before = bytesOf(out);

    CheckpointedBuildOptions other = optionsFor(out);
    other.identity = "another-build";
    SpannerBuilder second(*space, smallParams());
    const BuildReport r = CheckpointedBuild(second, other).run();
    EXPECT_EQ(r.outcome, BuildReport::Outcome::Refused);
    EXPECT_EQ(r.error.file(), out);
    EXPECT_EQ(r.error.field(), "/checkpoint@build_hash");
    EXPECT_EQ(bytesOf(out), before);

    std::ofstream(dir.file("junk.h5")) << "not a checkpoint";
    SpannerBuilder third(*space, smallParams());
    const BuildReport j = CheckpointedBuild(third, optionsFor(dir.file("junk.h5"))).run();
    EXPECT_EQ(j.outcome, BuildReport::Outcome::Refused);
    EXPECT_EQ(j.error.file(), dir.file("junk.h5"));
    EXPECT_EQ(bytesOf(dir.file("junk.h5")), "not a checkpoint");

    other.fresh = true;  // starting over is asked for: allowed
    SpannerBuilder fourth(*space, smallParams());
    EXPECT_EQ(CheckpointedBuild(fourth, other).run().outcome, BuildReport::Outcome::Finished);
}

TEST(CheckpointedBuild, AStopAtTheLastTileIsAStopNotTheEnd)
{
    // A stop request polled after the last tile merged ends the build before its sampling phase:
    // that is an interrupted build (a job script requeues on it), not a finished one.
    auto space = paperSpace(3);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    SpannerBuilder b(*space, smallParams());
    CheckpointedBuildHooks hooks;
    hooks.stopRequested = [&] { return b.stats().tilesTotal > 0 && b.stats().tilesDone == b.stats().tilesTotal; };
    const BuildReport r = CheckpointedBuild(b, optionsFor(out), hooks).run();
    ASSERT_EQ(r.outcome, BuildReport::Outcome::Interrupted) << r.error.toString();
    EXPECT_EQ(r.stats.status, BuildStatus::Interrupted);
    EXPECT_EQ(r.stats.samples, 0u);
    auto ck = readCheckpointFile(out);
    ASSERT_TRUE(ck.isOk()) << ck.status().toString();
    EXPECT_TRUE(ck->state.latticeDone);
    EXPECT_EQ(ck->file.meta.buildStatus, "interrupted");
    SpannerBuilder last(*space, smallParams());
    const BuildReport done = CheckpointedBuild(last, optionsFor(out)).run();
    ASSERT_EQ(done.outcome, BuildReport::Outcome::Finished) << done.error.toString();
    EXPECT_EQ(done.contentHash, uninterruptedHash(*space));
}

namespace
{
/// Builds to `out` with a checkpoint at every boundary, stopping after `records` log records.
BuildReport buildUntilRecords(const MapSpace &space, const CheckpointedBuildOptions &o, std::uint64_t records,
                              std::uint64_t *fullInSampling = nullptr, std::uint64_t *replayed = nullptr)
{
    SpannerBuilder b(space, smallParams());
    std::uint64_t incremental = 0;
    CheckpointedBuildHooks hooks;
    hooks.onCheckpoint = [&](const CheckpointEvent &e)
    {
        incremental += e.incremental ? 1 : 0;
        if (fullInSampling && !e.incremental && e.status == "in progress" && e.phase == "sampling")
            ++*fullInSampling;  // the tile phase's end, and the folds of the log
    };
    hooks.onResume = [&](const ResumeEvent &e)
    {
        if (replayed)
            *replayed = e.logRecords;
    };
    hooks.stopRequested = [&] { return records > 0 && incremental >= records; };
    return CheckpointedBuild(b, o, hooks).run();
}

CheckpointedBuildOptions everyBoundary(const std::string &out)
{
    CheckpointedBuildOptions o = optionsFor(out);
    o.interval = 1e-6;
    o.maxOverhead = 0;
    return o;
}

/// The start of the last record of a log, and its record count.
std::pair<std::uint64_t, std::uint64_t> lastRecord(const std::string &log)
{
    auto l = CheckpointLog::open(log);
    EXPECT_TRUE(l.isOk()) << l.status().toString();
    CheckpointLogRecord r;
    std::uint64_t start = (*l)->bytes(), before = start;
    while (*(*l)->next(r))
    {
        start = before;
        before = (*l)->bytes();
    }
    return {start, (*l)->records()};
}

void copyFile(const std::string &from, const std::string &to)
{
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}
}  // namespace

TEST(CheckpointedBuild, PeriodicCheckpointsAreLogRecordsFoldedNowAndThen)
{
    auto space = paperSpace(3);
    const std::string want = uninterruptedHash(*space);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    CheckpointedBuildOptions o = everyBoundary(out);
    std::uint64_t full = 0, incremental = 0, legs = 0, replayedTotal = 0;
    for (;;)
    {
        std::uint64_t replayed = 0;
        const BuildReport r = buildUntilRecords(*space, o, 7, &full, &replayed);
        replayedTotal += replayed;
        ASSERT_NE(r.outcome, BuildReport::Outcome::Failed) << r.error.toString();
        ASSERT_NE(r.outcome, BuildReport::Outcome::Refused) << r.error.toString();
        if (r.outcome != BuildReport::Outcome::Interrupted)
        {
            EXPECT_EQ(r.contentHash, want);
            break;
        }
        ++legs;
        // The stop itself is a record: OUT alone is older than the build, the summary is not.
        auto sum = readCheckpointSummary(out);
        ASSERT_TRUE(sum.isOk()) << sum.status().toString();
        EXPECT_GT(sum->logRecords, 0u);
        EXPECT_EQ(sum->info.writes, r.writes);
        EXPECT_EQ(sum->meta.buildStatus, "interrupted");
        EXPECT_EQ(sum->stats.samples, r.stats.samples);
        incremental += sum->logRecords;
        ASSERT_LT(legs, 200u);
    }
    EXPECT_GT(legs, 3u);
    EXPECT_GE(incremental, legs);    // every stop was a record
    EXPECT_GT(replayedTotal, legs);  // every resume after the first replayed records
    EXPECT_GT(full, 1u);             // besides the tile phase's end, the log was folded into OUT
    EXPECT_FALSE(std::filesystem::exists(checkpointLogPath(out)));  // the end is one file

    // Off: every checkpoint is a full one, no log is written.
    CheckpointedBuildOptions off = everyBoundary(dir.file("off.h5"));
    off.logFraction = 0;
    SpannerBuilder b(*space, smallParams());
    std::uint64_t records = 0;
    bool sawLog = false;
    CheckpointedBuildHooks hooks;
    hooks.onCheckpoint = [&](const CheckpointEvent &e)
    {
        records += e.incremental ? 1 : 0;
        sawLog |= std::filesystem::exists(checkpointLogPath(off.out));
    };
    const BuildReport r = CheckpointedBuild(b, off, hooks).run();
    EXPECT_EQ(r.contentHash, want);
    EXPECT_EQ(records, 0u);
    EXPECT_FALSE(sawLog);
}

TEST(CheckpointedBuild, ALogRecordTornAtAnyByteResumesToTheSameRoadmap)
{
    // kill -9 during a log write leaves the record cut short (or not flushed): the resume drops
    // it, continues from the record before, and ends with the uninterrupted roadmap.
    auto space = paperSpace(3);
    const std::string want = uninterruptedHash(*space);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    CheckpointedBuildOptions o = everyBoundary(out);
    o.logFraction = 100;  // no folds: one log for the whole build
    const BuildReport stopped = buildUntilRecords(*space, o, 12);
    ASSERT_EQ(stopped.outcome, BuildReport::Outcome::Interrupted) << stopped.error.toString();
    const std::string log = checkpointLogPath(out);
    const auto [start, count] = lastRecord(log);
    ASSERT_GE(count, 12u);
    const std::uint64_t end = std::filesystem::file_size(log);
    copyFile(out, dir.file("keep.h5"));
    copyFile(log, dir.file("keep.h5.log"));
    std::vector<std::uint64_t> cuts;
    for (std::uint64_t c = start; c < end; c += (c < start + 40 ? 1 : (end - start) / 23 + 1))
        cuts.push_back(c);
    for (std::uint64_t cut : cuts)
    {
        copyFile(dir.file("keep.h5"), out);
        copyFile(dir.file("keep.h5.log"), log);
        std::filesystem::resize_file(log, cut);
        SpannerBuilder b(*space, smallParams());
        ResumeEvent seen;
        CheckpointedBuildHooks hooks;
        hooks.onResume = [&](const ResumeEvent &e) { seen = e; };
        CheckpointedBuildOptions quiet = optionsFor(out);  // to the end without periodic writes
        const BuildReport r = CheckpointedBuild(b, quiet, hooks).run();
        ASSERT_EQ(r.outcome, BuildReport::Outcome::Finished) << "cut at " << cut << ": " << r.error.toString();
        EXPECT_EQ(r.contentHash, want) << "cut at " << cut;
        EXPECT_EQ(seen.logRecords, count - 1) << "cut at " << cut;
        EXPECT_EQ(seen.logTornBytes, cut - start) << "cut at " << cut;
    }
    EXPECT_GT(cuts.size(), 50u);
}

TEST(CheckpointedBuild, ADamagedOrStaleLogIsRefusedOrIgnored)
{
    auto space = paperSpace(3);
    const std::string want = uninterruptedHash(*space);
    bolt::test::TempDir dir;
    const std::string out = dir.file("r.h5");
    CheckpointedBuildOptions o = everyBoundary(out);
    o.logFraction = 100;
    ASSERT_EQ(buildUntilRecords(*space, o, 6).outcome, BuildReport::Outcome::Interrupted);
    const std::string log = checkpointLogPath(out);
    copyFile(out, dir.file("keep.h5"));
    copyFile(log, dir.file("keep.h5.log"));

    // A damaged record with records after it: refused, both files left as they are.
    {
        std::fstream f(log, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(72 + 30);  // inside record 0 (after the 72-byte header)
        f.put('\x5a');
    }
    const std::string damaged = bytesOf(log), outBytes = bytesOf(out);
    SpannerBuilder b(*space, smallParams());
    const BuildReport r = CheckpointedBuild(b, optionsFor(out)).run();
    ASSERT_EQ(r.outcome, BuildReport::Outcome::Refused);
    EXPECT_EQ(r.error.file(), log);
    EXPECT_EQ(r.error.field(), "record 0");
    EXPECT_NE(r.error.message().find("--fresh"), std::string::npos) << r.error.message();
    EXPECT_EQ(bytesOf(log), damaged);
    EXPECT_EQ(bytesOf(out), outBytes);

    // A log that follows another checkpoint (the process died between a full write and starting
    // its log): not used, removed; the build resumes from OUT alone.
    copyFile(dir.file("keep.h5.log"), log);
    auto older = CheckpointLog::open(log);
    ASSERT_TRUE(older.isOk());
    CheckpointLogHeader h = (*older)->header();
    older->reset();
    h.snapshotWrites -= 1;
    ASSERT_TRUE(CheckpointLog::create(log, h).isOk());
    SpannerBuilder c(*space, smallParams());
    ResumeEvent seen;
    CheckpointedBuildHooks hooks;
    hooks.onResume = [&](const ResumeEvent &e) { seen = e; };
    const BuildReport s = CheckpointedBuild(c, optionsFor(out), hooks).run();
    ASSERT_EQ(s.outcome, BuildReport::Outcome::Finished) << s.error.toString();
    EXPECT_EQ(seen.logRecords, 0u);
    EXPECT_EQ(s.contentHash, want);
    EXPECT_FALSE(std::filesystem::exists(log));
}
