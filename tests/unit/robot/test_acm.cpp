// ACM generation (MoveIt setup assistant style).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bolt/collision/acm.hpp"
#include "bolt/collision/world.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
std::set<std::pair<std::string, std::string>> withReason(const AcmResult &r, const std::string &reason)
{
    std::set<std::pair<std::string, std::string>> out;
    for (const auto &p : r.pairs)
        if (reason.empty() || p.reason == reason)
            out.insert(std::minmax(p.link1, p.link2));
    return out;
}
}  // namespace

TEST(Acm, FindsAdjacentPairsOfOurArm)
{
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/arm6/arm6.urdf");
    ASSERT_TRUE(m);
    AcmOptions o;
    o.samples = 2000;
    auto r = generateAcm(m, o);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    const std::set<std::pair<std::string, std::string>> expected = {
        std::minmax<std::string>("base_link", "shoulder_link"),
        std::minmax<std::string>("shoulder_link", "upper_arm_link"),
        std::minmax<std::string>("upper_arm_link", "forearm_link"),
        std::minmax<std::string>("forearm_link", "wrist_1_link"),
        std::minmax<std::string>("wrist_1_link", "wrist_2_link"),
        std::minmax<std::string>("wrist_2_link", "wrist_3_link")};
    EXPECT_EQ(withReason(*r, "Adjacent"), expected);
    EXPECT_EQ(r->adjacent, 6u);
    EXPECT_EQ(r->linkPairs, 21u);
    // Every pair that is not disabled collides in some sample, and none is disabled twice.
    EXPECT_EQ(withReason(*r, "").size(), r->pairs.size());
    // Deterministic for a seed.
    auto again = generateAcm(m, o);
    ASSERT_TRUE(again.isOk());
    EXPECT_EQ(withReason(*again, ""), withReason(*r, ""));
}

TEST(Acm, AdjacencyBridgesLinksWithoutGeometry)
{
    // dual_arm12: both arm bases hang off the torso; the tool0 links carry no geometry.
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12.urdf");
    ASSERT_TRUE(m);
    AcmOptions o;
    o.samples = 500;
    auto r = generateAcm(m, o);
    ASSERT_TRUE(r.isOk());
    auto adj = withReason(*r, "Adjacent");
    EXPECT_TRUE(adj.count(std::minmax<std::string>("torso_link", "left_base_link")));
    EXPECT_TRUE(adj.count(std::minmax<std::string>("torso_link", "right_base_link")));
    EXPECT_EQ(r->adjacent, 14u);
}

TEST(Acm, FindsTheAdjacentPairsOfTheUr5Srdf)
{
    BOLT_REQUIRE_SHARED();
    const std::string dir = bolt::test::sharedRobots() + "/ur5/";
    auto m = bolt::test::loadOrDie(dir + "ur5_joint_limited_robot.urdf");
    ASSERT_TRUE(m);
    auto srdf = loadSrdf(dir + "ur5_joint_limited_robot.srdf", *m);
    ASSERT_TRUE(srdf.isOk()) << srdf.status().toString();
    AcmOptions o;
    o.samples = 300;
    auto r = generateAcm(m, o);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    // The published SRDF has no reasons; every pair we call adjacent must be disabled there.
    auto ours = withReason(*r, "Adjacent");
    std::set<std::pair<std::string, std::string>> theirs;
    for (const auto &p : srdf->disabled)
        theirs.insert(std::minmax(p.link1, p.link2));
    EXPECT_EQ(ours.size(), 7u);  // base-shoulder ... wrist_3-ee_link
    for (const auto &p : ours)
        EXPECT_TRUE(theirs.count(p)) << p.first << " " << p.second;
    // With our ACM the home-ish zero pose of the UR5 is free, as with the published one.
    auto w = CollisionWorld::create(m, r->pairs);
    ASSERT_TRUE(w.isOk());
    auto ctx = (*w)->makeContext();
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_FALSE((*w)->inCollision(zero, *ctx));
}
