#include "bolt/graph/nearest.hpp"

#include <algorithm>
#include <cmath>

namespace bolt
{
NearestNeighbors::NearestNeighbors(std::vector<double> lower, std::vector<double> upper, double cellSize)
  : lower_(std::move(lower)), upper_(std::move(upper)), cell_(cellSize)
{
    useGrid_ = lower_.size() <= 3 && cell_ > 0.0;
    if (useGrid_)
    {
        std::size_t total = 1;
        for (std::size_t i = 0; i < lower_.size(); ++i)
        {
            const auto n = static_cast<std::size_t>(std::floor((upper_[i] - lower_[i]) / cell_)) + 1;
            cellsPerAxis_.push_back(n);
            total *= n;
        }
        if (total > (1u << 22))
            useGrid_ = false;
        else
            buckets_.resize(total);
    }
    if (!useGrid_)
        buckets_.resize(1);
}

std::size_t NearestNeighbors::cellIndex(const double *q) const
{
    if (!useGrid_)
        return 0;
    std::size_t idx = 0;
    for (std::size_t i = lower_.size(); i-- > 0;)
    {
        auto c = static_cast<long>(std::floor((q[i] - lower_[i]) / cell_));
        c = std::clamp<long>(c, 0, static_cast<long>(cellsPerAxis_[i]) - 1);
        idx = idx * cellsPerAxis_[i] + static_cast<std::size_t>(c);
    }
    return idx;
}

void NearestNeighbors::add(const Roadmap &g, VertexId v)
{
    buckets_[cellIndex(g.state(v))].push_back(v);
    ++count_;
}

std::vector<Neighbor> NearestNeighbors::withinRadius(const Roadmap &g, const double *q, double radius) const
{
    std::vector<Neighbor> out;
    const std::size_t d = lower_.size();
    auto consider = [&](VertexId v) {
        const double *p = g.state(v);
        double s = 0.0;
        for (std::size_t i = 0; i < d; ++i)
            s += std::fabs(p[i] - q[i]);
        if (s <= radius)
            out.push_back({s, v});
    };
    if (!useGrid_)
    {
        for (VertexId v : buckets_[0])
            consider(v);
    }
    else
    {
        long lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (std::size_t i = 0; i < d; ++i)
        {
            const auto n = static_cast<long>(cellsPerAxis_[i]);
            lo[i] = std::clamp<long>(static_cast<long>(std::floor((q[i] - radius - lower_[i]) / cell_)), 0, n - 1);
            hi[i] = std::clamp<long>(static_cast<long>(std::floor((q[i] + radius - lower_[i]) / cell_)), 0, n - 1);
        }
        const long n0 = static_cast<long>(cellsPerAxis_[0]);
        const long n1 = d > 1 ? static_cast<long>(cellsPerAxis_[1]) : 1;
        for (long c2 = lo[2]; c2 <= hi[2]; ++c2)
            for (long c1 = lo[1]; c1 <= hi[1]; ++c1)
                for (long c0 = lo[0]; c0 <= hi[0]; ++c0)
                    for (VertexId v : buckets_[static_cast<std::size_t>((c2 * n1 + c1) * n0 + c0)])
                        consider(v);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Neighbor> NearestNeighbors::nearestK(const Roadmap &g, const double *q, std::size_t k) const
{
    std::vector<Neighbor> all;
    all.reserve(g.numVertices());
    for (const auto &bucket : buckets_)
        for (VertexId v : bucket)
        {
            const double *p = g.state(v);
            double s = 0.0;
            for (std::size_t i = 0; i < lower_.size(); ++i)
                s += std::fabs(p[i] - q[i]);
            all.push_back({s, v});
        }
    k = std::min(k, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<long>(k), all.end());
    all.resize(k);
    return all;
}
}  // namespace bolt
