#pragma once
// Nearest-neighbour queries over a roadmap's vertices in the L1 metric. Results are sorted by
// (distance, vertex id), so ties break the same way on every run.
#include <utility>
#include <vector>

#include "bolt/graph/roadmap.hpp"

namespace bolt
{
struct Neighbor
{
    double distance;
    VertexId id;
    bool operator<(const Neighbor &o) const { return distance < o.distance || (distance == o.distance && id < o.id); }
};

/// Vertices within L1 `radius` of q (inclusive), sorted. `skip` excludes one vertex id.
/// A uniform bucket grid over the bounds keeps this sublinear for the 2-D/3-D spaces; for
/// higher dimensions it scans.
class NearestNeighbors
{
public:
    NearestNeighbors(std::vector<double> lower, std::vector<double> upper, double cellSize);
    /// Must be called for each vertex of the roadmap, in id order.
    void add(const Roadmap &g, VertexId v);
    std::vector<Neighbor> withinRadius(const Roadmap &g, const double *q, double radius) const;
    /// The k nearest (k may exceed the size).
    std::vector<Neighbor> nearestK(const Roadmap &g, const double *q, std::size_t k) const;
    std::size_t size() const { return count_; }

private:
    std::size_t cellIndex(const double *q) const;
    std::vector<double> lower_, upper_;
    double cell_;
    std::vector<std::size_t> cellsPerAxis_;
    bool useGrid_;
    std::vector<std::vector<VertexId>> buckets_;
    std::size_t count_ = 0;
};
}  // namespace bolt
