// ArmSpace: CSpace validity and motion checks for arms, from one and many threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "bolt/collision/arm_space.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
const std::string kArm6 = bolt::test::sourceDir() + "/robots/arm6/arm6";

std::shared_ptr<ArmSpace> arm6Space(const Scene &scene, double resolution = 0.02)
{
    auto m = bolt::test::loadOrDie(kArm6 + ".urdf");
    if (!m)
        return nullptr;
    auto s = loadSrdf(kArm6 + ".srdf", *m);
    EXPECT_TRUE(s.isOk());
    auto w = CollisionWorld::create(m, s->disabled, scene);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    ArmSpaceOptions o;
    o.resolution = resolution;
    return std::make_shared<ArmSpace>(*w, o);
}

Scene thinPlate(double thickness)
{
    // A vertical plate in the plane y = 0.45, x in [-0.85, -0.3], which the stretched arm sweeps
    // through when the shoulder pans from -0.3 to -1.2 rad (both ends clear of it).
    Obstacle o;
    o.name = "plate";
    o.geometry.type = Geometry::Type::Box;
    o.geometry.size = Eigen::Vector3d(0.55, thickness, 0.6);
    o.geometry.origin.translation() = Eigen::Vector3d(-0.575, 0.45, 0.0);
    Scene s;
    s.obstacles.push_back(o);
    return s;
}
}  // namespace

TEST(ArmSpace, BisectionOrderVisitsEveryStateOnce)
{
    for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 8u, 100u})
    {
        auto order = bisectionOrder(n);
        ASSERT_EQ(order.size(), n + 1);
        EXPECT_EQ(order[0], 0u);
        if (n > 0)
        {
            EXPECT_EQ(order[1], n);
        }
        if (n >= 2)
        {
            EXPECT_EQ(order[2], n / 2);
        }
        std::sort(order.begin(), order.end());
        for (std::size_t i = 0; i <= n; ++i)
            EXPECT_EQ(order[i], i);
    }
}

TEST(ArmSpace, BoundsAndValidity)
{
    auto space = arm6Space({});
    ASSERT_TRUE(space);
    EXPECT_EQ(space->dimension(), 6u);
    const double home[6] = {0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
    EXPECT_TRUE(space->isValid(home));
    const double folded[6] = {0, 0, 3.1, 0, 0, 0};
    EXPECT_FALSE(space->isValid(folded));
    const double outside[6] = {0, 0, 0, 0, 0, 4.0};
    EXPECT_FALSE(space->isValid(outside));
    EXPECT_THROW(ArmSpace(nullptr), std::invalid_argument);
    ArmSpaceOptions bad;
    bad.resolution = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(ArmSpace, MotionThroughThinObstacleIsRejected)
{
    const double a[6] = {-0.3, 0, 0, 0, 0, 0}, b[6] = {-1.2, 0, 0, 0, 0, 0};
    auto free = arm6Space({});
    ASSERT_TRUE(free);
    EXPECT_TRUE(free->checkMotion(a, b));
    auto blocked = arm6Space(thinPlate(0.002));
    ASSERT_TRUE(blocked);
    EXPECT_TRUE(blocked->isValid(a));
    EXPECT_TRUE(blocked->isValid(b));
    EXPECT_FALSE(blocked->checkMotion(a, b));
    EXPECT_FALSE(blocked->checkMotion(b, a));
    // 0.9 rad at 0.02 rad per step: 45 steps, 46 states.
    EXPECT_EQ(blocked->motionSteps(a, b), 46u);
    // The motion that stays on the near side is fine.
    const double c[6] = {-0.35, 0, 0, 0, 0, 0};
    EXPECT_TRUE(blocked->checkMotion(a, c));
}

TEST(ArmSpace, MotionBetweenValidStatesSkipsOnlyTheEnds)
{
    // The same answers as checkMotion wherever both ends are valid ...
    const double a[6] = {-0.3, 0, 0, 0, 0, 0}, b[6] = {-1.2, 0, 0, 0, 0, 0}, c[6] = {-0.35, 0, 0, 0, 0, 0};
    auto blocked = arm6Space(thinPlate(0.05));
    ASSERT_TRUE(blocked);
    EXPECT_FALSE(blocked->checkMotionBetweenValid(a, b));
    EXPECT_FALSE(blocked->checkMotionBetweenValid(b, a));
    EXPECT_TRUE(blocked->checkMotionBetweenValid(a, c));
    Rng rng(7, 0);
    std::vector<double> p(6), q(6);
    std::size_t pairs = 0, valid = 0;
    while (pairs < 300)
    {
        blocked->sampleUniform(rng, p.data());
        blocked->sampleUniform(rng, q.data());
        if (!blocked->isValid(p.data()) || !blocked->isValid(q.data()))
            continue;
        ++pairs;
        const bool full = blocked->checkMotion(p.data(), q.data());
        valid += full;
        EXPECT_EQ(blocked->checkMotionBetweenValid(p.data(), q.data()), full);
    }
    EXPECT_GT(valid, 0u);
    EXPECT_LT(valid, pairs);
    // ... and the ends are not checked again (a caller's promise), while the bounds still are.
    auto space = arm6Space({});
    const double folded[6] = {0, 0, 3.1, 0, 0, 0}, home[6] = {0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
    ASSERT_FALSE(space->isValid(folded));
    EXPECT_FALSE(space->checkMotion(folded, folded));
    EXPECT_TRUE(space->checkMotionBetweenValid(folded, folded));
    const double outside[6] = {0, 0, 0, 0, 0, 4.0};
    EXPECT_FALSE(space->checkMotionBetweenValid(home, outside));
}

TEST(ArmSpace, ManyThreadsAgreeWithOne)
{
    auto space = arm6Space(thinPlate(0.05));
    ASSERT_TRUE(space);
    const std::size_t count = 4000;
    std::vector<double> qs(count * 6);
    Rng rng(21, 0);
    for (double &v : qs)
        v = rng.uniform(-M_PI, M_PI);
    std::vector<char> one(count), many(count), motionOne(count), motionMany(count);
    for (std::size_t s = 0; s < count; ++s)
    {
        one[s] = space->isValid(&qs[s * 6]);
        motionOne[s] = s + 1 < count && space->checkMotion(&qs[s * 6], &qs[(s + 1) * 6]);
    }
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
        threads.emplace_back(
            [&, t]
            {
                for (std::size_t s = static_cast<std::size_t>(t); s < count; s += 3)
                {
                    many[s] = space->isValid(&qs[s * 6]);
                    motionMany[s] = s + 1 < count && space->checkMotion(&qs[s * 6], &qs[(s + 1) * 6]);
                }
            });
    for (auto &t : threads)
        t.join();
    EXPECT_EQ(one, many);
    EXPECT_EQ(motionOne, motionMany);
}
