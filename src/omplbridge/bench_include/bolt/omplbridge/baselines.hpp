#pragma once
// The from-scratch baselines of the benchmarks and of `bolt verify`, on OMPL itself: not part of
// the installed API (their header is on the build tree's include path only, like GnatIndex's).
// OMPL headers stay in the .cpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/space/shortcut.hpp"

namespace bolt
{
/// The from-scratch baseline of the benchmarks: OMPL's RRTConnect with its default settings
/// (range 0.2 x the space's maximum extent), a fresh planner per query, on the same
/// SpaceInformation as the Bolt planner (bolt::makeSpaceInformation), then the same
/// PathSimplifier steps (reduceVertices, shortcutPath, reduceVertices). stats.totalSeconds covers solve() and the
/// simplification, not the planner's construction and setup(). Not thread-safe.
class RrtConnectBaseline
{
public:
    explicit RrtConnectBaseline(const CSpace &space);
    ~RrtConnectBaseline();
    RrtConnectBaseline(const RrtConnectBaseline &) = delete;
    RrtConnectBaseline &operator=(const RrtConnectBaseline &) = delete;
    PlanResult plan(const std::vector<double> &start, const std::vector<double> &goal, double seconds,
                    bool simplify = true);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// OMPL's PathSimplifier (reduceVertices, shortcutPath, reduceVertices: the steps the Bolt
/// planner used before it had its own shortcutter) on the same SpaceInformation as the Bolt
/// planner, both made once (as the planner kept one simplifier): the baseline of
/// tools/bench_shortcut. Not thread-safe.
class OmplSimplifierBaseline
{
public:
    explicit OmplSimplifierBaseline(const CSpace &space);
    ~OmplSimplifierBaseline();
    OmplSimplifierBaseline(const OmplSimplifierBaseline &) = delete;
    OmplSimplifierBaseline &operator=(const OmplSimplifierBaseline &) = delete;
    /// The simplified path, the simplifier's RNG seeded with `seed` first.
    Path simplify(const Path &path, std::uint32_t seed);
    /// Motion checks through the same SpaceInformation (si->checkMotion, as the Bolt planner's).
    MotionCheck motionCheck();
    /// The same SpaceInformation's CSpaceMotionValidator::checkMotionBetweenValid (both ends known valid).
    MotionCheck motionCheckBetweenValid();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
