// One arm of a two-arm robot on its own (ArmSpec::ignorePassiveLinks, a composite roadmap's
// part): the other arm's links leave every check, so an arm-arm collision is invisible to each
// part and seen only by the whole robot's checker.
#include <gtest/gtest.h>

#include <algorithm>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
const std::string kDual = bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12";

std::vector<std::string> armJoints(const std::string &side)
{
    std::vector<std::string> out;
    for (const char *j : {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"})
        out.push_back(side + "_" + j + "_joint");
    return out;
}

LoadedArm load(const std::vector<std::string> &joints, bool ignorePassive)
{
    ArmSpec s;
    s.urdf = kDual + ".urdf";
    s.srdf = kDual + ".srdf";
    s.joints = joints;
    s.ignorePassiveLinks = ignorePassive;
    auto a = loadArm(s);
    EXPECT_TRUE(a.isOk()) << a.status().toString();
    return a.isOk() ? std::move(*a) : LoadedArm{};
}
}  // namespace

TEST(CompositeArm, PassiveLinksAreTheOtherArmsMovingLinks)
{
    const LoadedArm left = load(armJoints("left"), true);
    ASSERT_TRUE(left.model);
    const std::vector<int> passive = passiveLinks(*left.model);
    ASSERT_FALSE(passive.empty());
    for (int l : passive)
    {
        const std::string &name = left.model->links()[static_cast<std::size_t>(l)].name;
        EXPECT_EQ(name.rfind("right_", 0), 0u) << name;
        EXPECT_NE(name, "right_base_link");  // fixed to the world: an obstacle for the left arm
    }
    EXPECT_NE(std::find(passive.begin(), passive.end(), left.model->findLink("right_wrist_3_link")), passive.end());
    // The whole robot has no passive link; the part checks fewer pairs than it would with them.
    const LoadedArm both = load({}, false);
    EXPECT_TRUE(passiveLinks(*both.model).empty());
    const LoadedArm leftChecked = load(armJoints("left"), false);
    EXPECT_LT(left.world->numCheckedPairs(), leftChecked.world->numCheckedPairs());
}

TEST(CompositeArm, ArmArmCollisionsAreTheWholeRobotsAlone)
{
    const LoadedArm left = load(armJoints("left"), true), right = load(armJoints("right"), true);
    const LoadedArm both = load({}, false);
    ASSERT_TRUE(both.space && left.space && right.space);
    ASSERT_EQ(both.jointNames.size(), 12u);
    ASSERT_EQ(std::vector<std::string>(both.jointNames.begin(), both.jointNames.begin() + 6), left.jointNames);
    // Random states until one where each arm alone is free but the two arms touch.
    Rng rng(3, 0);
    std::vector<double> q(12);
    int found = 0, checked = 0;
    for (int i = 0; i < 20000 && found < 3; ++i)
    {
        both.space->sampleUniform(rng, q.data());
        const bool l = left.space->isValid(q.data()), r = right.space->isValid(q.data() + 6);
        if (!l || !r)
            continue;
        ++checked;
        if (!both.space->isValid(q.data()))
        {
            ++found;
            auto ctx = both.world->makeContext();
            bool armArm = false;
            for (const auto &[a, b] : both.world->collidingPairs(q.data(), *ctx))
            {
                if (b < 0)
                    continue;
                const std::string &na = both.model->links()[static_cast<std::size_t>(a)].name;
                const std::string &nb = both.model->links()[static_cast<std::size_t>(b)].name;
                armArm |= na.substr(0, 5) != nb.substr(0, 5);
            }
            EXPECT_TRUE(armArm) << "a collision the parts did not see is between the arms";
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_EQ(found, 3) << "no arm-arm collision in " << checked << " states free for each arm";
}
