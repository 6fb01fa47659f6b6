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
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/graph/nearest.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"
#include "bolt/util/union_find.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace bolt
{
namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double *valuesOf(ob::State *s)
{
    return s->as<ob::RealVectorStateSpace::StateType>()->values;
}
const double *valuesOf(const ob::State *s)
{
    return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

}  // namespace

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
    return Status::ok();
}

namespace
{
/// OMPL's PathSimplifier with its random numbers reseeded per solve (it draws from an OMPL RNG
/// seeded from OMPL's process-wide seed sequence, so the same query gave other smoothed paths
/// run to run: a test failed one run in fifteen because of it).
class SeededSimplifier : public og::PathSimplifier
{
public:
    using og::PathSimplifier::PathSimplifier;
    void seed(std::uint64_t seed, std::uint64_t stream)
    {
        Rng r(seed, stream);
        rng_.setLocalSeed(static_cast<std::uint_fast32_t>(r.next() & 0xffffffffu));
    }
};
/// The simplifier's streams: after the repair sampler's (seed, k), a stream of their own.
constexpr std::uint64_t kSimplifierStreams = 1ull << 40;
}  // namespace

struct BoltPlanner::Impl
{
    ob::SpaceInformation *si = nullptr;
    Roadmap roadmap{1};
    double delta = 0;
    std::unique_ptr<NearestNeighbors> nn;
    std::unique_ptr<FrozenRoadmap> frozen;
    /// One simplifier for every solve: constructing one seeds an OMPL RNG (a Mersenne twister
    /// state), which was a tenth of a whole solve on the 3-D maps.
    std::unique_ptr<SeededSimplifier> simplifier;
    ob::State *a = nullptr, *b = nullptr;
    std::uint64_t solves = 0;
    std::size_t invalidEdges = 0, invalidVertices = 0;  // counters for the current solve
    bool trusted = false;                               // the stored vertices and edges are marked valid (trustRoadmap)
    void trustStored()
    {
        for (VertexId v = 0; v < static_cast<VertexId>(frozen->numBaseVertices()); ++v)
            frozen->setVertexCheck(v, Check::Valid);
        for (EdgeId e = 0; e < static_cast<EdgeId>(frozen->numBaseEdges()); ++e)
            frozen->setEdgeCheck(e, Check::Valid);
        trusted = true;
    }

    ~Impl()
    {
        if (a)
            si->freeState(a);
        if (b)
            si->freeState(b);
    }
    std::size_t dim() const { return roadmap.dimension(); }
    bool valid(const double *q)
    {
        std::copy(q, q + dim(), valuesOf(a));
        return si->satisfiesBounds(a) && si->isValid(a);
    }
    bool motion(const double *p, const double *q)
    {
        std::copy(p, p + dim(), valuesOf(a));
        std::copy(q, q + dim(), valuesOf(b));
        return si->checkMotion(a, b);
    }
    bool checkVertex(VertexId v)
    {
        Check c = frozen->vertexCheck(v);
        if (c == Check::Unknown)
        {
            c = valid(frozen->state(v)) ? Check::Valid : Check::Invalid;
            frozen->setVertexCheck(v, c);
            if (c == Check::Invalid)
                ++invalidVertices;
        }
        return c == Check::Valid;
    }
    bool checkEdge(EdgeId e)
    {
        Check c = frozen->edgeCheck(e);
        if (c == Check::Unknown)
        {
            c = motion(frozen->state(frozen->edgeSource(e)), frozen->state(frozen->edgeTarget(e))) ? Check::Valid
                                                                                                   : Check::Invalid;
            frozen->setEdgeCheck(e, c);
            if (c == Check::Invalid)
                ++invalidEdges;
        }
        return c == Check::Valid;
    }
    /// Stored vertices (kd-tree / grid) and overlay vertices (scanned) near q, sorted.
    std::vector<Neighbor> near(const double *q, double radius, std::size_t k, VertexId skip) const
    {
        std::vector<Neighbor> out = k ? nn->nearestK(roadmap, q, k) : nn->withinRadius(roadmap, q, radius);
        for (std::size_t v = frozen->numBaseVertices(); v < frozen->numVertices(); ++v)
        {
            if (v == skip)
                continue;
            const double d = frozen->distance(q, frozen->state(static_cast<VertexId>(v)));
            if (k || d <= radius)
                out.push_back({d, static_cast<VertexId>(v)});
        }
        std::sort(out.begin(), out.end());
        if (k && out.size() > k)
            out.resize(k);
        return out;
    }
    /// Candidates (checked lazily, when a path uses them): the vertices within the radius not
    /// known to be invalid; when there are none, the k nearest.
    WaypointLinks attach(const double *q, double radius, std::size_t k) const
    {
        WaypointLinks links;
        for (int pass = 0; pass < 2 && links.attachments.empty(); ++pass)
            for (const Neighbor &nb : near(q, radius, pass == 0 ? 0 : k, kNoEdge))
                if (frozen->vertexCheck(nb.id) != Check::Invalid)
                    links.attachments.push_back({nb.id, nb.distance, Check::Unknown});
        return links;
    }
    /// The k nearest not among the candidates yet (for a waypoint whose every candidate within
    /// the radius turned out invalid). False when there is nothing new to try.
    bool addFallback(WaypointLinks &links, const double *q, std::size_t k) const
    {
        bool added = false;
        for (const Neighbor &nb : near(q, 0, k, kNoEdge))
        {
            bool known = false;
            for (const Attachment &a : links.attachments)
                known = known || a.vertex == nb.id;
            if (!known && frozen->vertexCheck(nb.id) != Check::Invalid)
            {
                links.attachments.push_back({nb.id, nb.distance, Check::Unknown});
                added = true;
            }
        }
        return added;
    }
    /// Lazy check of one attachment (the vertex and the straight motion to it).
    bool checkLink(Attachment &a, const double *q)
    {
        if (a.check == Check::Unknown)
            a.check = checkVertex(a.vertex) && motion(q, frozen->state(a.vertex)) ? Check::Valid : Check::Invalid;
        return a.check == Check::Valid;
    }
};

