#pragma once
// Query pairs that no planner can solve, found from the checker alone (issue 13: the blocked
// pairs that neither Bolt nor RRTConnect solves), independent of any roadmap or planner.
//
// Project the free space onto one joint, or onto a pair of joints. A continuous motion projects
// to a connected curve, so it stays in one connected *piece* of the projection; two states whose
// projections lie in different pieces are in different components of the free space, and no path
// joins them. On an arm a joint limit that stops a link short of turning past an obstacle (the
// upper arm under a table, a wall the stretched arm cannot pass) splits a projection this way.
//
// Estimated on a grid: each joint's range is cut into equal bins (`bins` for one joint, `pairBins`
// per joint of a pair); a cell is *occupied* when one of up to `samplesPerBin` (`pairSamples`)
// states drawn uniformly with the projected joints inside the cell (every other joint inside its
// bounds) is valid, else *empty*. The pieces are the connected sets of occupied cells, cells
// touching at a side or a corner, and a continuous joint's first and last bins touching (the
// free space is open: a valid state on a cell boundary has valid states in every cell around it).
// An empty cell is evidence, not proof (a valid state could lie in a set the draws missed); the
// verification therefore also counts separated pairs that some planner solved (each disproves an
// empty cell). Draws come from the streams Rng(mixSeed(seed, projection), cell): the same pieces
// on every run.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bolt/space/cspace.hpp"

namespace bolt
{
struct SeparationOptions
{
    std::size_t bins = 256;            ///< bins of one joint's range. Default 256.
    std::size_t samplesPerBin = 1000;  ///< draws before a bin is called empty (0: no estimate at all).
    std::size_t pairBins = 32;         ///< bins per joint of a pair's grid (0: no pairs). Default 32.
    std::size_t pairSamples = 200;     ///< draws before a pair's cell is called empty. Default 200.
    std::size_t tripleBins = 0;        ///< bins per joint of a triple's grid (0: no triples). Default 0.
    std::size_t tripleSamples = 200;   ///< draws before a triple's cell is called empty. Default 200.
    std::uint64_t seed = 11;           ///< the draws' stream family. Default 11.
    /// Sets of joints (1 to 3 each, indices) projected on a grid of their own after the others:
    /// a closer look where the automatic grids are too coarse. Default none.
    std::vector<std::vector<std::size_t>> sets;
    std::size_t setBins = 128;     ///< bins per joint of those grids. Default 128.
    std::size_t setSamples = 200;  ///< draws before a cell of them is called empty. Default 200.
};

/// The free space's projection onto one joint or a pair of joints, on a grid.
struct Projection
{
    std::vector<std::size_t> joints;  ///< one joint, or two or three in increasing order
    std::size_t bins = 0;             ///< per joint
    std::size_t pieces = 0;           ///< connected sets of occupied cells
    std::vector<int> label;           ///< per cell (the first joint's bin major): its piece, -1 empty
};

/// A run of empty bins between two pieces of one joint's range: no valid state was found with
/// the joint in [lo, hi].
struct EmptyBand
{
    std::size_t joint = 0;
    double lo = 0, hi = 0;
};

class JointPieces
{
public:
    /// No estimate: nothing is separated.
    JointPieces() = default;
    /// The estimate for `space` as described above: every joint, then every pair of joints (when
    /// pairBins > 0), then every triple (when tripleBins > 0), then `sets`. Sequential; `space` is
    /// used from this thread. Throws std::invalid_argument for a set that is empty, has more than
    /// three joints, repeats one or names one past the dimension.
    static JointPieces estimate(const CSpace &space, const SeparationOptions &options);

    static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    /// The first projection (joints first, then pairs, triples and `sets`) whose pieces hold a and b apart; kNone when
    /// none does. A state in an empty cell is in no piece: that projection says nothing of it.
    std::size_t separatingProjection(const double *a, const double *b) const;
    bool separated(const double *a, const double *b) const { return separatingProjection(a, b) != kNone; }
    /// The piece of q in projection p; -1 when q's cell is empty or out of bounds.
    int piece(std::size_t p, const double *q) const;

    const std::vector<Projection> &projections() const { return projections_; }
    /// The bands that split one joint's range (between two of its pieces; not the empty runs at
    /// the ends of a bounded joint's range, which split nothing), in joint order; on a circle a
    /// band through pi is listed as its two halves, [lo, pi] and [-pi, hi].
    const std::vector<EmptyBand> &bands() const { return bands_; }
    const SeparationOptions &options() const { return options_; }
    bool enabled() const { return !projections_.empty(); }
    std::size_t checks() const { return checks_; }  ///< validity checks made by the estimate

private:
    SeparationOptions options_{0, 0, 0, 0, 0, 0, 0, {}, 0, 0};
    std::size_t checks_ = 0;
    std::vector<double> lower_, upper_;
    std::vector<Projection> projections_;
    std::vector<EmptyBand> bands_;
};
}  // namespace bolt
