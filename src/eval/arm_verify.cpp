#include "bolt/eval/arm_verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "bolt/eval/verify.hpp"
#include "bolt/omplbridge/baselines.hpp"
#include "bolt/spanner/query.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
namespace
{
/// Every state valid and every segment a valid motion under `recheck`, from `start` to `goal`.
bool pathValid(const CSpace &recheck, const std::vector<std::vector<double>> &path, const std::vector<double> &start,
               const std::vector<double> &goal)
{
    if (path.empty() || path.front() != start || path.back() != goal)
        return false;
    if (path.size() == 1)
        return recheck.isValid(path[0].data());
    for (std::size_t k = 1; k < path.size(); ++k)
        if (!recheck.checkMotion(path[k - 1].data(), path[k].data()))
            return false;
    return true;
}

void summarize(ArmVerifyGroup &gr, const std::vector<const ArmQueryRecord *> &recs, double stretch, double additive,
               std::size_t largestComponent)
{
    std::vector<double> bolt, rrt;
    double raw = 0, smoothed = 0;
    std::size_t ratios = 0;
    for (const ArmQueryRecord *r : recs)
    {
        ++gr.queries;
        gr.recheckFailed += r->recheckFailed;
        if (!r->rrtSeconds.empty())
            ++gr.rrtSolved;
        rrt.insert(rrt.end(), r->rrtSeconds.begin(), r->rrtSeconds.end());
        const BoltQueryStats &st = r->boltStats;
        gr.meanConnect += st.connectSeconds;
        gr.meanSearch += st.searchSeconds;
        gr.meanValidate += st.validateSeconds;
        gr.meanRepair += st.repairSeconds;
        gr.meanSimplify += st.simplifySeconds;
        gr.meanInvalidatedEdges += static_cast<double>(st.invalidatedEdges);
        gr.meanRepairDraws += static_cast<double>(st.repairDraws);
        gr.quickRejected += st.quickRejected;
        if (r->referenceFound)
            ++gr.withReference;
        if (r->separated())
        {
            ++gr.separated;
            gr.separatedSolved += r->solved || !r->rrtSeconds.empty();
        }
        if (!r->solved)
        {
            gr.unsolvedOffLargest += largestComponent > 0 && !r->separated() &&
                                     std::min(r->startComponent, r->goalComponent) < largestComponent;
            continue;
        }
        ++gr.solved;
        gr.solvedUnseparated += !r->separated();
        gr.solvedWithReference += r->referenceFound;
        bolt.push_back(r->boltSeconds);
        if (!r->referenceFound || !(r->reference > 0))
            continue;
        ++ratios;
        raw += r->rawLength / r->reference;
        smoothed += r->smoothedLength / r->reference;
        gr.worstRawRatio = std::max(gr.worstRawRatio, r->rawLength / r->reference);
        if (r->rawLength <= stretch * r->reference + additive + 1e-9)
            ++gr.withinBound;
    }
    if (gr.queries)
        for (double *m : {&gr.meanConnect, &gr.meanSearch, &gr.meanValidate, &gr.meanRepair, &gr.meanSimplify,
                          &gr.meanInvalidatedEdges, &gr.meanRepairDraws})
            *m /= static_cast<double>(gr.queries);
    if (ratios)
    {
        gr.meanRawRatio = raw / ratios;
        gr.meanSmoothedRatio = smoothed / ratios;
    }
    gr.boltP50 = quantile(bolt, 0.5);
    gr.boltP95 = quantile(bolt, 0.95);
    gr.rrtP50 = quantile(rrt, 0.5);
    gr.rrtP95 = quantile(rrt, 0.95);
}
}  // namespace

double quantile(std::vector<double> values, double q)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const double rank = std::ceil(q * static_cast<double>(values.size()));
    const std::size_t k = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
    return values[std::min(k, values.size() - 1)];
}