BoltPlanner::BoltPlanner(const ob::SpaceInformationPtr &si, const BoltPlannerOptions &options)
    : ob::Planner(si, "Bolt"), impl_(std::make_unique<Impl>()), options_(options)
{
    impl_->si = si.get();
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
        "landmarks",
        [this](unsigned v)
        {
            options_.landmarks = v;
            if (impl_->frozen)
                impl_->frozen->buildLandmarks(v);
        },
        [this] { return static_cast<unsigned>(options_.landmarks); });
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
    auto *rv = dynamic_cast<ob::RealVectorStateSpace *>(si_->getStateSpace().get());
    if (!rv)
        return Status::error("", "roadmap", "the state space is not a real vector space");
    if (rv->getDimension() != roadmap.dimension())
        return Status::error("", "roadmap",
                             "dimension " + std::to_string(roadmap.dimension()) + " does not match the state space's " +
                                 std::to_string(rv->getDimension()));
    if (!(delta > 0) || !std::isfinite(delta))
        return Status::error("", "delta", "must be positive");
    const auto &bounds = rv->getBounds();
    auto im = std::make_unique<Impl>();
    im->si = si_.get();
    im->delta = delta;
    im->roadmap = std::move(roadmap);
    im->nn = std::make_unique<NearestNeighbors>(bounds.low, bounds.high, delta);
    for (VertexId v = 0; v < im->roadmap.numVertices(); ++v)
        im->nn->add(im->roadmap, v);
    im->frozen = std::make_unique<FrozenRoadmap>(im->roadmap);
    im->frozen->buildLandmarks(options_.landmarks);
    im->a = si_->allocState();
    im->b = si_->allocState();
    im->simplifier = std::make_unique<SeededSimplifier>(si_);
    impl_ = std::move(im);
    setup_ = false;
    return Status::ok();
}

