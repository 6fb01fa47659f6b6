#pragma once
// Seconds as doubles: a monotonic clock for durations and schedules, and Unix time for stamps.
#include <chrono>

namespace bolt
{
inline double monotonicSeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
inline double unixSeconds()
{
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
}  // namespace bolt
