#include "bolt/eval/verify.hpp"

#include <cmath>
#include <stdexcept>

#include "bolt/spanner/query.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
bool drawValidState(const CSpace &space, Rng &rng, double *q, int tries)
{
    for (int t = 0; t < tries; ++t)
    {
        space.sampleUniform(rng, q);
        if (space.isValid(q))
            return true;
    }
    return false;
}

namespace
{
/// Pair i from stream Rng(seed, i): two valid uniform states, kept when `length` is finite.
template <class Length>
std::vector<QueryPair> drawQueries(const CSpace &space, const Length &length, std::size_t n, std::uint64_t seed,
                                   std::size_t *unreachableSkipped)
{
    std::vector<QueryPair> out;
    std::size_t skipped = 0;
    const std::size_t d = space.dimension();
    for (std::size_t i = 0; out.size() < n && i < n * 100; ++i)
    {
        Rng rng(seed, i);
        QueryPair p;
        p.start.resize(d);
        p.goal.resize(d);
        if (!drawValidState(space, rng, p.start.data()) || !drawValidState(space, rng, p.goal.data()))
            continue;
        p.optimal = length(p.start.data(), p.goal.data());
        if (!std::isfinite(p.optimal) || p.optimal <= 0)
        {
            ++skipped;
            continue;
        }
        out.push_back(std::move(p));
    }
    if (unreachableSkipped)
        *unreachableSkipped = skipped;
    return out;
}
}  // namespace

std::vector<QueryPair> makeQueries(const MapSpace &space, const GridReference &ref, std::size_t n, std::uint64_t seed,
                                   std::size_t *unreachableSkipped)
{
    const auto length = [&](const double *a, const double *b) { return ref.shortestLength(a, b); };
    return drawQueries(space, length, n, seed, unreachableSkipped);
}

std::vector<QueryPair> makeQueries(const CSpace &space, PrmReference &ref, std::size_t n, std::uint64_t seed,
                                   std::size_t *unreachableSkipped)
{
    if (&space != &ref.space())
        throw std::invalid_argument("makeQueries: the PRM* reference was built over another space");
    const auto length = [&](const double *a, const double *b) { return ref.shortestLength(a, b); };
    return drawQueries(space, length, n, seed, unreachableSkipped);
}

NearestNeighbors buildNearest(const Roadmap &g, const CSpace &space, double cellSize)
{
    NearestNeighbors nn(space.lower(), space.upper(), cellSize);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        nn.add(g, v);
    return nn;
}

VerifyStats verifyRoadmap(Roadmap &g, const NearestNeighbors &nn, const CSpace &space, double delta, double stretch,
                          const std::vector<QueryPair> &queries)
{
    VerifyStats s;
    s.stretch = stretch;
    s.additive = 4 * delta;
    QueryOptions opt;
    opt.connectRadius = delta;
    for (const auto &q : queries)
    {
        ++s.queries;
        const QueryResult r = solveQuery(g, nn, space, q.start.data(), q.goal.data(), opt);
        if (!r.solved)
            continue;
        ++s.solved;
        const double raw = r.rawLength / q.optimal, sm = r.smoothedLength / q.optimal;
        s.rawRatios.push_back(raw);
        s.smoothedRatios.push_back(sm);
        s.searchSeconds.push_back(r.searchSeconds);
        s.meanRawRatio += raw;
        s.meanSmoothedRatio += sm;
        s.meanSearchSeconds += r.searchSeconds;
        s.worstRawRatio = std::max(s.worstRawRatio, raw);
        if (r.rawLength <= stretch * q.optimal + s.additive + 1e-9)
            ++s.withinBound;
    }
    if (s.solved)
    {
        s.meanRawRatio /= s.solved;
        s.meanSmoothedRatio /= s.solved;
        s.meanSearchSeconds /= s.solved;
    }
    return s;
}
}  // namespace bolt