Status BoltPlanner::loadRoadmap(const std::string &path)
{
    auto rf = readRoadmapFile(path);
    if (!rf)
        return rf.status();
    const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(si_->getStateSpace().get());
    const Roadmap &g = rf->roadmap;
    if (rv && g.dimension() == rv->getDimension())
    {
        const auto &bounds = rv->getBounds();
        for (VertexId v = 0; v < g.numVertices(); ++v)
            for (std::size_t i = 0; i < g.dimension(); ++i)
                if (g.state(v)[i] < bounds.low[i] || g.state(v)[i] > bounds.high[i])
                    return Status::error(path, "/roadmap/vertices",
                                         "vertex " + std::to_string(v) + " lies outside the state space's bounds");
    }
    const Status s = setRoadmap(std::move(rf->roadmap), rf->meta.delta);
    if (!s)
        return Status::error(path, s.field() == "delta" ? "/roadmap@delta" : "/roadmap@dimension", s.message());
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
    if (!impl_->frozen)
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
    if (impl_->frozen)
    {
        impl_->frozen->reset();
        impl_->trusted = false;
    }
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
    Impl &im = *impl_;
    if (options_.trustRoadmap && !im.trusted)
        im.trustStored();
    if (!im.frozen)
    {
        failure_ = "no roadmap loaded";
        return ob::PlannerStatus::CRASH;
    }
    const std::uint64_t solveIndex = im.solves++;  // the repair sampler's stream, whatever path this solve takes
    im.invalidEdges = im.invalidVertices = 0;
    const std::size_t d = im.dim();
    auto finish = [&](ob::PlannerStatus::StatusType st, std::string why)
    {
        failure_ = std::move(why);
        stats_.invalidatedEdges = im.invalidEdges;
        stats_.invalidatedVertices = im.invalidVertices;
        stats_.totalSeconds = since(t0);
        return ob::PlannerStatus(st);
    };

    // Waypoints: start, via points, goal.
    std::vector<std::vector<double>> wps;
    const ob::State *start = pdef_->getStartStateCount() ? pdef_->getStartState(0) : nullptr;
    if (!start)
        return finish(ob::PlannerStatus::INVALID_START, "no start state");
    wps.emplace_back(valuesOf(start), valuesOf(start) + d);
    for (const auto &v : via_)
        wps.push_back(v);
    const ob::GoalPtr &goal = pdef_->getGoal();
    if (!goal || !goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        return finish(ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE, "the goal is not a GoalState or sampleable region");
    {
        auto *region = goal->as<ob::GoalSampleableRegion>();
        if (!region->canSample())
            return finish(ob::PlannerStatus::INVALID_GOAL, "the goal region has no sample");
        ob::ScopedState<> g(si_);
        region->sampleGoal(g.get());
        wps.emplace_back(valuesOf(g.get()), valuesOf(g.get()) + d);
    }
    for (std::size_t j = 0; j < wps.size(); ++j)
        if (!im.valid(wps[j].data()))
        {
            const bool isStart = j == 0, isGoal = j + 1 == wps.size();
            const std::string name = isStart ? "start state" : isGoal ? "goal state" : "via point " + std::to_string(j);
            return finish(isStart ? ob::PlannerStatus::INVALID_START : ob::PlannerStatus::INVALID_GOAL,
                          name + " is outside the bounds or in collision");
        }

    // 5. The path, smoothed per step between waypoints (a step that is one straight motion
    // stays as it is).
    auto emit = [&](const TaskPath &path)
    {
        auto tsimp = Clock::now();
        stats_.rawLength = path.length;
        auto pointOf = [&](const TaskPathStep &s) -> const double *
        { return s.isWaypoint ? wps[s.index].data() : im.frozen->state(static_cast<VertexId>(s.index)); };
        for (const TaskPathStep &s : path.steps)
            rawPath_.emplace_back(pointOf(s), pointOf(s) + d);
        auto full = std::make_shared<og::PathGeometric>(si_);
        SeededSimplifier &simplifier = *im.simplifier;
        simplifier.seed(options_.seed, kSimplifierStreams + solveIndex);
        std::size_t segStart = 0;
        for (std::size_t k = 1; k < path.steps.size(); ++k)
        {
            if (!path.steps[k].isWaypoint)
                continue;
            og::PathGeometric seg(si_);
            ob::ScopedState<> st(si_);
            for (std::size_t m = segStart; m <= k; ++m)
            {
                std::copy(pointOf(path.steps[m]), pointOf(path.steps[m]) + d, valuesOf(st.get()));
                seg.append(st.get());
            }
            if (options_.simplify && seg.getStateCount() > 2)
            {
                simplifier.reduceVertices(seg);
                simplifier.shortcutPath(seg);
                simplifier.reduceVertices(seg);
            }
            for (std::size_t m = full->getStateCount() ? 1 : 0; m < seg.getStateCount(); ++m)
                full->append(seg.getState(m));
            segStart = k;
        }
        stats_.length = full->length();
        stats_.simplifySeconds = since(tsimp);
        pdef_->addSolutionPath(full, false, 0.0, getName());
        finish(ob::PlannerStatus::EXACT_SOLUTION, "");
        return ob::PlannerStatus::EXACT_SOLUTION;
    };

    // 0. The straight motions between consecutive waypoints first. They are the shortest paths
    // (the L1 triangle inequality), so A* would try them first anyway; when every one is valid
    // that is the answer, and no candidate is looked up. Otherwise their checks are kept.
    std::vector<WaypointLinks> links(wps.size());
    {
        auto tv = Clock::now();
        bool allDirect = true;
        for (std::size_t j = 0; allDirect && j + 1 < wps.size(); ++j)
        {
            links[j].next = im.motion(wps[j].data(), wps[j + 1].data()) ? Check::Valid : Check::Invalid;
            allDirect = links[j].next == Check::Valid;
        }
        stats_.validateSeconds += since(tv);
        if (allDirect)
        {
            TaskPath direct;
            direct.found = true;
            direct.length = 0;
            for (std::size_t j = 0; j < wps.size(); ++j)
            {
                TaskPathStep st;
                st.isWaypoint = true;
                st.index = j;
                st.layer = j + 1 < wps.size() ? j : j - 1;
                st.direct = j > 0;
                direct.steps.push_back(st);
                if (j > 0)
                    direct.length += im.frozen->distance(wps[j - 1].data(), wps[j].data());
            }
            return emit(direct);
        }
    }

    // 1. Connect.
    auto tc = Clock::now();
    const double radius = options_.connectionRadius > 0 ? options_.connectionRadius : im.delta;
    std::vector<char> fallback(wps.size(), 0);  // the k nearest were added
    for (std::size_t j = 0; j < wps.size(); ++j)
    {
        const Check next = links[j].next;
        links[j] = im.attach(wps[j].data(), radius, options_.connectionK);
        links[j].next = next;
    }
    stats_.connectSeconds = since(tc);

    // 2-4. Search, validate lazily, repair.
    Rng rng(options_.seed, solveIndex);
    const std::size_t overlayVertices = im.frozen->numVertices(), overlayEdges = im.frozen->numEdges();
    std::size_t draws = 0, idleRepairs = 0;
    TaskPath path;
    for (;;)
    {
        if (ptc)
            return finish(ob::PlannerStatus::TIMEOUT, "time limit reached");
        auto ts = Clock::now();
        path = im.frozen->search(wps, links);
        ++stats_.searches;
        stats_.expanded += path.expanded;
        stats_.searchSeconds += since(ts);
        if (path.found)
        {
            auto tv = Clock::now();
            bool ok = true;
            for (const TaskPathStep &s : path.steps)
                if (!s.isWaypoint && !im.checkVertex(static_cast<VertexId>(s.index)))
                    ok = false;
            for (std::size_t k = 1; ok && k < path.steps.size(); ++k)
            {
                const TaskPathStep &s = path.steps[k];
                if (s.linkWaypoint >= 0)
                {
                    const auto j = static_cast<std::size_t>(s.linkWaypoint);
                    ok = im.checkLink(links[j].attachments[s.linkIndex], wps[j].data());
                    if (!ok && options_.checkAround)
                        for (Attachment &a : links[j].attachments)
                            im.checkLink(a, wps[j].data());
                }
                else if (s.direct)
                {
                    WaypointLinks &l = links[s.index - 1];
                    if (l.next == Check::Unknown)
                        l.next =
                            im.motion(wps[s.index - 1].data(), wps[s.index].data()) ? Check::Valid : Check::Invalid;
                    ok = l.next == Check::Valid;
                }
                else if (s.edge != kNoEdge)
                {
                    ok = im.checkEdge(s.edge);
                    if (!ok && options_.checkAround)
                    {
                        // An obstacle that cuts this edge likely cuts its neighbours too: check the
                        // other unknown edges at both ends now rather than one per A* round.
                        for (VertexId x : {im.frozen->edgeSource(s.edge), im.frozen->edgeTarget(s.edge)})
                            if (im.frozen->vertexCheck(x) == Check::Valid)
                                im.frozen->forEachEdge(x, [&](VertexId, EdgeId e) { im.checkEdge(e); });
                    }
                }
            }
            stats_.validateSeconds += since(tv);
            if (ok)
                break;
            continue;
        }
        // No path: first widen the candidates of a waypoint whose every candidate was invalid
        // (the k nearest, as bolt::solveQuery does when it sees no vertex within the radius).
        {
            bool widened = false;
            for (std::size_t j = 0; j < wps.size(); ++j)
            {
                bool allInvalid = true;
                for (const Attachment &a : links[j].attachments)
                    allInvalid = allInvalid && a.check == Check::Invalid;
                if (fallback[j] || !allInvalid)
                    continue;
                fallback[j] = 1;
                widened = im.addFallback(links[j], wps[j].data(), options_.connectionK) || widened;
            }
            if (widened)
                continue;
        }
        // Repair: the remaining graph does not connect the query. A union-find over the graph
        // vertices (without the waypoints: in step j the search may not pass through any other
        // waypoint than w_j and w_{j+1}) tells when every step is connected again.
        auto tr = Clock::now();
        const std::size_t W = wps.size();
        UnionFind dsu(im.frozen->numVertices());  // grows with the overlay
        for (EdgeId e = 0; e < im.frozen->numEdges(); ++e)
        {
            const VertexId u = im.frozen->edgeSource(e), v = im.frozen->edgeTarget(e);
            if (im.frozen->edgeCheck(e) != Check::Invalid && im.frozen->vertexCheck(u) != Check::Invalid &&
                im.frozen->vertexCheck(v) != Check::Invalid)
                dsu.unite(u, v);
        }
        std::vector<UnionFind::Id> roots;
        auto connected = [&]
        {
            for (std::size_t j = 0; j + 1 < W; ++j)
            {
                if (links[j].next != Check::Invalid)
                    continue;
                roots.clear();
                for (const Attachment &x : links[j].attachments)
                    if (x.check != Check::Invalid && im.frozen->vertexCheck(x.vertex) != Check::Invalid)
                        roots.push_back(dsu.find(x.vertex));
                std::sort(roots.begin(), roots.end());
                bool step = false;
                for (const Attachment &y : links[j + 1].attachments)
                    if (y.check != Check::Invalid && im.frozen->vertexCheck(y.vertex) != Check::Invalid &&
                        std::binary_search(roots.begin(), roots.end(), dsu.find(y.vertex)))
                    {
                        step = true;
                        break;
                    }
                if (!step)
                    return false;
            }
            return true;
        };
        // The cut: valid ends of invalidated edges, invalidated vertices, the waypoints.
        std::vector<std::vector<double>> seeds = wps;
        for (EdgeId e = 0; e < im.frozen->numEdges(); ++e)
            if (im.frozen->edgeCheck(e) == Check::Invalid)
                for (VertexId v : {im.frozen->edgeSource(e), im.frozen->edgeTarget(e)})
                    if (im.frozen->vertexCheck(v) != Check::Invalid)
                        seeds.emplace_back(im.frozen->state(v), im.frozen->state(v) + d);
        for (VertexId v = 0; v < im.frozen->numVertices(); ++v)
            if (im.frozen->vertexCheck(v) == Check::Invalid)
                seeds.emplace_back(im.frozen->state(v), im.frozen->state(v) + d);
        bool joined = connected();
        if (joined && ++idleRepairs > 1)
            return finish(ob::PlannerStatus::CRASH,
                          "internal error: the search and the repair disagree on connectivity");
        std::vector<double> q(d);
        while (!joined && draws < options_.maxRepairSamples && !ptc)
        {
            // Half the draws around the cut, half around a repair state of this solve (the
            // local roadmap then grows outwards, as in EST, instead of piling up at the cut).
            const std::size_t own = im.frozen->numVertices() - overlayVertices;
            const double *c = own && (rng.next() & 1)
                                  ? im.frozen->state(static_cast<VertexId>(overlayVertices + rng.below(own)))
                                  : seeds[rng.below(seeds.size())].data();
            const double r = options_.repairRadius * im.delta *
                             (1.0 + static_cast<double>(draws) / static_cast<double>(options_.maxRepairSamples));
            ++draws;
            // Uniform in the L1 ball of radius r around c (CSpace::sampleL1Ball's method).
            double sum = 0;
            for (std::size_t i = 0; i < d; ++i)
                sum += (q[i] = rng.exponential());
            const double rr = r * std::pow(rng.uniform01(), 1.0 / static_cast<double>(d));
            for (std::size_t i = 0; i < d; ++i)
                q[i] = c[i] + ((rng.next() >> 63) ? rr : -rr) * q[i] / sum;
            if (!im.valid(q.data()))
                continue;
            const VertexId v = im.frozen->addVertex(q.data());
            im.frozen->setVertexCheck(v, Check::Valid);
            ++stats_.repairVertices;
            dsu.grow(im.frozen->numVertices());
            std::size_t joins = 0;
            for (const Neighbor &nb : im.near(q.data(), im.delta, 0, v))
            {
                if (joins >= options_.repairConnections)
                    break;
                // one edge per component: the budget goes to joining components, not to cycles
                if (dsu.find(nb.id) == dsu.find(v) || !im.checkVertex(nb.id) ||
                    !im.motion(q.data(), im.frozen->state(nb.id)))
                    continue;
                const EdgeId e = im.frozen->addEdge(v, nb.id);
                im.frozen->setEdgeCheck(e, Check::Valid);
                dsu.unite(v, nb.id);
                ++joins;
            }
            for (std::size_t j = 0; j < W; ++j)
            {
                const double dist = im.frozen->distance(q.data(), wps[j].data());
                if (dist <= radius && im.motion(wps[j].data(), q.data()))
                    links[j].attachments.push_back({v, dist, Check::Valid});
            }
            joined = connected();
            idleRepairs = 0;
        }
        stats_.repairDraws = draws;
        stats_.repairSeconds += since(tr);
        if (!joined)
        {
            // A failed repair keeps none of its samples: mostly they fill a pocket the query
            // cannot leave, and every later query would scan them.
            im.frozen->truncate(overlayVertices, overlayEdges);
            stats_.repairVertices = 0;
            if (ptc)
                return finish(ob::PlannerStatus::TIMEOUT, "time limit reached during repair");
            return finish(ob::PlannerStatus::ABORT,
                          "the roadmap cannot connect the query and repair found no connection in " +
                              std::to_string(draws) + " samples");
        }
    }

    return emit(path);
}

void BoltPlanner::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    const Impl &im = *impl_;
    if (!im.frozen)
        return;
    const FrozenRoadmap &f = *im.frozen;
    std::vector<ob::State *> temp;
    temp.reserve(f.numVertices());
    for (VertexId v = 0; v < f.numVertices(); ++v)
    {
        ob::State *s = si_->allocState();
        std::copy(f.state(v), f.state(v) + f.dimension(), valuesOf(s));
        temp.push_back(s);
        const int tag =
            v < f.numBaseVertices() ? static_cast<int>(im.roadmap.type(v)) : static_cast<int>(VertexType::Query);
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
    std::copy(waypoints.front().begin(), waypoints.front().end(), valuesOf(start.get()));
    std::copy(waypoints.back().begin(), waypoints.back().end(), valuesOf(goal.get()));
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
            r.path.emplace_back(valuesOf(path->getState(k)), valuesOf(path->getState(k)) + d);
    }
    p.clearQuery();
    return r;
}

