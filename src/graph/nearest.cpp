#include "bolt/graph/nearest.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bolt/util/l1.hpp"
#include "internal/kd_index.hpp"

namespace bolt
{
namespace
{
// Every backend's answer is computed with bolt/util/l1.hpp's sum (see nearest.hpp).
// Relative slack of the kd-tree bounds; nanoflann's sums differ from ours by ~d * 1e-16.
constexpr double kRelSlack = 1e-9;
constexpr std::size_t kMaxGridCells = std::size_t(1) << 22;
}  // namespace

const char *nearestBackendName(NearestBackend b)
{
    switch (b)
    {
        case NearestBackend::Auto:
            return "auto";
        case NearestBackend::BruteForce:
            return "brute_force";
        case NearestBackend::Grid:
            return "grid";
        case NearestBackend::KdTree:
            return "kdtree";
        case NearestBackend::KdTreeDynamic:
            return "kdtree_dynamic";
    }
    return "unknown";
}

NearestNeighbors::NearestNeighbors(std::vector<double> lower, std::vector<double> upper, double cellSize,
                                   NearestOptions options)
    : lower_(std::move(lower)), upper_(std::move(upper)), cell_(cellSize), options_(options)
{
    const std::size_t d = lower_.size();
    if (upper_.size() != d)
        throw std::invalid_argument("NearestNeighbors: lower and upper bounds differ in size");
    // Absolute slack for the kd-tree bounds: far above the rounding of sums of coordinates of
    // this magnitude, far below any distance that matters.
    double scale = 1.0;
    for (std::size_t i = 0; i < d; ++i)
        scale += std::max(std::fabs(lower_[i]), std::fabs(upper_[i]));
    slackAbs_ = 1e-12 * scale;

    bool gridFits = d <= 3 && cell_ > 0.0;
    if (gridFits)
    {
        std::size_t total = 1;
        for (std::size_t i = 0; i < d && gridFits; ++i)
        {
            const double n = std::floor((upper_[i] - lower_[i]) / cell_) + 1.0;
            if (!(n >= 1.0) || n > static_cast<double>(kMaxGridCells))
                gridFits = false;
            else
            {
                cellsPerAxis_.push_back(static_cast<std::size_t>(n));
                total *= cellsPerAxis_.back();
                gridFits = total <= kMaxGridCells;
            }
        }
        if (gridFits)
            buckets_.resize(total);
        else
            cellsPerAxis_.clear();
    }

    switch (options_.backend)
    {
        case NearestBackend::Auto:
            active_ = gridFits ? NearestBackend::Grid : NearestBackend::BruteForce;
            break;
        case NearestBackend::Grid:
            if (!gridFits)
                throw std::invalid_argument(
                    "NearestNeighbors: the grid backend needs d <= 3, a cell size > 0 and at most " +
                    std::to_string(kMaxGridCells) + " cells");
            active_ = NearestBackend::Grid;
            break;
        case NearestBackend::BruteForce:
        case NearestBackend::KdTree:
        case NearestBackend::KdTreeDynamic:
            active_ = options_.backend;
            break;
    }
    if (active_ != NearestBackend::Grid)
        buckets_.clear();
    if (active_ == NearestBackend::KdTree || active_ == NearestBackend::KdTreeDynamic)
        kd_ = std::make_unique<detail::KdIndex>(d, active_ == NearestBackend::KdTreeDynamic, options_.kdTailSize,
                                                options_.kdLeafSize);
}

NearestNeighbors::~NearestNeighbors() = default;
NearestNeighbors::NearestNeighbors(NearestNeighbors &&) noexcept = default;
NearestNeighbors &NearestNeighbors::operator=(NearestNeighbors &&) noexcept = default;

double NearestNeighbors::slack(double radius) const
{
    return radius * (1.0 + kRelSlack) + slackAbs_;
}

std::size_t NearestNeighbors::cellIndex(const double *q) const
{
    std::size_t idx = 0;
    for (std::size_t i = lower_.size(); i-- > 0;)
    {
        auto c = static_cast<long>(std::floor((q[i] - lower_[i]) / cell_));
        c = std::clamp<long>(c, 0, static_cast<long>(cellsPerAxis_[i]) - 1);
        idx = idx * cellsPerAxis_[i] + static_cast<std::size_t>(c);
    }
    return idx;
}

void NearestNeighbors::startKdTree(const Roadmap &g, NearestBackend kind)
{
    kd_ = std::make_unique<detail::KdIndex>(lower_.size(), kind == NearestBackend::KdTreeDynamic, options_.kdTailSize,
                                            options_.kdLeafSize);
    if (count_)
        kd_->addMany(g.states().data(), count_);
    active_ = kind;
    buckets_ = {};
}

void NearestNeighbors::add(const Roadmap &g, VertexId v)
{
    if (v != count_)
        throw std::logic_error("NearestNeighbors::add: vertices must be added in id order");
    switch (active_)
    {
        case NearestBackend::Grid:
            buckets_[cellIndex(g.state(v))].push_back(v);
            break;
        case NearestBackend::KdTree:
        case NearestBackend::KdTreeDynamic:
            kd_->add(g.states().data());
            break;
        default:
            break;
    }
    ++count_;
    if (options_.backend != NearestBackend::Auto)
        return;
    const bool grow = active_ == NearestBackend::Grid
                          ? count_ >= options_.autoGridMaxSize
                          : active_ == NearestBackend::BruteForce && lower_.size() <= options_.autoKdMaxDimension &&
                                count_ >= options_.autoKdMinSize;
    if (grow)
        startKdTree(g, NearestBackend::KdTree);
}

void NearestNeighbors::addAll(const Roadmap &g)
{
    const std::size_t n = g.numVertices();
    while (count_ < n && active_ != NearestBackend::KdTree)
        add(g, static_cast<VertexId>(count_));
    if (count_ < n)
    {
        // Past the last backend switch (the static kd-tree stays): one bulk insertion.
        kd_->addMany(g.states().data(), n - count_);
        count_ = n;
    }
}

namespace
{
/// Calls f(image) for q and, on a metric with circle columns, for each copy of q shifted by
/// +-2 pi in the circle columns whose radius-ball crosses -pi or pi (every combination): a point
/// within the radius on the torus is within it, in the plain L1 sum, of one of them (the shorter
/// arc of each column is the plain difference to q or to q shifted by one turn).
template <typename F>
void forEachImage(const L1Metric &metric, const double *q, double radius, F &&f)
{
    f(q);
    if (!metric.anyWraps())
        return;
    const std::size_t d = metric.dimension();
    std::vector<std::size_t> cols;             // the circle columns whose ball crosses the seam
    std::vector<std::vector<double>> offsets;  // per such column: 0, then the turns it needs
    for (std::size_t i = 0; i < d; ++i)
    {
        if (!metric.wraps(i))
            continue;
        std::vector<double> o{0.0};
        if (q[i] - radius < -kPi)
            o.push_back(kTwoPi);
        if (q[i] + radius > kPi)
            o.push_back(-kTwoPi);
        if (o.size() > 1)
        {
            cols.push_back(i);
            offsets.push_back(std::move(o));
        }
    }
    // Every combination of offsets but all zero (q itself, done above): an odometer.
    std::vector<std::size_t> digit(cols.size(), 0);
    std::vector<double> image(q, q + d);
    while (true)
    {
        std::size_t k = 0;
        for (; k < cols.size() && ++digit[k] == offsets[k].size(); ++k)
        {
            digit[k] = 0;
            image[cols[k]] = q[cols[k]];
        }
        if (k == cols.size())
            return;
        image[cols[k]] = q[cols[k]] + offsets[k][digit[k]];
        f(image.data());
    }
}
}  // namespace

std::vector<Neighbor> NearestNeighbors::withinRadius(const Roadmap &g, const double *q, double radius) const
{
    std::vector<Neighbor> out;
    const std::size_t d = lower_.size();
    const std::uint8_t *wraps = g.metric().flags();
    auto consider = [&](VertexId v)
    {
        double s;
        if (l1DistanceAtMost(g.state(v), q, d, radius, s, wraps))
            out.push_back({s, v});
    };
    switch (active_)
    {
        case NearestBackend::Grid:
            forEachImage(g.metric(), q, radius, [&](const double *p) { gridCandidates(p, radius, consider); });
            break;
        case NearestBackend::KdTree:
        case NearestBackend::KdTreeDynamic:
        {
            std::vector<VertexId> candidates;
            forEachImage(g.metric(), q, radius,
                         [&](const double *p) { kd_->within(g.states().data(), p, slack(radius), candidates); });
            for (VertexId v : candidates)
                consider(v);
            break;
        }
        default:
            for (VertexId v = 0; v < count_; ++v)
                consider(v);
            break;
    }
    std::sort(out.begin(), out.end());
    if (wraps)  // a vertex near two images of q was found twice, with the same (distance, id)
        out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<Neighbor> withinRadiusAmong(const Roadmap &g, const std::vector<Neighbor> &around, const double *p,
                                        double radius)
{
    std::vector<Neighbor> out;
    const std::size_t d = g.dimension();
    const std::uint8_t *wraps = g.metric().flags();
    double s;
    for (const Neighbor &nb : around)  // the sum withinRadius's candidates get, in the same order
        if (l1DistanceAtMost(g.state(nb.id), p, d, radius, s, wraps))
            out.push_back({s, nb.id});
    std::sort(out.begin(), out.end());
    return out;
}

template <typename F>
void NearestNeighbors::gridCandidates(const double *q, double radius, F &&consider) const
{
    const std::size_t d = lower_.size();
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

std::vector<Neighbor> NearestNeighbors::nearestK(const Roadmap &g, const double *q, std::size_t k) const
{
    const std::size_t d = lower_.size();
    const std::uint8_t *wraps = g.metric().flags();
    std::vector<Neighbor> all;
    if (active_ == NearestBackend::KdTree || active_ == NearestBackend::KdTreeDynamic)
    {
        std::vector<VertexId> candidates;
        kd_->nearest(g.states().data(), q, k, kRelSlack, slackAbs_, candidates);
        all.reserve(candidates.size());
        for (VertexId v : candidates)
            all.push_back({l1Distance(g.state(v), q, d, wraps), v});
        if (wraps && k > 0 && !all.empty())
        {
            // The plain k nearest are k vertices within R (their largest torus distance) of q on
            // the torus too, so the torus k nearest are among those within R: ask for them.
            const std::size_t kk = std::min(k, all.size());
            std::nth_element(all.begin(), all.begin() + static_cast<long>(kk - 1), all.end());
            std::vector<Neighbor> within = withinRadius(g, q, all[kk - 1].distance);
            within.resize(std::min(within.size(), k));
            return within;
        }
    }
    else
    {
        // The grid has no k-nearest search of its own: both scan (ids in order), keeping the k
        // smallest (distance, id) in a max-heap; a point is abandoned once it is beyond the k-th.
        k = std::min(k, count_);
        if (k == 0)
            return all;
        all.reserve(k);
        for (VertexId v = 0; v < count_; ++v)
        {
            double s;
            if (all.size() < k)
            {
                all.push_back({l1Distance(g.state(v), q, d, wraps), v});
                std::push_heap(all.begin(), all.end());
            }
            else if (l1DistanceAtMost(g.state(v), q, d, all.front().distance, s, wraps) && Neighbor{s, v} < all.front())
            {
                std::pop_heap(all.begin(), all.end());
                all.back() = {s, v};
                std::push_heap(all.begin(), all.end());
            }
        }
        std::sort(all.begin(), all.end());
        return all;
    }
    k = std::min(k, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<long>(k), all.end());
    all.resize(k);
    return all;
}
}  // namespace bolt
