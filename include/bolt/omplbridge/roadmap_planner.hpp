#pragma once
// Queries on a stored roadmap in a possibly changed environment: the Bolt planner's options and
// outcomes, and RoadmapPlanner, a facade over the OMPL planner (omplbridge/bolt_planner.hpp)
// for callers that should not include OMPL (the CLI, benchmarks). OMPL headers stay in the .cpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Parameters of the Bolt planner; each has an OMPL parameter of the same name (declareParam).
struct BoltPlannerOptions
{
    /// Start, via and goal states join the visible vertices within this L1 radius; when none is
    /// visible there, the visible ones among the `connection_k` nearest (checked lazily). 0
    /// (default): the roadmap's Delta (as bolt::solveQuery and `bolt verify`).
    double connectionRadius = 0;
    /// Nearest vertices tried when none is visible within the radius. Default 20.
    std::size_t connectionK = 20;
    /// Repair: states drawn near the cut per solve() before it reports failure (0: no repair).
    /// Default 3000.
    std::size_t maxRepairSamples = 3000;
    /// Repair: samples are drawn in L1 balls of radius repairRadius x Delta around the cut,
    /// growing linearly to twice that over the sample budget. Default 2.0 (the test that cuts a
    /// chain roadmap with a 5 x 11 box needed 1024 draws at 1.0, 329 at 1.5, 191 at 2.0, 187 at 3.0).
    double repairRadius = 2.0;
    /// Repair: a new sample is joined to at most this many visible vertices within Delta
    /// (nearest first, one per connected component). Default 8.
    std::size_t repairConnections = 8;
    /// Lazy checks: when a path edge (or a start/via/goal candidate) is invalid, also check the
    /// other unknown edges at both its ends (the other candidates of that state) at once, instead
    /// of finding them one per A* round. Default false: measured neutral (3-D maps with 1-5 boxes,
    /// tools/bench_query, two runs each: median 0.061-0.062 ms on, 0.056-0.059 off; p95 0.285-0.289
    /// on, 0.304-0.322 off; A* rounds the same).
    bool checkAround = false;
    /// Smooth the path with Bolt's shortcutter (bolt/space/shortcut.hpp: greedy vertex
    /// shortcuts, `shortcutRounds` rounds of seeded partial shortcuts, greedy again), each step
    /// between via points on its own so every via point stays on the path. Default true.
    bool simplify = true;
    /// Random partial shortcuts per smoothing: up to this many times the path's state count
    /// (ShortcutOptions::rounds). 0 (default): greedy vertex shortcuts only. On the UR5 in its
    /// work cell 0.41 ms at 0, 1.1 at 1, 1.4 at 2 against OMPL's PathSimplifier's 1.0 ms p50,
    /// paths 1 % longer than its at 0, 1.2 % shorter at 1 (docs/BENCHMARKS.md "One query engine
    /// (issue 14)"). The default was 1 until the quick search made smoothing most of a query's
    /// time: there, with quick search 1.5, blocked pairs took 0.74 ms (p50) at 0 against 1.41 at
    /// 1, smoothed paths 3.5 % longer (0.767 against 0.741 of the reference; "The quick search").
    std::size_t shortcutRounds = 0;
    /// A* landmarks (FrozenRoadmap::buildLandmarks): graph distances from this many vertices,
    /// computed when the roadmap is set (one Dijkstra each, plus one per large component; 8 bytes
    /// per vertex each; 8 took 1.1-1.3 s on a 301k-vertex 6-DOF roadmap). They raise the L1
    /// heuristic where obstacles make roadmap paths much longer than straight lines, and show at
    /// once that a query's ends lie in different components (on that roadmap, 541 components:
    /// search mean 28.2 -> 2.4 ms, tools/bench_astar, docs/BENCHMARKS.md). Not
    /// used while repair samples are kept (until clear()). 0: L1 only. Default 8.
    std::size_t landmarks = 8;
    /// The A* heuristic's weight (FrozenRoadmap::search) of the exact search: >= 1; each roadmap
    /// path it returns is at most this many times the shortest one of the roadmap between the
    /// same connections, so a roadmap's stretch promise t becomes weight x t. 1 (default): the
    /// shortest. The trade-off on the UR5 in its work cell: docs/BENCHMARKS.md "Search weight".
    double searchWeight = 1.0;
    /// The roadmap's stretch promise t (/roadmap@stretch): its shortest paths are within
    /// t x the optimal path + 4 Delta per step between waypoints. 0 (default): unknown, or take
    /// it from the file (BoltPlanner::loadRoadmap does; `bolt verify` and `bolt query` pass it).
    /// Used by the quick search below; a non-finite or negative value does not validate.
    double stretch = 0;
    /// The quick search: when `stretch` is known, a first search with this heuristic weight,
    /// whose validated path is kept when it already keeps the promise by itself: at most
    /// t x (the L1 distance from waypoint to waypoint, a lower bound on any path) + 4 Delta per
    /// step, hence within t x the optimal path + 4 Delta per step. A longer one is searched again
    /// exactly (searchWeight). Weighted A* expands far fewer nodes where the roadmap's paths are
    /// much longer than their L1 lower bounds (docs/BENCHMARKS.md "The quick search": on the UR5
    /// cell's blocked pairs the search's mean 1.75 ms became 0.165 ms at 1.5 and 0.071 ms at 2,
    /// every path kept; 1.5 solved as many and smoothed 0.5 % shorter than 2).
    /// Raw paths may then be longer than the roadmap's shortest, never beyond the promise.
    /// 1 (or at most searchWeight): off, the exact search alone. Default 1.5.
    double quickWeight = 1.5;
    /// The stored roadmap's vertices and edges count as valid without a check: set it when the
    /// environment is the one the roadmap was built in (bolt verify does when the roadmap's
    /// robot_model_hash matches the job's URDF, SRDF and scene). Start, via and goal
    /// connections and the smoothed path are still checked. Applied at the next solve after
    /// the roadmap is set or clear(); turning it off takes effect at clear(). Default false.
    bool trustRoadmap = false;
    /// Seed of the repair sampler and of the smoothing's random shortcuts: solve k (counted
    /// from the planner's construction or its last clear()) uses the streams (seed, k) and
    /// (seed, 2^40 + k), so the same query on a fresh or cleared planner gives the same path.
    std::uint64_t seed = 1;

