#include "internal/planner_core.hpp"

#include "internal/ompl_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/util/rng.hpp"
#include "bolt/util/union_find.hpp"

namespace ob = ompl::base;

namespace bolt::detail
{

PlannerCore::PlannerCore(ob::SpaceInformation *si, Roadmap roadmap, double delta, std::size_t landmarks)
    : si_(si), roadmap_(std::move(roadmap)), delta_(delta)
{
    std::vector<double> low, high;
    columnBounds(*si_->getStateSpace(), low, high);
    nn_ = std::make_unique<NearestNeighbors>(low, high, delta_);
    for (VertexId v = 0; v < roadmap_.numVertices(); ++v)
        nn_->add(roadmap_, v);
    frozen_ = std::make_unique<FrozenRoadmap>(roadmap_);
    frozen_->buildLandmarks(landmarks);
    a_ = si_->allocState();
    b_ = si_->allocState();
}

PlannerCore::~PlannerCore()
{
    si_->freeState(a_);
    si_->freeState(b_);
}

void PlannerCore::trustStored()
{
    frozen_->setStoredChecks(Check::Valid);
    trusted_ = true;
}

void PlannerCore::reset()
{
    frozen_->reset();
    trusted_ = false;
}

bool PlannerCore::valid(const double *q)
{
    detail::writeColumns(si_, q, a_);
    return si_->satisfiesBounds(a_) && si_->isValid(a_);
}

bool PlannerCore::motion(const double *p, const double *q)
{
    detail::writeColumns(si_, p, a_);
    detail::writeColumns(si_, q, b_);
    return si_->checkMotion(a_, b_);
}

bool PlannerCore::motionBetweenValid(const double *p, const double *q)
{
    const auto *ours = dynamic_cast<const CSpaceMotionValidator *>(si_->getMotionValidator().get());
    if (!ours)
        return motion(p, q);
    detail::writeColumns(si_, p, a_);
    detail::writeColumns(si_, q, b_);
    return ours->checkMotionBetweenValid(a_, b_);
}

bool PlannerCore::checkVertex(VertexId v)
{
    Check c = frozen_->vertexCheck(v);
    if (c == Check::Unknown)
    {
        c = valid(frozen_->state(v)) ? Check::Valid : Check::Invalid;
        frozen_->setVertexCheck(v, c);
        if (c == Check::Invalid)
            ++invalidVertices_;
    }
    return c == Check::Valid;
}

bool PlannerCore::checkEdge(EdgeId e)
{
    Check c = frozen_->edgeCheck(e);
    if (c == Check::Unknown)
    {
        c = motion(frozen_->state(frozen_->edgeSource(e)), frozen_->state(frozen_->edgeTarget(e))) ? Check::Valid
                                                                                                   : Check::Invalid;
        frozen_->setEdgeCheck(e, c);
        if (c == Check::Invalid)
            ++invalidEdges_;
    }
    return c == Check::Valid;
}

bool PlannerCore::checkLink(Attachment &a, const double *q)
{
    if (a.check == Check::Unknown)
        a.check = checkVertex(a.vertex) && motion(q, frozen_->state(a.vertex)) ? Check::Valid : Check::Invalid;
    return a.check == Check::Valid;
}

void PlannerCore::beginQuery(PlannerQuery &q)
{
    invalidEdges_ = invalidVertices_ = 0;
    q.links.assign(q.waypoints.size(), WaypointLinks{});
    q.widened.assign(q.waypoints.size(), 0);
    q.overlayVertices = frozen_->numVertices();
    q.overlayEdges = frozen_->numEdges();
    q.draws = q.idleRepairs = 0;
}

std::vector<Neighbor> PlannerCore::near(const double *x, double radius, std::size_t k, VertexId skip) const
{
    std::vector<Neighbor> out = k ? nn_->nearestK(roadmap_, x, k) : nn_->withinRadius(roadmap_, x, radius);
    for (std::size_t v = frozen_->numBaseVertices(); v < frozen_->numVertices(); ++v)
    {
        if (v == skip)
            continue;
        const double d = frozen_->distance(x, frozen_->state(static_cast<VertexId>(v)));
        if (k || d <= radius)
            out.push_back({d, static_cast<VertexId>(v)});
    }
    std::sort(out.begin(), out.end());
    if (k && out.size() > k)
        out.resize(k);
    return out;
}

WaypointLinks PlannerCore::attach(const double *x, double radius, std::size_t k) const
{
    WaypointLinks links;
    for (const Neighbor &nb :
         connectCandidates([&](double r, std::size_t kk) { return near(x, r, kk, kNoEdge); }, radius, k,
                           [&](const Neighbor &nb) { return frozen_->vertexCheck(nb.id) != Check::Invalid; }))
        links.attachments.push_back({nb.id, nb.distance, Check::Unknown});
    return links;
}

bool PlannerCore::addFallback(WaypointLinks &links, const double *x, std::size_t k) const
{
    bool added = false;
    for (const Neighbor &nb : near(x, 0, k, kNoEdge))
    {
        bool known = false;
        for (const Attachment &a : links.attachments)
            known = known || a.vertex == nb.id;
        if (!known && frozen_->vertexCheck(nb.id) != Check::Invalid)
        {
            links.attachments.push_back({nb.id, nb.distance, Check::Unknown});
            added = true;
        }
    }
    return added;
}

bool PlannerCore::straightMotions(PlannerQuery &q, BoltQueryStats &stats)
{
    // The shortest paths (the L1 triangle inequality), so A* would try them first anyway; when
    // every one is valid that is the answer and no candidate is looked up. Otherwise the checks
    // are kept for the search.
    const auto tv = Clock::now();
    bool all = true;
    const auto &w = q.waypoints;
    for (std::size_t j = 0; all && j + 1 < w.size(); ++j)
    {
        q.links[j].next = motion(w[j].data(), w[j + 1].data()) ? Check::Valid : Check::Invalid;
        all = q.links[j].next == Check::Valid;
    }
    stats.validateSeconds += since(tv);
    return all;
}

TaskPath PlannerCore::straightPath(const PlannerQuery &q) const
{
    TaskPath direct;
    direct.found = true;
    direct.length = 0;
    const auto &w = q.waypoints;
    for (std::size_t j = 0; j < w.size(); ++j)
    {
        TaskPathStep st;
        st.isWaypoint = true;
        st.index = j;
        st.layer = j + 1 < w.size() ? j : j - 1;
        st.direct = j > 0;
        direct.steps.push_back(st);
        if (j > 0)
            direct.length += frozen_->distance(w[j - 1].data(), w[j].data());
    }
    return direct;
}

void PlannerCore::connect(PlannerQuery &q, double radius, std::size_t k, BoltQueryStats &stats)
{
    const auto tc = Clock::now();
    for (std::size_t j = 0; j < q.waypoints.size(); ++j)
    {
        const Check next = q.links[j].next;
        q.links[j] = attach(q.waypoints[j].data(), radius, k);
        q.links[j].next = next;
    }
    stats.connectSeconds += since(tc);
}

TaskPath PlannerCore::search(PlannerQuery &q, BoltQueryStats &stats, double weight)
{
    const auto ts = Clock::now();
    TaskPath path = frozen_->search(q.waypoints, q.links, weight);
    ++stats.searches;
    stats.expanded += path.expanded;
    stats.searchSeconds += since(ts);
    return path;
}

double PlannerCore::promise(const PlannerQuery &q, double t) const
{
    double lower = 0;
    const auto &w = q.waypoints;
    for (std::size_t j = 0; j + 1 < w.size(); ++j)
        lower += frozen_->distance(w[j].data(), w[j + 1].data());
    return t * lower + 4.0 * delta_ * static_cast<double>(w.size() - 1);
}

bool PlannerCore::validate(const TaskPath &path, PlannerQuery &q, bool checkAround, BoltQueryStats &stats)
{
    const auto tv = Clock::now();
    const auto &w = q.waypoints;
    bool ok = true;
    for (const TaskPathStep &s : path.steps)
        if (!s.isWaypoint && !checkVertex(static_cast<VertexId>(s.index)))
            ok = false;
    for (std::size_t k = 1; ok && k < path.steps.size(); ++k)
    {
        const TaskPathStep &s = path.steps[k];
        if (s.linkWaypoint >= 0)
        {
            const auto j = static_cast<std::size_t>(s.linkWaypoint);
            ok = checkLink(q.links[j].attachments[s.linkIndex], w[j].data());
            if (!ok && checkAround)
                for (Attachment &a : q.links[j].attachments)
                    checkLink(a, w[j].data());
        }
        else if (s.direct)
        {
            WaypointLinks &l = q.links[s.index - 1];
            if (l.next == Check::Unknown)
                l.next = motion(w[s.index - 1].data(), w[s.index].data()) ? Check::Valid : Check::Invalid;
            ok = l.next == Check::Valid;
        }
        else if (s.edge != kNoEdge)
        {
            ok = checkEdge(s.edge);
            if (!ok && checkAround)
            {
                // An obstacle that cuts this edge likely cuts its neighbours too: check the other
                // unknown edges at both ends now rather than one per A* round.
                for (VertexId x : {frozen_->edgeSource(s.edge), frozen_->edgeTarget(s.edge)})
                    if (frozen_->vertexCheck(x) == Check::Valid)
                        frozen_->forEachEdge(x, [&](VertexId, EdgeId e) { checkEdge(e); });
            }
        }
    }
    stats.validateSeconds += since(tv);
    return ok;
}

bool PlannerCore::widen(PlannerQuery &q, std::size_t k)
{
    bool widened = false;
    for (std::size_t j = 0; j < q.waypoints.size(); ++j)
    {
        bool allInvalid = true;
        for (const Attachment &a : q.links[j].attachments)
            allInvalid = allInvalid && a.check == Check::Invalid;
        if (q.widened[j] || !allInvalid)
            continue;
        q.widened[j] = 1;
        widened = addFallback(q.links[j], q.waypoints[j].data(), k) || widened;
    }
    return widened;
}

RepairOutcome PlannerCore::repair(PlannerQuery &q, const BoltPlannerOptions &options, double radius, Rng &rng,
                                  const std::function<bool()> &stop, BoltQueryStats &stats)
{
    // A union-find over the graph vertices (without the waypoints: in step j the search may not
    // pass through any other waypoint than w_j and w_{j+1}) tells when every step is connected.
    const auto tr = Clock::now();
    const auto &wps = q.waypoints;
    auto &links = q.links;
    const std::size_t W = wps.size(), d = dim();
    FrozenRoadmap &f = *frozen_;
    UnionFind dsu(f.numVertices());  // grows with the overlay
    for (EdgeId e = 0; e < f.numEdges(); ++e)
    {
        const VertexId u = f.edgeSource(e), v = f.edgeTarget(e);
        if (f.edgeCheck(e) != Check::Invalid && f.vertexCheck(u) != Check::Invalid &&
            f.vertexCheck(v) != Check::Invalid)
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
                if (x.check != Check::Invalid && f.vertexCheck(x.vertex) != Check::Invalid)
                    roots.push_back(dsu.find(x.vertex));
            std::sort(roots.begin(), roots.end());
            bool step = false;
            for (const Attachment &y : links[j + 1].attachments)
                if (y.check != Check::Invalid && f.vertexCheck(y.vertex) != Check::Invalid &&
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
    for (EdgeId e = 0; e < f.numEdges(); ++e)
        if (f.edgeCheck(e) == Check::Invalid)
            for (VertexId v : {f.edgeSource(e), f.edgeTarget(e)})
                if (f.vertexCheck(v) != Check::Invalid)
                    seeds.emplace_back(f.state(v), f.state(v) + d);
    for (VertexId v = 0; v < f.numVertices(); ++v)
        if (f.vertexCheck(v) == Check::Invalid)
            seeds.emplace_back(f.state(v), f.state(v) + d);
    bool joined = connected();
    if (joined && ++q.idleRepairs > 1)
        return RepairOutcome::Inconsistent;
    std::vector<double> x(d);
    while (!joined && q.draws < options.maxRepairSamples && !stop())
    {
        // Half the draws around the cut, half around a repair state of this solve (the local
        // roadmap then grows outwards, as in EST, instead of piling up at the cut).
        const std::size_t own = f.numVertices() - q.overlayVertices;
        const double *c = own && (rng.next() & 1) ? f.state(static_cast<VertexId>(q.overlayVertices + rng.below(own)))
                                                  : seeds[rng.below(seeds.size())].data();
        const double r = options.repairRadius * delta_ *
                         (1.0 + static_cast<double>(q.draws) / static_cast<double>(options.maxRepairSamples));
        ++q.draws;
        sampleInL1Ball(rng, c, r, d, x.data());  // bounds: valid() checks them
        roadmap_.metric().normalize(x.data());   // continuous joints wrap round
        if (!valid(x.data()))
            continue;
        const VertexId v = f.addVertex(x.data());
        f.setVertexCheck(v, Check::Valid);
        ++stats.repairVertices;
        dsu.grow(f.numVertices());
        std::size_t joins = 0;
        for (const Neighbor &nb : near(x.data(), delta_, 0, v))
        {
            if (joins >= options.repairConnections)
                break;
            // one edge per component: the budget goes to joining components, not to cycles
            if (dsu.find(nb.id) == dsu.find(v) || !checkVertex(nb.id) || !motion(x.data(), f.state(nb.id)))
                continue;
            const EdgeId e = f.addEdge(v, nb.id);
            f.setEdgeCheck(e, Check::Valid);
            dsu.unite(v, nb.id);
            ++joins;
        }
        for (std::size_t j = 0; j < W; ++j)
        {
            const double dist = f.distance(x.data(), wps[j].data());
            if (dist <= radius && motion(wps[j].data(), x.data()))
                links[j].attachments.push_back({v, dist, Check::Valid});
        }
        joined = connected();
        q.idleRepairs = 0;
    }
    stats.repairDraws = q.draws;
    stats.repairSeconds += since(tr);
    if (joined)
        return RepairOutcome::Joined;
    // A failed repair keeps none of its samples: mostly they fill a pocket the query cannot
    // leave, and every later query would scan them.
    f.truncate(q.overlayVertices, q.overlayEdges);
    for (WaypointLinks &l : links)  // and the query forgets its links to them
        l.attachments.erase(std::remove_if(l.attachments.begin(), l.attachments.end(),
                                           [&](const Attachment &a) { return a.vertex >= q.overlayVertices; }),
                            l.attachments.end());
    stats.repairVertices = 0;
    return stop() ? RepairOutcome::Stopped : RepairOutcome::Exhausted;
}

Path PlannerCore::statesOf(const TaskPath &path, const PlannerQuery &q) const
{
    Path out;
    for (const TaskPathStep &s : path.steps)
    {
        const double *x = s.isWaypoint ? q.waypoints[s.index].data() : frozen_->state(static_cast<VertexId>(s.index));
        out.emplace_back(x, x + dim());
    }
    return out;
}

Path PlannerCore::smooth(const TaskPath &path, const Path &states, bool simplify, std::size_t rounds,
                         std::uint64_t seed, std::uint64_t stream)
{
    ShortcutOptions shortcut;
    shortcut.rounds = rounds;
    Rng seeds(seed, stream);  // one seed per step
    // The states of a validated path are valid: motions between them need not check their ends.
    const MotionCheck check = [this](const double *p, const double *x) { return motion(p, x); };
    const MotionCheck between = [this](const double *p, const double *x) { return motionBetweenValid(p, x); };
    Path out;
    std::size_t segStart = 0;
    for (std::size_t k = 1; k < path.steps.size(); ++k)
    {
        if (!path.steps[k].isWaypoint)
            continue;
        Path seg(states.begin() + static_cast<std::ptrdiff_t>(segStart),
                 states.begin() + static_cast<std::ptrdiff_t>(k + 1));
        if (simplify && seg.size() > 2)
        {
            shortcut.seed = seeds.next();
            Path cut = shortcutPath(roadmap_.metric(), check, between, seg, shortcut);
            if (!cut.empty())  // empty: a step of the validated path failed its check again; keep it
                seg = std::move(cut);
        }
        out.insert(out.end(), seg.begin() + (out.empty() ? 0 : 1), seg.end());
        segStart = k;
    }
    return out;
}
}  // namespace bolt::detail
