// The checkpoint log's file format (bolt/storage/checkpoint_log.hpp, docs/FORMAT.md "Checkpoint
// log"): every field of a record round-trips; a torn last record, cut at any byte, is dropped and
// the records before it are read; a damaged record with records after it is an error naming it;
// an append after a torn tail cuts the tail off first.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "../test_support.hpp"
#include "bolt/storage/checkpoint_log.hpp"

using namespace bolt;

namespace
{
constexpr std::size_t kDim = 3;

CheckpointLogHeader header()
{
    CheckpointLogHeader h;
    h.identity = "build-identity-0123456789abcdef";
    h.dimension = kDim;
    h.snapshotWrites = 7;
    h.snapshotWrittenAt = 1766000000.25;
    return h;
}

/// A record with every field set, distinct per `k`.
CheckpointLogRecord record(std::uint32_t k)
{
    CheckpointLogRecord r;
    r.writes = 8 + k;
    r.writtenAt = 1766000001.5 + k;
    r.phase = k % 2 ? "sampling" : "tiles";
    r.status = k == 2 ? "interrupted" : "in progress";
    SpannerDelta &d = r.delta;
    d.now.stats.status = BuildStatus::Interrupted;
    d.now.stats.samples = 1000 + k;
    d.now.stats.latticePoints = 11;
    d.now.stats.latticeVertices = 12;
    d.now.stats.latticeEdges = 13;
    d.now.stats.latticeMotions = 14;
    d.now.stats.tilesTotal = 15;
    d.now.stats.tilesDone = 16;
    d.now.stats.qualityEnabledAt = 17;
    d.now.stats.consecutiveFailures = 18 + k;
    d.now.stats.clearedEdges = 19;
    for (std::size_t i = 0; i < d.now.stats.outcomes.size(); ++i)
        d.now.stats.outcomes[i] = 100 * i + k;
    d.now.stats.latticeSeconds = 1.25;
    d.now.stats.samplingSeconds = 2.5 + k;
    d.now.qualityOn = k % 2 == 0;
    d.now.latticeDone = true;
    d.now.complete = false;
    d.now.nextSample = 5000 + k;
    d.now.spooledTiles = 0;
    d.firstVertex = 40 + 2 * k;
    d.types = {VertexType::Coverage, VertexType::Quality};
    d.coords = {0.1, 0.2, 0.3 + k, -1, -2, -3};
    d.edges = {{1, 41, true}, {2, 3, false}, {1, 41, false}, {1, 41, true}};
    d.interfaceVertices = {4, 9};
    InterfaceData ir;
    ir.set(true, d.coords.data(), d.coords.data() + 3, kDim);
    ir.d = 0.75;
    d.interfaces.dim = kDim;
    d.interfaces.add(4, 1, 2, ir);
    d.interfaces.add(9, 0, 3, ir);
    d.interfaces.records.back().b = kBareInterfaceSide;  // A with points, B bare
    d.interfaces.records.push_back(
        {9, 1, 3, kBareInterfaceSide, kBareInterfaceSide, std::numeric_limits<double>::infinity()});
    d.bridged = {{(std::uint64_t(1) << 32) | 2u, true}, {(std::uint64_t(3) << 32) | 5u, false}};
    d.latticeIdsCleared = k == 1;
    d.latticeIdsAdded = {{123456789012ull, 7u}};
    d.verticesAfter = d.firstVertex + 2;
    d.edgesAfter = 99 + k;
    return r;
}

void expectSame(const CheckpointLogRecord &a, const CheckpointLogRecord &b)
{
    EXPECT_EQ(a.writes, b.writes);
    EXPECT_EQ(a.writtenAt, b.writtenAt);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.status, b.status);
    const SpannerDelta &x = a.delta, &y = b.delta;
    EXPECT_EQ(x.now.stats.status, y.now.stats.status);
    EXPECT_EQ(x.now.stats.samples, y.now.stats.samples);
    EXPECT_EQ(x.now.stats.latticePoints, y.now.stats.latticePoints);
    EXPECT_EQ(x.now.stats.latticeVertices, y.now.stats.latticeVertices);
    EXPECT_EQ(x.now.stats.latticeEdges, y.now.stats.latticeEdges);
    EXPECT_EQ(x.now.stats.latticeMotions, y.now.stats.latticeMotions);
    EXPECT_EQ(x.now.stats.tilesTotal, y.now.stats.tilesTotal);
    EXPECT_EQ(x.now.stats.tilesDone, y.now.stats.tilesDone);
    EXPECT_EQ(x.now.stats.qualityEnabledAt, y.now.stats.qualityEnabledAt);
    EXPECT_EQ(x.now.stats.consecutiveFailures, y.now.stats.consecutiveFailures);
    EXPECT_EQ(x.now.stats.clearedEdges, y.now.stats.clearedEdges);
    EXPECT_EQ(x.now.stats.outcomes, y.now.stats.outcomes);
    EXPECT_EQ(x.now.stats.latticeSeconds, y.now.stats.latticeSeconds);
    EXPECT_EQ(x.now.stats.samplingSeconds, y.now.stats.samplingSeconds);
    EXPECT_EQ(x.now.qualityOn, y.now.qualityOn);
    EXPECT_EQ(x.now.latticeDone, y.now.latticeDone);
    EXPECT_EQ(x.now.complete, y.now.complete);
    EXPECT_EQ(x.now.nextSample, y.now.nextSample);
    EXPECT_EQ(x.now.spooledTiles, y.now.spooledTiles);
    EXPECT_EQ(x.firstVertex, y.firstVertex);
    EXPECT_EQ(x.types, y.types);
    EXPECT_EQ(x.coords, y.coords);
    ASSERT_EQ(x.edges.size(), y.edges.size());
    for (std::size_t i = 0; i < x.edges.size(); ++i)
        EXPECT_TRUE(x.edges[i].a == y.edges[i].a && x.edges[i].b == y.edges[i].b &&
                    x.edges[i].added == y.edges[i].added);
    EXPECT_EQ(x.interfaceVertices, y.interfaceVertices);
    ASSERT_EQ(x.interfaces.size(), y.interfaces.size());
    for (std::size_t i = 0; i < x.interfaces.size(); ++i)
    {
        const InterfaceRecord &p = x.interfaces.records[i], &q = y.interfaces.records[i];
        EXPECT_TRUE(p.v == q.v && p.r == q.r && p.rp == q.rp && p.hasA() == q.hasA() && p.hasB() == q.hasB() &&
                    p.pointsA() == q.pointsA() && p.pointsB() == q.pointsB() && p.d == q.d &&
                    x.interfaces.data(p).values == y.interfaces.data(q).values);
    }
    ASSERT_EQ(x.bridged.size(), y.bridged.size());
    for (std::size_t i = 0; i < x.bridged.size(); ++i)
        EXPECT_TRUE(x.bridged[i].key == y.bridged[i].key && x.bridged[i].added == y.bridged[i].added);
    EXPECT_EQ(x.latticeIdsCleared, y.latticeIdsCleared);
    EXPECT_EQ(x.latticeIdsAdded, y.latticeIdsAdded);
    EXPECT_EQ(x.verticesAfter, y.verticesAfter);
    EXPECT_EQ(x.edgesAfter, y.edgesAfter);
}

