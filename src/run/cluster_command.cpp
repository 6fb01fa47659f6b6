#include "internal/cluster_command.hpp"

#include <chrono>

#include "bolt/run/job.hpp"
#include "bolt/run/signals.hpp"
#include "bolt/util/bytes.hpp"
#include "internal/build_setup.hpp"

namespace bolt::detail
{
namespace
{
constexpr double kSetupTimeout = 600;  ///< s for every rank to load its job and robot

/// Waits for rank 0's kTagFinish (a worker whose own set-up failed) and returns its code.
int awaitFinish(Peers &peers, double timeout)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (std::chrono::steady_clock::now() < end)
        if (auto m = peers.receive(0.2); m && m->source == 0 && m->tag == kTagFinish)
        {
            ByteReader r(m->bytes);
            return r.get<std::int32_t>("exit code");
        }
    return kExitInterrupted;
}
}  // namespace

Status collectHellos(Peers &peers, const std::string &identity, double timeout, std::vector<unsigned> &threads)
{
    threads.assign(static_cast<std::size_t>(peers.size() - 1), 1);
    std::vector<char> seen(static_cast<std::size_t>(peers.size()), 0);
    int missing = peers.size() - 1;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(timeout, kSetupTimeout));
    while (missing > 0)
    {
        if (std::chrono::steady_clock::now() >= end)
            return Status::error(
                "rank " + std::to_string(std::find(seen.begin() + 1, seen.end(), 0) - seen.begin()), "",
                "did not report in " + std::to_string(static_cast<int>(std::max(timeout, kSetupTimeout))) + " s");
        auto m = peers.receive(0.2);
        if (!m)
            continue;
        if (m->tag != kTagHello || seen[static_cast<std::size_t>(m->source)])
            continue;
        seen[static_cast<std::size_t>(m->source)] = 1;
        --missing;
        const std::string rank = "rank " + std::to_string(m->source);
        try
        {
            ByteReader r(m->bytes);
            const bool ok = r.get<std::uint8_t>("ok") != 0;
            const std::string text = r.getString("identity or error");
            const auto n = r.get<std::uint32_t>("threads");
            if (!ok)
                return Status::error(rank, "", text);
            if (text != identity)
                return Status::error(rank, "",
                                     "sees another build (identity " + text + ", rank 0 has " + identity +
                                         "): every rank must read the same job, robot and map files");
            threads[static_cast<std::size_t>(m->source - 1)] = std::max(1u, n);
        }
        catch (const std::runtime_error &e)
        {
            return Status::error(rank, "hello", e.what());
        }
    }
    return Status::ok();
}

int serveBuild(const BuildCommand &c, Peers &peers, std::ostream &err)
{
    StopSignals signals;  // a stop signal here asks rank 0 to stop; this rank ends when rank 0 says
    auto prepared = prepareBuild(c.job, c.seed, c.threads);
    ByteWriter hello;
    if (!prepared)
    {
        hello.put<std::uint8_t>(0);
        hello.putString(prepared.status().toString());
        hello.put<std::uint32_t>(0);
        peers.send(0, kTagHello, hello.take());
        // Rank 0 prints it if its own set-up succeeded (else it prints its own, the same error).
        return awaitFinish(peers, kSetupTimeout);
    }
    Built &b = *prepared;
    hello.put<std::uint8_t>(1);
    hello.putString(buildIdentity(b));
    hello.put<std::uint32_t>(b.executor->concurrency());
    peers.send(0, kTagHello, hello.take());
    const SpannerBuilder::ServeResult r = b.builder->serve(
        peers, [&signals] { return signals.requested(); }, b.job.parallel.leaderTimeout);
    if (!r.error)
        err << "bolt: rank " << peers.rank() << ": error: " << r.error.toString() << "\n";
    return r.exitCode;
}

nlohmann::json clusterJson(const ClusterStats &s)
{
    return nlohmann::json{{"ranks", s.ranks},
                          {"tiles_remote", s.tilesRemote},
                          {"tiles_local", s.tilesLocal},
                          {"tiles_duplicated", s.tilesDuplicated},
                          {"tile_bytes", s.tileBytes},
                          {"merge_seconds", s.mergeSeconds},
                          {"local_tile_seconds", s.localTileSeconds},
                          {"remote_tile_seconds", s.remoteTileSeconds},
                          {"batches", s.batches},
                          {"chunks_remote", s.chunksRemote},
                          {"chunks_local", s.chunksLocal},
                          {"chunks_duplicated", s.chunksDuplicated},
                          {"sample_bytes_in", s.sampleBytesIn},
                          {"sample_bytes_out", s.sampleBytesOut},
                          {"replica_bytes", s.replicaBytes},
                          {"commit_seconds", s.commitSeconds},
                          {"local_chunk_seconds", s.localChunkSeconds},
                          {"remote_chunk_seconds", s.remoteChunkSeconds},
                          {"wait_seconds", s.waitSeconds},
                          {"tile_receive_seconds", s.tileReceiveSeconds},
                          {"chunk_receive_seconds", s.chunkReceiveSeconds},
                          {"delta_seconds", s.deltaSeconds}};
}
}  // namespace bolt::detail
