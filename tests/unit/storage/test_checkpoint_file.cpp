// Checkpoint files: a round trip gives back the roadmap (with its neighbour order) and the whole
// builder state, and a build continued from the file ends with the uninterrupted roadmap;
// damaged files (truncated, flipped bytes) are refused with an error naming the file and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../test_support.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/storage/file_guard.hpp"

using namespace bolt;

namespace
{
std::shared_ptr<MapSpace> paperSpace(int level, int dim)
{
    auto map = loadGridMap(bolt::test::paperMap(level));
    EXPECT_TRUE(map.isOk());
    return std::make_shared<MapSpace>(std::make_shared<const GridMap>(*map), dim, 1.0);
}
SpannerParams params(Algorithm a)
{
    SpannerParams p;
    p.algorithm = a;
    p.switches = a == Algorithm::Bolt ? BoltSwitches::allOn() : BoltSwitches::allOff();
    p.switches.latticeEdges = a == Algorithm::Bolt;
    p.maxFailures = 500;
    p.coverageFailures = 250;
    p.tileSize = {3};
    return p;
}
RoadmapMetadata meta()
{
    RoadmapMetadata m;
    m.algorithm = "spars2";
    m.spaceKind = "map2d";
    m.delta = 6.93;
    m.buildStatus = "interrupted";
    m.jointNames = {"x", "y"};
    return m;
}
CheckpointInfo info()
{
    CheckpointInfo i;
    i.buildHash = "00112233aabbccdd";
    i.phase = "sampling";
    i.writes = 3;
    i.writtenAt = 1.5e9;
    i.maxFailures = 500;
    i.coverageFailures = 250;
    return i;
}
std::string bytesOf(const std::string &p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeBytes(const std::string &p, const std::string &b)
{
    std::ofstream(p, std::ios::binary) << b;
}
}  // namespace

TEST(CheckpointFile, RoundTripRestoresTheBuildExactly)
{
    bolt::test::TempDir dir;
    auto space = paperSpace(3, 2);
    // SPARS2, Bolt, and Bolt with the quality criterion on from the start at q = 3, whose
    // interface records are mostly bare (format 4: flags bits 2-3, no interface_points rows).
    for (int config = 0; config < 3; ++config)
    {
        const Algorithm a = config == 0 ? Algorithm::Spars2 : Algorithm::Bolt;
        SpannerParams p = params(a);
        if (config == 2)
        {
            p.switches.delayedQuality = false;
            p.qualityStretch = 3.0;
        }
        SpannerBuilder whole(*space, p);
        whole.build();
        for (unsigned stopAt : {5u, 40u})  // in the tile phase (Bolt) and in sampling
        {
            SpannerBuilder first(*space, p);
            unsigned calls = 0;
            ASSERT_EQ(first.build([&] { return ++calls >= stopAt; }).status, BuildStatus::Interrupted);
            const std::string path = dir.file("c.h5");
            CheckpointInfo in = info();
            const SpannerState saved = first.state();
            in.phase = checkpointPhase(saved);
            ASSERT_TRUE(writeCheckpointFile(path, first.roadmap(), meta(), in, saved).isOk());
            // Any roadmap reader reads it as the roadmap so far.
            auto plain = readRoadmapFile(path);
            ASSERT_TRUE(plain.isOk()) << plain.status().toString();
            EXPECT_EQ(roadmapContentHash(plain->roadmap), roadmapContentHash(first.roadmap()));

            auto ck = readCheckpointFile(path);
            ASSERT_TRUE(ck.isOk()) << ck.status().toString();
            const Roadmap &g = ck->file.roadmap;
            for (VertexId v = 0; v < g.numVertices(); ++v)
                ASSERT_EQ(g.neighbors(v), first.roadmap().neighbors(v));
            EXPECT_EQ(ck->info.buildHash, in.buildHash);
            EXPECT_EQ(ck->info.phase, in.phase);
            EXPECT_EQ(ck->info.writes, 3u);
            EXPECT_EQ(ck->state.nextSample, saved.nextSample);
            EXPECT_EQ(ck->state.stats.samples, saved.stats.samples);
            EXPECT_EQ(ck->state.stats.tilesDone, saved.stats.tilesDone);
            EXPECT_EQ(ck->state.stats.outcomes, saved.stats.outcomes);
            EXPECT_EQ(ck->state.stats.status, BuildStatus::Interrupted);
            EXPECT_EQ(ck->state.qualityOn, saved.qualityOn);
            EXPECT_EQ(ck->state.latticeDone, saved.latticeDone);
            EXPECT_EQ(ck->state.bridged, saved.bridged);
            EXPECT_EQ(ck->state.latticeIds, saved.latticeIds);
            EXPECT_EQ(ck->state.spooledTiles, 0u);
            ASSERT_EQ(ck->state.interfaces.size(), saved.interfaces.size());
            EXPECT_LE(ck->state.interfaces.numSides(), saved.interfaces.numSides());  // shared again on reading
            std::size_t bare = 0;
            for (std::size_t i = 0; i < saved.interfaces.size(); ++i)
            {
                const auto &x = ck->state.interfaces.records[i], &y = saved.interfaces.records[i];
                EXPECT_EQ(x.v, y.v);
                EXPECT_EQ(x.rp, y.rp);
                EXPECT_EQ(x.hasA(), y.hasA());
                EXPECT_EQ(x.hasB(), y.hasB());
                EXPECT_EQ(x.pointsA(), y.pointsA());
                EXPECT_EQ(x.pointsB(), y.pointsB());
                bare += (y.hasA() && !y.pointsA()) || (y.hasB() && !y.pointsB());
                EXPECT_EQ(ck->state.interfaces.data(x).values, saved.interfaces.data(y).values);
                EXPECT_EQ(x.d, y.d);
            }
            if (config == 2 && stopAt == 40)
            {
                EXPECT_GT(bare, saved.interfaces.size() / 2);
            }
            SpannerBuilder resumed(*space, p);
            resumed.restore(std::move(ck->file.roadmap), std::move(ck->state));
            resumed.build();
            EXPECT_EQ(roadmapContentHash(resumed.roadmap()), roadmapContentHash(whole.roadmap()))
                << algorithmName(a) << " stopped at call " << stopAt;
            auto summary = readCheckpointSummary(path);
            ASSERT_TRUE(summary.isOk());
            EXPECT_TRUE(summary->hasCheckpoint);
            EXPECT_EQ(summary->vertices, first.roadmap().numVertices());
            EXPECT_EQ(summary->stats.samples, saved.stats.samples);
        }
    }
}

TEST(CheckpointFile, DamagedFilesAreRefusedWithTheFileAndField)
{
    bolt::test::TempDir dir;
    auto space = paperSpace(3, 2);
    SpannerBuilder b(*space, params(Algorithm::Spars2));
    unsigned calls = 0;
    b.build([&] { return ++calls >= 30; });
    const SpannerState s = b.state();
    ASSERT_FALSE(s.interfaces.empty());
    const std::string good = dir.file("good.h5");
    ASSERT_TRUE(writeCheckpointFile(good, b.roadmap(), meta(), info(), s).isOk());
    const std::string bytes = bytesOf(good);
    const std::string bad = dir.file("bad.h5");

    for (double frac : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.999})
    {
        writeBytes(bad, bytes.substr(0, static_cast<std::size_t>(frac * static_cast<double>(bytes.size()))));
        auto r = readCheckpointFile(bad);
        ASSERT_FALSE(r.isOk()) << "truncated at " << frac;
        EXPECT_EQ(r.status().file(), bad);
        EXPECT_FALSE(r.status().field().empty());
    }
    // Flipped bytes in the roadmap data and in the state data: found by the file guard, and by the
    // hashes inside the file when the guard is made to match.
    auto flipAt = [&](const double *pattern, std::size_t n, const char *expectField)
    {
        const std::string needle(reinterpret_cast<const char *>(pattern), n * sizeof(double));
        const auto at = bytes.find(needle);
        ASSERT_NE(at, std::string::npos);
        std::string damaged = bytes;
        damaged[at + 3] = static_cast<char>(damaged[at + 3] ^ 0x5a);
        writeBytes(bad, damaged);
        auto r = readCheckpointFile(bad);  // the file guard sees it first
        ASSERT_FALSE(r.isOk());
        EXPECT_EQ(r.status().field(), "file_guard") << r.status().toString();
        // Sealed again (a file crafted to pass the guard): the hashes inside still find it.
        ASSERT_TRUE(sealFile(bad).isOk());
        r = readCheckpointFile(bad);
        ASSERT_FALSE(r.isOk());
        EXPECT_EQ(r.status().field(), expectField) << r.status().toString();
    };
    flipAt(b.roadmap().state(0), 2 * b.roadmap().numVertices(), "/roadmap@content_hash");
    const InterfaceRecord &first = s.interfaces.records[0];
    flipAt(s.interfaces.point(first.hasA() ? first.a : first.b), 2, "/checkpoint@state_hash");
    // A plain roadmap file is not a checkpoint.
    const std::string plain = dir.file("plain.h5");
    ASSERT_TRUE(writeRoadmapFile(plain, b.roadmap(), meta()).isOk());
    auto r = readCheckpointFile(plain);
    ASSERT_FALSE(r.isOk());
    EXPECT_EQ(r.status().field(), "/checkpoint");
    EXPECT_EQ(bytesOf(good), bytes);  // reading never writes
}