// ---- RrtConnectBaseline ----

struct RrtConnectBaseline::Impl
{
    ob::SpaceInformationPtr si;
};

RrtConnectBaseline::RrtConnectBaseline(const CSpace &space) : impl_(std::make_unique<Impl>())
{
    impl_->si = makeSpaceInformation(space);
}

RrtConnectBaseline::~RrtConnectBaseline() = default;

PlanResult RrtConnectBaseline::plan(const std::vector<double> &start, const std::vector<double> &goal, double seconds,
                                    bool simplify)
{
    const auto &si = impl_->si;
    const std::size_t d = si->getStateDimension();
    ob::ScopedState<> s(si), g(si);
    std::copy(start.begin(), start.end(), valuesOf(s.get()));
    std::copy(goal.begin(), goal.end(), valuesOf(g.get()));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    og::RRTConnect rrt(si);
    rrt.setProblemDefinition(pdef);
    rrt.setup();
    PlanResult r;
    const auto t0 = Clock::now();
    const ob::PlannerStatus st = rrt.solve(ob::timedPlannerTerminationCondition(seconds));
    r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
    r.status = st.asString();
    if (r.solved)
    {
        auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
        r.stats.rawLength = path->length();
        for (std::size_t k = 0; k < path->getStateCount(); ++k)
            r.rawPath.emplace_back(valuesOf(path->getState(k)), valuesOf(path->getState(k)) + d);
        const auto ts = Clock::now();
        if (simplify)
        {
            og::PathSimplifier simplifier(si);
            simplifier.reduceVertices(*path);
            simplifier.shortcutPath(*path);
            simplifier.reduceVertices(*path);
        }
        r.stats.simplifySeconds = since(ts);
        r.stats.length = path->length();
        for (std::size_t k = 0; k < path->getStateCount(); ++k)
            r.path.emplace_back(valuesOf(path->getState(k)), valuesOf(path->getState(k)) + d);
    }
    else
        r.failure = "RRTConnect found no solution in the time limit";
    r.stats.totalSeconds = since(t0);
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
