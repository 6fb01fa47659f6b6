#pragma once
// The one path shortcutter of Bolt, used by the builder's smoothed-path check, `bolt query`, the
// composite planner and the Bolt planner. A path is a list of states joined by straight motions
// (linear interpolation, the shorter way round on continuous joints; the metric's L1 lengths).
//
// 1. Greedy: from each kept state, jump to the farthest later state it can see (checked from the
//    end backwards). Deterministic and never longer than the input (triangle inequality). This
//    is all the builder uses (`rounds` = 0), so roadmaps do not depend on random numbers here.
// 2. With `rounds` > 0, random shortcuts between points inside segments, seeded (Rng(seed,
//    stream)): two points of the path at most `rangeRatio` of its length apart along it, kept
//    when the straight motion between them is valid and shorter than the path between them (and
//    the pieces of the two segments they cut are valid motions too: a discretized check of part
//    of a valid motion may see what the whole motion's check stepped over).
//    The greedy pass only removes vertices; these cut corners (OMPL's PathSimplifier::
//    shortcutPath does the same; Geraerts & Overmars, "Creating high-quality paths for motion
//    planning", IJRR 2007, call it partial shortcut). `rounds` x max(8, the path's state
//    count) attempts; only an attempt that would shorten the path checks a motion.
// 3. Then the greedy pass once more (when step 2 changed the path).
//
// With `betweenValid` (the caller knows every input state valid): every motion between two
// states the path already holds, and the pieces beside a partial shortcut whose ends its own
// check has just shown valid, go through it (CSpace::checkMotionBetweenValid: the ends are not
// checked again); only the shortcut's own motion between two new points is checked in full.
// The same answers, so the same path.
//
// The same input, options and checker give the same path.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "bolt/util/l1.hpp"

namespace bolt
{
class CSpace;

using Path = std::vector<std::vector<double>>;
/// True when the straight motion a -> b is valid (both states included).
using MotionCheck = std::function<bool(const double *, const double *)>;

struct ShortcutOptions
{
    std::size_t rounds = 0;    ///< random partial shortcuts: 0 = the greedy pass alone
    double rangeRatio = 0.33;  ///< the farthest two points of one attempt are apart, a fraction of the length
    std::uint64_t seed = 0, stream = 0;
};

/// Shortcuts `path` (see above). Keeps the first and last state; returns an empty path when two
/// consecutive input states cannot be joined.
Path shortcutPath(const L1Metric &metric, const MotionCheck &motion, const Path &path,
                  const ShortcutOptions &options = {});
Path shortcutPath(const L1Metric &metric, const MotionCheck &motion, const MotionCheck &betweenValid, const Path &path,
                  const ShortcutOptions &options = {});
/// The same with the space's checkMotion.
Path shortcutPath(const CSpace &space, const Path &path, const ShortcutOptions &options = {});
/// The path's L1 length (plain; with a metric, the metric's).
double pathLength(const Path &path);
double pathLength(const L1Metric &metric, const Path &path);
double pathLength(const CSpace &space, const Path &path);
}  // namespace bolt