ArmVerifyReport verifyQueries(const QueryEngine &engine, const CSpace &space, const CSpace &recheck, double delta,
                              double stretch, const ArmVerifyOptions &o)
{
    ArmVerifyReport rep;
    rep.delta = delta;
    rep.stretch = stretch;
    rep.additive = 4 * delta;
    rep.searchWeight = o.planner.searchWeight;
    const std::size_t d = space.dimension();

    // The query set: independent of the roadmap (streams of the seed only).
    const std::size_t maxPairs = o.maxPairs ? o.maxPairs : 100 * (o.queries + o.minBlocked + 1);
    std::size_t randomTaken = 0, blocked = 0;
    for (std::uint64_t i = 0; i < maxPairs && (randomTaken < o.queries || blocked < o.minBlocked); ++i)
    {
        Rng rng(o.seed, i);
        std::vector<double> a(d), b(d);
        ++rep.pairsDrawn;
        if (!drawValidState(space, rng, a.data()) || !drawValidState(space, rng, b.data()))
        {
            ++rep.invalidDraws;
            continue;
        }
        const bool isBlocked = !space.checkMotion(a.data(), b.data());
        const bool inRandom = randomTaken < o.queries;
        if (!inRandom && !isBlocked)
            continue;
        ArmQueryRecord r;
        r.stream = i;
        r.start = std::move(a);
        r.goal = std::move(b);
        r.inRandomSet = inRandom;
        r.blocked = isBlocked;
        randomTaken += inRandom;
        blocked += isBlocked;
        rep.records.push_back(std::move(r));
    }

    // The pairs no planner can solve, from the checker alone.
    const auto sep0 = std::chrono::steady_clock::now();
    rep.pieces = JointPieces::estimate(space, o.separation);
    rep.separationSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sep0).count();
    for (ArmQueryRecord &r : rep.records)
    {
        r.separatingProjection = rep.pieces.separatingProjection(r.start.data(), r.goal.data());
        if (engine.seenComponent)
        {
            r.startComponent = engine.seenComponent(r.start.data());
            r.goalComponent = engine.seenComponent(r.goal.data());
        }
    }

    // The roadmap's planner, one for the whole set.
    for (ArmQueryRecord &r : rep.records)
    {
        const std::vector<double> &a = r.start, &b = r.goal;
        if (o.clearBetweenQueries && engine.clear)
            engine.clear();
        const PlanResult res = engine.plan(a, b, o.querySeconds);
        r.boltSeconds = res.stats.totalSeconds;
        r.boltStats = res.stats;
        if (res.solved)
        {
            const bool ok = pathValid(recheck, res.path, a, b) && pathValid(recheck, res.rawPath, a, b);
            r.recheckFailed = !ok;
            r.solved = ok;
            r.smoothedLength = pathLength(space, res.path);
            r.rawLength = pathLength(space, res.rawPath);
        }
    }

    // The reference, from scratch: the straight motion (the L1 optimum) or the best RRTConnect.
    RrtConnectBaseline rrt(space);
    for (ArmQueryRecord &r : rep.records)
    {
        const std::vector<double> &a = r.start, &b = r.goal;
        if (!r.blocked)
        {
            r.referenceFound = true;
            r.reference = space.distance(a.data(), b.data());
        }
        else
        {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t run = 0; run < o.referenceRuns; ++run)
            {
                const PlanResult res = rrt.plan(a, b, o.referenceSeconds, true);
                if (!res.solved || !pathValid(recheck, res.path, a, b))
                    continue;
                r.rrtSeconds.push_back(res.stats.totalSeconds);
                best = std::min(best, pathLength(space, res.path));
            }
            // Bolt's own validated path bounds the optimum too; the reference stays the
            // from-scratch one, so a Bolt path shorter than it shows as a ratio below 1.
            r.referenceFound = std::isfinite(best);
            r.reference = r.referenceFound ? best : 0.0;
        }
    }

    std::vector<const ArmQueryRecord *> inRandom, inBlocked;
    for (const ArmQueryRecord &r : rep.records)
    {
        if (r.inRandomSet)
            inRandom.push_back(&r);
        if (r.blocked)
            inBlocked.push_back(&r);
    }
    // A weighted search returns a roadmap path within w times the roadmap's shortest.
    const double w = rep.searchWeight;
    const std::size_t largest = engine.seenComponent ? engine.largestComponent : 0;
    summarize(rep.random, inRandom, w * stretch, w * rep.additive, largest);
    summarize(rep.blocked, inBlocked, w * stretch, w * rep.additive, largest);

    // Coverage: random valid states that see the roadmap (a vertex within Delta).
    std::size_t seen = 0;
    for (std::size_t i = 0; i < o.coverageSamples; ++i)
    {
        Rng rng(o.seed + 1, i);
        std::vector<double> q(d);
        if (!drawValidState(space, rng, q.data()))
            continue;
        ++rep.coverageSamples;
        seen += engine.sees(q.data());
    }
    rep.coverage = rep.coverageSamples ? static_cast<double>(seen) / rep.coverageSamples : 0.0;
    return rep;
}

