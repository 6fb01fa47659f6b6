// The real third-party models in ../shared/robots (test data, used in place).
#include <gtest/gtest.h>

#include <thread>

#include "bolt/collision/world.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
struct Case
{
    std::string urdf, srdf;
    std::size_t variables;  ///< movable, non-mimic joints
};

const std::vector<Case> &cases()
{
    static const std::vector<Case> c = {
        {"ur5/ur5_robot.urdf", "ur5/ur5_joint_limited_robot.srdf", 6},
        {"ur5/ur5_joint_limited_robot.urdf", "ur5/ur5_joint_limited_robot.srdf", 6},
        {"panda/panda.urdf", "panda/panda.srdf", 8},  // 7 arm + 1 finger (the other mimics it)
        {"panda/erd_primitive/panda_collision.urdf", "panda/erd_primitive/panda.srdf", 8},
        {"yumi/yumi.urdf", "yumi/yumi.srdf", 16},                       // 14 arm + 2 grippers (2 mimics)
        {"baxter/baxter.urdf", "baxter/baxter_manipulation.srdf", 17},  // 14 arm + head + 2 grippers
        {"baxter/baxter_stl.urdf", "baxter/baxter_manipulation.srdf", 17},
        {"dual_ur5/dual_ur5.urdf", "dual_ur5/dual_ur5.srdf", 12},
    };
    return c;
}

std::shared_ptr<const CollisionWorld> world(const std::shared_ptr<const RobotModel> &m, const Srdf &s,
                                            bool hulls = false, int orderingSamples = 20)
{
    WorldOptions wo;
    wo.convexHulls = hulls;
    wo.orderingSamples = orderingSamples;
    auto w = CollisionWorld::create(m, s.disabled, {}, wo);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    return w ? *w : nullptr;
}
}  // namespace

TEST(SharedModels, EveryModelLoadsWithItsJointCountAndNamedPosesAreFree)
{
    BOLT_REQUIRE_SHARED();
    for (const Case &c : cases())
    {
        SCOPED_TRACE(c.urdf);
        auto m = bolt::test::loadOrDie(bolt::test::sharedRobots() + "/" + c.urdf);
        ASSERT_TRUE(m);
        EXPECT_EQ(m->numVariables(), c.variables);
        auto s = loadSrdf(bolt::test::sharedRobots() + "/" + c.srdf, *m);
        ASSERT_TRUE(s.isOk()) << s.status().toString();
        auto w = world(m, *s);
        ASSERT_TRUE(w);
        auto ctx = w->makeContext();
        // States of a hand-only group are applied on top of the arm's "ready" pose (the
        // default, all-zero arm pose of the Panda is in collision).
        const std::vector<double> *base = nullptr;
        std::vector<double> ready;
        if (s->findState("ready"))
        {
            ready = *namedConfiguration(*s, "ready", *m);
            base = &ready;
        }
        for (const GroupState &gs : s->groupStates)
        {
            if (gs.name == "transport")
                continue;  // Panda's 'transport' folds the wrist into the hand (upstream SOURCE.md)
            auto q = namedConfiguration(*s, gs.name, *m, gs.group == "hand" ? base : nullptr);
            ASSERT_TRUE(q.isOk());
            EXPECT_FALSE(w->inCollision(q->data(), *ctx)) << "named state " << gs.name;
        }
    }
}

TEST(SharedModels, PlanningJointsFromSrdfGroups)
{
    BOLT_REQUIRE_SHARED();
    const std::string dir = bolt::test::sharedRobots();
    auto yumi = bolt::test::loadOrDie(dir + "/yumi/yumi.urdf");
    ASSERT_TRUE(yumi);
    auto s = loadSrdf(dir + "/yumi/yumi.srdf", *yumi);
    ASSERT_TRUE(s.isOk());
    auto joints = groupJoints(*s, "both_arms", *yumi, "yumi.srdf");
    ASSERT_TRUE(joints.isOk()) << joints.status().toString();
    EXPECT_EQ(joints->size(), 14u);
    LoadOptions o;
    o.planning.joints = *joints;
    auto arms = bolt::test::loadOrDie(dir + "/yumi/yumi.urdf", o);
    ASSERT_TRUE(arms);
    EXPECT_EQ(arms->numVariables(), 14u);
    LoadOptions chain;
    chain.planning.chainBase = "panda_link0";
    chain.planning.chainTip = "panda_link8";
    auto panda = bolt::test::loadOrDie(dir + "/panda/panda.urdf", chain);
    ASSERT_TRUE(panda);
    EXPECT_EQ(panda->numVariables(), 7u);
    // Baxter's SRDF prefixes joint names with "baxter/".
    auto baxter = bolt::test::loadOrDie(dir + "/baxter/baxter.urdf");
    ASSERT_TRUE(baxter);
    auto bs = loadSrdf(dir + "/baxter/baxter_manipulation.srdf", *baxter);
    ASSERT_TRUE(bs.isOk()) << bs.status().toString();
    ASSERT_NE(bs->findState("neutral"), nullptr);
    EXPECT_EQ(bs->findState("neutral")->values[0].first.find('/'), std::string::npos);
}