    /// Error naming the field when a value is out of range.
    Status validate() const;
    /// What searchWeight accepts: a finite number >= 1.
    static bool validSearchWeight(double w) { return w >= 1 && std::isfinite(w); }
};

/// What one solve did.
struct BoltQueryStats
{
    double totalSeconds = 0;
    double connectSeconds = 0;         ///< finding the candidates of start, via and goal states
    double searchSeconds = 0;          ///< A* (all rounds)
    double validateSeconds = 0;        ///< lazy checks of path vertices, edges and start/goal motions
    double repairSeconds = 0;          ///< local sampling
    double simplifySeconds = 0;        ///< smoothing (the shortcutter)
    std::size_t searches = 0;          ///< A* rounds
    bool quickRejected = false;        ///< the quick search's path broke the promise: searched again
    std::size_t expanded = 0;          ///< A* nodes expanded, all rounds
    std::size_t invalidatedEdges = 0;  ///< stored or repair edges found invalid (this solve)
    std::size_t invalidatedVertices = 0;
    std::size_t repairDraws = 0;     ///< states drawn by the repair (valid or not)
    std::size_t repairVertices = 0;  ///< valid repair states kept (this solve)
    double rawLength = 0;            ///< of the validated roadmap path, before smoothing
    double length = 0;               ///< of the returned (smoothed) path
};

struct PlanResult
{
    bool solved = false;
    std::string status;                        ///< OMPL's PlannerStatus as text ("Exact solution", "Timeout", ...)
    std::string failure;                       ///< why not, when !solved
    std::vector<std::vector<double>> path;     ///< the returned path (smoothed when enabled)
    std::vector<std::vector<double>> rawPath;  ///< the validated roadmap path
    BoltQueryStats stats;
};

/// The Bolt planner over one CSpace (the current environment, which may hold obstacles the
/// roadmap was not built with). The space must outlive the planner. Lazy validation results and
/// repair samples are kept between plan() calls (the environment is assumed unchanged) until
/// clear(). Not thread-safe.
class RoadmapPlanner
{
public:
    /// `delta`: the roadmap's visibility radius (/roadmap@delta). Throws std::invalid_argument
    /// when the dimensions differ, delta <= 0 or the options do not validate.
    RoadmapPlanner(const CSpace &space, const Roadmap &roadmap, double delta, const BoltPlannerOptions &options = {});
    ~RoadmapPlanner();
    RoadmapPlanner(const RoadmapPlanner &) = delete;
    RoadmapPlanner &operator=(const RoadmapPlanner &) = delete;

    /// waypoints: start, via points..., goal (at least 2, each of the space's dimension).
    /// `seconds`: wall-time limit of the whole solve (repair stops there).
    PlanResult plan(const std::vector<std::vector<double>> &waypoints, double seconds);
    /// Forgets the lazy checks and the repair samples.
    void clear();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// ompl::RNG::setSeed: must come before OMPL creates its first RNG (any planner or sampler).
void setOmplSeed(std::uint64_t seed);
/// Silences OMPL's console output (ompl::msg::LOG_NONE), for benchmarks: RRTConnect logs every
/// solve, and SpaceInformation::setup reports L1 distances above the (L2) maximum extent.
void silenceOmpl();
}  // namespace bolt
