// Self-collision and scene checks on our own arms; exact checker vs the naive baseline;
// 1 thread vs 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "bolt/collision/world.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
struct Loaded
{
    std::shared_ptr<const RobotModel> model;
    Srdf srdf;
    std::shared_ptr<const CollisionWorld> world;
};

Loaded load(const std::string &urdf, const std::string &srdf, const Scene &scene = {}, WorldOptions wo = {})
{
    Loaded l;
    l.model = bolt::test::loadOrDie(urdf);
    if (!l.model)
        return l;
    auto s = loadSrdf(srdf, *l.model);
    EXPECT_TRUE(s.isOk()) << s.status().toString();
    if (s)
        l.srdf = *s;
    auto w = CollisionWorld::create(l.model, l.srdf.disabled, scene, wo);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    if (w)
        l.world = *w;
    return l;
}

std::vector<double> randomConfigs(const RobotModel &m, std::size_t count, std::uint64_t seed)
{
    const auto lo = m.lowerBounds(), hi = m.upperBounds();
    std::vector<double> qs(count * lo.size());
    Rng rng(seed, 3);
    for (std::size_t s = 0; s < count; ++s)
        for (std::size_t i = 0; i < lo.size(); ++i)
            qs[s * lo.size() + i] = rng.uniform(lo[i], hi[i]);
    return qs;
}

const std::string kArm6 = bolt::test::sourceDir() + "/robots/arm6/arm6";
const std::string kDual = bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12";
}  // namespace

TEST(Collision, Arm6KnownFreeAndCollidingConfigurations)
{
    Loaded l = load(kArm6 + ".urdf", kArm6 + ".srdf");
    ASSERT_TRUE(l.world);
    auto ctx = l.world->makeContext();
    auto home = namedConfiguration(l.srdf, "home", *l.model);
    ASSERT_TRUE(home.isOk());
    EXPECT_FALSE(l.world->inCollision(home->data(), *ctx));
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_FALSE(l.world->inCollision(zero, *ctx));
    // Elbow folded back: the wrist lands on the shoulder.
    const double folded[6] = {0, 0, 3.1, 0, 0, 0};
    EXPECT_TRUE(l.world->inCollision(folded, *ctx));
    auto pairs = l.world->collidingPairs(folded, *ctx);
    ASSERT_FALSE(pairs.empty());
    for (auto p : pairs)
        EXPECT_FALSE(l.world->isAllowed(p.first, p.second));
}

TEST(Collision, DualArmHomeFreeArmsIntoTorsoCollide)
{
    Loaded l = load(kDual + ".urdf", kDual + ".srdf");
    ASSERT_TRUE(l.world);
    auto ctx = l.world->makeContext();
    auto home = namedConfiguration(l.srdf, "home", *l.model);
    ASSERT_TRUE(home.isOk());
    EXPECT_FALSE(l.world->inCollision(home->data(), *ctx));
    // From home, the left shoulder lift swings the upper arm into the torso.
    std::vector<double> q = *home;
    ASSERT_EQ(l.model->variableNames()[1], "left_shoulder_lift_joint");
    q[1] = 1.4;
    EXPECT_TRUE(l.world->inCollision(q.data(), *ctx));
    auto pairs = l.world->collidingPairs(q.data(), *ctx);
    const int torso = l.model->findLink("torso_link"), upper = l.model->findLink("left_upper_arm_link");
    EXPECT_NE(std::find(pairs.begin(), pairs.end(), std::make_pair(std::min(torso, upper), std::max(torso, upper))),
              pairs.end());
    // The right arm alone moving does not touch the left arm at home.
    q = *home;
    q[6] = 0.5;
    EXPECT_FALSE(l.world->inCollision(q.data(), *ctx));
}

TEST(Collision, SceneObstaclesFromFile)
{
    bolt::test::TempDir dir;
    const std::string scene = dir.file("table.xml", R"(<scene>
  <box name="table" size="2 2 0.04"><origin xyz="0 0 -0.05" rpy="0 0 0"/></box>
  <sphere name="ball" radius="0.05"><origin xyz="-0.81725 -0.19145 -0.005491"/></sphere>
  <cylinder name="post" radius="0.02" length="0.5"><origin xyz="2 2 0"/></cylinder>
</scene>)");
    auto s = loadScene(scene);
    ASSERT_TRUE(s.isOk()) << s.status().toString();
    ASSERT_EQ(s->obstacles.size(), 3u);
    Loaded l = load(kArm6 + ".urdf", kArm6 + ".srdf", *s);
    ASSERT_TRUE(l.world);
    EXPECT_EQ(l.world->numObstacles(), 3u);
    auto ctx = l.world->makeContext();
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_TRUE(l.world->inCollision(zero, *ctx)) << "the ball sits at the tool";
    auto home = namedConfiguration(l.srdf, "home", *l.model);
    EXPECT_FALSE(l.world->inCollision(home->data(), *ctx));
    const double down[6] = {0, 1.2, 0, 0, 0, 0};  // upper arm pointing down through the table
    EXPECT_TRUE(l.world->inCollision(down, *ctx));
    auto bad = loadScene(dir.file("bad.xml", "<scene><box name=\"b\" size=\"1 2\"/></scene>"));
    ASSERT_FALSE(bad.isOk());
    EXPECT_NE(bad.status().toString().find("<box> 'b'"), std::string::npos) << bad.status().toString();
}

