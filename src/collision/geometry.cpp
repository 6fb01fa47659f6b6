#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "internal/fcl_geometry.hpp"

namespace bolt
{
namespace detail
{
namespace
{
void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent, const Eigen::Vector3d &scale,
             MeshData &out)
{
    const aiMatrix4x4 t = parent * node->mTransformation;
    for (unsigned i = 0; i < node->mNumMeshes; ++i)
    {
        const aiMesh *m = scene->mMeshes[node->mMeshes[i]];
        const int base = static_cast<int>(out.vertices.size());
        for (unsigned v = 0; v < m->mNumVertices; ++v)
        {
            aiVector3D p = t * m->mVertices[v];
            out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
        }
        for (unsigned f = 0; f < m->mNumFaces; ++f)
        {
            const aiFace &face = m->mFaces[f];
            if (face.mNumIndices != 3)
                continue;  // points and lines carry no volume
            out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                     base + static_cast<int>(face.mIndices[1]),
                                     base + static_cast<int>(face.mIndices[2])});
        }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        collect(scene, node->mChildren[c], t, scale, out);
}

void boundingSphere(const std::vector<Eigen::Vector3d> &pts, Eigen::Vector3d &center, double &radius)
{
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for (const auto &p : pts)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    center = 0.5 * (lo + hi);
    radius = 0.0;
    for (const auto &p : pts)
        radius = std::max(radius, (p - center).norm());
}
/// Axis-aligned box of the points, as an OBB with identity axes.
void boundingBox(const std::vector<Eigen::Vector3d> &pts, FclGeometry &out)
{
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for (const auto &p : pts)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    out.obbCenter = 0.5 * (lo + hi);
    out.obbAxes.setIdentity();
    out.obbHalf = 0.5 * (hi - lo);
}
/// A .dae file, or any file whose first 4 kB name a COLLADA root (Assimp also picks its reader
/// by content).
bool looksLikeCollada(const std::string &path)
{
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".dae")
        return true;
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head.find("<COLLADA") != std::string::npos;
}
}  // namespace

Result<MeshData> loadMesh(const std::string &path, const Eigen::Vector3d &scale)
{
    if (looksLikeCollada(path))
        if (Status st = checkColladaFile(path); !st)
            return st;
    Assimp::Importer importer;
    // Keep URDF coordinates: ROS tools ignore a COLLADA file's up axis.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene *scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                       aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        return Status::error(path, "mesh", std::string("cannot load mesh: ") + importer.GetErrorString());
    MeshData out;
    collect(scene, scene->mRootNode, aiMatrix4x4(), scale, out);
    if (out.triangles.empty())
        return Status::error(path, "mesh", "mesh has no triangles");
    for (std::size_t v = 0; v < out.vertices.size(); ++v)
        if (!out.vertices[v].allFinite())
            return Status::error(path, "mesh", "vertex " + std::to_string(v) + " is not finite (NaN or infinite)");
    return out;
}

Result<FclGeometry> GeometryFactory::make(const Geometry &g, const std::string &file, const std::string &context)
{
    using T = Geometry::Type;
    FclGeometry out;
    switch (g.type)
    {
        case T::Box:
            out.geometry = std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
            out.sphereRadius = 0.5 * g.size.norm();
            out.obbHalf = 0.5 * g.size;
            break;
        case T::Sphere:
            out.geometry = std::make_shared<fcl::Sphered>(g.size.x());
            out.sphereRadius = g.size.x();
            out.obbHalf = Eigen::Vector3d::Constant(g.size.x());
            break;
        case T::Cylinder:
            out.geometry = std::make_shared<fcl::Cylinderd>(g.size.x(), g.size.y());
            out.sphereRadius = std::hypot(g.size.x(), 0.5 * g.size.y());
            out.obbHalf = Eigen::Vector3d(g.size.x(), g.size.x(), 0.5 * g.size.y());
            break;
        case T::Mesh:
        {
            auto key = std::make_tuple(g.meshPath, g.meshScale.x(), g.meshScale.y(), g.meshScale.z());
            auto it = cache_.find(key);
            if (it != cache_.end())
                return it->second;
            Result<MeshData> mesh = loadMesh(g.meshPath, g.meshScale);
            if (!mesh)
            {
                const std::string &where = mesh.status().field();  // inside the mesh file, if more than "mesh"
                return Status::error(file,
                                     context + " mesh '" + g.meshPath + "'" + (where == "mesh" ? "" : " " + where),
                                     mesh.status().message());
            }
            std::shared_ptr<fcl::Convexd> convex;
            if (hulls_ || prefilter_)
            {
                MeshData hull = convexHull(mesh->vertices);
                if (!hull.triangles.empty())
                {
                    auto verts = std::make_shared<std::vector<Eigen::Vector3d>>(hull.vertices);
                    auto faces = std::make_shared<std::vector<int>>();
                    for (const auto &t : hull.triangles)
                        faces->insert(faces->end(), {3, t[0], t[1], t[2]});
                    convex = std::make_shared<fcl::Convexd>(verts, static_cast<int>(hull.triangles.size()), faces);
                    convex->computeLocalAABB();
                }
                if (hulls_)
                {
                    if (!convex)
                        return Status::error(file, context + " mesh '" + g.meshPath + "'", "degenerate convex hull");
                    out.geometry = convex;
                    out.triangles = hull.triangles.size();
                    boundingSphere(hull.vertices, out.sphereCenter, out.sphereRadius);
                    boundingBox(hull.vertices, out);
                    cache_[key] = out;
                    return out;
                }
            }
            out.hull = convex;  // null when the mesh is flat (no volume): no prefilter then
            MeshData data = std::move(*mesh);
            auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Triangle> tris;
            tris.reserve(data.triangles.size());
            for (const auto &t : data.triangles)
                tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                                  static_cast<std::size_t>(t[2]));
            bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(data.vertices.size()));
            bvh->addSubModel(data.vertices, tris);
            bvh->endModel();
            bvh->computeLocalAABB();
            out.geometry = bvh;
            out.triangles = data.triangles.size();
            boundingSphere(data.vertices, out.sphereCenter, out.sphereRadius);
            {
                // The BVH root's OBB (fitted by FCL to the mesh).
                const fcl::OBBd &obb = bvh->getBV(0).bv.obb;
                out.obbCenter = obb.To;
                out.obbAxes = obb.axis;
                out.obbHalf = obb.extent;
            }
            cache_[key] = out;
            return out;
        }
    }
    out.geometry->computeLocalAABB();
    return out;
}
}  // namespace detail
}  // namespace bolt
