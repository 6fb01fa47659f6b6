// URDF/SRDF loading: tree, joint types, planning joints, package:// resolution, bad input.
#include <gtest/gtest.h>

#include <cstdlib>

#include "bolt/robot/srdf.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
const char *kTwoLinks = R"(<robot name="t">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="arm"><collision><origin xyz="0 0 0.5" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

std::string errorOf(const std::string &urdf, const LoadOptions &o = {})
{
    auto r = loadRobotModel(urdf, o);
    EXPECT_FALSE(r.isOk());
    return r ? std::string() : r.status().toString();
}
}  // namespace

TEST(RobotModel, LoadsOurArm)
{
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/arm6/arm6.urdf");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->name(), "arm6");
    EXPECT_EQ(m->numVariables(), 6u);
    EXPECT_EQ(m->links().size(), 8u);
    EXPECT_EQ(m->links()[0].name, "base_link");
    std::size_t cylinders = 0;
    for (const Link &l : m->links())
        for (const Geometry &g : l.collision)
            cylinders += g.type == Geometry::Type::Cylinder;
    EXPECT_EQ(cylinders, 7u);
    for (std::size_t l = 1; l < m->links().size(); ++l)
        EXPECT_LT(m->links()[l].parentLink, static_cast<int>(l)) << "topological order";
}

TEST(RobotModel, PlanningJointsByChainAndList)
{
    const std::string urdf = bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12.urdf";
    auto all = bolt::test::loadOrDie(urdf);
    ASSERT_TRUE(all);
    EXPECT_EQ(all->numVariables(), 12u);
    LoadOptions o;
    o.planning.chainBase = "torso_link";
    o.planning.chainTip = "left_tool0";
    auto left = bolt::test::loadOrDie(urdf, o);
    ASSERT_TRUE(left);
    ASSERT_EQ(left->numVariables(), 6u);
    EXPECT_EQ(left->variableNames().front(), "left_shoulder_pan_joint");
    EXPECT_EQ(left->variableNames().back(), "left_wrist_3_joint");
    LoadOptions l;
    l.planning.joints = {"right_elbow_joint", "left_elbow_joint"};
    auto two = bolt::test::loadOrDie(urdf, l);
    ASSERT_TRUE(two);
    EXPECT_EQ(two->variableNames(), (std::vector<std::string>{"right_elbow_joint", "left_elbow_joint"}));
}