/// Writes a log of `n` records; returns the file size after each record (index 0: the header).
std::vector<std::uint64_t> writeLog(const std::string &path, std::uint32_t n)
{
    auto log = CheckpointLog::create(path, header());
    EXPECT_TRUE(log.isOk()) << log.status().toString();
    std::vector<std::uint64_t> ends{(*log)->bytes()};
    for (std::uint32_t k = 0; k < n; ++k)
    {
        const Status st = (*log)->append(record(k));
        EXPECT_TRUE(st.isOk()) << st.toString();
        ends.push_back((*log)->bytes());
        EXPECT_EQ(std::filesystem::file_size(path), ends.back());
    }
    return ends;
}

/// Reads every valid record; the status of the first failure, if any.
Status readAll(const std::string &path, std::vector<CheckpointLogRecord> &out, std::uint64_t &torn)
{
    auto log = CheckpointLog::open(path);
    if (!log)
        return log.status();
    CheckpointLogRecord r;
    for (;;)
    {
        Result<bool> got = (*log)->next(r);
        if (!got)
            return got.status();
        if (!*got)
            break;
        out.push_back(r);
    }
    torn = (*log)->tornBytes();
    return Status::ok();
}
}  // namespace

TEST(CheckpointLog, RecordsRoundTripEveryField)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("r.h5.log");
    EXPECT_EQ(checkpointLogPath(dir.file("r.h5")), path);
    writeLog(path, 3);
    auto log = CheckpointLog::open(path);
    ASSERT_TRUE(log.isOk()) << log.status().toString();
    const CheckpointLogHeader &h = (*log)->header();
    EXPECT_EQ(h.identity, header().identity);
    EXPECT_EQ(h.dimension, header().dimension);
    EXPECT_EQ(h.snapshotWrites, header().snapshotWrites);
    EXPECT_EQ(h.snapshotWrittenAt, header().snapshotWrittenAt);
    std::vector<CheckpointLogRecord> got;
    std::uint64_t torn = 1;
    ASSERT_TRUE(readAll(path, got, torn).isOk());
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(torn, 0u);
    for (std::uint32_t k = 0; k < 3; ++k)
        expectSame(got[k], record(k));
    // The size estimate is an upper bound of what a record takes.
    const auto ends = writeLog(dir.file("s.log"), 1);
    EXPECT_GE(checkpointLogRecordBytes(record(0).delta, kDim), ends[1] - ends[0]);
}

