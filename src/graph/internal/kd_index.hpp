#pragma once
// Private to the graph module: nanoflann kd-trees behind NearestNeighbors (nanoflann is
// included only by kd_index.cpp). Returns candidate ids, a superset of the answer; the caller
// filters them with the exact L1 sum (see nearest.hpp).
//
// The index holds no coordinates: every call is given the roadmap's row-major array
// (`points`, row v the state of vertex v, at least size() rows), which may have moved since
// the last call; the trees hold ids and splits only.
#include <cstddef>
#include <memory>
#include <vector>

#include "bolt/graph/roadmap.hpp"

namespace bolt::detail
{
class KdIndex
{
public:
    /// dynamic = false: static trees over id blocks of tailSize * 2^i plus a scanned tail;
    /// dynamic = true: nanoflann's KDTreeSingleIndexDynamicAdaptor (tailSize unused).
    KdIndex(std::size_t dimension, bool dynamic, std::size_t tailSize, std::size_t leafSize);
    ~KdIndex();
    KdIndex(const KdIndex &) = delete;
    KdIndex &operator=(const KdIndex &) = delete;

    /// Indexes the next point, row size() of `points`.
    void add(const double *points);
    /// Indexes the next n rows of `points`; the blocks end as n calls of add() would leave them,
    /// each built once (restoring a big roadmap).
    void addMany(const double *points, std::size_t n);
    std::size_t size() const { return count_; }
    std::size_t dimension() const { return dim_; }

    /// Appends to `out` every id whose nanoflann L1 distance to q is below `bound` (the caller
    /// passes a bound slightly above its radius).
    void within(const double *points, const double *q, double bound, std::vector<VertexId> &out) const;
    /// Appends to `out` a superset of the k nearest ids: every id whose nanoflann distance is
    /// below grow(d_k), d_k the k-th smallest nanoflann distance (all ids when k >= size()).
    void nearest(const double *points, const double *q, std::size_t k, double relSlack, double absSlack,
                 std::vector<VertexId> &out) const;

private:
    struct Block;
    struct Dynamic;
    void addToBlocks();

    std::size_t dim_;
    bool dynamic_;
    std::size_t tailSize_, leafSize_;
    std::size_t count_ = 0;
    std::vector<std::unique_ptr<Block>> blocks_;  // consecutive id ranges, sizes decreasing
    std::size_t blocked_ = 0;                     // ids [0, blocked_) are in blocks_
    std::unique_ptr<Dynamic> dyn_;
};
}  // namespace bolt::detail