TEST(CheckpointFile, ABigFileIsHardlyBiggerThanItsData)
{
    // Uncompressed arrays in chunks of at least 1 MiB (chunk shapes are checked with h5py in
    // tests/integration/resume.sh): little overhead over the raw bytes.
    bolt::test::TempDir dir;
    Roadmap g(6);
    std::vector<double> q(6);
    for (int i = 0; i < 200000; ++i)
    {
        for (int k = 0; k < 6; ++k)
            q[static_cast<std::size_t>(k)] = i * 1e-3 + k;
        g.addVertex(q.data(), VertexType::Lattice);
        if (i)
            g.addEdge(static_cast<VertexId>(i - 1), static_cast<VertexId>(i));
    }
    const std::string path = dir.file("big.h5");
    RoadmapMetadata m = meta();
    m.jointNames.clear();
    ASSERT_TRUE(writeCheckpointFile(path, g, m, info(), SpannerState{}).isOk());
    // vertices, types; edges, weights, edge_rank
    const double raw = 200000.0 * (6 * 8 + 1) + 199999.0 * (16 + 8 + 8);
    const double size = static_cast<double>(std::filesystem::file_size(path));
    EXPECT_GT(size, raw);
    // At most one partly used 1 MiB chunk for each of the five big arrays, plus metadata.
    EXPECT_LT(size, raw + 5 * 1048576.0 + 65536);
}

