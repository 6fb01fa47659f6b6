// Continuous joints (circle columns, bolt/util/l1.hpp): the metric, the interpolation, the
// space's sampling, the lattice round the circle, the roadmap's A*, and the shortcutter
// (nearest neighbours across the seam: test_nearest.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/lattice/lattice.hpp"
#include "bolt/space/cspace.hpp"
#include "bolt/space/shortcut.hpp"
#include "bolt/util/l1.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

namespace
{
/// The torus L1 distance written out independently: per column the smaller of |a-b| and
/// 2 pi - |a-b| on circle columns.
double torus(const double *a, const double *b, const std::vector<std::uint8_t> &w, std::size_t d)
{
    double s = 0;
    for (std::size_t i = 0; i < d; ++i)
    {
        const double t = std::fabs(a[i] - b[i]);
        s += (!w.empty() && w[i]) ? std::min(t, kTwoPi - t) : t;
    }
    return s;
}

class FreeSpace : public CSpace
{
public:
    using CSpace::CSpace;
    bool isValid(const double *q) const override { return inBounds(q); }
    bool checkMotion(const double *a, const double *b) const override { return isValid(a) && isValid(b); }
};

std::vector<double> box(std::size_t d, double v)
{
    return std::vector<double>(d, v);
}
}  // namespace

TEST(ContinuousMetric, ShorterArcSymmetricAndPlainWithoutFlags)
{
    const L1Metric m(3, {1, 0, 1});
    const double a[3] = {3.0, 3.0, -kPi}, b[3] = {-3.0, -3.0, kPi};
    EXPECT_NEAR(m.distance(a, b), (kTwoPi - 6.0) + 6.0 + 0.0, 1e-15);
    EXPECT_EQ(m.distance(a, b), m.distance(b, a));  // exactly symmetric
    EXPECT_EQ(L1Metric(3).distance(a, b), l1Distance(a, b, 3));
    EXPECT_FALSE(L1Metric(3, {0, 0, 0}).anyWraps());  // all zero is no flag
    EXPECT_THROW(L1Metric(3, {1, 0}), std::invalid_argument);

    // distanceAtMost gives the full sum bit for bit, and abandons only above the bound.
    Rng rng(4, 0);
    const L1Metric m7(7, {1, 0, 1, 1, 0, 0, 1});
    double p[7], q[7];
    for (int k = 0; k < 2000; ++k)
    {
        for (int i = 0; i < 7; ++i)
        {
            p[i] = rng.uniform(-kPi, kPi);
            q[i] = rng.uniform(-kPi, kPi);
        }
        const double full = m7.distance(p, q);
        EXPECT_NEAR(full, torus(p, q, m7.wrapFlags(), 7), 1e-12);
        double s = 0;
        const double bound = rng.uniform(0, 12);
        if (m7.distanceAtMost(p, q, bound, s))
            EXPECT_EQ(s, full);
        else
            EXPECT_GT(full, bound);
    }
}

TEST(ContinuousMetric, InterpolationGoesTheShortWayAndStaysInBounds)
{
    const L1Metric m(2, {1, 0});
    const double a[2] = {3.0, 3.0}, b[2] = {-3.0, -3.0};
    double q[2];
    m.interpolate(a, b, 0.5, q);
    EXPECT_NEAR(std::fabs(q[0]), kPi, 1e-12);  // through pi, not through 0
    EXPECT_NEAR(q[1], 0.0, 1e-15);             // the plain column goes straight
    for (double s = 0; s <= 1.0; s += 0.05)
    {
        m.interpolate(a, b, s, q);
        EXPECT_LE(std::fabs(q[0]), kPi) << s;
        // Along the motion, distances add up: the point is on a shortest path.
        EXPECT_NEAR(m.distance(a, q) + m.distance(q, b), m.distance(a, b), 1e-12) << s;
    }
    m.interpolate(a, b, 1.0, q);
    EXPECT_NEAR(m.distance(q, b), 0.0, 1e-12);
    EXPECT_EQ(wrapAngle(3 * kPi), std::remainder(3 * kPi, kTwoPi));
    EXPECT_EQ(wrapAngle(1.0), 1.0);
}

