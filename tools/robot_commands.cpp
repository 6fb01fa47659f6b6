#include "robot_commands.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "bolt/collision/acm.hpp"
#include "bolt/robot/srdf.hpp"

namespace bolt
{
namespace
{
[[noreturn]] void fail(const std::string &cmd, const Status &st)
{
    std::cerr << "bolt " << cmd << ": " << st.toString() << std::endl;
    throw CLI::RuntimeError(2);
}

struct InfoArgs
{
    std::string urdf, srdf, chain, scene;
    std::vector<std::string> joints;
    bool json = false, hulls = false;
    int samples = 1000;
};

void runInfo(const InfoArgs &a)
{
    RobotInfoOptions o;
    o.srdfPath = a.srdf;
    o.timingSamples = a.samples;
    o.convexHulls = a.hulls;
    if (!a.chain.empty())
    {
        auto colon = a.chain.find(':');
        if (colon == std::string::npos)
            fail("robot-info", Status::error("", "--chain", "expected BASE_LINK:TIP_LINK"));
        o.planning.chainBase = a.chain.substr(0, colon);
        o.planning.chainTip = a.chain.substr(colon + 1);
    }
    o.planning.joints = a.joints;
    o.scenePath = a.scene;
    Result<RobotInfo> r = describeRobot(a.urdf, o);
    if (!r)
        fail("robot-info", r.status());
    const RobotInfo &info = *r;
    if (a.json)
    {
        nlohmann::json j;
        j["name"] = info.name;
        j["urdf"] = info.file;
        j["srdf"] = info.srdf;
        j["variables"] = info.variables;
        j["joints"] = nlohmann::json::array();
        for (const auto &ji : info.joints)
        {
            nlohmann::json e{{"name", ji.name}, {"type", ji.type}, {"parent", ji.parent}, {"child", ji.child}};
            if (ji.type != "fixed")
            {
                e["lower"] = ji.lower;
                e["upper"] = ji.upper;
            }
            if (ji.variable >= 0)
                e["variable"] = ji.variable;
            if (!ji.mimicOf.empty())
                e["mimic"] = ji.mimicOf;
            j["joints"].push_back(e);
        }
        j["links"] = info.links;
        j["links_with_geometry"] = info.linksWithGeometry;
        j["geometry"] = {{"box", info.boxes},
                         {"sphere", info.spheres},
                         {"cylinder", info.cylinders},
                         {"mesh", info.meshes},
                         {"mesh_triangles", info.meshTriangles}};
        j["allowed_pairs"] = info.allowedPairs;
        j["checked_pairs"] = info.checkedPairs;
        j["obstacles"] = info.obstacles;
        j["named_states"] = nlohmann::json::object();
        for (const auto &s : info.namedStates)
            j["named_states"][s.first] = s.second ? "free" : "colliding";
        j["check"] = {{"samples", info.timingSamples},
                      {"microseconds_per_configuration", info.checkMicroseconds},
                      {"colliding_fraction", info.collidingFraction}};
        std::cout << j.dump(2) << std::endl;
        return;
    }
    std::printf("robot %s (%s)\n", info.name.c_str(), info.file.c_str());
    std::printf("planning variables: %zu\n", info.variables);
    std::printf("joints: %zu\n", info.joints.size());
    for (const auto &ji : info.joints)
    {
        if (ji.type == "fixed")
            continue;
        std::printf("  %-28s %-10s [%9.4f, %9.4f]%s%s%s\n", ji.name.c_str(), ji.type.c_str(), ji.lower, ji.upper,
                    ji.variable >= 0 ? ("  var " + std::to_string(ji.variable)).c_str() : "",
                    ji.mimicOf.empty() ? "" : "  mimics ", ji.mimicOf.c_str());
    }
    std::printf("links: %zu (%zu with collision geometry)\n", info.links.size(), info.linksWithGeometry);
    std::printf("geometry: %zu box, %zu sphere, %zu cylinder, %zu mesh (%zu triangles)\n", info.boxes, info.spheres,
                info.cylinders, info.meshes, info.meshTriangles);
    std::printf("allowed link pairs: %zu; geometry pairs checked: %zu; obstacles: %zu\n", info.allowedPairs,
                info.checkedPairs, info.obstacles);
    for (const auto &s : info.namedStates)
        std::printf("named state %s: %s (joints it does not name at their defaults)\n", s.first.c_str(),
                    s.second ? "free" : "colliding");
    std::printf("check time: %.2f us per configuration (%d random configurations, %.1f%% colliding)\n",
                info.checkMicroseconds, info.timingSamples, 100.0 * info.collidingFraction);
}

struct AcmArgs
{
    std::string urdf, out, base;
    int samples = 10000;
    std::uint64_t seed = 1;
};

void runAcm(const AcmArgs &a)
{
    Result<RobotModel> m = loadRobotModel(a.urdf);
    if (!m)
        fail("acm", m.status());
    auto model = std::make_shared<const RobotModel>(std::move(*m));
    Srdf srdf;
    if (!a.base.empty())
    {
        Result<Srdf> s = loadSrdf(a.base, *model);
        if (!s)
            fail("acm", s.status());
        srdf = std::move(*s);
    }
    if (srdf.robotName.empty())
        srdf.robotName = model->name();
    AcmOptions o;
    o.samples = a.samples;
    o.seed = a.seed;
    Result<AcmResult> r = generateAcm(model, o);
    if (!r)
        fail("acm", r.status());
    srdf.disabled = r->pairs;
    if (Status st = writeSrdf(a.out, srdf); !st)
        fail("acm", st);
    std::printf("%s: %zu of %zu link pairs disabled (adjacent %zu, default %zu, always %zu, never %zu; %d samples)\n",
                a.out.c_str(), r->pairs.size(), r->linkPairs, r->adjacent, r->defaultPose, r->always, r->never,
                r->samples);
}
}  // namespace

void registerRobotCommands(CLI::App &app)
{
    auto info = std::make_shared<InfoArgs>();
    CLI::App *ri = app.add_subcommand("robot-info",
                                      "Joints, limits, links, collision geometry, allowed pairs and "
                                      "the self-collision check time of a URDF robot");
    ri->add_option("ROBOT", info->urdf, "URDF file")->required();
    ri->add_option("--srdf", info->srdf, "SRDF file (disabled collision pairs, named states)");
    ri->add_flag("--json", info->json, "print JSON");
    ri->add_option("--samples", info->samples, "random configurations to time (default 1000)")
        ->check(CLI::NonNegativeNumber);
    ri->add_flag("--convex-hulls", info->hulls, "check meshes as their convex hulls");
    ri->add_option("--scene", info->scene, "scene file with static obstacles");
    ri->add_option("--chain", info->chain, "planning joints: the chain BASE_LINK:TIP_LINK");
    ri->add_option("--joints", info->joints, "planning joints: this list")->delimiter(',');
    ri->callback([info] { runInfo(*info); });

    auto acm = std::make_shared<AcmArgs>();
    CLI::App *ac = app.add_subcommand("acm",
                                      "Generate the SRDF disable_collisions list (adjacent, default-pose, "
                                      "always and never colliding pairs), as MoveIt's setup assistant does");
    ac->add_option("ROBOT", acm->urdf, "URDF file")->required();
    ac->add_option("--out", acm->out, "SRDF file to write")->required();
    ac->add_option("--samples", acm->samples, "random configurations (default 10000)")->check(CLI::NonNegativeNumber);
    ac->add_option("--seed", acm->seed, "seed of the random configurations (default 1)");
    ac->add_option("--srdf", acm->base, "SRDF whose groups and named states are kept in the output");
    ac->callback([acm] { runAcm(*acm); });
}
}  // namespace bolt