TEST(SharedModels, PandaAndYumiZeroPosesCollide)
{
    BOLT_REQUIRE_SHARED();
    for (const std::string name : {"panda/panda", "yumi/yumi"})
    {
        auto m = bolt::test::loadOrDie(bolt::test::sharedRobots() + "/" + name + ".urdf");
        ASSERT_TRUE(m);
        auto s = loadSrdf(bolt::test::sharedRobots() + "/" + name + ".srdf", *m);
        ASSERT_TRUE(s.isOk());
        auto w = world(m, *s, false, 5);
        ASSERT_TRUE(w);
        auto ctx = w->makeContext();
        std::vector<double> zero(m->numVariables(), 0.0);
        EXPECT_TRUE(w->inCollision(zero.data(), *ctx)) << name;
        EXPECT_TRUE(w->inCollisionNaive(zero.data(), *ctx)) << name;
    }
}

TEST(SharedModels, Ur5MeshesExactMatchesNaiveAndHullsNeverMiss)
{
    BOLT_REQUIRE_SHARED();
    const std::string dir = bolt::test::sharedRobots() + "/ur5/";
    auto m = bolt::test::loadOrDie(dir + "ur5_robot.urdf");
    ASSERT_TRUE(m);
    auto s = loadSrdf(dir + "ur5_joint_limited_robot.srdf", *m);
    ASSERT_TRUE(s.isOk());
    auto exact = world(m, *s, false, 100), hull = world(m, *s, true, 100);
    ASSERT_TRUE(exact && hull);
    WorldOptions plainOptions;  // no hull prefilter, no ordering, no witnesses
    plainOptions.hullPrefilter = false;
    plainOptions.orderingSamples = 0;
    auto plainWorld = CollisionWorld::create(m, s->disabled, {}, plainOptions);
    ASSERT_TRUE(plainWorld.isOk());
    auto plain = *plainWorld;
    auto ce = exact->makeContext(), ch = hull->makeContext(), cp = plain->makeContext();
    Rng rng(31, 0);
    const auto lo = m->lowerBounds(), hi = m->upperBounds();
    std::size_t mismatches = 0, missed = 0, colliding = 0, falsePositives = 0;
    const int count = 2000;
    for (int i = 0; i < count; ++i)
    {
        double q[6];
        for (int k = 0; k < 6; ++k)
            q[k] = rng.uniform(lo[static_cast<std::size_t>(k)], hi[static_cast<std::size_t>(k)]);
        const bool e = exact->inCollision(q, *ce), n = exact->inCollisionNaive(q, *ce), h = hull->inCollision(q, *ch);
        mismatches += e != n;
        mismatches += plain->inCollision(q, *cp) != n;
        missed += n && !h;
        falsePositives += h && !n;
        colliding += n;
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(missed, 0u);
    EXPECT_GT(colliding, count / 20);
    EXPECT_LT(colliding, count / 2);
    RecordProperty("hull_false_positives", static_cast<int>(falsePositives));
}

TEST(SharedModels, ExactCheckerMatchesFclOnDualUr5AndYumi)
{
    BOLT_REQUIRE_SHARED();
    for (const std::string name : {"dual_ur5/dual_ur5", "yumi/yumi"})
    {
        auto m = bolt::test::loadOrDie(bolt::test::sharedRobots() + "/" + name + ".urdf");
        ASSERT_TRUE(m);
        auto s = loadSrdf(bolt::test::sharedRobots() + "/" + name + ".srdf", *m);
        ASSERT_TRUE(s.isOk());
        auto w = world(m, *s, false, 50);
        ASSERT_TRUE(w);
        auto ctx = w->makeContext();
        Rng rng(33, 0);
        const auto lo = m->lowerBounds(), hi = m->upperBounds();
        std::vector<double> q(lo.size());
        std::size_t mismatches = 0, colliding = 0;
        const int count = name == "yumi/yumi" ? 300 : 2000;
        for (int i = 0; i < count; ++i)
        {
            for (std::size_t k = 0; k < q.size(); ++k)
                q[k] = rng.uniform(lo[k], hi[k]);
            const bool naive = w->inCollisionNaive(q.data(), *ctx);
            mismatches += w->inCollision(q.data(), *ctx) != naive;
            colliding += naive;
        }
        EXPECT_EQ(mismatches, 0u) << name;
        EXPECT_GT(colliding, 0u) << name;
    }
}

TEST(SharedModels, DualUr5TwoThreadsMatchOneOn10000Configurations)
{
    BOLT_REQUIRE_SHARED();
    const std::string dir = bolt::test::sharedRobots() + "/dual_ur5/";
    auto m = bolt::test::loadOrDie(dir + "dual_ur5.urdf");
    ASSERT_TRUE(m);
    auto s = loadSrdf(dir + "dual_ur5.srdf", *m);
    ASSERT_TRUE(s.isOk());
    auto w = world(m, *s);
    ASSERT_TRUE(w);
    const std::size_t count = 10000, n = 12;
    std::vector<double> qs(count * n);
    Rng rng(32, 0);
    const auto lo = m->lowerBounds(), hi = m->upperBounds();
    for (std::size_t i = 0; i < count; ++i)
        for (std::size_t k = 0; k < n; ++k)
            qs[i * n + k] = rng.uniform(lo[k], hi[k]);
    std::vector<char> one(count), two(count);
    auto ctx = w->makeContext();
    for (std::size_t i = 0; i < count; ++i)
        one[i] = w->inCollision(&qs[i * n], *ctx);
    auto worker = [&](std::size_t first)
    {
        auto c = w->makeContext();
        for (std::size_t i = first; i < count; i += 2)
            two[i] = w->inCollision(&qs[i * n], *c);
    };
    std::thread a(worker, 0), b(worker, 1);
    a.join();
    b.join();
    EXPECT_EQ(one, two);
}