TEST(RobotModel, ChainWhoseLinksDoNotConnectIsAnError)
{
    LoadOptions o;
    o.planning.chainBase = "left_tool0";
    o.planning.chainTip = "right_tool0";
    const std::string e = errorOf(bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12.urdf", o);
    EXPECT_NE(e.find("dual_arm12.urdf"), std::string::npos) << e;
    EXPECT_NE(e.find("chain 'left_tool0' -> 'right_tool0'"), std::string::npos) << e;
    EXPECT_NE(e.find("do not connect"), std::string::npos) << e;
}

TEST(RobotModel, UnknownPlanningJointIsAnError)
{
    bolt::test::TempDir dir;
    LoadOptions o;
    o.planning.joints = {"nope"};
    const std::string e = errorOf(dir.file("t.urdf", kTwoLinks), o);
    EXPECT_NE(e.find("joint 'nope'"), std::string::npos) << e;
}

TEST(RobotModel, MalformedXmlNamesFileAndLine)
{
    bolt::test::TempDir dir;
    const std::string f = dir.file("bad.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
    const std::string e = errorOf(f);
    EXPECT_NE(e.find("bad.urdf"), std::string::npos) << e;
    EXPECT_NE(e.find("line"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(RobotModel, JointWithoutLimitsIsAnError)
{
    bolt::test::TempDir dir;
    std::string xml = kTwoLinks;
    xml.replace(xml.find("<limit"), xml.find("</joint>") - xml.find("<limit"), "");
    const std::string e = errorOf(dir.file("nolimit.urdf", xml));
    EXPECT_NE(e.find("nolimit.urdf"), std::string::npos) << e;
    EXPECT_NE(e.find("joint 'j1'"), std::string::npos) << e;
    EXPECT_NE(e.find("<limit>"), std::string::npos) << e;
}

TEST(RobotModel, MimicCycleIsAnError)
{
    bolt::test::TempDir dir;
    const std::string f = dir.file("cycle.urdf", R"(<robot name="c">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j2"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j1"/></joint>
</robot>)");
    const std::string e = errorOf(f);
    EXPECT_NE(e.find("cycle.urdf"), std::string::npos) << e;
    EXPECT_NE(e.find("mimic cycle"), std::string::npos) << e;
    EXPECT_NE(e.find("joint 'j"), std::string::npos) << e;
}

TEST(RobotModel, LinksThatAreNotATreeAreRefusedBeforeUrdfdom)
{
    // urdfdom leaks its half-built tree on some of these (tools/fuzz.sh found the first).
    const std::string lim = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
    auto joint = [&](const std::string &n, const std::string &p, const std::string &c)
    {
        return "<joint name=\"" + n + "\" type=\"revolute\"><parent link=\"" + p + "\"/><child link=\"" + c + "\"/>" +
               lim + "</joint>";
    };
    const std::string links = R"(<link name="a"/><link name="b"/><link name="c"/>)";
    const struct
    {
        std::string body, want;
    } cases[] = {
        {links + joint("j1", "a", "b") + joint("j2", "b", "b"), "joint 'j2': link 'b' is its own parent"},
        {links + joint("j1", "a", "b") + joint("j2", "c", "b"), "joint 'j2': link 'b' has two parent joints"},
        {links + joint("j1", "b", "c") + joint("j2", "c", "b"), "the joints form a loop"},
        {links + joint("j1", "a", "z"), "joint 'j1': names the unknown link 'z'"},
        {links + R"(<link name="a"/>)", "link 'a': defined twice"},
        {links + joint("j1", "a", "b") + joint("j1", "b", "c"), "joint 'j1': defined twice"},
    };
    bolt::test::TempDir dir;
    for (const auto &c : cases)
    {
        const std::string e = errorOf(dir.file("tree.urdf", "<robot name=\"t\">" + c.body + "</robot>"));
        EXPECT_NE(e.find("tree.urdf"), std::string::npos) << e;
        EXPECT_NE(e.find(c.want), std::string::npos) << c.want << " / " << e;
    }
}

TEST(RobotModel, MissingMeshNamesLinkAndUri)
{
    bolt::test::TempDir dir;
    std::string xml = kTwoLinks;
    xml.replace(xml.find("<box size=\"0.1 0.1 0.1\"/>"), std::string("<box size=\"0.1 0.1 0.1\"/>").size(),
                "<mesh filename=\"package://pkg/meshes/gone.stl\"/>");
    const std::string e = errorOf(dir.file("mesh.urdf", xml));
    EXPECT_NE(e.find("mesh.urdf"), std::string::npos) << e;
    EXPECT_NE(e.find("link 'base'"), std::string::npos) << e;
    EXPECT_NE(e.find("package://pkg/meshes/gone.stl"), std::string::npos) << e;
    EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST(RobotModel, PackageUrisResolveAgainstModelFolderAndSearchPath)
{
    bolt::test::TempDir dir;
    const std::string mesh = dir.file("elsewhere/pkg/meshes/m.stl", "solid x\nendsolid x\n");
    dir.file("model/inner/pkg2/m.stl", "solid x\nendsolid x\n");
    const std::string urdf = dir.file("model/r.urdf", "<robot name=\"r\"/>");
    EXPECT_EQ(resolveResource("package://pkg/meshes/m.stl", urdf, {}), "");
    EXPECT_EQ(resolveResource("package://pkg/meshes/m.stl", urdf, {dir.file("elsewhere")}), mesh);
    EXPECT_EQ(resolveResource("package://inner/pkg2/m.stl", urdf, {}), dir.file("model/inner/pkg2/m.stl"));
    EXPECT_EQ(resolveResource("inner/pkg2/m.stl", urdf, {}), dir.file("model/inner/pkg2/m.stl"));
    // The environment variable is a colon-separated search path.
    std::string xml = kTwoLinks;
    xml.replace(xml.find("<box size=\"0.1 0.1 0.1\"/>"), std::string("<box size=\"0.1 0.1 0.1\"/>").size(),
                "<mesh filename=\"package://pkg/meshes/m.stl\" scale=\"2 2 2\"/>");
    const std::string withMesh = dir.file("model/with_mesh.urdf", xml);
    const std::string envValue = "/nonexistent:" + dir.file("elsewhere");
    setenv("BOLT_PACKAGE_PATH", envValue.c_str(), 1);
    auto m = loadRobotModel(withMesh);
    unsetenv("BOLT_PACKAGE_PATH");
    ASSERT_TRUE(m.isOk()) << m.status().toString();
    const Geometry &g = m->links()[0].collision[0];
    EXPECT_EQ(g.meshPath, mesh);
    EXPECT_DOUBLE_EQ(g.meshScale.x(), 2.0);
}

TEST(Srdf, ParsesPairsStatesAndGroups)
{
    auto m = bolt::test::loadOrDie(bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12.urdf");
    ASSERT_TRUE(m);
    auto s = loadSrdf(bolt::test::sourceDir() + "/robots/dual_arm12/dual_arm12.srdf", *m);
    ASSERT_TRUE(s.isOk()) << s.status().toString();
    EXPECT_FALSE(s->disabled.empty());
    ASSERT_NE(s->findState("home"), nullptr);
    auto joints = groupJoints(*s, "both_arms", *m, "f");
    ASSERT_TRUE(joints.isOk()) << joints.status().toString();
    EXPECT_EQ(joints->size(), 12u);
    auto q = namedConfiguration(*s, "home", *m);
    ASSERT_TRUE(q.isOk());
    EXPECT_EQ(q->size(), 12u);
}

TEST(Srdf, UnknownLinkOrJointNamesFileAndElement)
{
    bolt::test::TempDir dir;
    auto m = loadRobotModel(dir.file("t.urdf", kTwoLinks));
    ASSERT_TRUE(m.isOk());
    auto bad =
        parseSrdf("<robot name=\"t\"><disable_collisions link1=\"base\" link2=\"ghost\" reason=\"Never\"/></robot>",
                  "t.srdf", *m);
    ASSERT_FALSE(bad.isOk());
    EXPECT_NE(bad.status().toString().find("t.srdf"), std::string::npos);
    EXPECT_NE(bad.status().toString().find("link2='ghost'"), std::string::npos) << bad.status().toString();
    auto badJoint = parseSrdf(
        "<robot name=\"t\"><group_state name=\"home\" group=\"g\"><joint name=\"j9\" "
        "value=\"0\"/></group_state></robot>",
        "t.srdf", *m);
    ASSERT_FALSE(badJoint.isOk());
    EXPECT_NE(badJoint.status().toString().find("joint 'j9'"), std::string::npos) << badJoint.status().toString();
    auto malformed = parseSrdf("<robot><group name=\"g\"></robot>", "t.srdf", *m);
    ASSERT_FALSE(malformed.isOk());
    EXPECT_NE(malformed.status().toString().find("malformed XML"), std::string::npos);
    // A namespace prefix on joint names is accepted when the plain name exists.
    auto prefixed = parseSrdf(
        "<robot name=\"t\"><group_state name=\"s\" group=\"g\"><joint name=\"ns/j1\" "
        "value=\"0.5\"/></group_state></robot>",
        "t.srdf", *m);
    ASSERT_TRUE(prefixed.isOk()) << prefixed.status().toString();
    EXPECT_EQ(prefixed->groupStates[0].values[0].first, "j1");
}

TEST(Srdf, WriteThenReadRoundTrips)
{
    bolt::test::TempDir dir;
    auto m = loadRobotModel(dir.file("t.urdf", kTwoLinks));
    ASSERT_TRUE(m.isOk());
    Srdf s;
    s.robotName = "t";
    s.disabled.push_back({"base", "arm", "Adjacent"});
    s.groupStates.push_back({"home", "all", {{"j1", 0.25}}});
    s.groups.push_back({"all", {}, {"j1"}, {}, {}});
    ASSERT_TRUE(writeSrdf(dir.file("t.srdf"), s).isOk());
    auto r = loadSrdf(dir.file("t.srdf"), *m);
    ASSERT_TRUE(r.isOk()) << r.status().toString();
    ASSERT_EQ(r->disabled.size(), 1u);
    EXPECT_EQ(r->disabled[0].reason, "Adjacent");
    EXPECT_DOUBLE_EQ(r->groupStates[0].values[0].second, 0.25);
}
