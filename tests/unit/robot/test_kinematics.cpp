// Forward kinematics against the published UR5 Denavit-Hartenberg parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "bolt/robot/kinematics.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
/// Standard DH forward kinematics of the UR5 (base -> flange), written independently of the URDF.
Eigen::Isometry3d ur5Dh(const double *q)
{
    const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
    const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
    const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i)
    {
        const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
        Eigen::Matrix4d m;
        m << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0, 0, 0, 1;
        t = t * Eigen::Isometry3d(m);
    }
    return t;
}

Eigen::Isometry3d linkPose(const RobotModel &m, const KinematicsData &d, const std::string &name)
{
    int l = m.findLink(name);
    EXPECT_GE(l, 0) << name;
    return d.linkPose[static_cast<std::size_t>(l)];
}
}  // namespace

TEST(Kinematics, Arm6ZeroPoseToolPosition)
{
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/arm6/arm6.urdf");
    ASSERT_TRUE(m);
    ASSERT_EQ(m->numVariables(), 6u);
    KinematicsData data(*m);
    const double q[6] = {0, 0, 0, 0, 0, 0};
    forwardKinematics(*m, q, data);
    // Zero pose of the UR5 in DH base coordinates: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
    Eigen::Vector3d p = linkPose(*m, data, "tool0").translation();
    EXPECT_NEAR(p.x(), -0.81725, 1e-9);
    EXPECT_NEAR(p.y(), -0.19145, 1e-9);
    EXPECT_NEAR(p.z(), -0.005491, 1e-9);
    const double q2[6] = {M_PI / 2, 0, 0, 0, 0, 0};
    forwardKinematics(*m, q2, data);
    p = linkPose(*m, data, "tool0").translation();
    EXPECT_NEAR(p.x(), 0.19145, 1e-9);
    EXPECT_NEAR(p.y(), -0.81725, 1e-9);
    EXPECT_NEAR(p.z(), -0.005491, 1e-9);
    // Upper arm and forearm straight up: tool above the base at d1 - a2 - a3 + d5.
    const double q3[6] = {0, -M_PI / 2, 0, -M_PI / 2, 0, 0};
    forwardKinematics(*m, q3, data);
    p = linkPose(*m, data, "tool0").translation();
    EXPECT_NEAR(p.z(), 0.089159 + 0.425 + 0.39225 + 0.09465, 1e-9);
}

TEST(Kinematics, Arm6MatchesDhOnRandomConfigurations)
{
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/arm6/arm6.urdf");
    ASSERT_TRUE(m);
    KinematicsData data(*m);
    bolt::Rng rng(7, 0);
    for (int s = 0; s < 200; ++s)
    {
        double q[6];
        for (double &v : q)
            v = rng.uniform(-M_PI, M_PI);
        forwardKinematics(*m, q, data);
        Eigen::Isometry3d ref = ur5Dh(q), got = linkPose(*m, data, "tool0");
        EXPECT_LT((ref.translation() - got.translation()).norm(), 1e-9);
        EXPECT_LT((ref.linear() - got.linear()).norm(), 1e-9);
    }
}

TEST(Kinematics, SharedUr5ToolPositionsMatchDh)
{
    BOLT_REQUIRE_SHARED();
    auto m = bolt::test::loadOrDie(bolt::test::sharedRobots() + "/ur5/ur5_robot.urdf");
    ASSERT_TRUE(m);
    ASSERT_EQ(m->numVariables(), 6u);
    KinematicsData data(*m);
    const double q0[6] = {0, 0, 0, 0, 0, 0};
    forwardKinematics(*m, q0, data);
    // ROS base_link is the DH base turned by pi about z.
    Eigen::Vector3d p = linkPose(*m, data, "ee_link").translation();
    EXPECT_NEAR(p.x(), 0.81725, 1e-6);
    EXPECT_NEAR(p.y(), 0.19145, 1e-6);
    EXPECT_NEAR(p.z(), -0.005491, 1e-6);
    bolt::Rng rng(8, 0);
    for (int s = 0; s < 100; ++s)
    {
        double q[6];
        for (double &v : q)
            v = rng.uniform(-M_PI, M_PI);
        forwardKinematics(*m, q, data);
        Eigen::Isometry3d rel = linkPose(*m, data, "base").inverse() * linkPose(*m, data, "tool0");
        EXPECT_LT((rel.translation() - ur5Dh(q).translation()).norm(), 1e-6);
    }
}

TEST(Kinematics, MimicPrismaticAndContinuousJoints)
{
    bolt::test::TempDir dir;
    const std::string urdf = dir.file("m.urdf", R"(<robot name="m">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="follow" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="slide" multiplier="-2" offset="0.1"/></joint>
  <joint name="spin" type="continuous"><parent link="c"/><child link="d"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/></joint>
</robot>)");
    auto m = bolt::test::loadOrDie(urdf);
    ASSERT_TRUE(m);
    ASSERT_EQ(m->numVariables(), 2u);  // slide, spin; the mimic follows
    EXPECT_EQ(m->variableNames()[0], "slide");
    EXPECT_EQ(m->variableNames()[1], "spin");
    EXPECT_DOUBLE_EQ(m->lowerBounds()[1], -M_PI);
    EXPECT_DOUBLE_EQ(m->upperBounds()[1], M_PI);
    KinematicsData data(*m);
    const double q[2] = {0.3, M_PI / 2};
    forwardKinematics(*m, q, data);
    Eigen::Isometry3d d = data.linkPose[static_cast<std::size_t>(m->findLink("d"))];
    EXPECT_NEAR(d.translation().x(), 0.3, 1e-12);
    EXPECT_NEAR(d.translation().y(), -2 * 0.3 + 0.1, 1e-12);
    EXPECT_NEAR(d.translation().z(), 1.0, 1e-12);
    EXPECT_NEAR((d.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
}
