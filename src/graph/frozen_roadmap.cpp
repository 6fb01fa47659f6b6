#include "bolt/graph/frozen_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <numeric>
#include <stdexcept>

#include "bolt/util/l1.hpp"
#include "internal/astar.hpp"

namespace bolt
{
/// How a search node was reached: the edge (or kNoEdge), and -1 (none), -2 (the straight motion
/// from the previous waypoint) or waypoint * 2^32 + attachment index.
struct FrozenVia
{
    EdgeId edge = kNoEdge;
    long link = -1;
};

struct FrozenRoadmap::Scratch
{
    detail::AStar<FrozenVia> astar;
    std::vector<std::tuple<VertexId, std::size_t, std::size_t>> reverse;  ///< (vertex, waypoint, index)
    std::vector<std::uint32_t> attached;  ///< per graph vertex: == generation when in `reverse`
    std::uint32_t generation = 0;
    std::vector<std::pair<const double *, double>> targets;  ///< see search()
    std::vector<std::size_t> layerTargets, active;
    std::vector<std::pair<double, std::size_t>> score;
    std::vector<char> layerAlt;
};

namespace
{
/// VertexOrder::Spatial: the vertices (ids) in the order of the leaves of a k-d split of their
/// states. Each range splits at its median in its widest coordinate (ties by id, so the halves
/// hold the same vertices whatever the sort's implementation), down to kLeaf vertices, each
/// leaf in id order.
std::vector<VertexId> spatialOrder(const std::vector<double> &states, std::size_t dim, std::size_t n)
{
    constexpr std::size_t kLeaf = 8;
    std::vector<VertexId> order(n);
    std::iota(order.begin(), order.end(), VertexId{0});
    std::vector<double> lo(dim), hi(dim);
    std::vector<std::pair<std::size_t, std::size_t>> ranges{{0, n}};
    while (!ranges.empty())
    {
        const auto [a, b] = ranges.back();
        ranges.pop_back();
        const auto first = order.begin() + static_cast<std::ptrdiff_t>(a);
        const auto last = order.begin() + static_cast<std::ptrdiff_t>(b);
        std::fill(lo.begin(), lo.end(), std::numeric_limits<double>::infinity());
        std::fill(hi.begin(), hi.end(), -std::numeric_limits<double>::infinity());
        for (auto it = first; it != last; ++it)
            for (std::size_t j = 0; j < dim; ++j)
            {
                const double x = states[*it * dim + j];
                lo[j] = std::min(lo[j], x);
                hi[j] = std::max(hi[j], x);
            }
        std::size_t axis = 0;
        for (std::size_t j = 1; j < dim; ++j)
            if (hi[j] - lo[j] > hi[axis] - lo[axis])
                axis = j;
        if (b - a <= kLeaf || !(hi[axis] > lo[axis]))
        {
            std::sort(first, last);
            continue;
        }
        const std::size_t mid = a + (b - a) / 2;
        std::nth_element(first, order.begin() + static_cast<std::ptrdiff_t>(mid), last,
                         [&](VertexId u, VertexId v)
                         {
                             const double x = states[u * dim + axis], y = states[v * dim + axis];
                             return x < y || (x == y && u < v);
                         });
        ranges.emplace_back(mid, b);
        ranges.emplace_back(a, mid);
    }
    return order;
}
}  // namespace

FrozenRoadmap::~FrozenRoadmap() = default;
FrozenRoadmap::FrozenRoadmap(FrozenRoadmap &&) noexcept = default;
FrozenRoadmap &FrozenRoadmap::operator=(FrozenRoadmap &&) noexcept = default;

FrozenRoadmap::FrozenRoadmap(const Roadmap &g, VertexOrder order)
    : dim_(g.dimension()), metric_(g.metric()), baseVertices_(g.numVertices()), scratch_(std::make_unique<Scratch>())
{
    const std::vector<Edge> edges = g.edges();
    baseEdges_ = edges.size();
    if (baseVertices_ >= std::numeric_limits<VertexId>::max() || baseEdges_ >= kNoEdge)
        throw std::invalid_argument("FrozenRoadmap: too many vertices or edges");
    if (order == VertexOrder::Spatial && baseVertices_ > 1)
    {
        outer_ = spatialOrder(g.states(), dim_, baseVertices_);
        inner_.resize(baseVertices_);
        states_.resize(baseVertices_ * dim_);
        for (VertexId i = 0; i < baseVertices_; ++i)
        {
            inner_[outer_[i]] = i;
            std::copy_n(g.state(outer_[i]), dim_, states_.begin() + static_cast<std::ptrdiff_t>(i * dim_));
        }
    }
    else
        states_ = g.states();
    offsets_.assign(baseVertices_ + 1, 0);
    for (const Edge &e : edges)
    {
        ++offsets_[in(e.u) + 1];
        ++offsets_[in(e.v) + 1];
    }
    for (std::size_t v = 0; v < baseVertices_; ++v)
        offsets_[v + 1] += offsets_[v];
    slots_.resize(2 * baseEdges_);
    std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
        const Edge &e = edges[k];
        edgeU_.push_back(e.u);
        edgeV_.push_back(e.v);
        edgeW_.push_back(e.weight);
        const VertexId u = in(e.u), v = in(e.v);
        slots_[fill[u]++] = {v, static_cast<EdgeId>(k), e.weight};
        slots_[fill[v]++] = {u, static_cast<EdgeId>(k), e.weight};
    }
    checkE_.assign(baseEdges_, Check::Unknown);
    checkV_.assign(baseVertices_, Check::Unknown);
    extra_.resize(baseVertices_);
}

