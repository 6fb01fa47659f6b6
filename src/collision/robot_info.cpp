#include <chrono>

#include "bolt/collision/acm.hpp"
#include "bolt/collision/world.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
Result<RobotInfo> describeRobot(const std::string &urdfPath, const RobotInfoOptions &options)
{
    LoadOptions loadOptions;
    loadOptions.planning = options.planning;
    Result<RobotModel> loaded = loadRobotModel(urdfPath, loadOptions);
    if (!loaded)
        return loaded.status();
    auto model = std::make_shared<const RobotModel>(std::move(*loaded));
    RobotInfo info;
    info.name = model->name();
    info.file = urdfPath;
    info.srdf = options.srdfPath;
    info.variables = model->numVariables();
    for (const Joint &j : model->joints())
    {
        RobotInfo::JointInfo ji;
        ji.name = j.name;
        ji.type = toString(j.type);
        ji.parent = model->links()[static_cast<std::size_t>(j.parentLink)].name;
        ji.child = model->links()[static_cast<std::size_t>(j.childLink)].name;
        if (j.mimicJoint >= 0)
            ji.mimicOf = model->joints()[static_cast<std::size_t>(j.mimicJoint)].name;
        ji.lower = j.lower;
        ji.upper = j.upper;
        ji.variable = j.variable;
        info.joints.push_back(std::move(ji));
    }
    for (const Link &l : model->links())
    {
        info.links.push_back(l.name);
        if (!l.collision.empty())
            ++info.linksWithGeometry;
        for (const Geometry &g : l.collision)
        {
            switch (g.type)
            {
                case Geometry::Type::Box:
                    ++info.boxes;
                    break;
                case Geometry::Type::Sphere:
                    ++info.spheres;
                    break;
                case Geometry::Type::Cylinder:
                    ++info.cylinders;
                    break;
                case Geometry::Type::Mesh:
                    ++info.meshes;
                    break;
            }
        }
    }
    Srdf srdf;
    if (!options.srdfPath.empty())
    {
        Result<Srdf> s = loadSrdf(options.srdfPath, *model);
        if (!s)
            return s.status();
        srdf = std::move(*s);
    }
    Scene scene;
    if (!options.scenePath.empty())
    {
        Result<Scene> sc = loadScene(options.scenePath);
        if (!sc)
            return sc.status();
        scene = std::move(*sc);
    }
    info.obstacles = scene.obstacles.size();
    WorldOptions wo;
    wo.convexHulls = options.convexHulls;
    wo.seed = options.seed;
    auto world = CollisionWorld::create(model, srdf.disabled, scene, wo);
    if (!world)
        return world.status();
    const CollisionWorld &w = **world;
    info.meshTriangles = w.numMeshTriangles();
    info.allowedPairs = w.numAllowedLinkPairs();
    info.checkedPairs = w.numCheckedPairs();
    auto ctx = w.makeContext();
    for (const GroupState &gs : srdf.groupStates)
    {
        Result<std::vector<double>> q = namedConfiguration(srdf, gs.name, *model);
        info.namedStates.emplace_back(gs.name, q && !w.inCollision(q->data(), *ctx));
    }
    // Timing on seeded random configurations.
    const std::size_t n = model->numVariables();
    const int samples = std::max(0, options.timingSamples);
    std::vector<double> qs(n * static_cast<std::size_t>(samples));
    Rng rng(options.seed, 2);
    const std::vector<double> lo = model->lowerBounds(), hi = model->upperBounds();
    for (int s = 0; s < samples; ++s)
        for (std::size_t i = 0; i < n; ++i)
            qs[static_cast<std::size_t>(s) * n + i] = rng.uniform(lo[i], hi[i]);
    std::size_t colliding = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < samples; ++s)
        colliding += w.inCollision(qs.data() + static_cast<std::size_t>(s) * n, *ctx) ? 1 : 0;
    auto t1 = std::chrono::steady_clock::now();
    info.timingSamples = samples;
    if (samples > 0)
    {
        info.checkMicroseconds = std::chrono::duration<double, std::micro>(t1 - t0).count() / samples;
        info.collidingFraction = static_cast<double>(colliding) / samples;
    }
    return info;
}
}  // namespace bolt
