#pragma once
// Private to omplbridge: the Bolt planner's state and its solve as named stages, each testable
// alone (tests/unit/omplbridge/test_planner_stages.cpp). BoltPlanner::solve reads the waypoints
// from OMPL's problem definition and runs
//
//   straight motions -> connect -> { search -> validate } -> widen -> repair -> smooth
//
// where search and validate repeat until a path is valid, and widen and repair run when no path
// is left (docs: include/bolt/omplbridge/bolt_planner.hpp). The roadmap, its frozen copy with
// the lazy check states and the overlay (repair samples) live here, between solves.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/graph/nearest.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/space/shortcut.hpp"

namespace bolt
{
class Rng;
namespace detail
{
/// One solve: its waypoints (start, via points, goal) and what the stages found out about them.
struct PlannerQuery
{
    std::vector<std::vector<double>> waypoints;
    /// Per waypoint: its candidate vertices and the straight motion to the next waypoint.
    std::vector<WaypointLinks> links;
    /// Per waypoint: the k nearest were added to its candidates (widen).
    std::vector<char> widened;
    /// Overlay sizes before this solve's repair (a failed repair drops what it added).
    std::size_t overlayVertices = 0, overlayEdges = 0;
    std::size_t draws = 0;        ///< repair draws of this solve
    std::size_t idleRepairs = 0;  ///< repairs that found the query connected already
};

enum class RepairOutcome
{
    Joined,        ///< every step of the query is connected again
    Exhausted,     ///< the sample budget ran out (the samples are dropped)
    Stopped,       ///< the stop condition (time limit) ended it (the samples are dropped)
    Inconsistent,  ///< the search found nothing twice where the repair sees a connection
};

class PlannerCore
{
public:
    /// `si` must outlive the core. The roadmap is in si's real vector space, of its dimension.
    PlannerCore(ompl::base::SpaceInformation *si, Roadmap roadmap, double delta, std::size_t landmarks);
    ~PlannerCore();
    PlannerCore(const PlannerCore &) = delete;
    PlannerCore &operator=(const PlannerCore &) = delete;

    std::size_t dim() const { return roadmap_.dimension(); }
    const Roadmap &roadmap() const { return roadmap_; }
    double delta() const { return delta_; }
    FrozenRoadmap &frozen() { return *frozen_; }
    const FrozenRoadmap &frozen() const { return *frozen_; }
    void buildLandmarks(std::size_t count) { frozen_->buildLandmarks(count); }
    /// Marks every stored vertex and edge valid (trust_roadmap) until reset().
    void trustStored();
    bool trusted() const { return trusted_; }
    /// Forgets the lazy checks and the overlay.
    void reset();

    /// Checks through si (bounds and validity; its motion validator).
    bool valid(const double *q);
    bool motion(const double *p, const double *q);
    /// The same for two states known valid (CSpace::checkMotionBetweenValid through the space's
    /// motion validator when it is Bolt's; else a full check).
    bool motionBetweenValid(const double *p, const double *q);
    /// Lazy checks: the state kept in the frozen roadmap; Invalid ones counted for the solve.
    bool checkVertex(VertexId v);
    bool checkEdge(EdgeId e);
    bool checkLink(Attachment &a, const double *q);
    /// Starts a solve: counters to zero; the query's overlay sizes recorded.
    void beginQuery(PlannerQuery &q);
    std::size_t invalidEdges() const { return invalidEdges_; }
    std::size_t invalidVertices() const { return invalidVertices_; }

    // ---- the stages ----
    /// 0. The straight motions between consecutive waypoints (checked, kept in links[j].next).
    /// True when all are valid: that path is the answer (the L1 optimum).
    bool straightMotions(PlannerQuery &q, BoltQueryStats &stats);
    /// The path of straight motions through every waypoint.
    TaskPath straightPath(const PlannerQuery &q) const;
    /// 1. Candidates of every waypoint: the vertices within `radius` not known invalid, or when
    /// there are none the k nearest (checked lazily, when a path uses them).
    void connect(PlannerQuery &q, double radius, std::size_t k, BoltQueryStats &stats);
    /// 2. A* over what is not known invalid, its heuristic weighted by `weight` (>= 1).
    TaskPath search(PlannerQuery &q, BoltQueryStats &stats, double weight = 1.0);
    /// What a roadmap of stretch t promises for this query, from lower bounds alone: t x the L1
    /// distance from waypoint to waypoint (no path between two states is shorter) + 4 Delta per
    /// step. A path at most this long is within t x the optimal path + 4 Delta per step.
    double promise(const PlannerQuery &q, double t) const;
    /// 3. Lazy validation of a found path: its vertices, then its edges and links in order, until
    /// one is invalid. True when the whole path is valid. `checkAround`: an invalid edge or link
    /// also checks the other unknown ones at its ends.
    bool validate(const TaskPath &path, PlannerQuery &q, bool checkAround, BoltQueryStats &stats);
    /// When no path is left: a waypoint whose every candidate is invalid gets the k nearest once
    /// (as bolt::solveQuery does when it sees no vertex within the radius). True when any did.
    bool widen(PlannerQuery &q, std::size_t k);
    /// 4. Repair: the remaining graph does not connect the query; states are drawn in L1 balls
    /// around the cut (valid ends of invalid edges, invalid vertices, the waypoints) and around
    /// this solve's repair states, joined to their visible neighbours within Delta (one edge per
    /// component), until every step is connected again or `stop()` or the budget ends it. A
    /// repair that does not join keeps none of its states (nor the query's links to them).
    RepairOutcome repair(PlannerQuery &q, const BoltPlannerOptions &options, double radius, Rng &rng,
                         const std::function<bool()> &stop, BoltQueryStats &stats);
    /// 5. The path's states (`states`: statesOf(path, q)), each step between waypoints shortcut on
    /// its own (space/shortcut.hpp, seeds drawn from Rng(seed, stream)) so every via point stays.
    Path smooth(const TaskPath &path, const Path &states, bool simplify, std::size_t rounds, std::uint64_t seed,
                std::uint64_t stream);
    /// The states of a task path (waypoints and vertices).
    Path statesOf(const TaskPath &path, const PlannerQuery &q) const;

    /// Stored vertices (kd-tree / grid) and overlay vertices (scanned) near x, sorted: within
    /// `radius`, or the k nearest when k > 0.
    std::vector<Neighbor> near(const double *x, double radius, std::size_t k, VertexId skip) const;

private:
    WaypointLinks attach(const double *x, double radius, std::size_t k) const;
    bool addFallback(WaypointLinks &links, const double *x, std::size_t k) const;

    ompl::base::SpaceInformation *si_;
    Roadmap roadmap_;
    double delta_;
    std::unique_ptr<NearestNeighbors> nn_;
    std::unique_ptr<FrozenRoadmap> frozen_;
    ompl::base::State *a_ = nullptr, *b_ = nullptr;
    std::size_t invalidEdges_ = 0, invalidVertices_ = 0;  ///< this solve's
    bool trusted_ = false;
};
}  // namespace detail
}  // namespace bolt
