#pragma once
// A spanner build over several ranks (processes, e.g. MPI ranks on many nodes) that gives the
// roadmap one process gives (SpannerBuilder, "Parallelism"). Rank 0 leads: it owns the roadmap,
// merges tiles and commits samples in order, and writes the checkpoints; every rank, rank 0
// included, checks tiles and pre-checks samples.
//  - Tile phase: rank 0 hands out tile numbers in order, 2 per worker thread ahead, and
//    merges the results in tile order; a result is the tile's valid points and edges (TileResult,
//    about 9 bytes per valid point). A tile that holds up the merge for longer than
//    straggleFactor times the mean tile time is also checked by rank 0 itself (same answer: the
//    checks are pure), so a slow or lost rank delays the merge by about one tile.
//  - Sampling phase: the workers hold a replica of the roadmap (sent whole when the phase starts
//    on this run, then as each batch's changes: new vertices, added and removed edges). Each
//    batch of sample_batch samples is cut into chunks handed out as for tiles; a worker draws its
//    samples, pre-checks them against its replica and returns the samples with their memos
//    (check answers and neighbour lists). Rank 0 commits the batch in sample order with those
//    memos, exactly as one process commits a batch it pre-checked on threads.
//  - Faults: a worker that holds work and sends nothing for workerTimeout seconds (or 10 times
//    the longest unit seen, if longer) is lost: rank 0 does its work itself, and the build stops
//    at the next unit boundary (clusterFault) so that its caller can checkpoint and end the job.
//    So is a worker whose message broke off half-way (kTagPeerLost: it died while sending; the
//    transport gives up on it once a stop signal came). A worker that gets a stop signal asks
//    rank 0 to stop (clusterStopRequested).
// Messages use util/peers.hpp; their layouts are in docs/FORMAT.md "Cluster messages".
#include <cstdint>
#include <vector>

#include "bolt/util/peers.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Message tags. Run layer: Hello .. Finish; builder: the rest.
enum ClusterTag : int
{
    kTagHello = 1,         ///< worker -> 0: set-up done (or its error), identity, threads
    kTagFinish = 2,        ///< 0 -> worker: the build is over, exit with this code
    kTagStopRequest = 3,   ///< worker -> 0: a stop signal reached me
    kTagTiles = 10,        ///< 0 -> worker: tile numbers to check
    kTagTileResult = 11,   ///< worker -> 0: one checked tile
    kTagTilesEnd = 12,     ///< 0 -> worker: drop the tiles not yet checked; answer with kTagEndAck
    kTagReplica = 20,      ///< 0 -> worker: the whole roadmap (sampling phase starts)
    kTagDelta = 21,        ///< 0 -> worker: a batch's changes to the roadmap
    kTagChunk = 22,        ///< 0 -> worker: samples to pre-check
    kTagChunkResult = 23,  ///< worker -> 0: pre-checked samples
    kTagSamplingEnd = 24,  ///< 0 -> worker: the sampling phase stops here; answer with kTagEndAck
    kTagChunkCancel = 25,  ///< 0 -> worker: rank 0 does this chunk itself; skip it if not begun
    kTagEndAck = 30
};

struct ClusterOptions
{
    /// Seconds a worker may hold work without a word before it counts as lost (default 30; at
    /// least 10 times the longest tile or chunk seen so far is allowed in any case).
    double workerTimeout = 30;
    /// A unit that holds up the merge this many times the mean unit time is also done by rank 0.
    double straggleFactor = 4;
    /// Pre-check the next batch's samples while the current batch commits (against a roadmap one
    /// batch old: the commit then finds fewer answers in the memo, and decides the same). Off:
    /// nothing changes between a sample's pre-check and its commit (tests of the memo's trip).
    bool pipeline = true;
    /// Threads of each worker rank, index r - 1 for rank r (from their Hello messages): a worker
    /// gets 2 units per thread ahead.
    std::vector<unsigned> workerThreads;
};

/// Rank 0's account of the distribution (counters of this run).
struct ClusterStats
{
    int ranks = 1;
    std::uint64_t tilesRemote = 0, tilesLocal = 0, tilesDuplicated = 0;
    std::uint64_t tileBytes = 0;  ///< of the tile results received
    std::uint64_t chunksRemote = 0, chunksLocal = 0, chunksDuplicated = 0;
    std::uint64_t batches = 0, sampleBytesIn = 0;  ///< chunk results received
    std::uint64_t sampleBytesOut = 0;              ///< replicas and deltas sent (all workers)
    std::uint64_t replicaBytes = 0;                ///< of those, whole replicas
    double mergeSeconds = 0;                       ///< merging (or spooling) tiles, on rank 0
    double localTileSeconds = 0;                   ///< checking tiles on rank 0
    double remoteTileSeconds = 0;                  ///< checking tiles on the workers (as they report it)
    double commitSeconds = 0;                      ///< committing batches, on rank 0
    double localChunkSeconds = 0, remoteChunkSeconds = 0;
    double waitSeconds = 0;          ///< rank 0 waiting for a result with nothing else to do
    double tileReceiveSeconds = 0;   ///< rank 0 decoding tile results
    double chunkReceiveSeconds = 0;  ///< rank 0 decoding chunk results
    double deltaSeconds = 0;         ///< rank 0 encoding and sending replicas and deltas
};

/// The leader's last word to every worker (kTagFinish): their exit code.
void sendFinish(Peers &peers, int exitCode);
}  // namespace bolt
