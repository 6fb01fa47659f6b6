// The spanner build over ranks (bolt/spanner/cluster.hpp), with in-process ranks
// (makeLocalPeers): the same roadmap as one process, the workers' memos used as a thread's are,
// lost and stopping workers, garbled messages.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "../test_support.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/spanner/cluster.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/bytes.hpp"
#include "bolt/util/peers.hpp"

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
    p.maxFailures = 600;
    p.coverageFailures = 300;
    p.sampleBatch = 24;
    p.tileSize = {4};
    return p;
}

/// Rank 0 builds with the given stop callback while ranks 1.. serve on threads; returns rank 0's
/// builder after it told the workers to finish (with code 0) and they returned.
struct RankedBuild
{
    std::vector<std::unique_ptr<Peers>> peers;
    std::vector<std::unique_ptr<SpannerBuilder>> builders;
    std::vector<SpannerBuilder::ServeResult> served;

    RankedBuild(const CSpace &space, const SpannerParams &p, int ranks, double workerTimeout = 30,
                std::function<bool(int rank)> workerStop = {}, bool pipeline = true)
    {
        peers = makeLocalPeers(ranks);
        for (int r = 0; r < ranks; ++r)
            builders.push_back(std::make_unique<SpannerBuilder>(space, p));
        served.resize(static_cast<std::size_t>(ranks));
        ClusterOptions o;
        o.workerTimeout = workerTimeout;
        o.workerThreads.assign(static_cast<std::size_t>(ranks - 1), 1);
        o.pipeline = pipeline;
        builders[0]->setCluster(peers[0].get(), o);
        std::vector<std::thread> workers;
        for (int r = 1; r < ranks; ++r)
            workers.emplace_back(
                [this, r, workerStop]
                {
                    served[static_cast<std::size_t>(r)] = builders[static_cast<std::size_t>(r)]->serve(
                        *peers[static_cast<std::size_t>(r)], [&] { return workerStop && workerStop(r); }, 60);
                });
        SpannerBuilder &lead = *builders[0];
        lead.build([&] { return lead.clusterStopRequested() || !lead.clusterFault(); });
        sendFinish(*peers[0], 0);
        for (auto &t : workers)
            t.join();
    }
    SpannerBuilder &lead() { return *builders[0]; }
};
}  // namespace

TEST(Cluster, RanksGiveTheSameRoadmapAsOneProcess)
{
    auto space = paperSpace(3, 3);
    for (Algorithm a : {Algorithm::Bolt, Algorithm::Spars2})
    {
        SpannerBuilder alone(*space, params(a));
        alone.build();
        for (int ranks : a == Algorithm::Bolt ? std::vector<int>{2, 3} : std::vector<int>{2})
        {
            RankedBuild rb(*space, params(a), ranks);
            EXPECT_EQ(roadmapContentHash(rb.lead().roadmap()), roadmapContentHash(alone.roadmap()))
                << algorithmName(a) << ", " << ranks << " ranks";
            EXPECT_EQ(rb.lead().stats().samples, alone.stats().samples);
            EXPECT_EQ(rb.lead().stats().status, BuildStatus::Complete);
            const ClusterStats &cs = rb.lead().clusterStats();
            EXPECT_EQ(cs.ranks, ranks);
            EXPECT_GT(cs.chunksRemote, 0u);  // the workers did pre-check samples
            if (a == Algorithm::Bolt)
            {
                EXPECT_GT(cs.tilesRemote, 0u);  // and check tiles
            }
            EXPECT_GT(cs.replicaBytes, 0u);
            for (int r = 1; r < ranks; ++r)
            {
                EXPECT_TRUE(rb.served[static_cast<std::size_t>(r)].error.isOk());
                EXPECT_EQ(rb.served[static_cast<std::size_t>(r)].exitCode, 0);
            }
        }
    }
}

TEST(Cluster, ACommitFindsEveryCheckAWorkerPreChecked)
{
    // One sample per batch, no pipeline: nothing changes between the pre-check on a worker
    // (against its replica) and the commit on rank 0, so the commit must find every answer in the
    // shipped memo. This holds only if the replica equals rank 0's roadmap and the memo survives
    // the trip.
    auto space = paperSpace(3, 3);
    SpannerParams p = params(Algorithm::Bolt);
    p.coverageFailures = 1000000;
    p.maxSamples = 2000;
    p.sampleBatch = 1;
    SpannerBuilder alone(*space, p);
    alone.build();
    RankedBuild rb(*space, p, 2, 30, {}, false);
    EXPECT_EQ(roadmapContentHash(rb.lead().roadmap()), roadmapContentHash(alone.roadmap()));
    EXPECT_EQ(rb.lead().stats().commitChecks, 0u);
    EXPECT_GT(rb.lead().clusterStats().chunksRemote, 100u);
    const auto &o = rb.lead().stats().outcomes;
    EXPECT_GT(o[static_cast<std::size_t>(SampleOutcome::InterfaceEdge)], 0u);
    // Pipelined, sample k + 1 is pre-checked before sample k is committed (against a replica
    // without sample k's vertex and edges): the same decisions.
    RankedBuild piped(*space, p, 2);
    EXPECT_EQ(roadmapContentHash(piped.lead().roadmap()), roadmapContentHash(alone.roadmap()));
    EXPECT_GT(piped.lead().clusterStats().chunksRemote, 100u);
}

