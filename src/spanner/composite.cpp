#include "bolt/spanner/composite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "bolt/graph/frozen_roadmap.hpp"
#include "bolt/graph/nearest.hpp"
#include "bolt/spanner/query.hpp"

namespace bolt
{
namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A part-graph neighbour: node id (vertex, or n for the start, n + 1 for the goal) and length.
struct Step
{
    std::uint32_t node;
    double length;
};

struct PairHash
{
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t> &p) const
    {
        return std::hash<std::uint64_t>()(p.first * 0x9E3779B97F4A7C15ULL ^ p.second);
    }
};
}  // namespace

std::string CompositeOptions::validate() const
{
    if (attachments == 0)
        return "attachments must be at least 1";
    if (maxExpansions == 0)
        return "max_expansions must be at least 1";
    return "";
}

struct CompositePlanner::Impl
{
    struct Part
    {
        CompositePart spec;
        FrozenRoadmap frozen;
        NearestNeighbors nn;
        std::uint32_t n = 0;  ///< roadmap vertices; n = start, n + 1 = goal
        // Per query:
        std::vector<double> start, goal;                             ///< the part's share of the query
        std::vector<Step> startLinks, goalLinks;                     ///< S's and G's neighbours
        std::unordered_map<std::uint32_t, std::vector<Step>> extra;  ///< vertex -> S / G
        bool stays = false;                                          ///< start == goal: one node, h = 0

        Part(const CompositePart &p)
            : spec(p),
              frozen(*p.roadmap),
              nn(p.space->lower(), p.space->upper(), p.delta),
              n(static_cast<std::uint32_t>(p.roadmap->numVertices()))
        {
            nn.addAll(*p.roadmap);
        }
        const double *state(std::uint32_t x) const
        {
            if (x < n)
                return frozen.state(x);
            return x == n ? start.data() : goal.data();
        }
        /// Neighbours of x in the part graph with the query's start and goal (no waiting).
        template <typename F>
        void forEachStep(std::uint32_t x, F &&f) const
        {
            if (x == n)
            {
                for (const Step &s : startLinks)
                    f(s);
                return;
            }
            if (x == n + 1)
            {
                for (const Step &s : goalLinks)
                    f(s);
                return;
            }
            frozen.forEachEdge(x, [&](VertexId w, EdgeId, double weight) { f(Step{w, weight}); });
            if (!extra.empty())
            {
                const auto it = extra.find(x);
                if (it != extra.end())
                    for (const Step &s : it->second)
                        f(s);
            }
        }
        /// Visible vertices within Delta (at most `limit`, nearest first), else among the k nearest.
        std::vector<Step> visible(const double *q, std::size_t limit, std::size_t k) const
        {
            std::vector<Step> out;
            for (const Neighbor &nb : connectCandidates(
                     [&](double r, std::size_t kk)
                     { return kk ? nn.nearestK(*spec.roadmap, q, kk) : nn.withinRadius(*spec.roadmap, q, r); },
                     spec.delta, k, [&](const Neighbor &nb) { return spec.space->checkMotion(q, frozen.state(nb.id)); },
                     limit))
                out.push_back({nb.id, nb.distance});
            return out;
        }
        // The heuristic: exact roadmap distances to the goal, found on demand by a backward A*
        // from the goal towards the start (L1 to the start as its heuristic), resumed whenever
        // a distance is asked for a node it has not closed yet (Silver's Reverse Resumable
        // A*, "Cooperative pathfinding", AIIDE 2005). Exact, so consistent.
        std::vector<double> dist;                       ///< backward g (exact once closed)
        std::vector<char> settled;                      ///< closed by the backward search
        using Item = std::pair<double, std::uint32_t>;  ///< (g + L1 to the start, node)
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> back;
        std::size_t backExpanded = 0;

