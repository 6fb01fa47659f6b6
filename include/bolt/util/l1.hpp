#pragma once
// The L1 (joint-space) distance, the one metric of Bolt: the plain sum of |a_i - b_i| in index
// order. Every distance a roadmap depends on (edge weights, Delta neighbourhoods, the A*
// heuristic, path lengths) is this sum, bit for bit, so roadmap content hashes do not depend on
// which module computed it; |a_i - b_i| == |b_i - a_i| exactly, so it is symmetric too.
//
// Continuous joints: a column may be flagged as an angle on the circle (a URDF `continuous`
// joint). Its values lie in [-pi, pi] (both ends the same configuration) and its term is the
// shorter arc, min(|a_i - b_i|, 2 pi - |a_i - b_i|): still exactly symmetric, still a metric
// (the L1 metric of the torus), and the same sum as OMPL's compound of SO2StateSpace and
// one-dimensional RealVectorStateSpace components with weight 1. No flags: the plain sum.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bolt
{
/// 2 pi and pi as the circle's columns use them.
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kPi = 3.141592653589793238462643383280;

namespace detail
{
inline double l1Term(double a, double b, bool wraps)
{
    const double t = std::fabs(a - b);
    return wraps && t > kPi ? kTwoPi - t : t;
}
}  // namespace detail

/// The distance; `wraps` (d flags, 1 = circle column) or nullptr for none.
inline double l1Distance(const double *a, const double *b, std::size_t d, const std::uint8_t *wraps = nullptr)
{
    double s = 0.0;
    if (!wraps)
        for (std::size_t i = 0; i < d; ++i)
            s += std::fabs(a[i] - b[i]);
    else
        for (std::size_t i = 0; i < d; ++i)
            s += detail::l1Term(a[i], b[i], wraps[i] != 0);
    return s;
}

/// The same sum, abandoned once a partial sum exceeds `bound` (looked at every 4 terms; the terms
/// are >= 0, so partial sums never decrease). When it returns true, s <= bound is the full sum,
/// bit for bit as l1Distance; when false, the distance is above bound.
inline bool l1DistanceAtMost(const double *a, const double *b, std::size_t d, double bound, double &s,
                             const std::uint8_t *wraps = nullptr)
{
    s = 0.0;
    std::size_t i = 0;
    if (!wraps)
    {
        for (; i + 4 <= d; i += 4)
        {
            s += std::fabs(a[i] - b[i]);
            s += std::fabs(a[i + 1] - b[i + 1]);
            s += std::fabs(a[i + 2] - b[i + 2]);
            s += std::fabs(a[i + 3] - b[i + 3]);
            if (s > bound)
                return false;
        }
        for (; i < d; ++i)
            s += std::fabs(a[i] - b[i]);
        return s <= bound;
    }
    for (; i < d; ++i)
    {
        s += detail::l1Term(a[i], b[i], wraps[i] != 0);
        if ((i & 3) == 3 && s > bound)
            return false;
    }
    return s <= bound;
}

/// The signed step from a to b along column i: b - a, or on a circle column the shorter way
/// round (in [-pi, pi]; pi when both ways are equally long).
inline double l1Step(double a, double b, bool wraps)
{
    double t = b - a;
    if (wraps)
    {
        if (t > kPi)
            t -= kTwoPi;
        else if (t < -kPi)
            t += kTwoPi;
    }
    return t;
}

/// An angle brought back into [-pi, pi] (IEEE remainder by 2 pi: exact; angles inside are kept).
inline double wrapAngle(double x)
{
    return x > kPi || x < -kPi ? std::remainder(x, kTwoPi) : x;
}

/// The metric of one space: its dimension and which columns are circles. Small and copyable;
/// roadmaps, spaces and the shortcutter carry one.
class L1Metric
{
public:
    L1Metric() = default;
    /// `wraps` empty (no circle column) or of size d (else throws std::invalid_argument); all
    /// zero is stored as empty.
    explicit L1Metric(std::size_t dimension, std::vector<std::uint8_t> wraps = {});

    std::size_t dimension() const { return dim_; }
    bool anyWraps() const { return !wraps_.empty(); }
    bool wraps(std::size_t i) const { return !wraps_.empty() && wraps_[i] != 0; }
    /// d flags, or empty.
    const std::vector<std::uint8_t> &wrapFlags() const { return wraps_; }
    /// The flags for l1Distance: nullptr when no column wraps.
    const std::uint8_t *flags() const { return wraps_.empty() ? nullptr : wraps_.data(); }

    double distance(const double *a, const double *b) const { return l1Distance(a, b, dim_, flags()); }
    bool distanceAtMost(const double *a, const double *b, double bound, double &s) const
    {
        return l1DistanceAtMost(a, b, dim_, bound, s, flags());
    }
    /// out = a + s (b - a), the shorter way round on circle columns (results in [-pi, pi]).
    void interpolate(const double *a, const double *b, double s, double *out) const;
    /// Brings circle columns of q back into [-pi, pi].
    void normalize(double *q) const;

    bool operator==(const L1Metric &o) const { return dim_ == o.dim_ && wraps_ == o.wraps_; }
    bool operator!=(const L1Metric &o) const { return !(*this == o); }

private:
    std::size_t dim_ = 0;
    std::vector<std::uint8_t> wraps_;
};

inline L1Metric::L1Metric(std::size_t dimension, std::vector<std::uint8_t> wraps)
    : dim_(dimension), wraps_(std::move(wraps))
{
    if (!wraps_.empty() && wraps_.size() != dim_)
        throw std::invalid_argument("L1Metric: " + std::to_string(wraps_.size()) + " wrap flags for dimension " +
                                    std::to_string(dim_));
    bool any = false;
    for (std::uint8_t &w : wraps_)
    {
        w = w ? 1 : 0;
        any = any || w;
    }
    if (!any)
        wraps_.clear();
}

inline void L1Metric::interpolate(const double *a, const double *b, double s, double *out) const
{
    if (wraps_.empty())
    {
        for (std::size_t i = 0; i < dim_; ++i)
            out[i] = a[i] + s * (b[i] - a[i]);
        return;
    }
    for (std::size_t i = 0; i < dim_; ++i)
        out[i] = wraps_[i] ? wrapAngle(a[i] + s * l1Step(a[i], b[i], true)) : a[i] + s * (b[i] - a[i]);
}

inline void L1Metric::normalize(double *q) const
{
    for (std::size_t i = 0; i < wraps_.size(); ++i)
        if (wraps_[i])
            q[i] = wrapAngle(q[i]);
}
}  // namespace bolt