TEST(Cluster, AWorkerStopSignalStopsTheBuild)
{
    auto space = paperSpace(3, 3);
    SpannerParams p = params(Algorithm::Bolt);
    p.maxFailures = 100000;  // would run long
    std::atomic<int> polls{0};
    RankedBuild rb(*space, p, 2, 30, [&](int) { return ++polls > 200; });
    EXPECT_TRUE(rb.lead().clusterStopRequested());
    EXPECT_EQ(rb.lead().stats().status, BuildStatus::Interrupted);
    EXPECT_TRUE(rb.lead().clusterFault().isOk());
}

TEST(Cluster, ALostWorkerIsDetectedAndItsWorkDoneOnRankZero)
{
    // Rank 1 never answers (a hung process): rank 0 must check the tiles it holds itself, say
    // which rank was lost, and stop the build instead of waiting forever.
    auto space = paperSpace(3, 3);
    SpannerParams p = params(Algorithm::Bolt);
    auto peers = makeLocalPeers(2);
    SpannerBuilder lead(*space, p);
    ClusterOptions o;
    o.workerTimeout = 0.3;
    o.workerThreads = {1};
    lead.setCluster(peers[0].get(), o);
    lead.build([&] { return !lead.clusterFault(); });
    EXPECT_FALSE(lead.clusterFault().isOk());
    EXPECT_NE(lead.clusterFault().toString().find("rank 1"), std::string::npos) << lead.clusterFault().toString();
    EXPECT_NE(lead.clusterFault().toString().find("lost"), std::string::npos);
    EXPECT_EQ(lead.stats().status, BuildStatus::Interrupted);
    EXPECT_GT(lead.clusterStats().tilesLocal, 0u);
}

TEST(Cluster, AGarbledResultIsAFaultNamingTheRank)
{
    auto space = paperSpace(3, 3);
    SpannerParams p = params(Algorithm::Bolt);
    auto peers = makeLocalPeers(2);
    std::thread liar(
        [&]
        {
            // Answers every tile assignment with bytes that are no tile, until the end of the phase.
            for (;;)
            {
                auto m = peers[1]->receive(1);
                if (!m || m->tag == kTagTilesEnd || m->tag == kTagFinish)
                {
                    if (m && m->tag == kTagTilesEnd)
                        peers[1]->send(0, kTagEndAck, Bytes{});
                    return;
                }
                if (m->tag == kTagTiles)
                    peers[1]->send(0, kTagTileResult, Bytes{1, 2, 3});
            }
        });
    SpannerBuilder lead(*space, p);
    ClusterOptions o;
    o.workerThreads = {1};
    lead.setCluster(peers[0].get(), o);
    lead.runLattice([&] { return !lead.clusterFault(); });
    liar.join();
    EXPECT_FALSE(lead.clusterFault().isOk());
    EXPECT_NE(lead.clusterFault().toString().find("rank 1"), std::string::npos);
    EXPECT_NE(lead.clusterFault().toString().find("tile"), std::string::npos) << lead.clusterFault().toString();
}

TEST(Cluster, ByteReaderRefusesShortMessages)
{
    ByteWriter w;
    w.put<std::uint32_t>(7);
    w.putVector(std::vector<double>{1.0, 2.0});
    const Bytes b = w.take();
    ByteReader ok(b);
    EXPECT_EQ(ok.get<std::uint32_t>("x"), 7u);
    EXPECT_EQ(ok.getVector<double>("v"), (std::vector<double>{1.0, 2.0}));
    EXPECT_TRUE(ok.atEnd());
    const Bytes cut(b.begin(), b.end() - 1);
    ByteReader shortOne(cut);
    shortOne.get<std::uint32_t>("x");
    EXPECT_THROW(shortOne.getVector<double>("v"), std::runtime_error);
    Bytes huge = b;
    huge[4] = 0xff;  // a count far beyond the message
    ByteReader lying(huge);
    lying.get<std::uint32_t>("x");
    EXPECT_THROW(lying.getVector<double>("v"), std::runtime_error);
}

TEST(Cluster, LocalPeersKeepOrderAndTimeOut)
{
    auto peers = makeLocalPeers(2);
    EXPECT_FALSE(peers[1]->receive(0.01).has_value());
    for (std::uint8_t i = 0; i < 5; ++i)
        peers[0]->send(1, 10 + i, Bytes{i});
    for (std::uint8_t i = 0; i < 5; ++i)
    {
        auto m = peers[1]->receive(0);
        ASSERT_TRUE(m.has_value());
        EXPECT_EQ(m->source, 0);
        EXPECT_EQ(m->tag, 10 + i);
        EXPECT_EQ(m->bytes, Bytes{i});
    }
    EXPECT_EQ(peers[0]->bytesSent(), 5u);
    EXPECT_EQ(peers[1]->bytesReceived(), 5u);
}
