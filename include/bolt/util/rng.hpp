#pragma once
// Seeded random streams. Every stream is derived from (seed, stream id) only, so sample k of a
// build is the same whatever the thread count or the order work is scheduled in (STYLE.md 5).
// The generator is xoshiro256** seeded by splitmix64; uniform doubles use the top 53 bits,
// so results are identical on every platform (no std:: distributions, whose output is
// implementation-defined).
#include <cstdint>

namespace bolt
{
/// splitmix64 step: also used to mix seeds and ids.
std::uint64_t splitmix64(std::uint64_t &state);
/// A hash of two 64-bit words, for deriving stream seeds.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

class Rng
{
public:
    /// The stream `stream` of the family `seed`.
    Rng(std::uint64_t seed, std::uint64_t stream);
    std::uint64_t next();
    /// Uniform in [0, 1).
    double uniform01();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    /// Exponential with rate 1 (for sampling in L1 balls).
    double exponential();
    /// Uniform integer in [0, n), n > 0.
    std::uint64_t below(std::uint64_t n);

private:
    std::uint64_t s_[4];
};
}  // namespace bolt
