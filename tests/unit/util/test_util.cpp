#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "bolt/util/hash.hpp"
#include "bolt/util/rng.hpp"
#include "bolt/util/status.hpp"

using namespace bolt;

TEST(Rng, SameSeedAndStreamGiveTheSameSequence)
{
    Rng a(42, 7), b(42, 7), c(42, 8), d(43, 7);
    bool differsC = false, differsD = false;
    for (int i = 0; i < 100; ++i)
    {
        const auto x = a.next();
        EXPECT_EQ(x, b.next());
        differsC |= x != c.next();
        differsD |= x != d.next();
    }
    EXPECT_TRUE(differsC);
    EXPECT_TRUE(differsD);
}

TEST(Rng, UniformIsInRangeAndCoversIt)
{
    Rng r(1, 0);
    double lo = 1, hi = 0, sum = 0;
    for (int i = 0; i < 100000; ++i)
    {
        const double u = r.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        sum += u;
    }
    EXPECT_LT(lo, 1e-3);
    EXPECT_GT(hi, 1 - 1e-3);
    EXPECT_NEAR(sum / 100000, 0.5, 0.01);
    std::set<std::uint64_t> seen;
    for (int i = 0; i < 1000; ++i)
    {
        const auto k = r.below(10);
        ASSERT_LT(k, 10u);
        seen.insert(k);
    }
    EXPECT_EQ(seen.size(), 10u);
}

TEST(Hash, Fnv1aKnownValues)
{
    Fnv1a empty;
    EXPECT_EQ(empty.hex(), "cbf29ce484222325");
    Fnv1a a;
    a.update("a", 1);
    EXPECT_EQ(a.hex(), "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
}

TEST(Hash, HashBitsSeesEveryBitAndContinues)
{
    const double a[3] = {1.0, -2.5, 3.25};
    double b[3] = {1.0, -2.5, 3.25};
    EXPECT_EQ(hashBits(a, 3), hashBits(b, 3));
    EXPECT_EQ(hashBits(a, 3), hashBits(a + 1, 2, hashBits(a, 1)));  // continued over parts
    EXPECT_NE(hashBits(a, 3), hashBits(a, 2));
    std::uint64_t bits;
    std::memcpy(&bits, &b[1], sizeof bits);
    for (int k = 0; k < 64; ++k)  // any one bit flipped changes it
    {
        const std::uint64_t flipped = bits ^ (std::uint64_t{1} << k);
        std::memcpy(&b[1], &flipped, sizeof flipped);
        EXPECT_NE(hashBits(a, 3), hashBits(b, 3)) << "bit " << k;
    }
    const double zero = 0.0, negativeZero = -0.0;  // equal values, different bits
    EXPECT_NE(hashBits(&zero, 1), hashBits(&negativeZero, 1));
}

TEST(Status, OneLineNamesFileAndField)
{
    const auto s = Status::error("job.yaml", "space.clearance", "must be positive");
    EXPECT_FALSE(s.isOk());
    EXPECT_EQ(s.toString(), "job.yaml: space.clearance: must be positive");
    EXPECT_TRUE(Status::ok().isOk());
}

TEST(Status, StaysOneLineWhateverTheInputHeld)
{
    // A YAML key with a newline, a tab and a NUL-like control byte quoted back from a file.
    const auto s = Status::error("a\nb.yaml", std::string("key\nnext\x01"), "bad\r\tvalue");
    EXPECT_EQ(s.toString(), "a\\nb.yaml: key\\nnext\\x01: bad\\r value");
    const auto big = Status::error("f", "k", std::string(100000, 'x'));
    EXPECT_EQ(big.toString().size(), 2000u);
    EXPECT_EQ(big.toString().substr(1997), "...");
}
