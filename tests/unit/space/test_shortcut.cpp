#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bolt/space/shortcut.hpp"

using namespace bolt;

namespace
{
/// 2-D free plane with the open box (x0, x1) x (y0, y1) as the obstacle; motions sampled every 1e-3.
struct Box
{
    double x0, x1, y0, y1;
    bool valid(const double *q) const { return !(q[0] > x0 && q[0] < x1 && q[1] > y0 && q[1] < y1); }
    bool motion(const double *a, const double *b) const
    {
        const double len = std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]);
        const int steps = std::max(1, static_cast<int>(std::ceil(len / 1e-3)));
        for (int i = 0; i <= steps; ++i)
        {
            const double s = static_cast<double>(i) / steps,
                         q[2] = {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
            if (!valid(q))
                return false;
        }
        return true;
    }
    MotionCheck check() const
    {
        return [this](const double *a, const double *b) { return motion(a, b); };
    }
};

void expectValid(const Box &box, const Path &p)
{
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        EXPECT_TRUE(box.motion(p[i].data(), p[i + 1].data())) << "segment " << i;
}
}  // namespace

TEST(Shortcut, GreedyDropsVerticesItCanSeePastAndKeepsTheEnds)
{
    const Box box{0.5, 1.5, -1, 1.5};
    // around the box: up, across, down, with redundant states on the way
    const Path in{{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {2, 1}, {2, 0}};
    const Path out = shortcutPath(L1Metric(2), box.check(), in);
    ASSERT_GE(out.size(), 3u);
    EXPECT_EQ(out.front(), in.front());
    EXPECT_EQ(out.back(), in.back());
    expectValid(box, out);
    EXPECT_LE(pathLength(out), pathLength(in) + 1e-12);
    EXPECT_LT(out.size(), in.size());
    // no obstacle: the straight motion
    const Box none{10, 11, 10, 11};
    EXPECT_EQ(shortcutPath(L1Metric(2), none.check(), in), (Path{{0, 0}, {2, 0}}));
}

TEST(Shortcut, ABrokenInputGivesNoPath)
{
    const Box box{0.5, 1.5, -1, 1.5};
    const Path in{{0, 0}, {0, 2}, {2, 0.5}, {2, 0}};  // (0,2) -> (2,0.5) crosses the box
    EXPECT_TRUE(shortcutPath(L1Metric(2), box.check(), in).empty());
}

TEST(Shortcut, PartialShortcutsCutCornersTheGreedyPassCannot)
{
    // The box blocks every vertex-to-vertex shortcut of the detour, so the greedy pass keeps its
    // four states (length 8); straight motions above the box between points inside the first and
    // last segments are valid and shorter. The L1 optimum is 1.5 + 2 + 1.5 = 5; with the default
    // range (a third of the length) a cut must span the 2 across, so it rarely gets one here.
    const Box box{0.5, 1.5, -1, 1.5};
    const Path in{{0, 0}, {0, 3}, {2, 3}, {2, 0}};
    const Path greedy = shortcutPath(L1Metric(2), box.check(), in);
    EXPECT_EQ(greedy, in);
    ShortcutOptions o;
    o.rounds = 10;
    o.seed = 7;
    for (double range : {0.33, 1.0})
    {
        o.rangeRatio = range;
        const Path cut = shortcutPath(L1Metric(2), box.check(), in, o);
        expectValid(box, cut);
        EXPECT_EQ(cut.front(), in.front());
        EXPECT_EQ(cut.back(), in.back());
        EXPECT_LE(pathLength(cut), pathLength(in)) << "range " << range;
        if (range > 0.5)
        {
            EXPECT_LT(pathLength(cut), 5.3);
        }
        EXPECT_GE(pathLength(cut), 5 - 1e-9);
    }
}

TEST(Shortcut, TheSameSeedGivesTheSamePath)
{
    const Box box{0.5, 1.5, -1, 1.5};
    const Path in{{0, 0}, {0, 3}, {2, 3}, {2, 0}};
    ShortcutOptions o;
    o.rounds = 3;
    bool differ = false;
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        o.seed = seed;
        const Path a = shortcutPath(L1Metric(2), box.check(), in, o);
        EXPECT_EQ(a, shortcutPath(L1Metric(2), box.check(), in, o)) << "seed " << seed;
        o.seed = seed + 100;
        differ = differ || a != shortcutPath(L1Metric(2), box.check(), in, o);
    }
    EXPECT_TRUE(differ) << "the seed is not used";
}