double FrozenRoadmap::distance(const double *a, const double *b) const
{
    return metric_.distance(a, b);
}

std::vector<VertexId> FrozenRoadmap::layout() const
{
    if (!outer_.empty())
        return outer_;
    std::vector<VertexId> ids(baseVertices_);
    std::iota(ids.begin(), ids.end(), VertexId{0});
    return ids;
}

VertexId FrozenRoadmap::addVertex(const double *q)
{
    const auto v = static_cast<VertexId>(numVertices());
    states_.insert(states_.end(), q, q + dim_);
    checkV_.push_back(Check::Unknown);
    extra_.emplace_back();
    return v;
}

EdgeId FrozenRoadmap::addEdge(VertexId u, VertexId v)
{
    const auto e = static_cast<EdgeId>(numEdges());
    edgeU_.push_back(std::min(u, v));
    edgeV_.push_back(std::max(u, v));
    edgeW_.push_back(distance(state(u), state(v)));
    checkE_.push_back(Check::Unknown);
    extra_[in(u)].emplace_back(in(v), e);
    extra_[in(v)].emplace_back(in(u), e);
    return e;
}

void FrozenRoadmap::reset()
{
    // Only the ends of overlay edges have overlay lists to empty: not a pass over every vertex's
    // (a planner resets once per query).
    for (std::size_t e = baseEdges_; e < numEdges(); ++e)
        for (const VertexId v : {edgeU_[e], edgeV_[e]})
            if (v < baseVertices_)
                extra_[in(v)].clear();
    states_.resize(baseVertices_ * dim_);
    edgeU_.resize(baseEdges_);
    edgeV_.resize(baseEdges_);
    edgeW_.resize(baseEdges_);
    checkE_.resize(baseEdges_);
    checkV_.resize(baseVertices_);
    setStoredChecks(Check::Unknown);
    extra_.resize(baseVertices_);
}

void FrozenRoadmap::setStoredChecks(Check c)
{
    std::fill(checkE_.begin(), checkE_.begin() + static_cast<std::ptrdiff_t>(baseEdges_), c);
    std::fill(checkV_.begin(), checkV_.begin() + static_cast<std::ptrdiff_t>(baseVertices_), c);
}

void FrozenRoadmap::truncate(std::size_t vertices, std::size_t edges)
{
    vertices = std::max(vertices, baseVertices_);
    edges = std::max(edges, baseEdges_);
    for (std::size_t e = edges; e < numEdges(); ++e)
        for (VertexId v : {edgeU_[e], edgeV_[e]})
            if (v < vertices)
                for (auto &list = extra_[in(v)]; !list.empty() && list.back().second >= edges;)
                    list.pop_back();  // overlay edges are appended in id order
    if (vertices < numVertices())
    {
        states_.resize(vertices * dim_);
        checkV_.resize(vertices);
        extra_.resize(vertices);
    }
    if (edges < numEdges())
    {
        edgeU_.resize(edges);
        edgeV_.resize(edges);
        edgeW_.resize(edges);
        checkE_.resize(edges);
    }
}

