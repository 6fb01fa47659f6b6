#pragma once
// Private: Geometry -> FCL collision geometry (assimp for meshes).
#include <fcl/fcl.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "bolt/robot/model.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
namespace detail
{
struct FclGeometry
{
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    /// Bounding sphere in the geometry's own frame.
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();
    double sphereRadius = 0.0;
    /// Oriented bounding box in the geometry's own frame: centre, axes (columns), half extents.
    Eigen::Vector3d obbCenter = Eigen::Vector3d::Zero();
    Eigen::Matrix3d obbAxes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d obbHalf = Eigen::Vector3d::Zero();
    std::size_t triangles = 0;
    /// Meshes checked exactly: their convex hull (a solid that contains the mesh), used to
    /// prove separation cheaply. Null for primitives and in convex-hull mode.
    std::shared_ptr<fcl::CollisionGeometryd> hull;
};

/// Triangle soup of a mesh file, scaled; node transforms of the file applied.
struct MeshData
{
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
};

/// Loads a mesh with assimp (STL ASCII/binary, DAE with URDF axes, OBJ, ...). A COLLADA file is
/// first checked by checkColladaFile; a mesh with a vertex that is not finite is refused.
Result<MeshData> loadMesh(const std::string &path, const Eigen::Vector3d &scale);

/// The counts, offsets and indices of a COLLADA file against what the file holds (Assimp trusts
/// them; mesh_check.cpp). Errors name the file and the element with its line.
Status checkColladaFile(const std::string &path);

/// Convex hull of a point set (quickhull); triangles oriented outwards.
MeshData convexHull(const std::vector<Eigen::Vector3d> &points);

/// Caches meshes by (path, scale, hull) while a world is built.
class GeometryFactory
{
public:
    /// convexHulls: meshes become their hulls. hullPrefilter (exact mode only): also build each
    /// mesh's hull for the separation test.
    GeometryFactory(bool convexHulls, bool hullPrefilter) : hulls_(convexHulls), prefilter_(hullPrefilter) {}
    /// `context` names the element in errors (e.g. "link 'wrist_1_link'").
    Result<FclGeometry> make(const Geometry &g, const std::string &file, const std::string &context);

private:
    bool hulls_, prefilter_;
    std::map<std::tuple<std::string, double, double, double>, FclGeometry> cache_;
};
}  // namespace detail
}  // namespace bolt