TEST(CheckpointFile, ASpooledTilePhaseKeepsItsCount)
{
    // A spooled tile phase (lattice.spool): an empty roadmap, the tiles counted in the state.
    bolt::test::TempDir dir;
    const std::string path = dir.file("c.h5");
    SpannerState s;
    s.stats.tilesDone = s.spooledTiles = 42;
    s.stats.tilesTotal = 100;
    s.stats.latticeVertices = 1234;
    s.stats.status = BuildStatus::BudgetReached;
    CheckpointInfo in = info();
    in.phase = checkpointPhase(s);
    ASSERT_TRUE(writeCheckpointFile(path, Roadmap(2), meta(), in, s).isOk());
    auto ck = readCheckpointFile(path);
    ASSERT_TRUE(ck.isOk()) << ck.status().toString();
    EXPECT_EQ(ck->state.spooledTiles, 42u);
    EXPECT_EQ(ck->state.stats.latticeVertices, 1234u);
    EXPECT_EQ(ck->info.phase, "tiles");
    auto summary = readCheckpointSummary(path);
    ASSERT_TRUE(summary.isOk());
    EXPECT_EQ(summary->spooledTiles, 42u);
    EXPECT_EQ(summary->vertices, 0u);
}

// Format 2 (the state hash FNV-1a; tests/data/README.md says how the file was made) is still
// read and its hash still checked; what is written now is format 4 (XXH3), read back the same.
TEST(CheckpointFile, AFormatTwoCheckpointIsReadAndItsStateHashChecked)
{
    bolt::test::TempDir dir;
    const std::string v2 = std::string(BOLT_SOURCE_DIR) + "/tests/data/checkpoint-v2-default-8000.h5";
    auto summary = readCheckpointSummary(v2);
    ASSERT_TRUE(summary.isOk()) << summary.status().toString();
    EXPECT_EQ(summary->formatVersion, 2);
    auto r = readCheckpointFile(v2);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    EXPECT_EQ(r->info.phase, "sampling");
    EXPECT_EQ(r->state.stats.samples, 8000u);
    ASSERT_EQ(r->state.interfaces.size(), 231u);

    // Written again: the current format, the same state.
    const std::string v3 = dir.file("v3.h5");
    ASSERT_TRUE(writeCheckpointFile(v3, r->file.roadmap, r->file.meta, r->info, r->state).isOk());
    auto s3 = readCheckpointSummary(v3);
    ASSERT_TRUE(s3.isOk());
    EXPECT_EQ(s3->formatVersion, kCheckpointFormatVersion);
    EXPECT_EQ(kCheckpointFormatVersion, 4);
    auto r3 = readCheckpointFile(v3);
    ASSERT_TRUE(r3.isOk()) << r3.status().toString();
    EXPECT_EQ(r3->state.interfaces.size(), r->state.interfaces.size());
    EXPECT_EQ(r3->state.stats.samples, r->state.stats.samples);
    EXPECT_EQ(roadmapContentHash(r3->file.roadmap), roadmapContentHash(r->file.roadmap));

    // A byte of the format 2 file's interface points flipped, the file guard made to match: the
    // FNV-1a state hash finds it.
    const InterfaceRecord &first = r->state.interfaces.records[0];
    const double *point = r->state.interfaces.point(first.hasA() ? first.a : first.b);
    const std::string bytes = bytesOf(v2);
    const std::string needle(reinterpret_cast<const char *>(point), 2 * sizeof(double));
    const auto at = bytes.find(needle);
    ASSERT_NE(at, std::string::npos);
    std::string damaged = bytes;
    damaged[at + 3] = static_cast<char>(damaged[at + 3] ^ 0x5a);
    const std::string bad = dir.file("bad-v2.h5");
    writeBytes(bad, damaged);
    ASSERT_TRUE(sealFile(bad).isOk());
    auto rb = readCheckpointFile(bad);
    ASSERT_FALSE(rb.isOk());
    EXPECT_EQ(rb.status().field(), "/checkpoint@state_hash") << rb.status().toString();
}