std::vector<double> FrozenRoadmap::baseDistancesFrom(VertexId source) const
{
    // All the distances from one source: Dijkstra, on its own (8 bytes per vertex, where the A*
    // engine's records are 24: through the engine with h = 0 the landmarks took 1.4x as long).
    // The same open-list key as the engine's.
    std::vector<double> dist(baseVertices_, std::numeric_limits<double>::infinity());
    std::vector<detail::HeapKey> heap;  // min-heap on the distance, lazy deletion
    dist[source] = 0;
    heap.push_back(detail::heapKey(0.0, 0.0, source));
    while (!heap.empty())
    {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        const auto u = static_cast<VertexId>(heap.back());
        const auto duBits = static_cast<std::uint64_t>(heap.back() >> 64);
        heap.pop_back();
        const double du = dist[u];
        if (duBits != detail::bitsOf(du))
            continue;
        for (std::size_t k = offsets_[u]; k < offsets_[u + 1]; ++k)
        {
            const VertexId w = slots_[k].target;
            const double nd = du + slots_[k].weight;
            if (nd < dist[w])
            {
                dist[w] = nd;
                heap.push_back(detail::heapKey(nd, 0.0, w));
                std::push_heap(heap.begin(), heap.end(), std::greater<>());
            }
        }
    }
    return dist;
}

