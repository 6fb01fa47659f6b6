#include "bolt/spanner/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

namespace bolt
{
double l1BallVolume(int d, double r)
{
    double v = 1.0;
    for (int k = 1; k <= d; ++k)
        v *= 2.0 * r / k;
    return v;
}

double coverBalls(double freeVolume, int d, double delta)
{
    return freeVolume / l1BallVolume(d, delta);
}

double latticeBallCount(int d, int r)
{
    auto choose = [](int n, int k)
    {
        double c = 1.0;
        for (int i = 1; i <= k; ++i)
            c = c * (n - k + i) / i;
        return c;
    };
    double n = 0;
    for (int k = 0; k <= std::min(d, r); ++k)
        n += std::pow(2.0, k) * choose(d, k) * choose(r, k);
    return n;
}

double thinnedFraction(const std::vector<double> &spacing, double radius, double maxWork)
{
    const std::size_t d = spacing.size();
    if (!(radius > 0.0) || d == 0)
        return 1.0;
    // A torus of side s > 2 r / spacing on every joint, so that torus distances within the
    // radius are lattice distances; greedy in lattice order over it.
    double steps = 0;
    for (double h : spacing)
        steps = std::max(steps, radius / h);
    const auto minSide = static_cast<long>(std::max(3.0, std::floor(2.0 * steps) + 1.0));
    // The integer offsets k with sum |k_a| spacing_a <= radius that come earlier in lattice order
    // than 0 (lexicographically negative): the only kept points the rule can have seen.
    std::vector<std::vector<long>> offsets;
    std::vector<long> k(d, 0);
    const double minPoints = std::pow(static_cast<double>(minSide), static_cast<double>(d));
    if (minPoints > maxWork)
        return -1.0;
    std::function<bool(std::size_t, double)> enumerate = [&](std::size_t a, double left)
    {
        if (a == d)
        {
            for (std::size_t i = 0; i < d; ++i)
                if (k[i] != 0)
                {
                    if (k[i] < 0)
                        offsets.push_back(k);
                    break;
                }
            return static_cast<double>(offsets.size()) * minPoints <= maxWork;
        }
        const auto m = static_cast<long>(std::floor(left / spacing[a] + 1e-12));
        for (long v = -m; v <= m; ++v)
        {
            k[a] = v;
            if (!enumerate(a + 1, left - static_cast<double>(std::labs(v)) * spacing[a]))
                return false;
        }
        k[a] = 0;
        return true;
    };
    if (!enumerate(0, radius))
        return -1.0;
    // As large a torus as the work allows (the wrap-around disturbs only its last points),
    // at most 4 million points (the early exit at the first kept neighbour makes the real work far less than the
    // bound).
    const double perPoint = static_cast<double>(std::max<std::size_t>(1, offsets.size()));
    const double budget = std::min(4e6, maxWork / perPoint);
    auto side = static_cast<long>(std::floor(std::pow(budget, 1.0 / static_cast<double>(d)) + 1e-9));
    side = std::max(side, minSide);
    const double points = std::pow(static_cast<double>(side), static_cast<double>(d));
    const auto n = static_cast<std::size_t>(points);
    std::vector<long> stride(d, 1);
    for (std::size_t a = d - 1; a-- > 0;)
        stride[a] = stride[a + 1] * side;
    // Offsets as index deltas per wrapped coordinate: apply per axis with wrap-around.
    std::vector<char> kept(n, 0);
    std::vector<long> idx(d, 0);
    std::size_t count = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
        bool free = true;
        for (const auto &off : offsets)
        {
            long q = 0;
            for (std::size_t a = 0; a < d; ++a)
                q += ((idx[a] + off[a] + side) % side) * stride[a];
            if (kept[static_cast<std::size_t>(q)])
            {
                free = false;
                break;
            }
        }
        // on the torus the later points (wrapping round to the start) are also neighbours of
        // the last ones; the greedy order ignores them, as a big lattice's far end would
        if (free)
        {
            kept[p] = 1;
            ++count;
        }
        for (std::size_t a = d; a-- > 0;)
            if (++idx[a] < side)
                break;
            else
                idx[a] = 0;
    }
    return static_cast<double>(count) / points;
}
}  // namespace bolt
