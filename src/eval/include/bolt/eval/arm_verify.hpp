#pragma once
// Verification of a roadmap in any CSpace, arms above all (issue 13; `bolt verify` on robot
// jobs): how well the roadmap answers queries drawn independently of it, against planning from
// scratch on the same checker.
//
// - Queries: pair i comes from the stream Rng(seed, i): two states drawn uniformly inside the
//   bounds until valid. The first `queries` pairs are the random set; a pair is *blocked* when
//   its straight motion start -> goal is invalid. Pairs are drawn on past the random set, keeping
//   only blocked ones, until `minBlocked` blocked pairs are in hand (or `maxPairs` pairs were
//   drawn): the blocked set is every blocked pair drawn.
// - Bolt: the Bolt planner (RoadmapPlanner, lazy validation, repair, smoothing) on the roadmap,
//   cleared before each query (clearBetweenQueries) so each query measures the stored roadmap.
// - Reference (independent of the roadmap): an unblocked pair's straight motion, which is the L1
//   optimum; a blocked pair's shortest of `referenceRuns` runs of OMPL's RRTConnect followed by
//   OMPL's PathSimplifier (an upper bound on the optimum, so ratios may fall below 1). The same
//   runs give RRTConnect's query time (solve + simplify) on the same checker.
// - Every returned path (smoothed and raw roadmap path) is re-checked with `recheck`, a checker
//   of the same scene at a finer motion resolution; a path failing it counts as unsolved.
// - Stretch bound: a raw roadmap path within t x reference + 4 Delta (SPARS's additive term:
//   start and goal each join the roadmap within Delta, and the interface slack); w times that
//   when the planner's A* is weighted by w (BoltPlannerOptions::searchWeight).
// - Coverage estimate: the fraction of `coverageSamples` random valid states (their own streams)
//   that see (a valid straight motion) a roadmap vertex within Delta.
// - Separated pairs (eval/separation.hpp): pairs whose start and goal lie in different pieces of
//   the free space's projection onto one joint or a pair of joints, which no planner can solve;
//   estimated from the checker alone, and counted with the separated pairs some planner solved
//   anyway (each disproves an empty cell).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bolt/eval/separation.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/spanner/composite.hpp"

