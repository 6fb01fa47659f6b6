#include "bolt/space/shortcut.hpp"

#include <algorithm>

#include "bolt/space/cspace.hpp"
#include "bolt/util/l1.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
namespace
{
/// Attempts per round on a path of fewer states.
constexpr std::size_t kMinAttempts = 8;

/// `segmentsChecked`: every motion path[i] -> path[i + 1] is known to pass `motion` (it did in
/// this shortcutter, in this direction), so it is not checked again.
Path greedy(const MotionCheck &motion, const Path &path, bool segmentsChecked = false)
{
    if (path.size() < 3)
        return path;
    Path out{path.front()};
    std::size_t i = 0;
    while (i + 1 < path.size())
    {
        std::size_t j = path.size() - 1;
        while (j > i + 1 && !motion(path[i].data(), path[j].data()))
            --j;
        if (j == i + 1 && !segmentsChecked && !motion(path[i].data(), path[j].data()))
            return {};  // the input itself is broken here
        out.push_back(path[j]);
        i = j;
    }
    return out;
}

/// The point at arc length t of `path` (cumulative lengths `at`): segment index and the point.
std::size_t pointAt(const L1Metric &metric, const Path &path, const std::vector<double> &at, double t,
                    std::vector<double> &out)
{
    std::size_t k = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), t) - at.begin());
    k = std::min(std::max<std::size_t>(k, 1), at.size() - 1) - 1;  // segment k: path[k] -> path[k + 1]
    const double len = at[k + 1] - at[k];
    const double s = len > 0 ? std::clamp((t - at[k]) / len, 0.0, 1.0) : 0.0;
    out.resize(path[k].size());
    metric.interpolate(path[k].data(), path[k + 1].data(), s, out.data());
    return k;
}
}  // namespace

double pathLength(const Path &path)
{
    return path.empty() ? 0.0 : pathLength(L1Metric(path.front().size()), path);
}

double pathLength(const L1Metric &metric, const Path &path)
{
    double len = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        len += metric.distance(path[i].data(), path[i + 1].data());
    return len;
}

double pathLength(const CSpace &space, const Path &path)
{
    return pathLength(space.metric(), path);
}

Path shortcutPath(const L1Metric &metric, const MotionCheck &motion, const Path &path, const ShortcutOptions &options)
{
    return shortcutPath(metric, motion, motion, path, options);
}

Path shortcutPath(const L1Metric &metric, const MotionCheck &motion, const MotionCheck &betweenValid, const Path &path,
                  const ShortcutOptions &options)
{
    const MotionCheck &known = betweenValid ? betweenValid : motion;
    Path p = greedy(known, path);
    if (options.rounds == 0 || p.size() < 3)
        return p;
    Rng rng(options.seed, options.stream);
    std::vector<double> at, a, b;
    const std::size_t limit = options.rounds * std::max<std::size_t>(p.size(), kMinAttempts);
    bool cut = false;
    auto arcLengths = [&]
    {
        at.assign(1, 0.0);
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
            at.push_back(at.back() + metric.distance(p[i].data(), p[i + 1].data()));
    };
    arcLengths();
    for (std::size_t attempt = 0; attempt < limit && p.size() >= 3; ++attempt)
    {
        const double total = at.back();
        const double range = options.rangeRatio * total;
        double t1 = rng.uniform(0, total);
        double t2 = rng.uniform(std::max(0.0, t1 - range), std::min(total, t1 + range));
        if (t2 < t1)
            std::swap(t1, t2);
        const std::size_t k1 = pointAt(metric, p, at, t1, a), k2 = pointAt(metric, p, at, t2, b);
        // Points on one segment, or on two neighbouring ones around a vertex: nothing to cut
        // (the greedy pass owns vertex removal). Keep only a real corner cut.
        if (k2 <= k1)
            continue;
        const double along = (at[k1 + 1] - t1) + (at[k2] - at[k1 + 1]) + (t2 - at[k2]);
        const double straight = metric.distance(a.data(), b.data());
        if (!(straight < along * (1 - 1e-9)) || !motion(a.data(), b.data()))
            continue;
        // The pieces of the two cut segments are checked too: a motion check is discretized, and
        // a part of a valid motion is not checked at the same points (in a map, it can graze a
        // corner the whole motion's checks stepped over).
        const bool newA = metric.distance(a.data(), p[k1].data()) > 0;
        const bool newB = metric.distance(b.data(), p[k2 + 1].data()) > 0;
        if ((newA && !known(p[k1].data(), a.data())) || (newB && !known(b.data(), p[k2 + 1].data())))
            continue;
        Path next(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k1 + 1));
        if (newA)
            next.push_back(a);
        if (newB)
            next.push_back(b);
        next.insert(next.end(), p.begin() + static_cast<std::ptrdiff_t>(k2 + 1), p.end());
        p = std::move(next);
        cut = true;
        arcLengths();  // only a cut changes them
    }
    // Unchanged since the first greedy pass: nothing to drop. Else each segment of p passed a
    // check here already, in path order (the first pass's jumps, the shortcuts, their pieces;
    // `known` checks a subset of what `motion` does), so the second pass checks only jumps.
    return cut ? greedy(known, p, true) : p;
}

Path shortcutPath(const CSpace &space, const Path &path, const ShortcutOptions &options)
{
    return shortcutPath(
        space.metric(), [&space](const double *a, const double *b) { return space.checkMotion(a, b); }, path, options);
}
}  // namespace bolt
