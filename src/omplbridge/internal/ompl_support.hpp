#pragma once
// Private to omplbridge: the columns of a state, and seconds since a time point
// (the stage timings), for the planner, its stages and the baselines.
#include <chrono>

#include <vector>

#include "bolt/omplbridge/ompl_space.hpp"

namespace bolt::detail
{
/// The columns of a state of si's space (a SpaceInformationPtr or pointer), and back: a real
/// vector space or the compound joint space (bolt/omplbridge/ompl_space.hpp).
template <typename SI>
void writeColumns(const SI &si, const double *q, ompl::base::State *s)
{
    columnsToState(*si->getStateSpace(), q, s);
}
template <typename SI>
std::vector<double> readColumns(const SI &si, const ompl::base::State *s)
{
    return stateToColumns(*si->getStateSpace(), s);
}

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace bolt::detail
