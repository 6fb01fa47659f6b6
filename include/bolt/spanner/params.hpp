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

/// Which points of the lattice (job key lattice.pattern). Cubic: every point of the d-cubic
/// honeycomb of spacing beta (the paper). BodyCentred: the points whose indices along the joints
/// are all even or all odd (the body-centred cubic lattice of spacing 2 beta): its L1 covering
/// radius is d beta / 2, the cubic honeycomb's, with 2^(d-1) times fewer points
/// (docs/STRETCH.md, "The body-centred lattice"). Auto: body-centred for d >= kHighDimension
/// without lattice_edges, else cubic (see latticeBodyCentred()).
enum class LatticePattern
{
    Auto,
    Cubic,
    BodyCentred
};

struct BoltSwitches
{
    bool lattice = true;             ///< lattice pre-sampling with beta = 2 Delta / d - Psi
    bool latticeEdges = false;       ///< also connect lattice neighbours along each axis directly
    bool computedStretch = true;     ///< t from the dimension (highDimensionStretch) instead of `stretch`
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
    /// Stretch factor t used when the computed stretch is off, and by the computed stretch for
    /// d >= kHighDimension. Default 3.0 (OMPL's default).
    double stretch = 3.0;
    /// M: stop after this many consecutive samples that added nothing. Default 15000 (paper).
    std::uint64_t maxFailures = 15000;
    /// M_coverage: failures before the quality criterion is switched on. Default 5000 (paper).
    std::uint64_t coverageFailures = 5000;
    /// Samples drawn around each sample to find interface neighbours; 0 = 2 * dimension (OMPL's).
    unsigned nearSamples = 0;
    /// Draws allowed to find one valid sample near a state; when all fail it is skipped.
    unsigned nearSampleTries = 100;
    /// Keep no points for the interface records of pairs that can never ask for an addition
    /// (SpannerBuilder::settledPair): the same roadmap, far less memory. Not a job key: false
    /// only to measure or test that it changes nothing.
    bool bareSettledInterfaces = true;
    /// Budgets: 0 means none. A build that stops on a budget reports "budget reached".
    std::uint64_t maxSamples = 0;
    /// Wall-clock seconds of this run, both phases together, counted from the builder's run start
    /// (SpannerBuilder::setRunStart; by default its construction): a resumed build gets the whole
    /// allowance again, as a scheduler's allocation does.
    double maxSeconds = 0.0;
    /// Seconds of both phases over every run of the build (resumes add up).
    double maxTotalSeconds = 0.0;
    /// Lattice tiles merged at most (0 = all); the sampling phase is then skipped.
    std::uint64_t maxTiles = 0;

    /// Lattice thinning (job key lattice.thin), a fraction of Delta: a valid lattice point joins the
    /// roadmap only when no vertex already in it lies within thin x Delta (L1), decided in tile
    /// order while merging, so the roadmap is the same for every thread count. 0: every valid
    /// point (the paper). Negative (default, `auto`): 1 for d >= kHighDimension without
    /// lattice_edges on the cubic pattern, else 0 (see latticeThin()). Needs lattice_edges off
    /// when positive.
    double latticeThin = -1.0;
    /// Lattice pattern (job key lattice.pattern); BodyCentred needs lattice_edges off.
    LatticePattern latticePattern = LatticePattern::Auto;
    /// Interface stretch s (job key algorithm.interface_stretch): with the L1 relaxation on, the
    /// interface criterion adds no edge (and no interface vertex) between the two nearest
    /// visible vertices when the graph already joins them by a path at most s times the
    /// edge's length (the vertex's: the two half-motions through the sample). s = 1 is the
    /// paper's relaxation (a path as short). Negative (default, `auto`): 1 for d < kHighDimension,
    /// t for d >= kHighDimension (see interfaceStretch(); docs/STRETCH.md).
    double interfaceStretch = -1.0;
    /// Quality stretch q (job key algorithm.quality_stretch): the quality criterion's L1
    /// relaxation (an edge r-r') and smoothed-path check (a quality path) widened the same way:
    /// nothing is added when the graph already joins r and r' by a path at most q times the
    /// addition's length. q = 1 is the paper's test (a path as short). Negative (default,
    /// `auto`): 1 for d < kHighDimension, t for d >= kHighDimension (see qualityStretch();
    /// docs/STRETCH.md).
    double qualityStretch = -1.0;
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
    /// one by one in order. Affects speed only, never the roadmap. Default 256.
    unsigned sampleBatch = 256;
    std::uint64_t seed = 1;

