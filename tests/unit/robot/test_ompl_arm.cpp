// The OMPL adapters (omplbridge) on an arm: OMPL's validity and motion checks agree with
// ArmSpace, and OMPL's RRTConnect plans with them around an obstacle.
#include <gtest/gtest.h>

#include <cmath>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "bolt/collision/arm_space.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;
namespace ob = ompl::base;

namespace
{
std::shared_ptr<ArmSpace> arm6WithPlate()
{
    const std::string base = bolt::test::sourceDir() + "/robots/arm6/arm6";
    auto m = bolt::test::loadOrDie(base + ".urdf");
    if (!m)
        return nullptr;
    auto s = loadSrdf(base + ".srdf", *m);
    EXPECT_TRUE(s.isOk());
    Obstacle o;
    o.name = "plate";
    o.geometry.type = Geometry::Type::Box;
    o.geometry.size = Eigen::Vector3d(0.55, 0.02, 0.6);
    o.geometry.origin.translation() = Eigen::Vector3d(-0.575, 0.45, 0.0);
    Scene scene;
    scene.obstacles.push_back(o);
    auto w = CollisionWorld::create(m, s->disabled, scene);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    return std::make_shared<ArmSpace>(*w);
}

void setState(ob::State *st, const double *q, std::size_t d)
{
    for (std::size_t i = 0; i < d; ++i)
        st->as<ob::RealVectorStateSpace::StateType>()->values[i] = q[i];
}
}  // namespace

TEST(OmplArm, AdaptersAgreeWithArmSpace)
{
    auto space = arm6WithPlate();
    ASSERT_TRUE(space);
    auto si = makeSpaceInformation(*space);
    const std::size_t d = space->dimension();
    EXPECT_EQ(si->getStateDimension(), d);
    ob::State *a = si->allocState(), *b = si->allocState();
    Rng rng(3, 0);
    std::vector<double> qa(d), qb(d);
    int valid = 0, invalid = 0, motionsChecked = 0;
    for (int i = 0; i < 200; ++i)
    {
        space->sampleUniform(rng, qa.data());
        space->sampleUniform(rng, qb.data());
        setState(a, qa.data(), d);
        setState(b, qb.data(), d);
        const bool v = space->isValid(qa.data());
        EXPECT_EQ(si->isValid(a), v);
        (v ? valid : invalid)++;
        EXPECT_DOUBLE_EQ(si->distance(a, b), space->distance(qa.data(), qb.data()));  // L1
        if (v && space->isValid(qb.data()))
        {
            EXPECT_EQ(si->checkMotion(a, b), space->checkMotion(qa.data(), qb.data()));
            ++motionsChecked;
        }
    }
    EXPECT_GT(valid, 0);
    EXPECT_GT(invalid, 0);
    EXPECT_GT(motionsChecked, 0);
    si->freeState(a);
    si->freeState(b);
}

TEST(OmplArm, RrtConnectPlansAroundThePlate)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = arm6WithPlate();
    ASSERT_TRUE(space);
    // Stretched arm, shoulder pan -0.3 and -1.2 rad: both clear; the straight motion sweeps through
    // the plate (test_arm_space.cpp checks that), so the planner must go around it.
    const double qs[6] = {-0.3, 0, 0, 0, 0, 0}, qg[6] = {-1.2, 0, 0, 0, 0, 0};
    ASSERT_TRUE(space->isValid(qs));
    ASSERT_TRUE(space->isValid(qg));
    auto si = makeSpaceInformation(*space);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    for (int i = 0; i < 6; ++i)
    {
        start[i] = qs[i];
        goal[i] = qg[i];
    }
    pdef->setStartAndGoalStates(start, goal);
    ompl::geometric::RRTConnect planner(si);
    planner.setProblemDefinition(pdef);
    planner.setup();
    ASSERT_TRUE(planner.solve(ob::timedPlannerTerminationCondition(10.0)) == ob::PlannerStatus::EXACT_SOLUTION);
    auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    ASSERT_GE(path->getStateCount(), 2u);
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
        EXPECT_TRUE(space->checkMotion(path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values,
                                       path->getState(i + 1)->as<ob::RealVectorStateSpace::StateType>()->values));
}
