#pragma once
// Parameters of the spanner builder: SPARS2 (Dobson & Bekris) and the six Bolt modifications
// (Coleman & Correll, "Sparser Sparse Roadmaps"), each one a switch so the ablation can be
// run. `Algorithm::Spars2` and `Algorithm::Bolt` are presets of the switches; a job may
// override any switch in either.
#include <cstdint>
#include <string>
#include <vector>

#include "bolt/util/status.hpp"

namespace bolt
{
enum class Algorithm
{
    Spars2,
    Bolt
};
const char *algorithmName(Algorithm a);

struct BoltSwitches
{
    bool lattice = true;             ///< lattice pre-sampling with beta = 2 Delta / d - Psi
    bool latticeEdges = false;       ///< also connect lattice neighbours along each axis directly
    bool computedStretch = true;     ///< t = d beta / (beta - 4 delta) instead of `stretch`
    bool delayedQuality = true;      ///< quality criterion only after M_coverage failures
    bool clearEdges = true;          ///< clear the edges within Delta of each new vertex
    bool directConnectivity = true;  ///< join components by a direct edge before adding a vertex
    bool smoothedPathCheck = true;   ///< a quality path must be shorter than the graph's path
    bool l1Relaxation = true;        ///< skip an edge when the graph has a path as short

    static BoltSwitches allOff();
    static BoltSwitches allOn();
};

struct SpannerParams
{
    Algorithm algorithm = Algorithm::Bolt;
    BoltSwitches switches = BoltSwitches::allOn();
    /// Delta = deltaFraction * maximum extent of the space (OMPL's sparseDeltaFraction). Default 0.1.
    double deltaFraction = 0.1;
    /// delta = denseDeltaFraction * Delta. Default 0.1 (the original implementation's).
    double denseDeltaFraction = 0.1;
    /// Psi = penetrationFraction * Delta. Default 0.01.
    double penetrationFraction = 0.01;
    /// Stretch factor t used when the computed stretch is off. Default 3.0 (OMPL's default).
    double stretch = 3.0;
    /// M: stop after this many consecutive samples that added nothing. Default 15000 (paper).
    std::uint64_t maxFailures = 15000;
    /// M_coverage: failures before the quality criterion is switched on. Default 5000 (paper).
    std::uint64_t coverageFailures = 5000;
    /// Samples drawn around each sample to find interface neighbours; 0 = 2 * dimension (OMPL's).
    unsigned nearSamples = 0;
    /// Draws allowed to find one valid sample near a state; when all fail it is skipped.
    unsigned nearSampleTries = 100;
    /// Budgets: 0 means none. A build that stops on a budget reports "budget reached".
    std::uint64_t maxSamples = 0;
    double maxSeconds = 0.0;
    /// Lattice tiles merged at most (0 = all); the sampling phase is then skipped.
    std::uint64_t maxTiles = 0;

    /// Lattice spacing per joint; empty = beta on every joint, an entry of 0 = beta for that joint.
    std::vector<double> latticeSpacing;
    /// Position of the first lattice point above each joint's lower limit; empty = centred.
    std::vector<double> latticeOffset;
    /// Lattice points per tile along each joint (one entry for all, or one per joint);
    /// empty = automatic: floor(4096^(1/d)) per joint, at least 2 (2-D: 64, 3-D: 16, 6-D: 4, 12-D: 2).
    std::vector<std::uint64_t> tileSize;
    /// Tiles being checked at once (bounds the memory of the tile phase); 0 = 4 x threads.
    std::size_t tilesInFlight = 0;
    /// Random samples drawn and pre-checked in parallel per batch before they are committed
    /// one by one in order. Affects speed only, never the roadmap. Default 64.
    unsigned sampleBatch = 64;
    std::uint64_t seed = 1;

    /// Checks ranges; the error names the job key (e.g. "algorithm.delta_fraction").
    Status validate(const std::string &file) const;
};

/// Derived quantities of the paper's formulas for a space of dimension d and extent.
struct DerivedParams
{
    double delta = 0;          ///< Delta, the visibility (sparse) radius
    double denseDelta = 0;     ///< delta used for the interface samples (clamped, see stretch)
    double penetration = 0;    ///< Psi
    double latticeStep = 0;    ///< beta = 2 Delta / d - Psi
    double stretch = 0;        ///< t in use
    bool denseDeltaClamped = false;
};

/// beta = 2 Delta / d - Psi (paper eq. 3).
double latticeStep(double delta, int d, double penetration);
/// t = d beta / (beta - 4 delta). The paper prints 2 delta in eq. 6; the table's values
/// (3.36, 7.68) and the derivation (pi* = beta - 4 delta) use 4 delta. The formula is only
/// meaningful while beta - 4 delta > 0, which fails for d >= 5 with delta = 0.1 Delta.
/// Rule (documented in README): delta is clamped to beta / 5, so pi* >= beta / 5 and t <= 5 d.
/// `clampedDenseDelta` receives the delta actually used.
double computedStretch(int d, double beta, double denseDelta, double *clampedDenseDelta = nullptr);
DerivedParams deriveParams(const SpannerParams &p, int d, double maximumExtent);
}  // namespace bolt