    /// Checks ranges; the error's field is the member's name (e.g. "deltaFraction",
    /// "switches.latticeEdges"): the job layer names its own key (bolt/run/job.hpp jobKeyOf).
    Status validate(const std::string &file) const;
    /// Checks the per-joint lists (latticeSpacing, latticeOffset, tileSize: one entry or one per
    /// joint) against a space of dimension d; fields as validate's.
    Status checkDimension(std::size_t d, const std::string &file) const;
};

/// From this dimension on, the paper's lattice oversamples coverage (d^d / d! beta-cells per
/// Delta ball: 65 at d = 6) and its computed stretch is at least d: the high-dimension rules of
/// computedStretch and latticeThin apply. docs/STRETCH.md derives both.
constexpr int kHighDimension = 4;

/// The thinning fraction in use: p.latticeThin, or its `auto` value for dimension d.
double latticeThin(const SpannerParams &p, int d);

/// Whether the lattice in use for dimension d is the body-centred one (p.latticePattern or its
/// `auto` value).
bool latticeBodyCentred(const SpannerParams &p, int d);
/// The job-file name of the pattern in use (DerivedParams::latticeBodyCentred).
inline const char *latticePatternName(bool bodyCentred)
{
    return bodyCentred ? "body_centred" : "cubic";
}

/// The interface stretch in use for dimension d and stretch t: p.interfaceStretch, or its `auto`
/// value; 0 when the L1 relaxation is off (every interface edge is added, as in SPARS2).
double interfaceStretch(const SpannerParams &p, int d, double t);

/// The quality stretch in use for dimension d and stretch t: p.qualityStretch, or its `auto`
/// value. It applies where the L1 relaxation (quality edges) and the smoothed-path check
/// (quality paths) are on.
double qualityStretch(const SpannerParams &p, int d, double t);

/// Derived quantities of the paper's formulas for a space of dimension d and extent.
struct DerivedParams
{
    double delta = 0;                 ///< Delta, the visibility (sparse) radius
    double denseDelta = 0;            ///< delta used for the interface samples (clamped, see stretch)
    double penetration = 0;           ///< Psi
    double latticeStep = 0;           ///< beta = 2 Delta / d - Psi
    double stretch = 0;               ///< t in use
    double latticeThin = 0;           ///< thinning radius in use, as a fraction of Delta (0: none)
    bool latticeBodyCentred = false;  ///< the body-centred lattice (else the cubic one)
    double interfaceStretch = 0;      ///< interface stretch in use (0: the relaxation is off)
    double qualityStretch = 1;        ///< quality stretch in use
    bool denseDeltaClamped = false;
    bool stretchFromDimension = false;  ///< t came from the high-dimension rule (d >= kHighDimension)
};

/// beta = 2 Delta / d - Psi (paper eq. 3).
double latticeStep(double delta, int d, double penetration);
/// The paper's t = d beta / (beta - 4 delta) (d < kHighDimension). The paper prints 2 delta in
/// eq. 6; the table's values (3.36, 7.68) and the derivation (pi* = beta - 4 delta) use 4 delta.
/// The formula is only meaningful while beta - 4 delta > 0; when beta - 4 delta < beta / 5,
/// delta is clamped to beta / 5 (then t = 5 d). `clampedDenseDelta` receives the delta used.
/// For d >= kHighDimension use computedStretchFor: there the formula is at least d for any
/// delta (beta / (beta - 4 delta) >= 1), so it can never keep a quality promise worth having.
double computedStretch(int d, double beta, double denseDelta, double *clampedDenseDelta = nullptr);
/// The computed stretch rule of deriveParams: the paper's formula below kHighDimension, else
/// `highDimensionStretch` (the job's `stretch`, default 3), with delta unchanged. docs/STRETCH.md.
double computedStretchFor(int d, double beta, double denseDelta, double highDimensionStretch,
                          double *clampedDenseDelta = nullptr);
DerivedParams deriveParams(const SpannerParams &p, int d, double maximumExtent);
}  // namespace bolt