namespace bolt
{
struct ArmVerifyOptions
{
    std::size_t queries = 1000;          ///< random valid pairs. Default 1000.
    std::size_t minBlocked = 200;        ///< blocked pairs wanted at least. Default 200.
    std::size_t maxPairs = 0;            ///< pairs drawn at most (0: 100 x (queries + minBlocked)).
    std::uint64_t seed = 7;              ///< query streams Rng(seed, i); coverage uses seed + 1.
    std::size_t referenceRuns = 3;       ///< RRTConnect + simplify runs per blocked pair. Default 3.
    double referenceSeconds = 2.0;       ///< time limit of one reference run. Default 2 s.
    double querySeconds = 2.0;           ///< Bolt planner time limit per query. Default 2 s.
    std::size_t coverageSamples = 1000;  ///< states of the coverage estimate. Default 1000.
    SeparationOptions separation;        ///< the separated pairs' estimate (samplesPerBin 0: none)
    BoltPlannerOptions planner;          ///< the Bolt planner's options (connection radius = Delta)
    /// clear() the planner before each query, so that every query sees the stored roadmap alone
    /// (no repair samples or lazy checks of earlier queries). Default true.
    bool clearBetweenQueries = true;
};

/// One query of the verification.
struct ArmQueryRecord
{
    std::uint64_t stream = 0;         ///< the pair's stream index i
    std::vector<double> start, goal;  ///< the pair's states
    bool inRandomSet = false;         ///< one of the first `queries` pairs
    bool blocked = false;             ///< straight start-goal motion invalid
    bool solved = false;              ///< Bolt returned a path that passed the re-check
    bool recheckFailed = false;       ///< Bolt returned a path that failed the re-check
    bool referenceFound = false;
    double reference = 0;                      ///< reference length (L1), when found
    double rawLength = 0, smoothedLength = 0;  ///< Bolt's, when solved
    double boltSeconds = 0;
    BoltQueryStats boltStats;                               ///< the Bolt planner's phases and counts
    std::vector<double> rrtSeconds;                         ///< each reference run that solved (blocked pairs only)
    std::size_t separatingProjection = JointPieces::kNone;  ///< the projection whose pieces separate the pair
    /// The largest roadmap component each end sees (a vertex within Delta, valid motion): its
    /// vertex count, 0 when it sees none (QueryEngine::seenComponent; 0 when the engine has none).
    std::size_t startComponent = 0, goalComponent = 0;
    bool separated() const { return separatingProjection != JointPieces::kNone; }
};

/// Figures over one set of queries (the random set, or the blocked set).
struct ArmVerifyGroup
{
    std::size_t queries = 0, solved = 0, recheckFailed = 0;
    std::size_t withReference = 0;        ///< queries with a reference length (known to be solvable)
    std::size_t solvedWithReference = 0;  ///< of those, solved by Bolt
    std::size_t withinBound = 0;          ///< solved with a reference, raw <= w (t ref + 4 Delta)
    std::size_t rrtSolved = 0;            ///< queries at least one reference run solved (blocked only)
    double meanRawRatio = 0, meanSmoothedRatio = 0, worstRawRatio = 0;  ///< Bolt / reference
    double boltP50 = 0, boltP95 = 0;                                    ///< seconds, solved queries
    double rrtP50 = 0, rrtP95 = 0;  ///< seconds, solved reference runs (0 when none ran)
    /// Mean seconds of the Bolt planner's phases over all queries of the set (BoltQueryStats).
    double meanConnect = 0, meanSearch = 0, meanValidate = 0, meanRepair = 0, meanSimplify = 0;
    double meanInvalidatedEdges = 0, meanRepairDraws = 0;
    std::size_t quickRejected = 0;      ///< solves whose quick search broke the promise (searched again)
    std::size_t separated = 0;          ///< queries whose pair is separated (no planner can solve them)
    std::size_t separatedSolved = 0;    ///< of those, solved by Bolt or a reference run (disproofs)
    std::size_t solvedUnseparated = 0;  ///< solved queries among the unseparated ones
    /// Unsolved, unseparated queries with an end that does not see the roadmap's largest
    /// component (it sees a smaller one, or none); 0 without QueryEngine::seenComponent.
    std::size_t unsolvedOffLargest = 0;
    double successRate() const { return queries ? static_cast<double>(solved) / queries : 0.0; }
    /// Success among the queries not separated (all those some planner could solve).
    double unseparatedSuccessRate() const
    {
        return queries > separated ? static_cast<double>(solvedUnseparated) / (queries - separated) : 0.0;
    }
    /// Success among the queries the reference solved (those known to be solvable).
    double solvableSuccessRate() const
    {
        return withReference ? static_cast<double>(solvedWithReference) / withReference : 0.0;
    }
};

struct ArmVerifyReport
{
    ArmVerifyGroup random, blocked;
    std::size_t pairsDrawn = 0;    ///< streams used in all
    std::size_t invalidDraws = 0;  ///< streams with no valid state (drawValidState's draws; skipped)
    double coverage = 0;           ///< fraction of coverage samples seeing a vertex within Delta
    JointPieces pieces;            ///< the joints' pieces behind the separated pairs
    double separationSeconds = 0;  ///< the estimate's wall time
    std::size_t coverageSamples = 0;
    std::size_t vertices = 0, edges = 0, components = 0, largestComponent = 0;
    double delta = 0, stretch = 0, additive = 0;
    double searchWeight = 1;              ///< the planner's A* weight w (o.planner.searchWeight): the bound's factor
    double quickWeight = 1;               ///< the planner's quick search weight (1: off); keeps the bound
    std::vector<ArmQueryRecord> records;  ///< random set first, then the extra blocked pairs
};

/// Quantile q in [0, 1] of the values (nearest rank; 0 for none).
double quantile(std::vector<double> values, double q);

/// What the verification asks of the roadmap under test: a planner on it (`clear` may be empty)
/// and the coverage test (does a valid state see the roadmap).
struct QueryEngine
{
    std::function<void()> clear;
    std::function<PlanResult(const std::vector<double> &start, const std::vector<double> &goal, double seconds)> plan;
    std::function<bool(const double *q)> sees;
    /// Optional: the vertex count of the largest roadmap component q sees, 0 for none.
    std::function<std::size_t(const double *q)> seenComponent;
    std::size_t largestComponent = 0;  ///< with seenComponent: the roadmap's largest component
};

/// The verification of any query engine: the query set, the reference and the figures as
/// described above; `delta` sets the additive term (4 delta) of the stretch bound. The vertex,
/// edge and component counts are left 0 (the caller knows its roadmap).
ArmVerifyReport verifyQueries(const QueryEngine &engine, const CSpace &space, const CSpace &recheck, double delta,
                              double stretch, const ArmVerifyOptions &options);

/// A composite plan as the Bolt planner reports one: through every waypoint in turn (start,
/// via points, goal), the steps' paths joined, their times and counts summed (validate = the
/// product edge checks, search = the searches without them, simplify = the smoothing).
PlanResult planComposite(CompositePlanner &planner, const std::vector<std::vector<double>> &waypoints, double seconds);

/// Verification of a composite roadmap (spanner/composite.hpp) in the full space `space`: the
/// CompositePlanner answers the queries; coverage is CompositePlanner::sees; the additive term
/// is 4 x the sum of the parts' Deltas; vertices and edges are the parts' sums, components and
/// the largest component the products of the parts' (the product graph's). `stretch` is
/// reported against (the parts' stretch: the product has no guarantee of its own where the
/// parts meet).
ArmVerifyReport verifyCompositeRoadmap(const std::vector<CompositePart> &parts, const CSpace &space,
                                       const CSpace &recheck, double stretch, const ArmVerifyOptions &options,
                                       const CompositeOptions &composite = {});

/// Runs the verification. `space` is the planning checker (the build's scene or another one),
/// `recheck` the same environment at a finer motion resolution; `delta` and `stretch` are the
/// roadmap's. Deterministic in the queries and the reference lengths' inputs; the timings and
/// RRTConnect's paths are not (OMPL's process RNG). Not thread-safe.
ArmVerifyReport verifyArmRoadmap(const Roadmap &g, const CSpace &space, const CSpace &recheck, double delta,
                                 double stretch, const ArmVerifyOptions &options);
}  // namespace bolt
