#pragma once
// A reference for shortest-path lengths in any CSpace, independent of the spanner: a dense
// PRM* roadmap (S. Karaman and E. Frazzoli, "Sampling-based algorithms for optimal motion
// planning", IJRR 2011, k-nearest PRM*). GridReference (reference.hpp) is exact up to its grid
// spacing but only exists for the map spaces; this one works for arms.
//
// Construction: n samples, sample i drawn from its own stream Rng(seed, i) (uniform in the
// bounds, redrawn until valid); each is joined to its k nearest other samples (L1), with
//     k = ceil(e (1 + 1/d) ln n)
// (PRM*'s k_PRM = e (1 + 1/d), the constant OMPL's PRMstar uses), so the edge set is the union
// of the k-nearest relations (found by scanning all samples: O(n^2 d) in total, under a second
// for n = 5000). Every candidate edge is checked with space.checkMotion and kept with its L1
// length as weight. Candidates are enumerated in a fixed order and the checks are pure
// functions of the two states, so the roadmap is the same for a seed whatever `threads` is.
// Vertices carry VertexType::Coverage, which means nothing here.
//
// Query: start and goal are joined to the visible ones among their k nearest samples, the
// straight segment start-goal is also tried, and A* (Roadmap::shortestPath) gives the length.
//
// Why it is a valid test of a spanner: every PRM* path is a valid path (all its segments pass
// checkMotion), so the PRM* length L_prm is an upper bound on the optimum L*. A spanner with
// stretch t and additive cost c satisfies L_spanner <= t L* + c <= t L_prm + c, so checking
// `spanner <= t * prm + additive` never rejects a correct spanner; it is looser than the true
// bound by t (L_prm - L*). PRM* converges to L* as n grows (asymptotic optimality), slowly
// in L1: a path is L1-shortest only when it is monotone in every coordinate, and a random graph
// rarely has a monotone chain across a thin box. Measured in an obstacle-free unit box with
// n = 3000, graph paths between samples at least 0.5 apart are 0.1 % (d = 2) and 1.6 % (d = 3)
// longer than the L1 distance on average, 5.5 % and 16 % in the worst pair
// (tests/unit/eval/test_prm_reference.cpp). A pair PRM* cannot join (start or goal sees none of
// its k nearest samples, or a passage too narrow for n) is "not connected", never a wrong length.
//
// Choice of n (default 5000): for the 3-DOF arm of tests/unit/robot/test_arm_spanner.cpp
// (about 1.5 us per collision check) n = 5000 builds in about 3 s (88,000 candidate edges) and
// 200 queries take about 2 s. Raising n tightens the reference slowly: on that arm the spanner's
// shortest raw length relative to PRM* (a ratio below 1 means PRM* was longer than the spanner)
// went from 0.85 (n = 2000 and 5000) to 0.88 (n = 10,000) and 0.90 (n = 20,000), at 11 s to
// build and 22 s for the queries, while the mean ratio stayed at 1.03-1.04. The spanners it
// checks have t >= 3 and an additive 4 Delta, so a gap of that size moves the bound far less
// than the bound's own slack. Raise n for a tighter reference.
//
// Thread safety: construction may use several threads (each calls const members of the
// space, which CSpace promises are thread-safe). shortestLength adds and removes two
// temporary vertices, so it is not safe to call from several threads at once.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/space/cspace.hpp"

namespace bolt
{
struct PrmReferenceOptions
{
    /// n, the number of valid samples (default 5000; see the header comment for why).
    std::size_t samples = 5000;
    /// Seed of the sample streams Rng(seed, i) (default 1).
    std::uint64_t seed = 1;
    /// Uniform draws per sample stream before that sample is given up (default 10000);
    /// given-up samples are counted in PrmReferenceStats::skippedSamples.
    unsigned sampleTries = 10000;
    /// Threads for the motion checks of the edges (default 1). The result does not depend on it.
    unsigned threads = 1;
    /// Throws std::invalid_argument when samples < 2, sampleTries == 0 or threads == 0.
    void validate() const;
};

struct PrmReferenceStats
{
    std::size_t vertices = 0;
    std::size_t skippedSamples = 0;  ///< streams whose sampleTries draws were all invalid
    std::uint64_t draws = 0;         ///< uniform draws in total
    std::uint64_t invalidDraws = 0;  ///< of those, invalid (invalidDraws / draws estimates the invalid volume)
    std::size_t k = 0;               ///< neighbours per sample
    std::size_t candidateEdges = 0;  ///< distinct k-nearest pairs
    std::size_t edges = 0;           ///< of those, valid
    std::size_t components = 0;
    double seconds = 0;
};

class PrmReference
{
public:
    /// The space must outlive the reference. Throws std::invalid_argument on bad options.
    explicit PrmReference(const CSpace &space, PrmReferenceOptions options = {});

    /// k = ceil(e (1 + 1/d) ln n), at least 1.
    static std::size_t prmStarK(std::size_t n, std::size_t d);

    /// Length of the shortest L1 path from a to b through the reference (an upper bound on the
    /// optimum), or +infinity when a or b is invalid or they are not connected.
    double shortestLength(const double *a, const double *b);

    const CSpace &space() const { return space_; }
    const PrmReferenceOptions &options() const { return options_; }
    const PrmReferenceStats &stats() const { return stats_; }
    const Roadmap &roadmap() const { return g_; }

private:
    const CSpace &space_;
    PrmReferenceOptions options_;
    Roadmap g_;
    NearestNeighbors nn_;
    PrmReferenceStats stats_;
};
}  // namespace bolt