TEST(Shortcut, OnlyAShortcutsOwnMotionIsCheckedInFullGivenValidStates)
{
    // With betweenValid, every motion whose two ends are input states or ends of a passed full
    // check goes through it; the full check sees only the shortcuts' own new points. Same path.
    const Box box{0.5, 1.5, -1, 1.5};
    const Path in{{0, 0}, {0, 1}, {0, 3}, {1, 3}, {2, 3}, {2, 0}};
    std::vector<std::vector<double>> known(in.begin(), in.end());
    auto isKnown = [&](const double *q)
    { return std::any_of(known.begin(), known.end(), [&](const auto &k) { return k[0] == q[0] && k[1] == q[1]; }); };
    std::size_t full = 0, between = 0;
    const MotionCheck fullCheck = [&](const double *a, const double *b)
    {
        ++full;
        const bool ok = box.motion(a, b);
        if (ok)
        {
            known.push_back({a[0], a[1]});
            known.push_back({b[0], b[1]});
        }
        return ok;
    };
    const MotionCheck betweenCheck = [&](const double *a, const double *b)
    {
        ++between;
        EXPECT_TRUE(isKnown(a) && isKnown(b));
        return box.motion(a, b);
    };
    ShortcutOptions o;
    o.rounds = 10;
    o.rangeRatio = 1.0;
    o.seed = 7;
    const Path with = shortcutPath(L1Metric(2), fullCheck, betweenCheck, in, o);
    EXPECT_EQ(with, shortcutPath(L1Metric(2), box.check(), in, o));
    EXPECT_LT(pathLength(with), pathLength(in));
    EXPECT_GT(full, 0u);
    EXPECT_GT(between, 0u);
    // Without it, the one check does everything.
    full = between = 0;
    shortcutPath(L1Metric(2), fullCheck, MotionCheck{}, in, o);
    EXPECT_EQ(between, 0u);
    EXPECT_GT(full, 0u);
}

TEST(Shortcut, NoMotionIsCheckedAgainOnceItPassed)
{
    // The second greedy pass runs on a path whose every segment passed a check in this call (the
    // first pass's jumps, the shortcuts and their pieces): it checks only jumps over states.
    // Every (a, b) that passes is counted; none may pass twice. Same path as the plain call.
    const Box box{0.5, 1.5, -1, 1.5};
    const Path in{{0, 0}, {0, 1}, {0, 3}, {1, 3}, {2, 3}, {2, 0}};
    std::vector<std::vector<double>> passed;
    std::size_t again = 0;
    const MotionCheck counting = [&](const double *a, const double *b)
    {
        const bool ok = box.motion(a, b);
        const std::vector<double> key{a[0], a[1], b[0], b[1]};
        if (ok)
        {
            again += static_cast<std::size_t>(std::count(passed.begin(), passed.end(), key));
            passed.push_back(key);
        }
        return ok;
    };
    ShortcutOptions o;
    o.rangeRatio = 1.0;
    bool cut = false;
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        o.rounds = 3;
        o.seed = seed;
        passed.clear();
        const Path p = shortcutPath(L1Metric(2), counting, in, o);
        EXPECT_EQ(p, shortcutPath(L1Metric(2), box.check(), in, o)) << "seed " << seed;
        expectValid(box, p);
        cut = cut || pathLength(p) < 7.999;
    }
    EXPECT_TRUE(cut) << "no seed cut a corner: the second pass never ran";
    EXPECT_EQ(again, 0u);
}
