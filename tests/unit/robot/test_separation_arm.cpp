// The separated pairs' estimate (eval/separation.hpp) on the real UR5 in its work cell
// (robots/scenes/ur5_cell.xml, ../shared/robots/ur5): the table under the arm leaves no valid
// state with the upper arm pointing down into it, and the shoulder-lift limits of +-pi keep the
// arm from turning the other way round, so the shoulder lift's range splits in two; no other
// joint's does. Pairs of states on the two sides are separated, and RRTConnect finds no path.
#include <gtest/gtest.h>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/eval/separation.hpp"
#include "bolt/eval/verify.hpp"
#include "bolt/omplbridge/baselines.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

TEST(ArmSeparation, TheWorkCellsTableSplitsTheShoulderLiftOfTheUr5)
{
    BOLT_REQUIRE_SHARED();
    ArmSpec spec;
    spec.urdf = bolt::test::sharedRobots() + "/ur5/ur5_joint_limited_robot.urdf";
    spec.srdf = bolt::test::sharedRobots() + "/ur5/ur5_joint_limited_robot.srdf";
    spec.scene = bolt::test::sourceDir() + "/robots/scenes/ur5_cell.xml";
    auto arm = loadArm(spec);
    ASSERT_TRUE(arm.isOk()) << arm.status().toString();
    const ArmSpace &space = *arm->space;
    ASSERT_EQ(arm->jointNames[1], "shoulder_lift_joint");

    SeparationOptions o;
    o.bins = 64;
    o.samplesPerBin = 300;
    o.pairBins = 0;
    const JointPieces p = JointPieces::estimate(space, o);
    for (std::size_t j = 0; j < 6; ++j)
        EXPECT_EQ(p.projections()[j].pieces, j == 1 ? 2u : 1u) << arm->jointNames[j];
    ASSERT_EQ(p.bands().size(), 1u);
    const EmptyBand band = p.bands()[0];
    EXPECT_EQ(band.joint, 1u);
    // Pointing down (+pi/2) lies inside it; horizontal (0 and +-pi) does not.
    EXPECT_GT(band.lo, 0.0);
    EXPECT_LT(band.lo, 0.5);
    EXPECT_GT(band.hi, 2.6);
    EXPECT_LT(band.hi, 3.1416);

    // Valid states on either side: separated, and RRTConnect does not join them.
    Rng rng(3, 0);
    std::vector<double> below(6), above(6);
    int found = 0;
    for (int t = 0; t < 200000 && found != 3; ++t)
    {
        std::vector<double> q(6);
        space.sampleUniform(rng, q.data());
        if (!space.isValid(q.data()))
            continue;
        if (q[1] > band.hi && !(found & 1))
        {
            above = q;
            found |= 1;
        }
        else if (q[1] < band.lo && !(found & 2))
        {
            below = q;
            found |= 2;
        }
    }
    ASSERT_EQ(found, 3);
    EXPECT_TRUE(p.separated(below.data(), above.data()));
    RrtConnectBaseline rrt(space);
    EXPECT_FALSE(rrt.plan(below, above, 1.0, false).solved);
}
