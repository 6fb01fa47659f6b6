#pragma once
// Rank 0's state of a build over ranks (SpannerBuilder::setCluster): private to the spanner module.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "bolt/spanner/builder.hpp"
#include "bolt/spanner/cluster.hpp"

namespace bolt
{
/// Rank 0's view of its workers.
struct SpannerBuilder::ClusterLink
{
    Peers *peers = nullptr;
    ClusterOptions options;
    struct Worker
    {
        bool alive = true;
        unsigned threads = 1;
        std::size_t holding = 0;  ///< units handed out and not answered
        double lastHeard = 0;
    };
    std::vector<Worker> workers;  ///< by rank (0 unused)
    double meanUnit = 0, maxUnit = 0;
    std::uint64_t units = 0;

    void sawUnit(double seconds)
    {
        ++units;
        meanUnit += (seconds - meanUnit) / static_cast<double>(std::min<std::uint64_t>(units, 64));
        maxUnit = std::max(maxUnit, seconds);
    }
    double lostAfter() const { return std::max(options.workerTimeout, 10 * maxUnit); }
    double straggleAfter() const { return std::max(0.5, options.straggleFactor * meanUnit); }
    /// Units a worker may hold: one to check and one queued (rank 0 reads results and hands out
    /// more between its own units).
    std::size_t credit(int rank) const { return 2 * std::max(1u, workers[static_cast<std::size_t>(rank)].threads); }
};

}  // namespace bolt
