#pragma once
// Seeded random streams. Every stream is derived from (seed, stream id) only, so sample k of a
// build is the same whatever the thread count or the order work is scheduled in (STYLE.md 5).
// The generator is xoshiro256** seeded by splitmix64; uniform doubles use the top 53 bits,
// so results are identical on every platform (no std:: distributions, whose output is
// implementation-defined).
#include <array>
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

    /// The generator's state, to continue the stream elsewhere (another rank): fromState(state())
    /// draws what this one would.
    std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
    static Rng fromState(const std::array<std::uint64_t, 4> &s)
    {
        Rng r(0, 0);
        for (int i = 0; i < 4; ++i)
            r.s_[i] = s[static_cast<std::size_t>(i)];
        return r;
    }

private:
    std::uint64_t s_[4];
};
}  // namespace bolt
