#pragma once
// Private to omplbridge: the coordinates of a real vector state, and seconds since a time point
// (the stage timings), for the planner, its stages and the baselines.
#include <chrono>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace bolt::detail
{
inline double *valuesOf(ompl::base::State *s)
{
    return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}
inline const double *valuesOf(const ompl::base::State *s)
{
    return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace bolt::detail
