#include "bolt/util/rng.hpp"

#include <cmath>

namespace bolt
{
std::uint64_t splitmix64(std::uint64_t &state)
{
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream)
{
    std::uint64_t s = seed ^ 0x6a09e667f3bcc909ULL;
    std::uint64_t a = splitmix64(s);
    std::uint64_t t = stream ^ a;
    return splitmix64(t);
}

Rng::Rng(std::uint64_t seed, std::uint64_t stream)
{
    std::uint64_t s = mixSeed(seed, stream);
    for (auto &w : s_)
        w = splitmix64(s);
}

static inline std::uint64_t rotl(std::uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

std::uint64_t Rng::next()
{
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double Rng::uniform01()
{
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::exponential()
{
    // 1 - u is in (0, 1], so the log is finite.
    return -std::log(1.0 - uniform01());
}

namespace
{
__extension__ typedef unsigned __int128 U128;  // a GCC/Clang extension; __extension__ keeps -Wpedantic quiet
}  // namespace

std::uint64_t Rng::below(std::uint64_t n)
{
    // Lemire's multiply-shift with rejection: unbiased.
    while (true)
    {
        const U128 m = static_cast<U128>(next()) * n;
        const std::uint64_t low = static_cast<std::uint64_t>(m);
        if (low >= n || low >= (0 - n) % n)
            return static_cast<std::uint64_t>(m >> 64);
    }
}
}  // namespace bolt