TEST(Collision, ExactCheckerMatchesNaiveBaseline)
{
    for (const std::string &base : {kArm6, kDual})
    {
        Loaded l = load(base + ".urdf", base + ".srdf");
        ASSERT_TRUE(l.world);
        auto ctx = l.world->makeContext();
        const std::size_t n = l.model->numVariables(), count = 3000;
        auto qs = randomConfigs(*l.model, count, 11);
        std::size_t mismatches = 0, colliding = 0;
        for (std::size_t s = 0; s < count; ++s)
        {
            bool fast = l.world->inCollision(&qs[s * n], *ctx), naive = l.world->inCollisionNaive(&qs[s * n], *ctx);
            mismatches += fast != naive;
            colliding += naive;
        }
        EXPECT_EQ(mismatches, 0u) << base;
        EXPECT_GT(colliding, 0u);
        EXPECT_LT(colliding, count);
    }
}

TEST(Collision, TwoThreadsGiveTheSameAnswersAsOne)
{
    Loaded l = load(kDual + ".urdf", kDual + ".srdf");
    ASSERT_TRUE(l.world);
    const std::size_t n = l.model->numVariables(), count = 10000;
    auto qs = randomConfigs(*l.model, count, 12);
    std::vector<char> one(count), two(count);
    {
        auto ctx = l.world->makeContext();
        for (std::size_t s = 0; s < count; ++s)
            one[s] = l.world->inCollision(&qs[s * n], *ctx);
    }
    auto worker = [&](std::size_t begin)
    {
        auto ctx = l.world->makeContext();
        for (std::size_t s = begin; s < count; s += 2)
            two[s] = l.world->inCollision(&qs[s * n], *ctx);
    };
    std::thread t0(worker, 0), t1(worker, 1);
    t0.join();
    t1.join();
    EXPECT_EQ(one, two);
}

TEST(Collision, PairOrderingIsDeterministic)
{
    WorldOptions wo;
    wo.seed = 5;
    Loaded a = load(kDual + ".urdf", kDual + ".srdf", {}, wo), b = load(kDual + ".urdf", kDual + ".srdf", {}, wo);
    ASSERT_TRUE(a.world && b.world);
    auto ca = a.world->makeContext(), cb = b.world->makeContext();
    auto qs = randomConfigs(*a.model, 200, 13);
    for (std::size_t s = 0; s < 200; ++s)
    {
        CheckStats sa, sb;
        a.world->inCollision(&qs[s * 12], *ca, &sa);
        b.world->inCollision(&qs[s * 12], *cb, &sb);
        EXPECT_EQ(sa.pairsTested, sb.pairsTested);
    }
}

TEST(Collision, SelfCollisionCanBeSwitchedOff)
{
    auto m = bolt::test::loadOrDie(kArm6 + ".urdf");
    ASSERT_TRUE(m);
    Scene scene;
    Obstacle o;
    o.geometry.type = Geometry::Type::Sphere;
    o.geometry.size = Eigen::Vector3d(0.05, 0, 0);
    o.geometry.origin.translation() = Eigen::Vector3d(-0.81725, -0.19145, -0.005491);  // at the zero-pose tool
    scene.obstacles.push_back(o);
    WorldOptions wo;
    wo.selfCollision = false;
    auto w = CollisionWorld::create(m, {}, scene, wo);
    ASSERT_TRUE(w.isOk());
    auto ctx = (*w)->makeContext();
    const double folded[6] = {0, 0, 3.1, 0, 0, 0}, zero[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_FALSE((*w)->inCollision(folded, *ctx)) << "self-collision is off";
    EXPECT_TRUE((*w)->inCollision(zero, *ctx)) << "the scene is still checked";
    EXPECT_EQ((*w)->numCheckedPairs(), 7u);  // 7 link geometries x 1 obstacle
}

TEST(Collision, BrokenPreconditionsThrow)
{
    auto m = bolt::test::loadOrDie(kArm6 + ".urdf");
    ASSERT_TRUE(m);
    WorldOptions wo;
    wo.orderingSamples = -1;
    EXPECT_THROW(CollisionWorld::create(m, {}, {}, wo), std::invalid_argument);
    EXPECT_THROW(CollisionWorld::create(nullptr, {}), std::invalid_argument);
    auto unknown = CollisionWorld::create(m, {{"base_link", "ghost_link", "Never"}});
    ASSERT_FALSE(unknown.isOk());
    EXPECT_NE(unknown.status().toString().find("ghost_link"), std::string::npos);
}