TEST(CheckpointLog, AVersionOneLogIsReadAndAppendedToInItsOwnLayout)
{
    // Version 1 has no bare sides: appended to such a log, a bare side is written as a set side of
    // zeros (which the builder, its pair being settled, reads as bare again), and the log stays
    // readable as version 1.
    bolt::test::TempDir dir;
    const std::string path = dir.file("v1.log");
    CheckpointLogHeader h = header();
    h.version = 1;
    {
        auto log = CheckpointLog::create(path, h);
        ASSERT_TRUE(log.isOk()) << log.status().toString();
        ASSERT_TRUE((*log)->append(record(0)).isOk());
    }
    auto log = CheckpointLog::open(path);
    ASSERT_TRUE(log.isOk()) << log.status().toString();
    EXPECT_EQ((*log)->header().version, 1u);
    CheckpointLogRecord got;
    ASSERT_TRUE((*log)->next(got).isOk());
    const CheckpointLogRecord want = record(0);
    ASSERT_EQ(got.delta.interfaces.size(), want.delta.interfaces.size());
    for (std::size_t i = 0; i < want.delta.interfaces.size(); ++i)
    {
        const InterfaceRecord &g = got.delta.interfaces.records[i], &w = want.delta.interfaces.records[i];
        EXPECT_EQ(g.hasA(), w.hasA());
        EXPECT_EQ(g.hasB(), w.hasB());
        EXPECT_EQ(g.pointsA(), w.hasA());  // no bare sides in version 1
        EXPECT_EQ(g.pointsB(), w.hasB());
        if (w.hasB() && !w.pointsB())
        {
            EXPECT_EQ(got.delta.interfaces.sigma(g.b)[0], 0.0);
        }
    }
    // The current version writes bare sides without points: the same record is smaller.
    const auto ends = writeLog(dir.file("v2.log"), 1);
    EXPECT_LT(ends[1] - ends[0], std::filesystem::file_size(path) - ends[0]);
    h.version = 3;
    auto refused = CheckpointLog::create(dir.file("v3.log"), h);
    EXPECT_FALSE(refused.isOk());
}

TEST(CheckpointLog, ATornLastRecordCutAtAnyByteIsDroppedAndTheOthersRead)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("r.log");
    const auto ends = writeLog(path, 3);
    const std::string cut = dir.file("cut.log");
    for (std::uint64_t size = ends[2]; size < ends[3]; ++size)
    {
        std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
        std::filesystem::resize_file(cut, size);
        std::vector<CheckpointLogRecord> got;
        std::uint64_t torn = 0;
        const Status st = readAll(cut, got, torn);
        ASSERT_TRUE(st.isOk()) << "cut at " << size << ": " << st.toString();
        ASSERT_EQ(got.size(), 2u) << "cut at " << size;
        EXPECT_EQ(torn, size - ends[2]);
        expectSame(got[1], record(1));
    }
    // A last record complete in length but with a wrong byte (a crash before its flush): torn too.
    std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
    {
        std::fstream f(cut, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(ends[3] - 20));
        f.put('\x5a');
    }
    std::vector<CheckpointLogRecord> got;
    std::uint64_t torn = 0;
    ASSERT_TRUE(readAll(cut, got, torn).isOk());
    EXPECT_EQ(got.size(), 2u);
    EXPECT_EQ(torn, ends[3] - ends[2]);

    // Appending after the torn record cuts it off: the new record follows the last valid one.
    {
        auto log = CheckpointLog::open(cut);
        ASSERT_TRUE(log.isOk());
        CheckpointLogRecord r;
        while (*(*log)->next(r))
        {
        }
        ASSERT_TRUE((*log)->append(record(5)).isOk());
    }
    got.clear();
    ASSERT_TRUE(readAll(cut, got, torn).isOk());
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(torn, 0u);
    expectSame(got[2], record(5));
}