TEST(ContinuousSpace, BoundsCheckedAndBallSamplesWrap)
{
    EXPECT_THROW(FreeSpace(box(2, -3), box(2, 3), {1, 0}), std::invalid_argument);  // not [-pi, pi]
    EXPECT_THROW(FreeSpace(box(2, -kPi), box(2, kPi), {1}), std::invalid_argument);
    const FreeSpace s(box(2, -kPi), box(2, kPi), {1, 0});
    Rng rng(9, 0);
    const double c[2] = {3.1, 0.0};
    double out[2];
    int across = 0;
    for (int k = 0; k < 500; ++k)
    {
        ASSERT_TRUE(s.sampleL1Ball(rng, c, 0.5, out));
        EXPECT_TRUE(s.inBounds(out));
        EXPECT_LE(s.distance(c, out), 0.5 + 1e-12);
        across += out[0] < 0;
    }
    EXPECT_GT(across, 50);  // wrapped to the other end instead of refused
}

TEST(ContinuousLattice, PointsSpreadEvenlyRoundTheCircle)
{
    const std::vector<double> lo = box(2, -kPi), hi = box(2, kPi);
    const Lattice plain(lo, hi, {1.0, 1.0});
    const Lattice circ(lo, hi, {1.0, 1.0}, {}, {1, 0});
    EXPECT_EQ(plain.counts()[0], 7u);  // floor(2 pi / 1) + 1
    EXPECT_EQ(circ.counts()[0], 7u);   // ceil(2 pi / 1)
    EXPECT_EQ(circ.counts()[1], 7u);
    EXPECT_NEAR(circ.spacing()[0], kTwoPi / 7, 1e-15);
    EXPECT_EQ(circ.spacing()[1], 1.0);
    // First and last point are one spacing apart across the seam, never on both -pi and pi.
    const double first = circ.origin()[0], last = first + 6 * circ.spacing()[0];
    EXPECT_NEAR(first, -kPi + 0.5 * kTwoPi / 7, 1e-12);
    EXPECT_NEAR(kTwoPi - (last - first), circ.spacing()[0], 1e-12);
    // 2 pi / spacing an integer: n points, not n + 1 with -pi and pi both.
    const Lattice exact(lo, hi, {kTwoPi / 4, 1.0}, {}, {1, 0});
    EXPECT_EQ(exact.counts()[0], 4u);
    EXPECT_THROW(Lattice(lo, hi, {1.0, 1.0}, {}, {1}), std::invalid_argument);
}

TEST(ContinuousRoadmap, WeightsAndShortestPathsWrap)
{
    Roadmap g(L1Metric(1, {1}));
    const double p[5][1] = {{3.0}, {-3.0}, {1.0}, {-1.0}, {0.0}};
    for (const auto &x : p)
        g.addVertex(x, VertexType::Coverage);
    ASSERT_TRUE(g.addEdge(0, 1));  // across the seam: 2 pi - 6
    g.addEdge(0, 2);
    g.addEdge(2, 4);
    g.addEdge(4, 3);
    g.addEdge(3, 1);
    EXPECT_NEAR(g.distance(0, 1), kTwoPi - 6.0, 1e-15);
    const PathResult r = g.shortestPath(2, 3);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.vertices, (std::vector<VertexId>{2, 4, 3}));
    const PathResult s = g.shortestPath(0, 3);
    ASSERT_TRUE(s.found);
    EXPECT_EQ(s.vertices, (std::vector<VertexId>{0, 1, 3}));  // 0.283 + 2.0 beats 2 + 1 + 1
    EXPECT_NEAR(s.length, kTwoPi - 6.0 + 2.0, 1e-12);
}

TEST(ContinuousShortcut, CutsAcrossTheSeam)
{
    const L1Metric m(1, {1});
    // The long way from 3 to -3 through 0; free space: the shortcut goes straight across pi.
    const Path in = {{3.0}, {1.0}, {0.0}, {-1.0}, {-3.0}};
    const Path out = shortcutPath(
        m, [](const double *, const double *) { return true; }, in);
    EXPECT_EQ(out, (Path{{3.0}, {-3.0}}));
    EXPECT_NEAR(pathLength(m, out), kTwoPi - 6.0, 1e-12);
    EXPECT_NEAR(pathLength(m, in), 6.0, 1e-12);
    EXPECT_NEAR(pathLength(in), 6.0, 1e-12);
}