        double toStart(std::uint32_t x) const { return spec.space->distance(state(x), start.data()); }
        /// Starts the backward search and runs it until the start is closed; false when the
        /// start cannot reach the goal.
        bool startBackward()
        {
            dist.assign(static_cast<std::size_t>(n) + 2, kInf);
            settled.assign(dist.size(), 0);
            back = {};
            backExpanded = 0;
            dist[n + 1] = 0;
            back.push({toStart(n + 1), n + 1});
            return std::isfinite(distanceToGoal(n));
        }
        /// The part's heuristic at x: 0 for a part that stays, else its distance to the goal.
        double h(std::uint32_t x) { return stays ? 0.0 : distanceToGoal(x); }
        /// The roadmap distance from x to the goal (infinity: not connected).
        double distanceToGoal(std::uint32_t x)
        {
            while (!settled[x] && !back.empty())
            {
                const auto [f, y] = back.top();
                back.pop();
                if (settled[y])
                    continue;
                settled[y] = 1;
                ++backExpanded;
                const double gy = dist[y];
                forEachStep(y,
                            [&](const Step &st)
                            {
                                const double nd = gy + st.length;
                                if (nd < dist[st.node])
                                {
                                    dist[st.node] = nd;
                                    back.push({nd + toStart(st.node), st.node});
                                }
                            });
            }
            return settled[x] ? dist[x] : kInf;
        }
    };

    const CSpace &full;
    CompositeOptions options;
    std::vector<Part> parts;
    std::vector<std::uint64_t> radix;  ///< key = sum id_k radix[k]
    std::size_t dim;

    Impl(const CSpace &f, const std::vector<CompositePart> &ps, const CompositeOptions &o)
        : full(f), options(o), dim(f.dimension())
    {
        const std::string why = o.validate();
        if (!why.empty())
            throw std::invalid_argument("CompositePlanner: " + why);
        if (ps.size() < 2)
            throw std::invalid_argument("CompositePlanner: needs at least two parts");
        std::vector<int> owner(dim, 0);
        for (const CompositePart &p : ps)
        {
            if (!p.roadmap || !p.space)
                throw std::invalid_argument("CompositePlanner: a part has no roadmap or space");
            if (p.columns.empty() || p.space->dimension() != p.columns.size() ||
                p.roadmap->dimension() != p.columns.size())
                throw std::invalid_argument("CompositePlanner: a part's space or roadmap has another dimension");
            if (!(p.delta > 0))
                throw std::invalid_argument("CompositePlanner: a part's delta must be positive");
            for (std::size_t c : p.columns)
            {
                if (c >= dim)
                    throw std::invalid_argument("CompositePlanner: a part's column is outside the full space");
                ++owner[c];
            }
        }
        if (std::any_of(owner.begin(), owner.end(), [](int k) { return k != 1; }))
            throw std::invalid_argument("CompositePlanner: the parts must cover every column exactly once");
        parts.reserve(ps.size());
        std::uint64_t r = 1;
        for (const CompositePart &p : ps)
        {
            parts.emplace_back(p);
            radix.push_back(r);
            const std::uint64_t size = static_cast<std::uint64_t>(p.roadmap->numVertices()) + 2;
            if (r > std::numeric_limits<std::uint64_t>::max() / size)
                throw std::invalid_argument("CompositePlanner: the product of the part sizes exceeds 2^64");
            r *= size;
        }
    }