TEST(CheckpointLog, ADamagedRecordWithRecordsAfterItIsAnError)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("r.log");
    const auto ends = writeLog(path, 3);
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(ends[1] + 40));  // inside record 1
        f.put('\x5a');
    }
    std::vector<CheckpointLogRecord> got;
    std::uint64_t torn = 0;
    const Status st = readAll(path, got, torn);
    ASSERT_FALSE(st.isOk());
    EXPECT_EQ(st.file(), path);
    EXPECT_EQ(st.field(), "record 1");
    EXPECT_NE(st.message().find("checksum"), std::string::npos) << st.message();
    EXPECT_EQ(got.size(), 1u);
}

TEST(CheckpointLog, NotALogOrADamagedHeaderIsRefusedByName)
{
    bolt::test::TempDir dir;
    const std::string junk = dir.file("junk.log");
    std::ofstream(junk) << "not a checkpoint log at all, but long enough to hold a header of 72 bytes .....";
    auto a = CheckpointLog::open(junk);
    ASSERT_FALSE(a.isOk());
    EXPECT_EQ(a.status().file(), junk);
    EXPECT_EQ(a.status().field(), "header");
    const std::string path = dir.file("r.log");
    writeLog(path, 1);
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(20);  // the identity
        f.put('X');
    }
    auto b = CheckpointLog::open(path);
    ASSERT_FALSE(b.isOk());
    EXPECT_EQ(b.status().field(), "header");
    EXPECT_NE(b.status().message().find("checksum"), std::string::npos);
    auto c = CheckpointLog::open(dir.file("missing.log"));
    ASSERT_FALSE(c.isOk());
    EXPECT_EQ(c.status().field(), "file");
    CheckpointLogHeader longId = header();
    longId.identity.assign(40, 'x');
    EXPECT_FALSE(CheckpointLog::create(dir.file("long.log"), longId).isOk());
}

TEST(CheckpointLog, CreateReplacesALogWithoutATempFileLeft)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("r.log");
    writeLog(path, 2);
    auto log = CheckpointLog::create(path, header());
    ASSERT_TRUE(log.isOk());
    EXPECT_EQ((*log)->records(), 0u);
    std::vector<CheckpointLogRecord> got;
    std::uint64_t torn = 0;
    ASSERT_TRUE(readAll(path, got, torn).isOk());
    EXPECT_TRUE(got.empty());
    std::size_t files = 0;
    for ([[maybe_unused]] const auto &e : std::filesystem::directory_iterator(dir.path))
        ++files;
    EXPECT_EQ(files, 1u);
}

TEST(CheckpointLog, ARecordOfManyMegabytesIsWrittenInChunksAndReadsBack)
{
    // A quality phase's record holds millions of interface records: it is written a chunk at a
    // time (never whole in memory), and must read back the same, checksum included.
    bolt::test::TempDir dir;
    const std::string path = dir.file("big.h5.log");
    CheckpointLogRecord big = record(1);
    SpannerDelta &d = big.delta;
    d.interfaceVertices.clear();
    d.interfaces = {};
    d.interfaces.dim = kDim;
    for (VertexId v = 0; v < 30000; ++v)  // 30,000 x 117 bytes: 3.5 MB, across several chunks
    {
        d.interfaceVertices.push_back(v);
        InterfaceData x;
        const double p[2 * kDim] = {0.5 * v, 1, 2, 3, 4, -1.0 * v};
        x.set(v % 3 != 0, p, p + kDim, kDim);
        if (v % 2 == 0)
            x.set(v % 3 == 0, p, p + kDim, kDim);
        x.d = 0.125 * v;
        d.interfaces.add(v, v + 1, v + 2, x);
    }
    d.verticesAfter = 30002;
    d.firstVertex = 30002 - d.types.size();
    auto log = CheckpointLog::create(path, header());
    ASSERT_TRUE(log.isOk()) << log.status().toString();
    ASSERT_TRUE((*log)->append(big).isOk());
    ASSERT_TRUE((*log)->append(record(2)).isOk());  // and the next record after it
    EXPECT_GT(std::filesystem::file_size(path), std::uint64_t(3) << 20);
    std::vector<CheckpointLogRecord> back;
    std::uint64_t torn = 1;
    ASSERT_TRUE(readAll(path, back, torn).isOk());
    EXPECT_EQ(torn, 0u);
    ASSERT_EQ(back.size(), 2u);
    expectSame(back[0], big);
    expectSame(back[1], record(2));
}
