// Mesh formats through the public API: a one-link robot whose collision mesh is a cube of side
// 0.2 centred 1 m along +z (after the file's own transforms), probed with a small sphere.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "bolt/collision/world.hpp"
#include "test_support.hpp"

using namespace bolt;

namespace
{
// Cube [-0.1, 0.1]^2 x [0.9, 1.1]: 8 corners, 12 triangles (outward).
const double kV[8][3] = {{-0.1, -0.1, 0.9}, {0.1, -0.1, 0.9}, {0.1, 0.1, 0.9}, {-0.1, 0.1, 0.9},
                         {-0.1, -0.1, 1.1}, {0.1, -0.1, 1.1}, {0.1, 0.1, 1.1}, {-0.1, 0.1, 1.1}};
const int kF[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                       {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

std::string asciiStl()
{
    std::string s = "solid cube\n";
    for (const auto &f : kF)
    {
        s += " facet normal 0 0 0\n  outer loop\n";
        for (int k = 0; k < 3; ++k)
            s += "   vertex " + std::to_string(kV[f[k]][0]) + " " + std::to_string(kV[f[k]][1]) + " " +
                 std::to_string(kV[f[k]][2]) + "\n";
        s += "  endloop\n endfacet\n";
    }
    return s + "endsolid cube\n";
}

/// Binary STL whose 80-byte header starts with "solid" (as some exporters write).
std::string binaryStlStartingWithSolid()
{
    std::string s(80, ' ');
    std::memcpy(&s[0], "solid binary cube, not ascii", 28);
    std::uint32_t n = 12;
    s.append(reinterpret_cast<const char *>(&n), 4);
    for (const auto &f : kF)
    {
        float rec[12] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c)
                rec[3 + 3 * k + c] = static_cast<float>(kV[f[k]][c]);
        s.append(reinterpret_cast<const char *>(rec), sizeof(rec));
        s.append(2, '\0');
    }
    return s;
}

std::string obj()
{
    std::string s = "# cube\n";
    for (const auto &v : kV)
        s += "v " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    for (const auto &f : kF)
        s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
    return s;
}

/// COLLADA with up_axis Z_UP and the cube at z = 1 given in file coordinates: URDF tools keep
/// them (no rotation to Y-up).
std::string dae()
{
    std::string pos, idx;
    for (const auto &v : kV)
        pos += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " ";
    for (const auto &f : kF)
        idx += std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " ";
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="cube" name="cube"><mesh>
    <source id="cube-pos"><float_array id="cube-pos-array" count="24">)" +
           pos + R"(</float_array>
      <technique_common><accessor source="#cube-pos-array" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="cube-vtx"><input semantic="POSITION" source="#cube-pos"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#cube-vtx" offset="0"/><p>)" +
           idx + R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n">
    <instance_geometry url="#cube"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

std::string robotWithMesh(const std::string &file, const std::string &scale = "1 1 1")
{
    return "<robot name=\"m\"><link name=\"base\"/><link name=\"body\"><collision><geometry><mesh filename=\"" + file +
           "\" scale=\"" + scale +
           "\"/></geometry></collision></link>"
           "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"body\"/><axis xyz=\"0 0 1\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
}

/// Does a 1 cm ball at p touch the mesh?
bool probe(const std::shared_ptr<const RobotModel> &m, const Eigen::Vector3d &p, bool hulls = false)
{
    Scene scene;
    Obstacle o;
    o.name = "probe";
    o.geometry.type = Geometry::Type::Sphere;
    o.geometry.size = Eigen::Vector3d(0.01, 0, 0);
    o.geometry.origin.translation() = p;
    scene.obstacles.push_back(o);
    WorldOptions wo;
    wo.convexHulls = hulls;
    auto w = CollisionWorld::create(m, {}, scene, wo);
    EXPECT_TRUE(w.isOk()) << w.status().toString();
    if (!w)
        return false;
    auto ctx = (*w)->makeContext();
    const double q = 0.0;
    return (*w)->inCollision(&q, *ctx);
}

void expectCube(const std::string &name, const std::string &content, double scale = 1.0)
{
    bolt::test::TempDir dir;
    dir.file("meshes/" + name, content);
    const std::string s = std::to_string(scale);
    auto m = bolt::test::loadOrDie(dir.file("m.urdf", robotWithMesh("meshes/" + name, s + " " + s + " " + s)));
    ASSERT_TRUE(m);
    auto w = CollisionWorld::create(m, {});
    ASSERT_TRUE(w.isOk()) << name << ": " << w.status().toString();
    EXPECT_EQ((*w)->numMeshTriangles(), 12u) << name;
    // Surface at z = 0.9 * scale; the probe touches it from just below, misses it well below.
    EXPECT_TRUE(probe(m, Eigen::Vector3d(0, 0, 0.9 * scale - 0.005))) << name;
    EXPECT_FALSE(probe(m, Eigen::Vector3d(0, 0, 0.9 * scale - 0.05))) << name;
    EXPECT_TRUE(probe(m, Eigen::Vector3d(0.1 * scale + 0.005, 0, 1.0 * scale))) << name;
    EXPECT_FALSE(probe(m, Eigen::Vector3d(0.1 * scale + 0.05, 0, 1.0 * scale))) << name;
}
}  // namespace

TEST(Meshes, AsciiStl)
{
    expectCube("cube.stl", asciiStl());
}
TEST(Meshes, BinaryStlWhoseHeaderStartsWithSolid)
{
    const std::string bin = binaryStlStartingWithSolid();
    ASSERT_EQ(bin.size(), 84u + 50u * 12u);
    ASSERT_EQ(bin.compare(0, 5, "solid"), 0);
    expectCube("cube_binary.stl", bin);
}
TEST(Meshes, UpperCaseExtensionAndScale)
{
    expectCube("CUBE.STL", binaryStlStartingWithSolid(), 2.0);
}
TEST(Meshes, Obj)
{
    expectCube("cube.obj", obj());
}
TEST(Meshes, DaeKeepsUrdfCoordinates)
{
    expectCube("cube.dae", dae());
}

TEST(Meshes, ConvexHullIsConservative)
{
    // An L-shaped non-convex prism: the hull covers the notch, the exact mesh does not.
    bolt::test::TempDir dir;
    const double pts[6][2] = {{0, 0}, {0.4, 0}, {0.4, 0.1}, {0.1, 0.1}, {0.1, 0.4}, {0, 0.4}};
    std::string s = "# L\n";
    for (double z : {0.0, 0.1})
        for (const auto &p : pts)
            s += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(z) + "\n";
    // Caps (fan from vertex 0) and sides.
    for (int i = 1; i + 1 < 6; ++i)
    {
        s += "f 1 " + std::to_string(i + 2) + " " + std::to_string(i + 1) + "\n";
        s += "f 7 " + std::to_string(i + 7) + " " + std::to_string(i + 8) + "\n";
    }
    for (int i = 0; i < 6; ++i)
    {
        int a = i + 1, b = (i + 1) % 6 + 1;
        s += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(b + 6) + "\n";
        s += "f " + std::to_string(a) + " " + std::to_string(b + 6) + " " + std::to_string(a + 6) + "\n";
    }
    dir.file("l.obj", s);
    auto m = bolt::test::loadOrDie(dir.file("m.urdf", robotWithMesh("l.obj")));
    ASSERT_TRUE(m);
    const Eigen::Vector3d notch(0.2, 0.2, 0.05), inside(0.05, 0.05, 0.05), outside(0.6, 0.6, 0.05);
    EXPECT_FALSE(probe(m, notch, false));
    EXPECT_TRUE(probe(m, notch, true));
    EXPECT_FALSE(probe(m, outside, true));
    EXPECT_TRUE(probe(m, inside, true)) << "hulls are solid";
}

TEST(Meshes, MalformedMeshIsAnErrorNamingTheMesh)
{
    bolt::test::TempDir dir;
    dir.file("broken.stl", "this is not a mesh at all");
    auto m = bolt::test::loadOrDie(dir.file("m.urdf", robotWithMesh("broken.stl")));
    ASSERT_TRUE(m);
    auto w = CollisionWorld::create(m, {});
    ASSERT_FALSE(w.isOk());
    EXPECT_NE(w.status().toString().find("broken.stl"), std::string::npos) << w.status().toString();
    EXPECT_NE(w.status().toString().find("link 'body'"), std::string::npos) << w.status().toString();
}

namespace
{
/// The collision world's error for a robot whose mesh is `content` saved as `name` (or, with
/// no content, the file `name` itself); "accepted" when it loads.
std::string meshError(const std::string &name, const std::string &content)
{
    bolt::test::TempDir dir;
    if (!content.empty())
        dir.file(name, content);
    auto m = bolt::test::loadOrDie(dir.file("m.urdf", robotWithMesh(name)));
    if (!m)
        return "model did not load";
    auto w = CollisionWorld::create(m, {});
    return w.isOk() ? std::string("accepted") : w.status().toString();
}
}  // namespace

TEST(Meshes, ColladaWhoseCountsDisagreeWithItsContentIsRefusedBeforeAssimp)
{
    // Assimp trusts these counts (an index list shorter than its element says made it allocate
    // 1.3 GB from a 5 kB file: tools/fuzz.sh); the check compares them with the file's content.
    const std::string good = dae();
    auto edit = [&](const std::string &from, const std::string &to)
    {
        std::string s = good;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? s : s.replace(at, from.size(), to);
    };
    const struct
    {
        std::string content, want;
    } cases[] = {
        {edit("<p>", "<p>0 1 2 "), "holds 39 indices, its counts say 36"},
        {edit("<triangles count=\"12\">", "<triangles count=\"13\">"),
         "<triangles> (line 10): holds 36 indices, its counts say 39"},
        {edit("<triangles count=\"12\">", "<triangles count=\"99999\">"), "no larger than the file"},
        {edit("count=\"24\"", "count=\"25\""), "count=\"25\" but it holds 24 values"},
        {edit("<accessor source=\"#cube-pos-array\" count=\"8\"", "<accessor source=\"#cube-pos-array\" count=\"9\""),
         "reads 27 values of 'cube-pos-array', which holds 24"},
        {edit("<p>", "<p>7 8 9 "), "is past every source"},
        {edit("offset=\"0\"", "offset=\"1000000\""), "offset must be"},
        {edit("</COLLADA>", ""), "malformed COLLADA"},
        {edit("id=\"cube-pos-array\" count=\"24\"", "id=\"cube-pos-array\""), "<float_array> (line 5): has no count"},
        {edit("url=\"#cube\"", "url=\"#nothing\""), "url=\"#nothing\" names no element of the file"},
    };
    for (const auto &c : cases)
    {
        const std::string e = meshError("cube.dae", c.content);
        EXPECT_NE(e.find("cube.dae"), std::string::npos) << e;
        EXPECT_NE(e.find(c.want), std::string::npos) << c.want << " / " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    // COLLADA content behind another extension is checked too (Assimp also reads by content).
    EXPECT_NE(meshError("cube.mesh", cases[0].content).find("holds 39 indices"), std::string::npos);
}

TEST(Meshes, MeshWithANonFiniteVertexIsRefused)
{
    const std::string e = meshError("cube.obj", obj() + "v inf 0 0\nf 1 2 9\n");
    EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST(Meshes, TheRealColladaMeshesPassTheCheck)
{
    BOLT_REQUIRE_SHARED();
    int n = 0;
    for (const auto &e : std::filesystem::recursive_directory_iterator(bolt::test::sharedRobots()))
    {
        std::string ext = e.path().extension().string();
        for (char &c : ext)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".dae")
            continue;
        ++n;
        EXPECT_EQ(meshError(e.path().string(), ""), "accepted") << e.path();
    }
    EXPECT_GT(n, 0) << "no .dae file under " << bolt::test::sharedRobots();
}
