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
            auto ck = readCheckpointFile(out);
            ASSERT_TRUE(ck.isOk()) << ck.status().toString();
            EXPECT_EQ(ck->state.latticeDone, !inTiles);
            EXPECT_EQ(ck->state.spooledTiles > 0, spool && inTiles);
            EXPECT_EQ(std::filesystem::exists(tileSpoolPath(out)), spool && inTiles);
            EXPECT_EQ(ck->info.buildHash, "test-build-1");
            EXPECT_EQ(ck->file.meta.buildStatus, "interrupted");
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
            EXPECT_EQ(e.path, out);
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