ArmVerifyReport verifyArmRoadmap(const Roadmap &g, const CSpace &space, const CSpace &recheck, double delta,
                                 double stretch, const ArmVerifyOptions &o)
{
    BoltPlannerOptions po = o.planner;
    if (po.stretch == 0)
        po.stretch = stretch;  // the quick search keeps the roadmap's promise
    RoadmapPlanner planner(space, g, delta, po);
    const NearestNeighbors nn = buildNearest(g, space, delta);
    QueryEngine engine;
    engine.clear = [&] { planner.clear(); };
    engine.plan = [&](const std::vector<double> &a, const std::vector<double> &b, double seconds) {
        return planner.plan({a, b}, seconds);
    };
    engine.sees = [&](const double *q)
    {
        for (const Neighbor &nb : nn.withinRadius(g, q, delta))
            if (space.checkMotion(q, g.state(nb.id)))
                return true;
        return false;
    };
    // Each vertex's component size, for the ends' seenComponent.
    const std::vector<std::size_t> componentSize = g.componentSizeOfEach();
    engine.largestComponent = componentSize.empty() ? 0 : *std::max_element(componentSize.begin(), componentSize.end());
    engine.seenComponent = [&](const double *q)
    {
        std::size_t best = 0;
        for (const Neighbor &nb : nn.withinRadius(g, q, delta))
            if (componentSize[nb.id] > best && space.checkMotion(q, g.state(nb.id)))
                best = componentSize[nb.id];
        return best;
    };
    ArmVerifyReport rep = verifyQueries(engine, space, recheck, delta, stretch, o);
    rep.quickWeight = po.stretch > 0 && po.quickWeight > po.searchWeight ? po.quickWeight : 1.0;
    rep.vertices = g.numVertices();
    rep.edges = g.numEdges();
    rep.components = g.numComponents();
    rep.largestComponent = engine.largestComponent;
    return rep;
}

PlanResult planComposite(CompositePlanner &planner, const std::vector<std::vector<double>> &waypoints, double seconds)
{
    PlanResult r;
    r.solved = waypoints.size() >= 2;
    BoltQueryStats &st = r.stats;
    for (std::size_t k = 0; r.solved && k + 1 < waypoints.size(); ++k)
    {
        const CompositeResult c = planner.plan(waypoints[k].data(), waypoints[k + 1].data(), seconds - st.totalSeconds);
        st.totalSeconds += c.stats.totalSeconds;
        st.connectSeconds += c.stats.connectSeconds;
        st.searchSeconds += c.stats.heuristicSeconds + c.stats.searchSeconds - c.stats.checkSeconds;
        st.validateSeconds += c.stats.checkSeconds;
        st.simplifySeconds += c.stats.smoothSeconds;
        st.searches += 1;
        st.expanded += c.stats.expanded;
        st.invalidatedEdges += c.stats.invalidEdges;
        if (!c.solved)
        {
            r.solved = false;
            r.failure = waypoints.size() > 2 ? "step " + std::to_string(k + 1) + ": " + c.failure : c.failure;
            break;
        }
        st.rawLength += c.rawLength;
        st.length += c.length;
        r.path.insert(r.path.end(), c.path.begin() + (r.path.empty() ? 0 : 1), c.path.end());
        r.rawPath.insert(r.rawPath.end(), c.rawPath.begin() + (r.rawPath.empty() ? 0 : 1), c.rawPath.end());
    }
    r.status = r.solved ? "Exact solution" : "No solution";
    if (!r.solved)
    {
        r.path.clear();
        r.rawPath.clear();
    }
    return r;
}

ArmVerifyReport verifyCompositeRoadmap(const std::vector<CompositePart> &parts, const CSpace &space,
                                       const CSpace &recheck, double stretch, const ArmVerifyOptions &o,
                                       const CompositeOptions &composite)
{
    CompositePlanner planner(space, parts, composite);
    QueryEngine engine;
    engine.plan = [&](const std::vector<double> &a, const std::vector<double> &b, double seconds) {
        return planComposite(planner, {a, b}, seconds);
    };
    engine.sees = [&](const double *q) { return planner.sees(q); };
    double delta = 0;
    for (const CompositePart &p : parts)
        delta += p.delta;
    ArmVerifyReport rep = verifyQueries(engine, space, recheck, delta, stretch, o);
    std::size_t components = 1, largest = 1;
    for (const CompositePart &p : parts)
    {
        rep.vertices += p.roadmap->numVertices();
        rep.edges += p.roadmap->numEdges();
        const auto sizes = p.roadmap->componentSizes();
        components *= sizes.size();
        largest *= sizes.empty() ? 0 : sizes.front();
    }
    rep.components = components;
    rep.largestComponent = largest;
    return rep;
}
}  // namespace bolt
