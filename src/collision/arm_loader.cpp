#include "bolt/collision/arm_loader.hpp"

#include <array>
#include <fstream>
#include <iterator>
#include <utility>

#include "bolt/robot/srdf.hpp"
#include "bolt/util/hash.hpp"

namespace bolt
{
namespace
{
bool hashFile(const std::string &path, Fnv1a &h)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return false;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    h.updateString(bytes);
    return true;
}

/// The spec's files with the field suffix each comes from, in hash order.
std::array<std::pair<const std::string *, const char *>, 3> specFiles(const ArmSpec &spec)
{
    return {{{&spec.urdf, ".urdf"}, {&spec.srdf, ".srdf"}, {&spec.scene, ".scene"}}};
}
}  // namespace

Result<LoadedArm> loadArm(const ArmSpec &spec)
{
    const std::string &f = spec.fieldPrefix;
    if (spec.urdf.empty())
        return Status::error("", f + ".urdf", "missing");
    if (!(spec.resolution > 0.0))
        return Status::error("", f + ".motion_resolution", "must be positive");
    LoadOptions lo;
    if (!spec.chain.empty())
    {
        const auto colon = spec.chain.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == spec.chain.size())
            return Status::error("", f + ".chain", "expected BASE_LINK:TIP_LINK");
        lo.planning.chainBase = spec.chain.substr(0, colon);
        lo.planning.chainTip = spec.chain.substr(colon + 1);
    }
    else
        lo.planning.joints = spec.joints;
    // A file the job names that cannot be opened is the job's error (its field); what is wrong
    // inside a file that opens is that file's (its element).
    for (const auto &[path, key] : specFiles(spec))
        if (!path->empty() && !std::ifstream(*path))
            return Status::error("", f + key, "cannot open " + *path);
    Result<RobotModel> m = loadRobotModel(spec.urdf, lo);
    if (!m)
        return m.status();
    Srdf srdf;
    if (!spec.srdf.empty())
    {
        Result<Srdf> s = loadSrdf(spec.srdf, *m);
        if (!s)
            return s.status();
        srdf = std::move(*s);
    }
    if (!spec.group.empty())
    {
        if (spec.srdf.empty())
            return Status::error("", f + ".group", "needs " + f + ".srdf");
        Result<std::vector<std::string>> joints = groupJoints(srdf, spec.group, *m, spec.srdf);
        if (!joints)
            return joints.status();
        lo.planning = {};
        lo.planning.joints = *joints;
        m = loadRobotModel(spec.urdf, lo);
        if (!m)
            return m.status();
    }
    Scene scene;
    if (!spec.scene.empty())
    {
        Result<Scene> sc = loadScene(spec.scene);
        if (!sc)
            return sc.status();
        scene = std::move(*sc);
    }
    LoadedArm arm;
    arm.model = std::make_shared<const RobotModel>(std::move(*m));
    WorldOptions wo;
    wo.convexHulls = spec.convexHulls;
    wo.selfCollision = spec.selfCollision;
    if (spec.ignorePassiveLinks)
        wo.ignoredLinks = passiveLinks(*arm.model);
    auto world = CollisionWorld::create(arm.model, srdf.disabled, scene, wo);
    if (!world)
        return world.status();
    arm.world = *world;
    ArmSpaceOptions ao;
    ao.resolution = spec.resolution;
    arm.space = std::make_shared<ArmSpace>(arm.world, ao);
    arm.jointNames = arm.model->variableNames();
    Result<std::string> hash = modelHash(spec);
    if (!hash)
        return hash.status();
    arm.modelHash = std::move(*hash);
    return arm;
}

std::vector<int> passiveLinks(const RobotModel &model)
{
    const auto &links = model.links();
    const auto &joints = model.joints();
    std::vector<char> moved(links.size(), 0);
    // links() is in depth-first preorder: a parent's flag is known before its children's.
    for (std::size_t l = 1; l < links.size(); ++l)
    {
        const int pj = links[l].parentJoint;
        bool passive = false;
        if (pj >= 0 && joints[static_cast<std::size_t>(pj)].isMovable())
        {
            int source = pj;
            const int mimic = model.mimicSources()[static_cast<std::size_t>(pj)].joint;
            if (mimic >= 0)
                source = mimic;
            passive = joints[static_cast<std::size_t>(source)].variable < 0;
        }
        const int parent = links[l].parentLink;
        moved[l] = passive || (parent >= 0 && moved[static_cast<std::size_t>(parent)]);
    }
    std::vector<int> out;
    for (std::size_t l = 0; l < links.size(); ++l)
        if (moved[l])
            out.push_back(static_cast<int>(l));
    return out;
}

Result<std::string> modelHash(const ArmSpec &spec)
{
    Fnv1a h;
    for (const auto &[path, key] : specFiles(spec))
        if (!path->empty() && !hashFile(*path, h))
            return Status::error("", spec.fieldPrefix + key, "cannot read " + *path);
    return h.hex();
}
}  // namespace bolt
