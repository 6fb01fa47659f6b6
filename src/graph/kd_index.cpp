#include "internal/kd_index.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace bolt::detail
{
namespace
{
/// nanoflann dataset adaptor over ids [begin, begin + count) of a KdIndex's coordinates. It holds
/// the vector, not its data pointer, because the vector grows while trees exist.
struct Slice
{
    const std::vector<double> *points;
    std::size_t begin, count, dim;
    std::size_t kdtree_get_point_count() const { return count; }
    double kdtree_get_pt(std::uint32_t i, std::size_t k) const { return (*points)[(begin + i) * dim + k]; }
    template <class Box>
    bool kdtree_get_bbox(Box &) const
    {
        return false;
    }
};

using Metric = nanoflann::L1_Adaptor<double, Slice, double, std::uint32_t>;
using StaticTree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Slice, -1, std::uint32_t>;
using DynamicTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, Slice, -1, std::uint32_t>;

/// Collects ids below a fixed bound (nanoflann's RadiusResultSet also stores distances).
struct WithinSet
{
    using DistanceType = double;
    using IndexType = std::uint32_t;
    double bound;
    std::vector<VertexId> *out;
    VertexId base;
    bool full() const { return true; }
    double worstDist() const { return bound; }
    bool addPoint(double d, std::uint32_t i)
    {
        if (d < bound)
            out->push_back(base + i);
        return true;
    }
};

/// Keeps the k smallest distances seen in a max-heap and every candidate below grow(k-th), so
/// that ties and rounding at the k-th distance cannot drop a true neighbour. Shared by all
/// blocks of one query, so each block prunes with the bound found so far.
struct KnnSet
{
    using DistanceType = double;
    using IndexType = std::uint32_t;
    KnnSet(std::size_t k_, double rel_, double abs_) : k(k_), rel(rel_), abs(abs_) { heap.reserve(k); }
    std::size_t k;
    double rel, abs;
    VertexId base = 0;
    double worst = std::numeric_limits<double>::infinity();
    std::vector<double> heap;
    std::vector<std::pair<double, VertexId>> candidates;

    bool full() const { return heap.size() == k; }
    double worstDist() const { return worst; }
    bool addPoint(double d, std::uint32_t i)
    {
        if (!(d < worst))
            return true;
        candidates.push_back({d, base + i});
        if (heap.size() < k)
        {
            heap.push_back(d);
            std::push_heap(heap.begin(), heap.end());
        }
        else if (d < heap.front())
        {
            std::pop_heap(heap.begin(), heap.end());
            heap.back() = d;
            std::push_heap(heap.begin(), heap.end());
        }
        if (heap.size() == k)
            worst = heap.front() * (1.0 + rel) + abs;
        return true;
    }
};

/// The L1 distance when it is below `bound`, else some value >= bound (the scan of a point
/// stops once a partial sum reaches the bound).
double l1Below(const double *a, const double *b, std::size_t d, double bound)
{
    double s = 0.0;
    std::size_t i = 0;
    for (; i + 4 <= d; i += 4)
    {
        s += std::fabs(a[i] - b[i]) + std::fabs(a[i + 1] - b[i + 1]) + std::fabs(a[i + 2] - b[i + 2]) +
             std::fabs(a[i + 3] - b[i + 3]);
        if (!(s < bound))
            return s;
    }
    for (; i < d; ++i)
        s += std::fabs(a[i] - b[i]);
    return s;
}
}  // namespace

struct KdIndex::Block
{
    Slice slice;
    StaticTree tree;
    Block(const std::vector<double> *points, std::size_t begin, std::size_t count, std::size_t dim,
          std::size_t leafSize)
        : slice{points, begin, count, dim},
          tree(static_cast<int>(dim), slice, nanoflann::KDTreeSingleIndexAdaptorParams(leafSize))
    {
    }
};

struct KdIndex::Dynamic
{
    Slice all;  // count 0: the adaptor is told of each point by addPoints
    DynamicTree tree;
    Dynamic(const std::vector<double> *points, std::size_t dim, std::size_t leafSize)
        : all{points, 0, 0, dim},
          tree(static_cast<int>(dim), all, nanoflann::KDTreeSingleIndexAdaptorParams(leafSize),
               std::numeric_limits<std::uint32_t>::max())
    {
    }
};

KdIndex::KdIndex(std::size_t dimension, bool dynamic, std::size_t tailSize, std::size_t leafSize)
    : dim_(dimension),
      dynamic_(dynamic),
      tailSize_(std::max<std::size_t>(tailSize, 1)),
      leafSize_(std::max<std::size_t>(leafSize, 1))
{
    if (dynamic_)
        dyn_ = std::make_unique<Dynamic>(&points_, dim_, leafSize_);
}

KdIndex::~KdIndex() = default;

void KdIndex::add(const double *q)
{
    points_.insert(points_.end(), q, q + dim_);
    const auto id = static_cast<std::uint32_t>(size() - 1);
    if (dynamic_)
        dyn_->tree.addPoints(id, id);
    else if (size() - blocked_ == tailSize_)
        addToBlocks();
}

void KdIndex::addMany(const double *q, std::size_t n)
{
    if (dynamic_)
    {
        for (std::size_t i = 0; i < n; ++i)
            add(q + i * dim_);
        return;
    }
    points_.insert(points_.end(), q, q + n * dim_);
    // add() keeps a binary counter of full tails: the blocks are the binary digits of their
    // number, largest first. Keep the blocks the new number shares, build the others once.
    const std::size_t tails = size() / tailSize_;
    std::vector<std::pair<std::size_t, std::size_t>> want;  // (begin, count)
    std::size_t begin = 0;
    for (int bit = 63; bit >= 0; --bit)
        if (tails & (std::size_t(1) << bit))
        {
            const std::size_t count = (std::size_t(1) << bit) * tailSize_;
            want.emplace_back(begin, count);
            begin += count;
        }
    std::size_t keep = 0;
    while (keep < blocks_.size() && keep < want.size() && blocks_[keep]->slice.begin == want[keep].first &&
           blocks_[keep]->slice.count == want[keep].second)
        ++keep;
    blocks_.resize(keep);
    for (std::size_t i = keep; i < want.size(); ++i)
        blocks_.push_back(std::make_unique<Block>(&points_, want[i].first, want[i].second, dim_, leafSize_));
    blocked_ = tails * tailSize_;
}

void KdIndex::addToBlocks()
{
    // Binary counter over blocks: the full tail joins every trailing block of its size.
    std::size_t begin = blocked_, count = tailSize_;
    while (!blocks_.empty() && blocks_.back()->slice.count == count)
    {
        begin = blocks_.back()->slice.begin;
        count *= 2;
        blocks_.pop_back();
    }
    blocks_.push_back(std::make_unique<Block>(&points_, begin, count, dim_, leafSize_));
    blocked_ += tailSize_;
}

void KdIndex::within(const double *q, double bound, std::vector<VertexId> &out) const
{
    const nanoflann::SearchParams params(32, 0.0f, false);
    if (dynamic_)
    {
        WithinSet set{bound, &out, 0};
        dyn_->tree.findNeighbors(set, q, params);
        return;
    }
    for (const auto &b : blocks_)
    {
        WithinSet set{bound, &out, static_cast<VertexId>(b->slice.begin)};
        b->tree.findNeighbors(set, q, params);
    }
    for (std::size_t v = blocked_; v < size(); ++v)
        if (l1Below(points_.data() + v * dim_, q, dim_, bound) < bound)
            out.push_back(static_cast<VertexId>(v));
}

void KdIndex::nearest(const double *q, std::size_t k, double relSlack, double absSlack,
                      std::vector<VertexId> &out) const
{
    if (k == 0)
        return;
    if (k >= size())
    {
        for (std::size_t v = 0; v < size(); ++v)
            out.push_back(static_cast<VertexId>(v));
        return;
    }
    const nanoflann::SearchParams params(32, 0.0f, false);
    KnnSet set(k, relSlack, absSlack);
    if (dynamic_)
        dyn_->tree.findNeighbors(set, q, params);
    else
    {
        // The tail first: its newest points are often the closest, which tightens the bound.
        for (std::size_t v = blocked_; v < size(); ++v)
            set.addPoint(l1Below(points_.data() + v * dim_, q, dim_, set.worst), static_cast<std::uint32_t>(v));
        for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it)
        {
            set.base = static_cast<VertexId>((*it)->slice.begin);
            (*it)->tree.findNeighbors(set, q, params);
        }
    }
    for (const auto &c : set.candidates)
        if (c.first < set.worst)
            out.push_back(c.second);
}
}  // namespace bolt::detail
