#include "internal/kd_index.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "bolt/util/l1.hpp"

namespace bolt::detail
{
namespace
{
/// The coordinates the calling thread's kd-tree work reads: the roadmap's own array (row v is
/// vertex v), set for the length of each call (ScopedPoints). The trees keep no copy of the
/// coordinates, and the array may move between calls (the roadmap grows, or is moved).
thread_local const double *tPoints = nullptr;

struct ScopedPoints
{
    const double *saved;
    explicit ScopedPoints(const double *points) : saved(tPoints) { tPoints = points; }
    ~ScopedPoints() { tPoints = saved; }
    ScopedPoints(const ScopedPoints &) = delete;
    ScopedPoints &operator=(const ScopedPoints &) = delete;
};

/// nanoflann dataset adaptor over ids [begin, begin + count) of the points in tPoints.
struct Slice
{
    std::size_t begin, count, dim;
    std::size_t kdtree_get_point_count() const { return count; }
    double kdtree_get_pt(std::uint32_t i, std::size_t k) const { return tPoints[(begin + i) * dim + k]; }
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

/// The L1 distance when it is at most `bound`, else infinity (the scan of a point stops once a
/// partial sum passes the bound).
double l1Below(const double *a, const double *b, std::size_t d, double bound)
{
    double s;
    return l1DistanceAtMost(a, b, d, bound, s) ? s : std::numeric_limits<double>::infinity();
}
}  // namespace

struct KdIndex::Block
{
    Slice slice;
    StaticTree tree;
    Block(std::size_t begin, std::size_t count, std::size_t dim, std::size_t leafSize)
        : slice{begin, count, dim},
          tree(static_cast<int>(dim), slice, nanoflann::KDTreeSingleIndexAdaptorParams(leafSize))
    {
    }
};

struct KdIndex::Dynamic
{
    Slice all;  // count 0: the adaptor is told of each point by addPoints
    DynamicTree tree;
    Dynamic(std::size_t dim, std::size_t leafSize)
        : all{0, 0, dim},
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
        dyn_ = std::make_unique<Dynamic>(dim_, leafSize_);
}

KdIndex::~KdIndex() = default;

void KdIndex::add(const double *points)
{
    const ScopedPoints scope(points);
    const auto id = static_cast<std::uint32_t>(count_++);
    if (dynamic_)
        dyn_->tree.addPoints(id, id);
    else if (size() - blocked_ == tailSize_)
        addToBlocks();
}

void KdIndex::addMany(const double *points, std::size_t n)
{
    if (dynamic_)
    {
        for (std::size_t i = 0; i < n; ++i)
            add(points);
        return;
    }
    const ScopedPoints scope(points);
    count_ += n;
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
        blocks_.push_back(std::make_unique<Block>(want[i].first, want[i].second, dim_, leafSize_));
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
    blocks_.push_back(std::make_unique<Block>(begin, count, dim_, leafSize_));
    blocked_ += tailSize_;
}

void KdIndex::within(const double *points, const double *q, double bound, std::vector<VertexId> &out) const
{
    const ScopedPoints scope(points);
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
        if (l1Below(points + v * dim_, q, dim_, bound) < bound)
            out.push_back(static_cast<VertexId>(v));
}

void KdIndex::nearest(const double *points, const double *q, std::size_t k, double relSlack, double absSlack,
                      std::vector<VertexId> &out) const
{
    const ScopedPoints scope(points);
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
            set.addPoint(l1Below(points + v * dim_, q, dim_, set.worst), static_cast<std::uint32_t>(v));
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