void FrozenRoadmap::buildLandmarks(std::size_t count, std::size_t perSearch)
{
    landmarks_ = 0;
    landmarksPerSearch_ = std::max<std::size_t>(perSearch, 1);
    landmarkDist_.clear();
    landmarkVertices_.clear();
    count = std::min(count, baseVertices_);
    if (count == 0)
        return;
    // Components of the stored graph, and their sizes. Vectors here are by place; choices go by
    // id (components numbered from the least id, ties to the least id), so the landmarks are
    // the same whatever the layout.
    constexpr auto kNone = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> component(baseVertices_, kNone), size;
    for (VertexId id = 0; id < baseVertices_; ++id)
    {
        const VertexId r = in(id);
        if (component[r] != kNone)
            continue;
        const std::size_t c = size.size();
        std::vector<VertexId> stack{r};
        component[r] = c;
        std::size_t n = 0;
        while (!stack.empty())
        {
            const VertexId u = stack.back();
            stack.pop_back();
            ++n;
            for (std::size_t k = offsets_[u]; k < offsets_[u + 1]; ++k)
                if (component[slots_[k].target] == kNone)
                {
                    component[slots_[k].target] = c;
                    stack.push_back(slots_[k].target);
                }
        }
        size.push_back(n);
    }
    // A component of at least N / (2 count) vertices gets a landmark first, largest first: a
    // landmark in the component of either end of a query shows the query hopeless, and only a
    // large component is costly to search through. Smaller components get none (searching one
    // is cheap). Then farthest-first: each next landmark is the vertex farthest (in the graph)
    // from every landmark so far.
    const std::size_t bigEnough = std::max<std::size_t>(2, baseVertices_ / (2 * count));
    std::vector<std::size_t> order(size.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
    std::size_t nextBig = 0;
    std::vector<char> hasLandmark(size.size(), 0);
    auto farthestFrom = [&](VertexId v)
    {
        const std::vector<double> d = baseDistancesFrom(v);
        VertexId best = v;
        for (VertexId id = 0; id < baseVertices_; ++id)
            if (const VertexId w = in(id); std::isfinite(d[w]) && d[w] > d[best])
                best = w;
        return best;
    };
    std::vector<double> nearest(baseVertices_, std::numeric_limits<double>::infinity());
    std::vector<std::vector<double>> rows;
    while (rows.size() < count)
    {
        while (nextBig < order.size() && hasLandmark[order[nextBig]])
            ++nextBig;
        VertexId next = 0;
        if (nextBig < order.size() && (rows.empty() || size[order[nextBig]] >= bigEnough))
        {
            // a periphery vertex of the largest component without a landmark
            VertexId first = 0;
            while (component[in(first)] != order[nextBig])
                ++first;
            next = farthestFrom(in(first));
        }
        else
        {
            double far = -1;
            for (VertexId id = 0; id < baseVertices_; ++id)
                if (const VertexId v = in(id); std::isfinite(nearest[v]) && nearest[v] > far)
                {
                    far = nearest[v];
                    next = v;
                }
            if (far <= 0)
                break;  // every vertex of the landmarks' components is a landmark already
        }
        hasLandmark[component[next]] = 1;
        landmarkVertices_.push_back(out(next));
        rows.push_back(baseDistancesFrom(next));
        for (VertexId v = 0; v < baseVertices_; ++v)
            nearest[v] = std::min(nearest[v], rows.back()[v]);
    }
    landmarks_ = rows.size();
    landmarkDist_.resize(baseVertices_ * landmarks_);
    for (std::size_t l = 0; l < landmarks_; ++l)
        for (std::size_t v = 0; v < baseVertices_; ++v)
            landmarkDist_[v * landmarks_ + l] = rows[l][v];
}

TaskPath FrozenRoadmap::search(const std::vector<std::vector<double>> &waypoints,
                               const std::vector<WaypointLinks> &links, double weight)
{
    TaskPath result;
    if (waypoints.size() < 2 || links.size() != waypoints.size())
        throw std::invalid_argument("FrozenRoadmap::search: needs >= 2 waypoints, one link list each");
    if (!(weight >= 1) || !std::isfinite(weight))
        throw std::invalid_argument("FrozenRoadmap::search: the heuristic's weight must be a finite number >= 1");
    const std::size_t K = waypoints.size() - 1;  // layers
    const std::size_t N = numVertices();
    const std::size_t n = N + waypoints.size();  // nodes per layer
    // chain[j]: straight L1 length from w_j through w_{j+1} ... to w_K
    std::vector<double> chain(K + 1, 0.0);
    for (std::size_t j = K; j-- > 0;)
        chain[j] = distance(waypoints[j].data(), waypoints[j + 1].data()) + chain[j + 1];
    Scratch &s = *scratch_;
    // graph vertex -> the attachments that reach it, sorted by vertex
    s.reverse.clear();
    for (std::size_t j = 0; j < links.size(); ++j)
        for (std::size_t k = 0; k < links[j].attachments.size(); ++k)
            if (links[j].attachments[k].check != Check::Invalid)
                s.reverse.emplace_back(in(links[j].attachments[k].vertex), j, k);
    std::sort(s.reverse.begin(), s.reverse.end());

    // Landmark bounds (see buildLandmarks): only while the graph is the stored one; overlay
    // edges (repair samples) may make paths shorter than the stored graph's distances.
    const bool alt = landmarks_ > 0 && numEdges() == baseEdges_ && N == baseVertices_;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Per layer l: the usable attachments b of w_{l+1} (the only ways out of the layer's graph
    // vertices) and the layer's active landmarks, the `landmarksPerSearch_` that bound the
    // distance between the nearest usable attachments of w_l and w_{l+1} best (a landmark that
    // shows them in different components first). The bound of a vertex v is
    // min_b (max_active |d(l, v) - d(l, b)| + |b w_{l+1}|): landmarks x attachments operations,
    // so only a few landmarks per search (ALT's "active landmarks").
    const std::size_t L = landmarks_, A = std::min(landmarksPerSearch_, L);
    auto &targets = s.targets;            // (landmark row, length), all layers
    auto &layerTargets = s.layerTargets;  // layer l's are [layerTargets[l], layerTargets[l + 1])
    auto &active = s.active;              // layer l's are [l * A, (l + 1) * A)
    targets.clear();
    layerTargets.assign(1, 0);
    active.clear();
    auto &layerAlt = s.layerAlt;
    layerAlt.clear();
    auto rowOf = [&](VertexId v) { return landmarkDist_.data() + static_cast<std::size_t>(v) * L; };
    auto usable = [&](const Attachment &a)
    { return a.check != Check::Invalid && checkV_[in(a.vertex)] != Check::Invalid; };
    auto firstUsable = [&](const WaypointLinks &w) -> const Attachment *
    {
        const Attachment *best = nullptr;
        for (const Attachment &a : w.attachments)
            if (usable(a) && (!best || a.length < best->length))
                best = &a;
        return best;
    };
    for (std::size_t l = 0; alt && l < K; ++l)
    {
        for (const Attachment &a : links[l + 1].attachments)
            if (usable(a))
                targets.emplace_back(rowOf(in(a.vertex)), a.length);
        layerTargets.push_back(targets.size());
        s.score.clear();
        const Attachment *from = firstUsable(links[l]), *to = firstUsable(links[l + 1]);
        for (std::size_t i = 0; i < L; ++i)
        {
            // |d(i, from) - d(i, to)|: inf ranks first (two components), NaN (neither reached) last
            double score = from && to ? std::fabs(rowOf(in(from->vertex))[i] - rowOf(in(to->vertex))[i]) : 0;
            if (std::isnan(score))
                score = -1;
            s.score.emplace_back(-score, i);
        }
        std::partial_sort(s.score.begin(), s.score.begin() + static_cast<std::ptrdiff_t>(A), s.score.end());
        for (std::size_t i = 0; i < A; ++i)
            active.push_back(s.score[i].second);
        // Where the best bound between the two is hardly above their L1 distance (open space,
        // or a detour around an obstacle the stored graph never saw), the landmarks would cost
        // more per node than they save: L1 alone for this layer. 1.2 from a same-process A/B on
        // the 3-D paper roadmaps (1.1 and 1.3 within noise of it; 0, always on, slower at the
        // median on level1-2, where expansions drop 23.6 -> 14.7 but each costs more).
        constexpr double kGain = 1.2;
        const double l1 = from && to ? distance(state(from->vertex), state(to->vertex)) : 0;
        layerAlt.push_back(!to || -s.score[0].first > kGain * l1);
    }

    auto pointOf = [&](std::size_t local) -> const double *
    { return local < N ? at(static_cast<VertexId>(local)) : waypoints[local - N].data(); };
    auto heuristic = [&](std::size_t layer, std::size_t local)
    {
        double h = distance(pointOf(local), waypoints[layer + 1].data());
        if (alt && local < N && layerAlt[layer])
        {
            // A landmark that reaches v and not b (or the reverse) shows b out of reach: inf.
            // Where it reaches neither, it gives no bound (NaN compares false). No usable
            // attachment at all: the layer's target is out of reach, inf.
            const double *dv = rowOf(static_cast<VertexId>(local));
            const std::size_t *act = active.data() + layer * A;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t t = layerTargets[layer]; t < layerTargets[layer + 1]; ++t)
            {
                const auto &[db, len] = targets[t];
                double m = 0;
                for (std::size_t i = 0; i < A; ++i)
                {
                    const double x = std::fabs(dv[act[i]] - db[act[i]]);
                    m = x > m ? x : m;
                }
                best = std::min(best, m + len);
            }
            h = std::max(h, best);
        }
        return weight * (h + chain[layer + 1]);  // inf stays inf: out of reach
    };
    // The node of waypoint j entered from layer j - 1: the start of layer j, or the goal.
    auto waypointLayer = [&](std::size_t j) { return j < K ? j : K - 1; };
    auto waypointNode = [&](std::size_t j) { return waypointLayer(j) * n + N + j; };
    const std::size_t startNode = N, goalNode = waypointNode(K);

    const std::size_t total = K * n;
    if (total >= detail::AStar<FrozenVia>::kNone)
        throw std::invalid_argument("FrozenRoadmap::search: too many waypoints for this roadmap (2^32 search nodes)");
    auto &astar = s.astar;
    astar.begin(total);
    if (s.attached.size() < N)
        s.attached.resize(N, 0);
    if (++s.generation == 0)
    {
        std::fill(s.attached.begin(), s.attached.end(), 0);
        s.generation = 1;
    }
    const std::uint32_t gen = s.generation;
    for (const auto &r : s.reverse)
        s.attached[std::get<0>(r)] = gen;
    // `to` is node layer * n + local; both parts are passed in, the heuristic computed once per
    // node and search (the engine keeps it).
    auto relax = [&](std::size_t from, std::size_t toLayer, std::size_t toLocal, double nd, EdgeId e, long link)
    {
        astar.relax(static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(toLayer * n + toLocal), nd,
                    FrozenVia{e, link}, [&] { return heuristic(toLayer, toLocal); });
    };
    astar.start(static_cast<std::uint32_t>(startNode), heuristic(0, N));
    const bool reached =
        astar.run(static_cast<std::uint32_t>(goalNode), kInf,
                  [&](std::uint32_t u)
                  {
                      const std::size_t layer = u / n, local = u - layer * n;
                      const double du = astar.node(u).g;
                      if (local >= N)
                      {
                          // the start of this layer: waypoint `layer`
                          const std::size_t j = local - N;
                          const auto &att = links[j].attachments;
                          for (std::size_t k = 0; k < att.size(); ++k)
                              if (usable(att[k]))
                                  relax(u, layer, in(att[k].vertex), du + att[k].length, kNoEdge,
                                        static_cast<long>((j << 32) | k));
                          if (links[j].next != Check::Invalid)
                              relax(u, waypointLayer(j + 1), N + j + 1,
                                    du + distance(waypoints[j].data(), waypoints[j + 1].data()), kNoEdge, -2);
                          return;
                      }
                      const auto v = static_cast<VertexId>(local);
                      if (v < baseVertices_)
                      {
                          // Ask for what the relaxes below read of each neighbour (its search record, its
                          // checks, its state, landmark row and CSR offset) before the first of them: the
                          // loads of all neighbours overlap instead of one cache miss after another. Hints
                          // only.
                          const std::size_t nodeBase = layer * n;
                          for (std::size_t k = offsets_[v]; k < offsets_[v + 1]; ++k)
                          {
                              const VertexId w = slots_[k].target;
                              astar.prefetch(static_cast<std::uint32_t>(nodeBase + w));
                              __builtin_prefetch(&checkE_[slots_[k].edge]);
                              __builtin_prefetch(&checkV_[w]);
                              __builtin_prefetch(at(w));
                              __builtin_prefetch(&offsets_[w]);
                              if (alt)
                                  __builtin_prefetch(rowOf(w));
                          }
                      }
                      forEachEdgeAt(v,
                                    [&](VertexId w, EdgeId e, double weight)
                                    {
                                        if (checkE_[e] != Check::Invalid && checkV_[w] != Check::Invalid)
                                        {
                                            relax(u, layer, w, du + weight, e, -1);
                                            // The search often expands a neighbour next (ties go to the
                                            // deeper node): its adjacency, too, is asked for now.
                                            if (w < baseVertices_)
                                                __builtin_prefetch(slots_.data() + offsets_[w]);
                                        }
                                    });
                      if (s.attached[v] != gen)
                          return;  // no waypoint attaches here: most vertices, and no search of `reverse`
                      auto it = std::lower_bound(s.reverse.begin(), s.reverse.end(),
                                                 std::make_tuple(v, std::size_t{0}, std::size_t{0}));
                      for (; it != s.reverse.end() && std::get<0>(*it) == v; ++it)
                      {
                          const auto [vv, j, k] = *it;
                          if (j == layer + 1)
                              relax(u, waypointLayer(j), N + j, du + links[j].attachments[k].length, kNoEdge,
                                    static_cast<long>((j << 32) | k));
                      }
                  });
    result.expanded = astar.expanded();
    if (!reached)
        return result;
    result.found = true;
    result.length = astar.node(static_cast<std::uint32_t>(goalNode)).g;
    astar.forEachBack(static_cast<std::uint32_t>(goalNode),
                      [&](std::uint32_t x)
                      {
                          TaskPathStep st;
                          st.layer = x / n;
                          const std::size_t local = x % n;
                          st.isWaypoint = local >= N;
                          st.index = st.isWaypoint ? local - N : out(static_cast<VertexId>(local));
                          const FrozenVia &via = astar.node(x);
                          st.edge = via.edge;
                          st.direct = via.link == -2;
                          if (via.link >= 0)
                          {
                              st.linkWaypoint = via.link >> 32;
                              st.linkIndex = static_cast<std::size_t>(via.link & 0xffffffffL);
                          }
                          result.steps.push_back(st);
                      });
    std::reverse(result.steps.begin(), result.steps.end());
    return result;
}
}  // namespace bolt
