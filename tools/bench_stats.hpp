#pragma once
// Summary statistics of the benchmark tools (not part of the library): the q-quantile with linear
// interpolation between the nearest ranks (NaN for no values) and the mean (NaN for none).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bolt::bench
{
inline double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

inline double mean(const std::vector<double> &v)
{
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? NAN : s / static_cast<double>(v.size());
}
}  // namespace bolt::bench
