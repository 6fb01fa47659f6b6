#include <tinyxml2.h>

#include <filesystem>
#include <sstream>

#include "bolt/collision/world.hpp"

namespace bolt
{
namespace
{
bool parseVec(const char *s, int n, double *out)
{
    if (!s)
        return false;
    std::istringstream in(s);
    for (int i = 0; i < n; ++i)
        if (!(in >> out[i]))
            return false;
    std::string rest;
    return !(in >> rest);
}
}  // namespace

Result<Scene> loadScene(const std::string &path)
{
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    {
        if (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
            doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
            return Status::error(path, "", "cannot open file");
        return Status::error(path, "line " + std::to_string(doc.ErrorLineNum()),
                             std::string("malformed XML: ") + doc.ErrorName());
    }
    const tinyxml2::XMLElement *root = doc.FirstChildElement("scene");
    if (!root)
        return Status::error(path, "scene", "no <scene> root element");
    const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
    Scene scene;
    for (const tinyxml2::XMLElement *e = root->FirstChildElement(); e; e = e->NextSiblingElement())
    {
        const std::string tag = e->Name();
        Obstacle o;
        o.name = e->Attribute("name") ? e->Attribute("name") : tag + std::to_string(scene.obstacles.size());
        const std::string field = "<" + tag + "> '" + o.name + "' (line " + std::to_string(e->GetLineNum()) + ")";
        Geometry &g = o.geometry;
        double v[3] = {0, 0, 0};
        if (tag == "box")
        {
            g.type = Geometry::Type::Box;
            if (!parseVec(e->Attribute("size"), 3, v))
                return Status::error(path, field, "size must be three numbers");
            g.size = Eigen::Vector3d(v[0], v[1], v[2]);
        }
        else if (tag == "sphere")
        {
            g.type = Geometry::Type::Sphere;
            if (!parseVec(e->Attribute("radius"), 1, v))
                return Status::error(path, field, "radius must be a number");
            g.size = Eigen::Vector3d(v[0], 0, 0);
        }
        else if (tag == "cylinder")
        {
            g.type = Geometry::Type::Cylinder;
            if (!parseVec(e->Attribute("radius"), 1, v) || !parseVec(e->Attribute("length"), 1, v + 1))
                return Status::error(path, field, "radius and length must be numbers");
            g.size = Eigen::Vector3d(v[0], v[1], 0);
        }
        else if (tag == "mesh")
        {
            g.type = Geometry::Type::Mesh;
            const char *f = e->Attribute("filename");
            if (!f)
                return Status::error(path, field, "no filename");
            std::filesystem::path p(f);
            if (p.is_relative())
                p = dir / p;
            if (!std::filesystem::is_regular_file(p))
                return Status::error(path, field, "mesh file not found: " + p.string());
            g.meshPath = p.lexically_normal().string();
            if (e->Attribute("scale"))
            {
                if (!parseVec(e->Attribute("scale"), 3, v))
                    return Status::error(path, field, "scale must be three numbers");
                g.meshScale = Eigen::Vector3d(v[0], v[1], v[2]);
            }
        }
        else
            return Status::error(path, field, "unknown obstacle type");
        if (g.type != Geometry::Type::Mesh && !(g.size.array() >= 0).all())
            return Status::error(path, field, "negative size");
        if (const tinyxml2::XMLElement *org = e->FirstChildElement("origin"))
        {
            double xyz[3] = {0, 0, 0}, rpy[3] = {0, 0, 0};
            if (org->Attribute("xyz") && !parseVec(org->Attribute("xyz"), 3, xyz))
                return Status::error(path, field + " origin xyz", "must be three numbers");
            if (org->Attribute("rpy") && !parseVec(org->Attribute("rpy"), 3, rpy))
                return Status::error(path, field + " origin rpy", "must be three numbers");
            g.origin = Eigen::Isometry3d::Identity();
            g.origin.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
            // URDF convention: fixed-axis roll, pitch, yaw = Rz(yaw) Ry(pitch) Rx(roll).
            g.origin.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
        }
        scene.obstacles.push_back(std::move(o));
    }
    return scene;
}
}  // namespace bolt
