// PrmReference (dense PRM*) on spaces whose L1 geodesics are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bolt/eval/prm_reference.hpp"
#include "bolt/eval/verify.hpp"
#include "bolt/storage/roadmap_file.hpp"

using namespace bolt;

namespace
{
/// The box [0, 1]^d with nothing in it.
class FreeBox : public CSpace
{
public:
    explicit FreeBox(std::size_t d) : CSpace(std::vector<double>(d, 0.0), std::vector<double>(d, 1.0)) {}
    bool isValid(const double *q) const override { return inBounds(q); }
    bool checkMotion(const double *a, const double *b) const override { return isValid(a) && isValid(b); }
};

/// The unit square with a zero-width wall on x = 0.5 from y = 0 up to y = wallTop; motions are
/// checked exactly (a segment is invalid when it crosses or touches the wall).
class WallSquare : public CSpace
{
public:
    explicit WallSquare(double wallTop) : CSpace({0.0, 0.0}, {1.0, 1.0}), top_(wallTop) {}
    bool isValid(const double *q) const override { return inBounds(q) && !onWall(q[0], q[1]); }
    bool checkMotion(const double *a, const double *b) const override
    {
        if (!isValid(a) || !isValid(b))
            return false;
        if ((a[0] - 0.5) * (b[0] - 0.5) > 0)
            return true;  // both on one side
        if (a[0] == b[0])
            return true;  // along x = 0.5, above the wall (both ends valid)
        const double s = (0.5 - a[0]) / (b[0] - a[0]);
        return a[1] + s * (b[1] - a[1]) > top_;
    }

private:
    bool onWall(double x, double y) const { return x == 0.5 && y <= top_; }
    double top_;
};
}  // namespace

TEST(PrmReference, KIsPrmStarsFormula)
{
    // ceil(e (1 + 1/d) ln n)
    EXPECT_EQ(PrmReference::prmStarK(5000, 3),
              static_cast<std::size_t>(std::ceil(std::exp(1.0) * 4.0 / 3.0 * std::log(5000.0))));
    EXPECT_EQ(PrmReference::prmStarK(5000, 3), 31u);
    EXPECT_EQ(PrmReference::prmStarK(1000, 2), 29u);
    EXPECT_GE(PrmReference::prmStarK(2, 100), 1u);
    PrmReferenceOptions bad;
    bad.samples = 1;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = {};
    bad.threads = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(PrmReference, FreeSpaceLengthApproachesTheL1Distance)
{
    // Without obstacles the L1 geodesic is the L1 distance; the straight segment is visible, so
    // the query returns it exactly. The graph path alone (between two roadmap vertices) is a
    // chain of short L1 segments; a monotone chain has exactly the L1 length, so the PRM* path
    // approaches it as n grows.
    for (std::size_t d : {2u, 3u})
    {
        FreeBox space(d);
        PrmReferenceOptions o;
        o.samples = 3000;
        PrmReference ref(space, o);
        EXPECT_EQ(ref.stats().vertices, 3000u);
        EXPECT_EQ(ref.stats().invalidDraws, 0u);
        EXPECT_EQ(ref.stats().edges, ref.stats().candidateEdges);  // every motion is valid
        EXPECT_EQ(ref.stats().components, 1u);
        const Roadmap &g = ref.roadmap();
        const double a[3] = {0.1, 0.2, 0.3}, b[3] = {0.9, 0.7, 0.6};
        EXPECT_DOUBLE_EQ(ref.shortestLength(a, b), space.distance(a, b));
        // Pairs of samples at least 0.5 apart (for close pairs one detour step is a large
        // fraction of the length).
        double worst = 0, mean = 0;
        int pairs = 0;
        for (VertexId u = 0; u < 200; ++u)
        {
            const VertexId v = static_cast<VertexId>(g.numVertices() - 1 - u);
            if (g.distance(u, v) < 0.5)
                continue;
            const double ratio = g.shortestPathLength(u, v) / g.distance(u, v);
            EXPECT_GE(ratio, 1.0 - 1e-12);  // never shorter than the L1 distance
            worst = std::max(worst, ratio);
            mean += ratio;
            ++pairs;
        }
        mean /= pairs;
        std::printf("free box d=%zu n=3000 k=%zu: graph path / L1 distance over %d pairs: mean %.4f worst %.4f\n", d,
                    ref.stats().k, pairs, mean, worst);
        EXPECT_GE(pairs, 100);
        EXPECT_LT(mean, d == 2 ? 1.005 : 1.03);
        EXPECT_LT(worst, d == 2 ? 1.08 : 1.25);
    }
}

TEST(PrmReference, AroundAWallIsLongerThanTheStraightLine)
{
    const double top = 0.7;
    WallSquare space(top);
    PrmReferenceOptions o;
    o.samples = 3000;
    PrmReference ref(space, o);
    EXPECT_LT(ref.stats().edges, ref.stats().candidateEdges);  // the wall cuts some
    const double a[2] = {0.3, 0.2}, b[2] = {0.7, 0.2};
    ASSERT_FALSE(space.checkMotion(a, b));
    const double len = ref.shortestLength(a, b);
    // L1 geodesic: up to the wall's top, across, down: 0.4 + 2 (0.7 - 0.2) = 1.4.
    const double optimum = 0.4 + 2 * (top - 0.2);
    std::printf("wall: PRM* %.4f, optimum %.4f, straight line %.4f\n", len, optimum, space.distance(a, b));
    EXPECT_GT(len, space.distance(a, b));
    EXPECT_GE(len, optimum - 1e-9);  // an upper bound on the optimum: it is a valid path
    EXPECT_LT(len, optimum * 1.03);
    // An invalid end (on the wall) has no path.
    const double onWall[2] = {0.5, 0.5};
    EXPECT_TRUE(std::isinf(ref.shortestLength(onWall, b)));
}

TEST(PrmReference, SameSeedSameRoadmapWhateverTheThreadCount)
{
    WallSquare space(0.7);
    PrmReferenceOptions o;
    o.samples = 1500;
    PrmReference one(space, o);
    o.threads = 3;
    PrmReference three(space, o);
    EXPECT_EQ(roadmapContentHash(one.roadmap()), roadmapContentHash(three.roadmap()));
    o.seed = 2;
    PrmReference other(space, o);
    EXPECT_NE(roadmapContentHash(one.roadmap()), roadmapContentHash(other.roadmap()));
}

TEST(PrmReference, QueriesAreConnectedPairsFromTheirOwnStreams)
{
    WallSquare space(0.7);
    PrmReferenceOptions o;
    o.samples = 1500;
    PrmReference ref(space, o);
    std::size_t skipped = 99;
    const auto qs = makeQueries(space, ref, 20, 5, &skipped);
    ASSERT_EQ(qs.size(), 20u);
    EXPECT_EQ(skipped, 0u);
    for (const auto &q : qs)
    {
        EXPECT_TRUE(space.isValid(q.start.data()));
        EXPECT_GE(q.optimal, space.distance(q.start.data(), q.goal.data()) - 1e-12);
    }
    // Deterministic, and the first pairs do not depend on how many are asked for.
    const auto again = makeQueries(space, ref, 5, 5);
    for (std::size_t i = 0; i < again.size(); ++i)
    {
        EXPECT_EQ(again[i].start, qs[i].start);
        EXPECT_EQ(again[i].optimal, qs[i].optimal);
    }
    FreeBox other(2);
    EXPECT_THROW(makeQueries(other, ref, 1, 1), std::invalid_argument);
}
