#pragma once
// OMPL's GNAT (ompl::NearestNeighborsGNAT<std::uint32_t>, Brin 1995, "Near neighbor search in
// large metric spaces") over points in the L1 metric, as a comparison for tools/bench_nn. OMPL
// headers stay in the .cpp.
//
// Points are copied in (id = insertion order); GNAT stores ids and calls an L1 distance over
// the copies, the way OMPL planners use it with states. Results are sorted by (distance, id);
// the radius is inclusive (GNAT is asked for a slightly larger radius, since its pruning on
// rounded distances can miss a point exactly on it, and the answer is cut with the exact sum).
// nearestK takes GNAT's k nearest as they are, so a tie at the k-th distance may be broken
// differently from NearestNeighbors. GNAT picks its pivots with OMPL's process-wide RNG, so
// its tree, and its timings, differ from run to run.
//
// Not thread-safe, not even for queries: the query point is passed to GNAT through a buffer.
#include <cstddef>
#include <memory>
#include <vector>

#include "bolt/graph/nearest.hpp"

namespace bolt
{
class GnatIndex
{
public:
    /// GNAT's parameters keep OMPL's defaults (degree 8, leaves of up to 50 points).
    explicit GnatIndex(std::size_t dimension);
    ~GnatIndex();
    GnatIndex(const GnatIndex &) = delete;
    GnatIndex &operator=(const GnatIndex &) = delete;

    /// Adds one point (GNAT's incremental insertion); its id is the previous size().
    void add(const double *q);
    std::size_t size() const;
    std::vector<Neighbor> withinRadius(const double *q, double radius) const;
    std::vector<Neighbor> nearestK(const double *q, std::size_t k) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
