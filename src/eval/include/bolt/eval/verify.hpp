#pragma once
// Query sets and roadmap verification against an independent reference: GridReference for the
// map spaces, PrmReference (a dense PRM*, an upper bound on the optimum) for any CSpace.
// Stretch bound checked per query: raw length <= t * optimal + 4 Delta (SPARS's asymptotic
// near-optimality with additive cost; the additive term covers the connections of start
// and goal to the roadmap, each within Delta of a vertex, and the interface slack).
#include <cstdint>
#include <vector>

#include "bolt/eval/prm_reference.hpp"
#include "bolt/eval/reference.hpp"
#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"

namespace bolt
{
class Rng;

/// Draws uniform states from rng into q until one is valid, at most `tries` draws (q then holds
/// the valid state); false when none was. The query sets of makeQueries and verifyArmRoadmap.
bool drawValidState(const CSpace &space, Rng &rng, double *q, int tries = 10000);

struct QueryPair
{
    std::vector<double> start, goal;
    double optimal = 0;
};

/// n pairs of valid states connected in the free space (pairs the reference cannot connect
/// are redrawn, and counted in `unreachableSkipped`). Pair i comes from stream Rng(seed, i).
std::vector<QueryPair> makeQueries(const MapSpace &space, const GridReference &ref, std::size_t n, std::uint64_t seed,
                                   std::size_t *unreachableSkipped = nullptr);
/// The same for any CSpace, with `optimal` = the PRM* length (an upper bound on the optimum):
/// pair i comes from stream Rng(seed, i); pairs the reference does not connect are redrawn and
/// counted in `unreachableSkipped`. `space` must be the reference's space (else
/// std::invalid_argument). Fewer than n pairs come back when 100 n streams were not enough.
std::vector<QueryPair> makeQueries(const CSpace &space, PrmReference &ref, std::size_t n, std::uint64_t seed,
                                   std::size_t *unreachableSkipped = nullptr);

struct VerifyStats
{
    std::size_t queries = 0, solved = 0, withinBound = 0;
    double meanRawRatio = 0, meanSmoothedRatio = 0, worstRawRatio = 0;
    double meanSearchSeconds = 0;
    double stretch = 0, additive = 0;
    std::vector<double> rawRatios, smoothedRatios, searchSeconds;  ///< per solved query
};

NearestNeighbors buildNearest(const Roadmap &g, const CSpace &space, double cellSize);
VerifyStats verifyRoadmap(Roadmap &g, const NearestNeighbors &nn, const CSpace &space, double delta, double stretch,
                          const std::vector<QueryPair> &queries);
}  // namespace bolt
