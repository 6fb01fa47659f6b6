#pragma once
// The Bolt planner: an ompl::base::Planner that answers queries on a stored sparse roadmap
// spanner (D. Coleman and N. Correll, "Sparser Sparse Roadmaps"; the roadmap is built offline by
// bolt build), in an environment that may have changed since the build. This header includes
// OMPL: include it only where OMPL is used (callers without OMPL: omplbridge/roadmap_planner.hpp).
//
// solve(ptc):
// 0. The straight motions start -> via_1 -> ... -> goal are checked first: when all are valid,
//    that is the path (A* would return it anyway: in L1 no roadmap path is shorter), with no
//    candidate lookup, search or smoothing; otherwise their checks are kept for step 2.
// 1. Start, via points (setViaPoints) and goal join the roadmap: every vertex within the
//    connection radius is a candidate (repair samples too); when there is none, or every one
//    turns out invalid, the connection_k nearest. Candidates are checked lazily, like edges
//    (step 3), so only those on a found path cost a motion check; the result is the same as
//    checking them all first (bolt::solveQuery's rule: the visible ones within the radius, else
//    the visible ones among the k nearest).
// 2. A* on a frozen compact copy of the roadmap (CSR arrays built once; FrozenRoadmap). With via
//    points the search runs on K copies of the roadmap joined at the via points, one A* for
//    start -> via_1 -> ... -> goal (the paper's roadmap per discrete step).
// 3. Lazy validation: the vertices, edges and start/via/goal motions of the found path are
//    checked against the current StateValidityChecker and MotionValidator (nearest the start
//    first, up to the first invalid one); what is invalid is removed and A* runs again.
//    Results are cached (an edge is checked at most once) until clear().
// 4. Repair, when the remaining roadmap no longer connects the query: states are drawn in L1
//    balls around the cut (the valid ends of invalidated edges, invalidated vertices, and the
//    start, via and goal states) or, half of the time, around an earlier repair state of the same
//    solve (so the local roadmap grows outwards), kept when valid and joined to the vertices
//    within Delta they see, nearest first, one edge per connected component (PRM's rule: the
//    edges join components instead of closing cycles), at most repair_connections of them; as
//    soon as a union-find over the remaining graph says the query is connected again,
//    back to step 2. After max_repair_samples draws, or when ptc fires, solve() reports
//    ABORT or TIMEOUT (never exits). Repair samples go into an overlay, not into the stored
//    roadmap: the samples of a successful repair stay (later queries use them) until clear();
//    a failed repair keeps none (they would mostly fill a closed pocket).
// 5. The path is smoothed by Bolt's seeded shortcutter (bolt/space/shortcut.hpp), each step between via points on its
// own.
//
// Goals: GoalState, or any GoalSampleableRegion (its first sample is used). clear() (called by
// ompl::tools::Benchmark before every run) keeps the loaded roadmap and forgets the lazy checks
// and repair samples; call it whenever the environment changes. Only real vector state spaces
// of the roadmap's dimension (e.g. bolt::makeSpaceInformation's L1 space) are supported.
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "bolt/graph/roadmap.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
class BoltPlanner : public ompl::base::Planner
{
public:
    /// No roadmap yet: call loadRoadmap (or setRoadmap) before setup().
    explicit BoltPlanner(const ompl::base::SpaceInformationPtr &si, const BoltPlannerOptions &options = {});
    /// `delta`: the roadmap's visibility radius. Throws std::invalid_argument on a dimension
    /// mismatch with the state space or delta <= 0.
    BoltPlanner(const ompl::base::SpaceInformationPtr &si, Roadmap roadmap, double delta,
                const BoltPlannerOptions &options = {});
    ~BoltPlanner() override;

    /// Reads a roadmap file (bolt::readRoadmapFile); errors name the file and the field (the
    /// dimension against the state space; a vertex outside the space's bounds). Its stretch
    /// (/roadmap@stretch) is the quick search's promise unless the options set one.
    Status loadRoadmap(const std::string &path);
    /// Same checks as the constructor, as a Status (field "roadmap" / "delta").
    Status setRoadmap(Roadmap roadmap, double delta);

    /// Mode-switch configurations visited in order between start and goal (empty: none).
    /// Each must have the space's dimension (else std::invalid_argument).
    void setViaPoints(std::vector<std::vector<double>> via);
    const std::vector<std::vector<double>> &viaPoints() const { return via_; }

    BoltPlannerOptions &options() { return options_; }
    const BoltPlannerOptions &options() const { return options_; }

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    void clear() override;
    void clearQuery() override;
    void setup() override;
    /// The roadmap as it stands (stored and repair vertices; edges not found invalid, both
    /// directions, with their L1 lengths), tags 0-4 as stored, 5 for repair vertices.
    void getPlannerData(ompl::base::PlannerData &data) const override;

    /// The last solve's counts and timings; failure() says why it did not solve.
    const BoltQueryStats &lastStats() const { return stats_; }
    const std::string &failure() const { return failure_; }
    /// The last solve's validated roadmap path (before smoothing), start to goal.
    const std::vector<std::vector<double>> &rawPath() const { return rawPath_; }

private:
    /// Start, via points and goal from the problem definition: UNKNOWN when read, else the
    /// status to return (INVALID_START, UNRECOGNIZED_GOAL_TYPE, INVALID_GOAL) and why.
    ompl::base::PlannerStatus::StatusType readWaypoints(std::vector<std::vector<double>> &wps, std::string &why) const;

    struct Impl;
    std::unique_ptr<Impl> impl_;
    BoltPlannerOptions options_;
    std::vector<std::vector<double>> via_;
    BoltQueryStats stats_;
    std::string failure_;
    std::vector<std::vector<double>> rawPath_;
};
}  // namespace bolt
