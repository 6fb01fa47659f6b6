#include "bolt/omplbridge/bolt_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/graph/nearest.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"
#include "internal/ompl_support.hpp"
#include "internal/planner_core.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace bolt
{
using detail::Clock;
using detail::since;

Status BoltPlannerOptions::validate() const
{
    if (!(connectionRadius >= 0) || !std::isfinite(connectionRadius))
        return Status::error("", "connection_radius", "must be a finite number >= 0");
    if (connectionK == 0)
        return Status::error("", "connection_k", "must be positive");
    if (!(repairRadius > 0) || !std::isfinite(repairRadius))
        return Status::error("", "repair_radius", "must be positive");
    if (repairConnections == 0)
        return Status::error("", "repair_connections", "must be positive");
    if (!validSearchWeight(searchWeight))
        return Status::error("", "search_weight", "must be a finite number >= 1");
    if (!validSearchWeight(quickWeight))
        return Status::error("", "quick_weight", "must be a finite number >= 1");
    if (!(stretch >= 0) || !std::isfinite(stretch))
        return Status::error("", "stretch", "must be a finite number >= 0");
    return Status::ok();
}

namespace
{
/// The shortcutter's streams: after the repair sampler's (seed, k), a stream of their own.
constexpr std::uint64_t kShortcutStreams = 1ull << 40;
}  // namespace

struct BoltPlanner::Impl
{
    std::unique_ptr<detail::PlannerCore> core;  ///< null until a roadmap is set
    std::uint64_t solves = 0;                   ///< since construction or the last clear()
    double fileStretch = 0;                     ///< /roadmap@stretch of the loaded file (0: set in memory)
};

BoltPlanner::BoltPlanner(const ob::SpaceInformationPtr &si, const BoltPlannerOptions &options)
    : ob::Planner(si, "Bolt"), impl_(std::make_unique<Impl>()), options_(options)
{
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    params_.declareParam<double>(
        "connection_radius", [this](double v) { options_.connectionRadius = v; },
        [this] { return options_.connectionRadius; });
    params_.declareParam<unsigned>(
        "connection_k", [this](unsigned v) { options_.connectionK = v; },
        [this] { return static_cast<unsigned>(options_.connectionK); });
    params_.declareParam<unsigned>(
        "max_repair_samples", [this](unsigned v) { options_.maxRepairSamples = v; },
        [this] { return static_cast<unsigned>(options_.maxRepairSamples); });
    params_.declareParam<double>(
        "repair_radius", [this](double v) { options_.repairRadius = v; }, [this] { return options_.repairRadius; });
    params_.declareParam<unsigned>(
        "repair_connections", [this](unsigned v) { options_.repairConnections = v; },
        [this] { return static_cast<unsigned>(options_.repairConnections); });
    params_.declareParam<bool>(
        "simplify", [this](bool v) { options_.simplify = v; }, [this] { return options_.simplify; });
    params_.declareParam<unsigned>(
        "shortcut_rounds", [this](unsigned v) { options_.shortcutRounds = v; },
        [this] { return static_cast<unsigned>(options_.shortcutRounds); });
    params_.declareParam<unsigned>(
        "landmarks",
        [this](unsigned v)
        {
            options_.landmarks = v;
            if (impl_->core)
                impl_->core->buildLandmarks(v);
        },
        [this] { return static_cast<unsigned>(options_.landmarks); });
    // The two A* weights: finite, at least 1.
    for (const auto &[name, field] : {std::pair{"search_weight", &BoltPlannerOptions::searchWeight},
                                      std::pair{"quick_weight", &BoltPlannerOptions::quickWeight}})
        params_.declareParam<double>(
            name,
            [this, name = std::string(name), field = field](double v)
            {
                if (!BoltPlannerOptions::validSearchWeight(v))
                    throw std::invalid_argument("BoltPlanner: " + name + " must be a finite number >= 1");
                options_.*field = v;
            },
            [this, field = field] { return options_.*field; });
    params_.declareParam<double>(
        "stretch",
        [this](double v)
        {
            if (!(v >= 0) || !std::isfinite(v))
                throw std::invalid_argument("BoltPlanner: stretch must be a finite number >= 0");
            options_.stretch = v;
        },
        [this] { return options_.stretch; });
    params_.declareParam<bool>(
        "trust_roadmap", [this](bool v) { options_.trustRoadmap = v; }, [this] { return options_.trustRoadmap; });
    params_.declareParam<bool>(
        "check_around", [this](bool v) { options_.checkAround = v; }, [this] { return options_.checkAround; });
    if (const Status s = options_.validate(); !s)
        throw std::invalid_argument("BoltPlanner: " + s.toString());
}

BoltPlanner::BoltPlanner(const ob::SpaceInformationPtr &si, Roadmap roadmap, double delta,
                         const BoltPlannerOptions &options)
    : BoltPlanner(si, options)
{
    if (const Status s = setRoadmap(std::move(roadmap), delta); !s)
        throw std::invalid_argument("BoltPlanner: " + s.toString());
}

BoltPlanner::~BoltPlanner() = default;

Status BoltPlanner::setRoadmap(Roadmap roadmap, double delta)
{
    if (const Status s = checkJointStateSpace(*si_->getStateSpace(), roadmap.metric()); !s)
        return Status::error("", "roadmap", s.message());
    if (!(delta > 0) || !std::isfinite(delta))
        return Status::error("", "delta", "must be positive");
    impl_->core = std::make_unique<detail::PlannerCore>(si_.get(), std::move(roadmap), delta, options_.landmarks);
    impl_->solves = 0;
    impl_->fileStretch = 0;
    setup_ = false;
    return Status::ok();
}

Status BoltPlanner::loadRoadmap(const std::string &path)
{
    auto rf = readRoadmapFile(path);
    if (!rf)
        return rf.status();
    const ob::StateSpace &space = *si_->getStateSpace();
    const Roadmap &g = rf->roadmap;
    if (const Status s = checkJointStateSpace(space, g.metric()); !s)
        return Status::error(path, g.metric().anyWraps() ? "/roadmap/continuous" : "/roadmap@dimension", s.message());
    std::vector<double> low, high;
    columnBounds(space, low, high);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        for (std::size_t i = 0; i < g.dimension(); ++i)
            if (g.state(v)[i] < low[i] || g.state(v)[i] > high[i])
                return Status::error(path, "/roadmap/vertices",
                                     "vertex " + std::to_string(v) + " lies outside the state space's bounds");
    // A compound of one component per joint: each named after its column's joint.
    if (space.isCompound() && !rf->meta.jointNames.empty())
    {
        const auto &subs = space.as<ob::CompoundStateSpace>()->getSubspaces();
        std::size_t col = 0;
        for (const auto &c : subs)
        {
            if (c->getDimension() == 1 && c->getName() != rf->meta.jointNames[col])
                return Status::error(path, "/roadmap/joint_names",
                                     "column " + std::to_string(col) + " is joint '" + rf->meta.jointNames[col] +
                                         "' but the state space's component there is '" + c->getName() + "'");
            col += c->getDimension();
        }
    }
    const Status s = setRoadmap(std::move(rf->roadmap), rf->meta.delta);
    if (!s)
        return Status::error(path, s.field() == "delta" ? "/roadmap@delta" : "/roadmap@dimension", s.message());
    impl_->fileStretch = rf->meta.stretch;  // finite, >= 0 (readRoadmapFile); 0: none
    return Status::ok();
}

void BoltPlanner::setViaPoints(std::vector<std::vector<double>> via)
{
    for (const auto &v : via)
        if (v.size() != si_->getStateDimension())
            throw std::invalid_argument("BoltPlanner::setViaPoints: a via point of dimension " +
                                        std::to_string(v.size()) + " in a space of dimension " +
                                        std::to_string(si_->getStateDimension()));
    via_ = std::move(via);
}

void BoltPlanner::setup()
{
    ob::Planner::setup();
    if (!impl_->core)
    {
        OMPL_ERROR("%s: no roadmap: call loadRoadmap or setRoadmap first", getName().c_str());
        setup_ = false;
    }
    if (const Status s = options_.validate(); !s)
    {
        OMPL_ERROR("%s: %s", getName().c_str(), s.toString().c_str());
        setup_ = false;
    }
}

void BoltPlanner::clear()
{
    ob::Planner::clear();
    if (impl_->core)
        impl_->core->reset();
    impl_->solves = 0;  // a cleared planner answers as a fresh one: solve k uses the streams k again
    stats_ = {};
    failure_.clear();
    rawPath_.clear();
}

void BoltPlanner::clearQuery()
{
    // Not ob::Planner::clearQuery(): it calls clear(), which would drop the repair samples and
    // the lazy checks that later queries in the same environment reuse.
    pis_.clear();
    pis_.update();
}

ob::PlannerStatus BoltPlanner::solve(const ob::PlannerTerminationCondition &ptc)
{
    const auto t0 = Clock::now();
    stats_ = {};
    failure_.clear();
    rawPath_.clear();
    checkValidity();
    if (!impl_->core)
    {
        failure_ = "no roadmap loaded";
        return ob::PlannerStatus::CRASH;
    }
    detail::PlannerCore &core = *impl_->core;
    if (options_.trustRoadmap && !core.trusted())
        core.trustStored();
    const std::uint64_t solveIndex = impl_->solves++;  // the random streams, whatever path this solve takes
    detail::PlannerQuery q;
    auto finish = [&](ob::PlannerStatus::StatusType st, std::string why)
    {
        failure_ = std::move(why);
        stats_.invalidatedEdges = core.invalidEdges();
        stats_.invalidatedVertices = core.invalidVertices();
        stats_.totalSeconds = since(t0);
        return ob::PlannerStatus(st);
    };
    {
        std::string why;
        if (const auto st = readWaypoints(q.waypoints, why); st != ob::PlannerStatus::UNKNOWN)
            return finish(st, why);
    }
    core.beginQuery(q);
    for (std::size_t j = 0; j < q.waypoints.size(); ++j)
        if (!core.valid(q.waypoints[j].data()))
        {
            const bool isStart = j == 0, isGoal = j + 1 == q.waypoints.size();
            const std::string name = isStart ? "start state" : isGoal ? "goal state" : "via point " + std::to_string(j);
            return finish(isStart ? ob::PlannerStatus::INVALID_START : ob::PlannerStatus::INVALID_GOAL,
                          name + " is outside the bounds or in collision");
        }

    TaskPath path;
    if (core.straightMotions(q, stats_))
        path = core.straightPath(q);
    else
    {
        const double radius = options_.connectionRadius > 0 ? options_.connectionRadius : core.delta();
        core.connect(q, radius, options_.connectionK, stats_);
        Rng rng(options_.seed, solveIndex);
        const std::function<bool()> stop = [&ptc] { return static_cast<bool>(ptc); };
        // The quick search (BoltPlannerOptions::quickWeight) until its path breaks the promise.
        const double t = options_.stretch > 0 ? options_.stretch : impl_->fileStretch;
        bool quick = t > 0 && options_.quickWeight > options_.searchWeight;
        const double promise = quick ? core.promise(q, t) : 0.0;
        for (;;)
        {
            if (ptc)
                return finish(ob::PlannerStatus::TIMEOUT, "time limit reached");
            path = core.search(q, stats_, quick ? options_.quickWeight : options_.searchWeight);
            if (path.found)
            {
                if (!core.validate(path, q, options_.checkAround, stats_))
                    continue;
                if (quick && path.length > promise)
                {
                    quick = false;  // the checks made stay known to the exact search
                    stats_.quickRejected = true;
                    continue;
                }
                break;
            }
            if (core.widen(q, options_.connectionK))
                continue;
            switch (core.repair(q, options_, radius, rng, stop, stats_))
            {
                case detail::RepairOutcome::Joined:
                    continue;
                case detail::RepairOutcome::Inconsistent:
                    return finish(ob::PlannerStatus::CRASH,
                                  "internal error: the search and the repair disagree on connectivity");
                case detail::RepairOutcome::Stopped:
                    return finish(ob::PlannerStatus::TIMEOUT, "time limit reached during repair");
                case detail::RepairOutcome::Exhausted:
                    return finish(ob::PlannerStatus::ABORT,
                                  "the roadmap cannot connect the query and repair found no connection in " +
                                      std::to_string(q.draws) + " samples");
            }
        }
    }

    // The path, each step between waypoints smoothed on its own (a step that is one straight
    // motion stays as it is).
    const auto tsimp = Clock::now();
    stats_.rawLength = path.length;
    rawPath_ = core.statesOf(path, q);
    const Path smoothed = core.smooth(path, rawPath_, options_.simplify, options_.shortcutRounds, options_.seed,
                                      kShortcutStreams + solveIndex);
    auto full = std::make_shared<og::PathGeometric>(si_);
    ob::ScopedState<> st(si_);
    for (const auto &x : smoothed)
    {
        detail::writeColumns(si_, x.data(), st.get());
        full->append(st.get());
    }
    stats_.length = full->length();
    stats_.simplifySeconds = since(tsimp);
    pdef_->addSolutionPath(full, false, 0.0, getName());
    finish(ob::PlannerStatus::EXACT_SOLUTION, "");
    return ob::PlannerStatus::EXACT_SOLUTION;
}

ob::PlannerStatus::StatusType BoltPlanner::readWaypoints(std::vector<std::vector<double>> &wps, std::string &why) const
{
    const ob::State *start = pdef_->getStartStateCount() ? pdef_->getStartState(0) : nullptr;
    if (!start)
    {
        why = "no start state";
        return ob::PlannerStatus::INVALID_START;
    }
    wps.push_back(detail::readColumns(si_, start));
    for (const auto &v : via_)
        wps.push_back(v);
    const ob::GoalPtr &goal = pdef_->getGoal();
    if (!goal || !goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
    {
        why = "the goal is not a GoalState or sampleable region";
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    auto *region = goal->as<ob::GoalSampleableRegion>();
    if (!region->canSample())
    {
        why = "the goal region has no sample";
        return ob::PlannerStatus::INVALID_GOAL;
    }
    ob::ScopedState<> g(si_);
    region->sampleGoal(g.get());
    wps.push_back(detail::readColumns(si_, g.get()));
    return ob::PlannerStatus::UNKNOWN;
}

void BoltPlanner::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    if (!impl_->core)
        return;
    const detail::PlannerCore &core = *impl_->core;
    const FrozenRoadmap &f = core.frozen();
    std::vector<ob::State *> temp;
    temp.reserve(f.numVertices());
    for (VertexId v = 0; v < f.numVertices(); ++v)
    {
        ob::State *s = si_->allocState();
        detail::writeColumns(si_, f.state(v), s);
        temp.push_back(s);
        const int tag =
            v < f.numBaseVertices() ? static_cast<int>(core.roadmap().type(v)) : static_cast<int>(VertexType::Query);
        data.addVertex(ob::PlannerDataVertex(s, tag));
    }
    for (EdgeId e = 0; e < f.numEdges(); ++e)
    {
        const VertexId u = f.edgeSource(e), v = f.edgeTarget(e);
        if (f.edgeCheck(e) == Check::Invalid || f.vertexCheck(u) == Check::Invalid ||
            f.vertexCheck(v) == Check::Invalid)
            continue;
        data.addEdge(u, v, ob::PlannerDataEdge(), ob::Cost(f.edgeWeight(e)));
        data.addEdge(v, u, ob::PlannerDataEdge(), ob::Cost(f.edgeWeight(e)));
    }
    data.decoupleFromPlanner();  // copies the states: ours are freed below
    for (ob::State *s : temp)
        si_->freeState(s);
}

// ---- RoadmapPlanner: the facade without OMPL in its header ----

struct RoadmapPlanner::Impl
{
    ob::SpaceInformationPtr si;
    std::shared_ptr<BoltPlanner> planner;
};

RoadmapPlanner::RoadmapPlanner(const CSpace &space, const Roadmap &roadmap, double delta,
                               const BoltPlannerOptions &options)
    : impl_(std::make_unique<Impl>())
{
    impl_->si = makeSpaceInformation(space);
    impl_->planner = std::make_shared<BoltPlanner>(impl_->si, roadmap, delta, options);
    impl_->planner->setup();
}

RoadmapPlanner::~RoadmapPlanner() = default;

void RoadmapPlanner::clear()
{
    impl_->planner->clear();
}

PlanResult RoadmapPlanner::plan(const std::vector<std::vector<double>> &waypoints, double seconds)
{
    const auto &si = impl_->si;
    const std::size_t d = si->getStateDimension();
    if (waypoints.size() < 2)
        throw std::invalid_argument("RoadmapPlanner::plan: needs a start and a goal");
    for (const auto &w : waypoints)
        if (w.size() != d)
            throw std::invalid_argument("RoadmapPlanner::plan: a waypoint of the wrong dimension");
    ob::ScopedState<> start(si), goal(si);
    detail::writeColumns(si, waypoints.front().data(), start.get());
    detail::writeColumns(si, waypoints.back().data(), goal.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    BoltPlanner &p = *impl_->planner;
    p.setProblemDefinition(pdef);
    p.setViaPoints({waypoints.begin() + 1, waypoints.end() - 1});
    const ob::PlannerStatus st = p.solve(ob::timedPlannerTerminationCondition(seconds));
    PlanResult r;
    r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
    r.status = st == ob::PlannerStatus::ABORT ? std::string("Aborted") : st.asString();
    r.failure = p.failure();
    r.stats = p.lastStats();
    r.rawPath = p.rawPath();
    if (r.solved)
    {
        auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
        for (std::size_t k = 0; k < path->getStateCount(); ++k)
            r.path.push_back(detail::readColumns(si, path->getState(k)));
    }
    p.clearQuery();
    return r;
}

void setOmplSeed(std::uint64_t seed)
{
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
}

void silenceOmpl()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
}
}  // namespace bolt