    std::uint32_t partId(std::uint64_t key, std::size_t k) const
    {
        const std::uint64_t size = static_cast<std::uint64_t>(parts[k].n) + 2;
        return static_cast<std::uint32_t>((key / radix[k]) % size);
    }
    void fullState(std::uint64_t key, double *out) const
    {
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            const Part &p = parts[k];
            const double *s = p.state(partId(key, k));
            for (std::size_t i = 0; i < p.spec.columns.size(); ++i)
                out[p.spec.columns[i]] = s[i];
        }
    }
    double heuristic(std::uint64_t key)
    {
        double h = 0;
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            h += parts[k].h(partId(key, k));
        }
        return h;
    }
    /// A part's move in a product edge: to `node` (itself: waiting), its length and the part's
    /// heuristic there.
    struct Move
    {
        std::uint32_t node;
        double length, h;
    };
    /// f(key of the neighbour, length, heuristic) for every product neighbour of key (not key
    /// itself) from which the goal is reachable. Each part's heuristic is looked up once per part
    /// move, not once per combination.
    template <typename F>
    void forEachNeighbour(std::uint64_t key, std::vector<std::vector<Move>> &lists, F &&f)
    {
        const std::size_t K = parts.size();
        lists.resize(K);
        for (std::size_t k = 0; k < K; ++k)
        {
            Part &p = parts[k];
            const std::uint32_t x = partId(key, k);
            lists[k].clear();
            auto add = [&](std::uint32_t node, double length)
            {
                const double h = p.h(node);
                if (std::isfinite(h))
                    lists[k].push_back({node, length, h});
            };
            add(x, 0.0);  // wait
            p.forEachStep(x, [&](const Step &s) { add(s.node, s.length); });
            if (lists[k].empty() || lists[k][0].node != x)
                return;  // x itself cannot reach the goal: no neighbour can lead there through it
        }
        std::vector<std::size_t> at(K, 0);
        while (true)
        {
            std::size_t k = 0;
            while (k < K && ++at[k] == lists[k].size())
                at[k++] = 0;
            if (k == K)
                break;
            std::uint64_t nk = 0;
            double len = 0, h = 0;
            for (std::size_t j = 0; j < K; ++j)
            {
                const Move &m = lists[j][at[j]];
                nk += static_cast<std::uint64_t>(m.node) * radix[j];
                len += m.length;
                h += m.h;
            }
            f(nk, len, h);
        }
    }

    CompositeResult plan(const double *start, const double *goal, double seconds)
    {
        const auto t0 = Clock::now();
        CompositeResult res;
        auto finish = [&](const std::string &why)
        {
            res.failure = why;
            res.stats.totalSeconds = since(t0);
            for (Part &p : parts)
                p.extra.clear();
            return res;
        };
        // The straight motion first: when valid it is the L1 optimum (as the Bolt planner does).
        {
            const auto tc = Clock::now();
            const bool direct = full.checkMotion(start, goal);
            res.stats.checkSeconds += since(tc);
            ++res.stats.checkedEdges;
            if (direct)
            {
                res.rawPath = {std::vector<double>(start, start + dim), std::vector<double>(goal, goal + dim)};
                res.path = res.rawPath;
                res.rawLength = res.length = full.distance(start, goal);
                res.solved = true;
                res.stats.totalSeconds = since(t0);
                return res;
            }
            ++res.stats.invalidEdges;
        }
        // Attachments of the start and goal in every part.
        for (Part &p : parts)
        {
            const std::size_t m = p.spec.columns.size();
            p.start.resize(m);
            p.goal.resize(m);
            for (std::size_t i = 0; i < m; ++i)
            {
                p.start[i] = start[p.spec.columns[i]];
                p.goal[i] = goal[p.spec.columns[i]];
            }
            p.extra.clear();
            p.startLinks = p.visible(p.start.data(), options.attachments, options.connectionK);
            p.goalLinks = p.visible(p.goal.data(), options.attachments, options.connectionK);
            const double direct = p.spec.space->distance(p.start.data(), p.goal.data());
            p.stays = direct == 0.0;
            if (!p.stays && p.spec.space->checkMotion(p.start.data(), p.goal.data()))
            {
                p.startLinks.push_back({p.n + 1, direct});
                p.goalLinks.push_back({p.n, direct});
            }
            for (const Step &s : p.startLinks)
                if (s.node < p.n)
                    p.extra[s.node].push_back({p.n, s.length});
            for (const Step &s : p.goalLinks)
                if (s.node < p.n)
                    p.extra[s.node].push_back({p.n + 1, s.length});
            if (!p.stays && (p.startLinks.empty() || p.goalLinks.empty()))
            {
                res.stats.connectSeconds = since(t0);
                return finish(p.startLinks.empty() ? "a part's start sees no roadmap vertex"
                                                   : "a part's goal sees no roadmap vertex");
            }
        }
        res.stats.connectSeconds = since(t0);
        const auto th = Clock::now();
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            Part &p = parts[k];
            if (p.stays)
                continue;  // the part stays where it is: its start and goal are one node (h = 0)
            if (!p.startBackward())
            {
                res.stats.heuristicSeconds = since(th);
                return finish("part " + std::to_string(k) + ": start and goal are in different components");
            }
        }
        res.stats.heuristicSeconds = since(th);

        // Product A* with lazy edge checks.
        const auto ts = Clock::now();
        std::uint64_t startKey = 0, goalKey = 0;
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            startKey += static_cast<std::uint64_t>(parts[k].n) * radix[k];
            goalKey += static_cast<std::uint64_t>(parts[k].stays ? parts[k].n : parts[k].n + 1) * radix[k];
        }
        constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
        struct Entry
        {
            double f, g;
            std::uint64_t key, parent;
            bool operator<(const Entry &o) const  // std::priority_queue: the top is the largest
            {
                if (f != o.f)
                    return f > o.f;
                if (g != o.g)
                    return g < o.g;  // deeper first among equal f
                if (key != o.key)
                    return key > o.key;
                return parent > o.parent;
            }
        };
        struct Queued
        {
            double g;
            std::uint64_t parent;
        };
        struct Closed
        {
            double g;
            std::uint64_t parent;
        };
        std::priority_queue<Entry> open;
        std::unordered_map<std::uint64_t, Queued> queued;
        std::unordered_map<std::uint64_t, Closed> closed;
        std::unordered_set<std::pair<std::uint64_t, std::uint64_t>, PairHash> invalid;
        std::vector<std::vector<Move>> lists;
        std::vector<double> a(dim), b(dim);
        auto push = [&](std::uint64_t key, std::uint64_t parent, double g, double h)
        {
            if (!std::isfinite(h) || closed.count(key))
                return;
            auto it = queued.find(key);
            if (it != queued.end() && !(g < it->second.g))
                return;
            queued[key] = {g, parent};
            open.push({g + h, g, key, parent});
        };
        push(startKey, kNone, 0.0, heuristic(startKey));
        bool found = false;
        std::size_t pops = 0;
        while (!open.empty())
        {
            const Entry e = open.top();
            open.pop();
            auto q = queued.find(e.key);
            if (q == queued.end() || q->second.parent != e.parent || q->second.g != e.g)
                continue;  // stale: a better entry replaced it, or the node was closed
            if ((++pops & 63) == 0 && since(t0) > seconds)
            {
                res.stats.searchSeconds = since(ts);
                return finish("time limit");
            }
            if (e.parent != kNone)
            {
                fullState(e.parent, a.data());
                fullState(e.key, b.data());
                const auto tc = Clock::now();
                const bool ok = full.checkMotion(a.data(), b.data());
                res.stats.checkSeconds += since(tc);
                ++res.stats.checkedEdges;
                if (!ok)
                {
                    ++res.stats.invalidEdges;
                    invalid.insert({e.parent, e.key});
                    queued.erase(q);
                    // The best other way in: from every closed neighbour over an edge not known invalid.
                    const double h = e.f - e.g;
                    forEachNeighbour(e.key, lists,
                                     [&](std::uint64_t nk, double len, double)
                                     {
                                         const auto c = closed.find(nk);
                                         if (c != closed.end() && !invalid.count({nk, e.key}))
                                             push(e.key, nk, c->second.g + len, h);
                                     });
                    continue;
                }
            }
            queued.erase(q);
            closed[e.key] = {e.g, e.parent};
            ++res.stats.expanded;
            if (e.key == goalKey)
            {
                found = true;
                break;
            }
            if (res.stats.expanded >= options.maxExpansions)
                break;
            forEachNeighbour(e.key, lists,
                             [&](std::uint64_t nk, double len, double h)
                             {
                                 if (invalid.empty() || !invalid.count({e.key, nk}))
                                     push(nk, e.key, e.g + len, h);
                             });
        }
        res.stats.searchSeconds = since(ts);
        if (!found)
            return finish(res.stats.expanded >= options.maxExpansions ? "expansion limit" : "no path in the product");

        std::vector<std::uint64_t> keys;
        for (std::uint64_t k = goalKey; k != kNone; k = closed.at(k).parent)
            keys.push_back(k);
        std::reverse(keys.begin(), keys.end());
        for (std::uint64_t k : keys)
        {
            std::vector<double> s(dim);
            fullState(k, s.data());
            res.rawPath.push_back(std::move(s));
        }
        // The ends are the query's own states (a part that stays has start == goal).
        res.rawPath.front().assign(start, start + dim);
        res.rawPath.back().assign(goal, goal + dim);
        if (res.rawPath.size() == 1)
            res.rawPath.push_back(res.rawPath.front());
        res.rawLength = pathLength(full, res.rawPath);
        const auto tm = Clock::now();
        res.path = options.smooth ? shortcutPath(full, res.rawPath) : res.rawPath;
        if (res.path.empty())
            res.path = res.rawPath;
        res.stats.smoothSeconds = since(tm);
        res.length = pathLength(full, res.path);
        res.solved = true;
        res.stats.totalSeconds = since(t0);
        for (Part &p : parts)
            p.extra.clear();
        return res;
    }

    bool sees(const double *q, std::size_t tries) const
    {
        std::vector<std::vector<Step>> lists(parts.size());
        std::vector<std::vector<double>> shares(parts.size());
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            const Part &p = parts[k];
            shares[k].resize(p.spec.columns.size());
            for (std::size_t i = 0; i < p.spec.columns.size(); ++i)
                shares[k][i] = q[p.spec.columns[i]];
            for (const Neighbor &nb : p.nn.withinRadius(*p.spec.roadmap, shares[k].data(), p.spec.delta))
            {
                if (lists[k].size() >= 3)
                    break;
                if (p.spec.space->checkMotion(shares[k].data(), p.frozen.state(nb.id)))
                    lists[k].push_back({nb.id, nb.distance});
            }
            if (lists[k].empty())
                return false;
        }
        std::vector<std::size_t> at(parts.size(), 0);
        std::vector<double> target(dim);
        for (std::size_t t = 0; t < tries; ++t)
        {
            for (std::size_t k = 0; k < parts.size(); ++k)
            {
                const double *s = parts[k].frozen.state(lists[k][at[k]].node);
                for (std::size_t i = 0; i < parts[k].spec.columns.size(); ++i)
                    target[parts[k].spec.columns[i]] = s[i];
            }
            if (full.checkMotion(q, target.data()))
                return true;
            std::size_t k = 0;
            while (k < parts.size() && ++at[k] == lists[k].size())
                at[k++] = 0;
            if (k == parts.size())
                break;
        }
        return false;
    }
};

CompositePlanner::CompositePlanner(const CSpace &full, std::vector<CompositePart> parts, CompositeOptions options)
    : impl_(std::make_unique<Impl>(full, parts, options))
{
}
CompositePlanner::~CompositePlanner() = default;

CompositeResult CompositePlanner::plan(const double *start, const double *goal, double seconds)
{
    return impl_->plan(start, goal, seconds);
}

bool CompositePlanner::sees(const double *q, std::size_t tries) const
{
    return impl_->sees(q, tries);
}

std::size_t CompositePlanner::numParts() const
{
    return impl_->parts.size();
}
}  // namespace bolt
