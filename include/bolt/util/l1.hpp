#pragma once
// The L1 (joint-space) distance, the one metric of Bolt: the plain sum of |a_i - b_i| in index
// order. Every distance a roadmap depends on (edge weights, Delta neighbourhoods, the A*
// heuristic, path lengths) is this sum, bit for bit, so roadmap content hashes do not depend on
// which module computed it; |a_i - b_i| == |b_i - a_i| exactly, so it is symmetric too.
#include <cmath>
#include <cstddef>

namespace bolt
{
inline double l1Distance(const double *a, const double *b, std::size_t d)
{
    double s = 0.0;
    for (std::size_t i = 0; i < d; ++i)
        s += std::fabs(a[i] - b[i]);
    return s;
}

/// The same sum, abandoned once a partial sum exceeds `bound` (looked at every 4 terms; the terms
/// are >= 0, so partial sums never decrease). When it returns true, s <= bound is the full sum,
/// bit for bit as l1Distance; when false, the distance is above bound.
inline bool l1DistanceAtMost(const double *a, const double *b, std::size_t d, double bound, double &s)
{
    s = 0.0;
    std::size_t i = 0;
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
}  // namespace bolt
