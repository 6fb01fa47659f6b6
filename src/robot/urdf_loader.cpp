// URDF loading: tinyxml2 first (syntax errors with line numbers, and the checks urdfdom does
// not make or reports only to its console: limits, mimic targets), then urdfdom for the model.
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bolt/robot/model.hpp"

namespace fs = std::filesystem;

namespace bolt
{
namespace
{
Eigen::Isometry3d toIsometry(const urdf::Pose &p)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    t.linear() = q.normalized().toRotationMatrix();
    return t;
}

std::vector<std::string> splitPath(const char *env)
{
    std::vector<std::string> out;
    if (!env)
        return out;
    std::string s(env), cur;
    for (char c : s)
    {
        if (c == ':')
        {
            if (!cur.empty())
                out.push_back(cur);
            cur.clear();
        }
        else
            cur += c;
    }
    if (!cur.empty())
        out.push_back(cur);
    return out;
}

/// Restores console_bridge's level on scope exit (urdfdom reports its errors there; we
/// report them as a Status instead).
struct QuietConsole
{
    console_bridge::LogLevel saved = console_bridge::getLogLevel();
    QuietConsole() { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); }
    ~QuietConsole() { console_bridge::setLogLevel(saved); }
};

Status prevalidate(const tinyxml2::XMLDocument &doc, const std::string &file)
{
    const tinyxml2::XMLElement *robot = doc.FirstChildElement("robot");
    if (!robot)
        return Status::error(file, "robot", "no <robot> root element");
    std::map<std::string, int> jointNames;
    for (const tinyxml2::XMLElement *j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
        if (const char *n = j->Attribute("name"))
            jointNames[n] = j->GetLineNum();
    for (const tinyxml2::XMLElement *j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    {
        const char *n = j->Attribute("name");
        const std::string line = " (line " + std::to_string(j->GetLineNum()) + ")";
        if (!n)
            return Status::error(file, "joint" + line, "joint without a name");
        const std::string field = "joint '" + std::string(n) + "'";
        const char *type = j->Attribute("type");
        if (!type)
            return Status::error(file, field, "no type" + line);
        std::string t(type);
        if (t == "floating" || t == "planar")
            return Status::error(file, field, "joint type '" + t + "' is not supported" + line);
        if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed")
            return Status::error(file, field, "unknown joint type '" + t + "'" + line);
        if (t == "revolute" || t == "prismatic")
        {
            const tinyxml2::XMLElement *lim = j->FirstChildElement("limit");
            if (!lim)
                return Status::error(file, field, "joint without <limit>" + line);
            if (!lim->Attribute("lower") || !lim->Attribute("upper"))
                return Status::error(file, field, "<limit> without lower/upper" + line);
        }
        if (const tinyxml2::XMLElement *mim = j->FirstChildElement("mimic"))
        {
            const char *target = mim->Attribute("joint");
            if (!target || !jointNames.count(target))
                return Status::error(file, field,
                                     "mimics unknown joint '" + std::string(target ? target : "") + "'" + line);
        }
        for (const char *tag : {"parent", "child"})
        {
            const tinyxml2::XMLElement *e = j->FirstChildElement(tag);
            if (!e || !e->Attribute("link"))
                return Status::error(file, field, std::string("no <") + tag + " link=...>" + line);
        }
    }
    // The links must form a tree. urdfdom finds most of this itself, but on some of these
    // refusals (a link that is its own child, a loop) its half-built tree holds itself in a
    // ring of shared pointers and is never freed (found by tools/fuzz.sh), so they are caught here.
    std::map<std::string, int> linkLines;
    for (const tinyxml2::XMLElement *l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    {
        const char *n = l->Attribute("name");
        const std::string line = " (line " + std::to_string(l->GetLineNum()) + ")";
        if (!n)
            return Status::error(file, "link" + line, "link without a name");
        if (!linkLines.emplace(n, l->GetLineNum()).second)
            return Status::error(file, "link '" + std::string(n) + "'",
                                 "defined twice (lines " + std::to_string(linkLines[n]) + " and " +
                                     std::to_string(l->GetLineNum()) + ")");
    }
    std::map<std::string, std::string> parentOf;  // child link -> parent link
    std::map<std::string, int> seenJoint;
    for (const tinyxml2::XMLElement *j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    {
        const std::string n = j->Attribute("name");
        const std::string field = "joint '" + n + "'";
        const std::string line = " (line " + std::to_string(j->GetLineNum()) + ")";
        if (!seenJoint.emplace(n, j->GetLineNum()).second)
            return Status::error(file, field, "defined twice" + line);
        const std::string parent = j->FirstChildElement("parent")->Attribute("link");
        const std::string child = j->FirstChildElement("child")->Attribute("link");
        for (const std::string *l : {&parent, &child})
            if (!linkLines.count(*l))
                return Status::error(file, field, "names the unknown link '" + *l + "'" + line);
        if (parent == child)
            return Status::error(file, field, "link '" + child + "' is its own parent" + line);
        if (parentOf.count(child))
            return Status::error(file, field, "link '" + child + "' has two parent joints" + line);
        parentOf[child] = parent;
    }
    for (const auto &entry : parentOf)
    {
        std::string l = entry.first;
        for (std::size_t steps = 0; parentOf.count(l); ++steps)
        {
            if (steps > parentOf.size())
                return Status::error(file, "link '" + entry.first + "'", "the joints form a loop through this link");
            l = parentOf[l];
        }
    }
    return Status::ok();
}
}  // namespace

std::string resolveResource(const std::string &uri, const std::string &urdfPath,
                            const std::vector<std::string> &searchPath)
{
    const fs::path modelDir = fs::absolute(fs::path(urdfPath)).parent_path();
    auto exists = [](const fs::path &p)
    {
        std::error_code ec;
        return fs::is_regular_file(p, ec);
    };
    const std::string pkg = "package://", fileUri = "file://";
    if (uri.compare(0, pkg.size(), pkg) == 0)
    {
        std::string rest = uri.substr(pkg.size());
        auto slash = rest.find('/');
        if (slash == std::string::npos)
            return {};
        const std::string name = rest.substr(0, slash), tail = rest.substr(slash + 1);
        std::vector<fs::path> roots;
        for (fs::path d = modelDir; !d.empty(); d = d.parent_path())
        {
            roots.push_back(d);
            if (d.filename() == name && exists(d / tail))
                return (d / tail).lexically_normal().string();  // the URDF lives inside package NAME
            if (d == d.parent_path())
                break;
        }
        for (const std::string &s : searchPath)
            roots.emplace_back(s);
        for (const fs::path &r : roots)
            if (exists(r / name / tail))
                return (r / name / tail).lexically_normal().string();
        return {};
    }
    fs::path p = uri.compare(0, fileUri.size(), fileUri) == 0 ? fs::path(uri.substr(fileUri.size())) : fs::path(uri);
    if (p.is_relative())
        p = modelDir / p;
    return exists(p) ? p.lexically_normal().string() : std::string();
}

Result<RobotModel> loadRobotModel(const std::string &urdfPath, const LoadOptions &options)
{
    std::ifstream in(urdfPath, std::ios::binary);
    if (!in)
        return Status::error(urdfPath, "", "cannot open file");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string xml = ss.str();

    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
        return Status::error(urdfPath, "line " + std::to_string(doc.ErrorLineNum()),
                             std::string("malformed XML: ") + doc.ErrorName());
    if (Status st = prevalidate(doc, urdfPath); !st)
        return st;

    urdf::ModelInterfaceSharedPtr um;
    {
        QuietConsole quiet;
        um = urdf::parseURDF(xml);
    }
    if (!um)
        return Status::error(urdfPath, "robot", "urdfdom rejected the model (bad element or attribute)");

    std::vector<std::string> searchPath = options.packagePath;
    if (options.usePackagePathEnv)
        for (const std::string &s : splitPath(std::getenv("BOLT_PACKAGE_PATH")))
            searchPath.push_back(s);

    // Links and joints in file order.
    const tinyxml2::XMLElement *robotEl = doc.FirstChildElement("robot");
    std::vector<Link> links;
    std::map<std::string, int> linkIndex;
    for (const tinyxml2::XMLElement *e = robotEl->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
    {
        const char *n = e->Attribute("name");
        if (!n || linkIndex.count(n))
            continue;
        auto it = um->links_.find(n);
        if (it == um->links_.end())
            continue;
        const urdf::Link &ul = *it->second;
        Link lk;
        lk.name = n;
        std::vector<urdf::CollisionSharedPtr> cols = ul.collision_array;
        if (cols.empty() && ul.collision)
            cols.push_back(ul.collision);
        for (const urdf::CollisionSharedPtr &c : cols)
        {
            if (!c || !c->geometry)
                continue;
            Geometry g;
            g.origin = toIsometry(c->origin);
            switch (c->geometry->type)
            {
                case urdf::Geometry::BOX:
                {
                    auto *b = static_cast<const urdf::Box *>(c->geometry.get());
                    g.type = Geometry::Type::Box;
                    g.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
                    break;
                }
                case urdf::Geometry::SPHERE:
                {
                    auto *s = static_cast<const urdf::Sphere *>(c->geometry.get());
                    g.type = Geometry::Type::Sphere;
                    g.size = Eigen::Vector3d(s->radius, 0, 0);
                    break;
                }
                case urdf::Geometry::CYLINDER:
                {
                    auto *cy = static_cast<const urdf::Cylinder *>(c->geometry.get());
                    g.type = Geometry::Type::Cylinder;
                    g.size = Eigen::Vector3d(cy->radius, cy->length, 0);
                    break;
                }
                case urdf::Geometry::MESH:
                {
                    auto *m = static_cast<const urdf::Mesh *>(c->geometry.get());
                    g.type = Geometry::Type::Mesh;
                    g.meshScale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
                    g.meshPath = resolveResource(m->filename, urdfPath, searchPath);
                    if (g.meshPath.empty())
                    {
                        if (options.requireMeshFiles)
                            return Status::error(urdfPath,
                                                 "link '" + lk.name + "' collision mesh '" + m->filename + "'",
                                                 "mesh file not found");
                        g.meshPath = m->filename;
                    }
                    break;
                }
                default:
                    return Status::error(urdfPath, "link '" + lk.name + "'", "unsupported collision geometry");
            }
            if (g.type != Geometry::Type::Mesh && !(g.size.array() >= 0.0).all())
                return Status::error(urdfPath, "link '" + lk.name + "'", "negative geometry size");
            lk.collision.push_back(std::move(g));
        }
        linkIndex[lk.name] = static_cast<int>(links.size());
        links.push_back(std::move(lk));
    }

    std::vector<Joint> joints;
    std::map<std::string, int> jointIndex;
    std::vector<std::string> mimicNames;
    for (const tinyxml2::XMLElement *e = robotEl->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
    {
        const std::string n = e->Attribute("name");
        auto it = um->joints_.find(n);
        if (it == um->joints_.end() || jointIndex.count(n))
            continue;
        const urdf::Joint &uj = *it->second;
        Joint jt;
        jt.name = n;
        switch (uj.type)
        {
            case urdf::Joint::REVOLUTE:
                jt.type = JointType::Revolute;
                break;
            case urdf::Joint::CONTINUOUS:
                jt.type = JointType::Continuous;
                break;
            case urdf::Joint::PRISMATIC:
                jt.type = JointType::Prismatic;
                break;
            case urdf::Joint::FIXED:
                jt.type = JointType::Fixed;
                break;
            default:
                return Status::error(urdfPath, "joint '" + n + "'", "unsupported joint type");
        }
        auto pl = linkIndex.find(uj.parent_link_name), cl = linkIndex.find(uj.child_link_name);
        if (pl == linkIndex.end())
            return Status::error(urdfPath, "joint '" + n + "'", "unknown parent link '" + uj.parent_link_name + "'");
        if (cl == linkIndex.end())
            return Status::error(urdfPath, "joint '" + n + "'", "unknown child link '" + uj.child_link_name + "'");
        jt.parentLink = pl->second;
        jt.childLink = cl->second;
        jt.origin = toIsometry(uj.parent_to_joint_origin_transform);
        Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
        if (jt.isMovable())
        {
            if (axis.norm() < 1e-12)
                return Status::error(urdfPath, "joint '" + n + "'", "zero axis");
            jt.axis = axis.normalized();
        }
        if (jt.type == JointType::Continuous)
        {
            jt.lower = -M_PI;
            jt.upper = M_PI;
        }
        else if (jt.isMovable() && uj.limits)
        {
            jt.lower = uj.limits->lower;
            jt.upper = uj.limits->upper;
        }
        if (uj.limits)
            jt.velocity = uj.limits->velocity;
        if (uj.mimic)
        {
            jt.multiplier = uj.mimic->multiplier;
            jt.offset = uj.mimic->offset;
        }
        mimicNames.push_back(uj.mimic ? uj.mimic->joint_name : std::string());
        jointIndex[n] = static_cast<int>(joints.size());
        joints.push_back(std::move(jt));
    }
    for (std::size_t j = 0; j < joints.size(); ++j)
        if (!mimicNames[j].empty())
        {
            auto it = jointIndex.find(mimicNames[j]);
            if (it == jointIndex.end())
                return Status::error(urdfPath, "joint '" + joints[j].name + "'",
                                     "mimics unknown joint '" + mimicNames[j] + "'");
            joints[j].mimicJoint = it->second;
        }
    return RobotModel::build(um->getName(), urdfPath, std::move(links), std::move(joints), options.planning);
}
}  // namespace bolt
