#include "bolt/eval/prm_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "bolt/util/rng.hpp"

namespace bolt
{
void PrmReferenceOptions::validate() const
{
    if (samples < 2)
        throw std::invalid_argument("PrmReferenceOptions: samples must be at least 2");
    if (sampleTries == 0)
        throw std::invalid_argument("PrmReferenceOptions: sampleTries must be positive");
    if (threads == 0)
        throw std::invalid_argument("PrmReferenceOptions: threads must be positive");
}

std::size_t PrmReference::prmStarK(std::size_t n, std::size_t d)
{
    const double kPrm = std::exp(1.0) * (1.0 + 1.0 / static_cast<double>(d));
    const double k = std::ceil(kPrm * std::log(static_cast<double>(n)));
    return std::max<std::size_t>(1, static_cast<std::size_t>(k));
}

namespace
{
/// Runs body(i) for i in [0, count) on `threads` threads, each taking a contiguous block.
/// body must only write to slot i of its outputs.
template <class Body>
void parallelFor(std::size_t count, unsigned threads, const Body &body)
{
    const std::size_t t = std::min<std::size_t>(threads, std::max<std::size_t>(count, 1));
    if (t <= 1)
    {
        for (std::size_t i = 0; i < count; ++i)
            body(i);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(t);
    for (std::size_t w = 0; w < t; ++w)
        pool.emplace_back(
            [&, w]
            {
                const std::size_t lo = count * w / t, hi = count * (w + 1) / t;
                for (std::size_t i = lo; i < hi; ++i)
                    body(i);
            });
    for (auto &th : pool)
        th.join();
}
}  // namespace

PrmReference::PrmReference(const CSpace &space, PrmReferenceOptions options)
    : space_(space), options_(options), g_(space.dimension()), nn_(space.lower(), space.upper(), 0.0)
{
    options_.validate();
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t d = space.dimension();
    const std::size_t n = options_.samples;

    // Samples: stream i gives sample i, whatever the thread count.
    std::vector<double> states(n * d);
    std::vector<char> found(n, 0);
    std::vector<std::uint64_t> draws(n, 0);
    parallelFor(n, options_.threads,
                [&](std::size_t i)
                {
                    Rng rng(options_.seed, i);
                    double *q = &states[i * d];
                    for (unsigned t = 0; t < options_.sampleTries; ++t)
                    {
                        space_.sampleUniform(rng, q);
                        ++draws[i];
                        if (space_.isValid(q))
                        {
                            found[i] = 1;
                            return;
                        }
                    }
                });
    for (std::size_t i = 0; i < n; ++i)
    {
        stats_.draws += draws[i];
        stats_.invalidDraws += draws[i] - (found[i] ? 1 : 0);
        if (!found[i])
        {
            ++stats_.skippedSamples;
            continue;
        }
        nn_.add(g_, g_.addVertex(&states[i * d], VertexType::Coverage));
    }
    stats_.vertices = g_.numVertices();

    // Candidate edges: the union of the k-nearest relations, as (u < v) pairs in sorted order.
    const std::size_t nv = g_.numVertices();
    stats_.k = prmStarK(std::max<std::size_t>(nv, 2), d);
    std::vector<std::vector<VertexId>> near(nv);
    parallelFor(nv, options_.threads,
                [&](std::size_t u)
                {
                    // k + 1: the vertex itself comes first (distance 0, ties broken by id, so a duplicate
                    // state could precede it; skipping by id handles both).
                    for (const auto &nb : nn_.nearestK(g_, g_.state(static_cast<VertexId>(u)), stats_.k + 1))
                        if (nb.id != u && near[u].size() < stats_.k)
                            near[u].push_back(nb.id);
                });
    std::vector<std::pair<VertexId, VertexId>> candidates;
    candidates.reserve(nv * stats_.k);
    for (std::size_t u = 0; u < nv; ++u)
        for (VertexId v : near[u])
            candidates.emplace_back(std::min<VertexId>(static_cast<VertexId>(u), v),
                                    std::max<VertexId>(static_cast<VertexId>(u), v));
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    stats_.candidateEdges = candidates.size();

    std::vector<char> valid(candidates.size(), 0);
    parallelFor(candidates.size(), options_.threads,
                [&](std::size_t e)
                { valid[e] = space_.checkMotion(g_.state(candidates[e].first), g_.state(candidates[e].second)); });
    for (std::size_t e = 0; e < candidates.size(); ++e)
        if (valid[e])
            g_.addEdge(candidates[e].first, candidates[e].second);
    stats_.edges = g_.numEdges();
    stats_.components = g_.numComponents();
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double PrmReference::shortestLength(const double *a, const double *b)
{
    const double inf = std::numeric_limits<double>::infinity();
    if (!space_.isValid(a) || !space_.isValid(b))
        return inf;
    double best = space_.checkMotion(a, b) ? space_.distance(a, b) : inf;
    if (best == 0.0)
        return best;
    auto visible = [&](const double *q)
    {
        std::vector<VertexId> out;
        for (const auto &nb : nn_.nearestK(g_, q, stats_.k))
            if (space_.checkMotion(q, g_.state(nb.id)))
                out.push_back(nb.id);
        return out;
    };
    const auto fromA = visible(a), fromB = visible(b);
    if (fromA.empty() || fromB.empty())
        return best;
    const VertexId s = g_.addVertex(a, VertexType::Query);
    const VertexId t = g_.addVertex(b, VertexType::Query);
    for (VertexId v : fromA)
        g_.addEdge(s, v);
    for (VertexId v : fromB)
        g_.addEdge(t, v);
    const PathResult p = g_.shortestPath(s, t, best);
    g_.popVertex();
    g_.popVertex();
    if (p.found)
        best = std::min(best, p.length);
    return best;
}
}  // namespace bolt
