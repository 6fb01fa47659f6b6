// `bolt render` on robot jobs (issue 13): what a person can see of an arm roadmap, the tool-frame
// positions of its vertices and its edges in three orthographic views over the robot's links at
// a named pose (SRDF group_state), coloured by vertex type.
#include <cmath>
#include <ostream>
#include <sstream>

#include "bolt/render/render.hpp"
#include "bolt/robot/kinematics.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "internal/build_setup.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
namespace detail
{
int runArmRender(const RenderCommand &c, const Job &job, std::ostream &out, std::ostream &err)
{
    if (c.files.size() != 1)
        return badInput(err, Status::error("", "FILE", "robot jobs draw one roadmap at a time"));
    if (const Status o = checkOutput(c.out); !o)
        return badInput(err, o);
    auto arm = makeArm(job);
    if (!arm)
        return badInput(err, arm.status());
    auto rf = readRoadmapFile(c.files[0]);
    if (!rf)
        return badInput(err, rf.status());
    if (const Status names = jointsMatch(*rf, c.files[0], *arm, c.job); !names)
        return badInput(err, names);
    const RobotModel &model = *arm->model;
    const std::size_t d = arm->jointNames.size();
    // The pose: an SRDF group_state by name, else the middle of the joint limits.
    std::vector<double> pose(d);
    for (std::size_t i = 0; i < d; ++i)
        pose[i] = 0.5 * (arm->space->lower()[i] + arm->space->upper()[i]);
    std::string poseName = "mid-limits";
    if (!c.pose.empty())
    {
        if (job.robotSpec.srdf.empty())
            return badInput(err,
                            Status::error(c.job, "--pose", "needs an SRDF (space.robot.srdf) for its group states"));
        auto srdf = loadSrdf(job.robotSpec.srdf, model);
        if (!srdf)
            return badInput(err, srdf.status());
        const GroupState *gs = nullptr;
        std::string known;
        for (const auto &s : srdf->groupStates)
        {
            known += (known.empty() ? "" : ", ") + s.name;
            if (s.name == c.pose && !gs)
                gs = &s;
        }
        if (!gs)
            return badInput(err, Status::error(job.robotSpec.srdf, "--pose",
                                               "no group_state '" + c.pose + "' (there are: " + known + ")"));
        for (const auto &[joint, value] : gs->values)
            for (std::size_t i = 0; i < d; ++i)
                if (arm->jointNames[i] == joint)
                    pose[i] = value;
        poseName = c.pose;
    }
    // The tool link: --link, else the child link of the last planning joint.
    int tool = -1;
    for (const Joint &j : model.joints())
        if (j.variable == static_cast<int>(d) - 1)
            tool = j.childLink;
    if (!c.link.empty())
    {
        tool = -1;
        for (std::size_t k = 0; k < model.links().size(); ++k)
            if (model.links()[k].name == c.link)
                tool = static_cast<int>(k);
        if (tool < 0)
            return badInput(err, Status::error(job.robotSpec.urdf, "--link", "no link '" + c.link + "'"));
    }
    if (tool < 0)
        return badInput(err, Status::error(job.robotSpec.urdf, "--link", "no tool link found"));

    const Roadmap &g = rf->roadmap;
    WorkspaceDrawing dr;
    KinematicsData kd(model);
    auto at = [&](const Eigen::Isometry3d &T) {
        return std::array<double, 3>{T.translation().x(), T.translation().y(), T.translation().z()};
    };
    dr.points.reserve(g.numVertices());
    for (VertexId v = 0; v < g.numVertices(); ++v)
    {
        forwardKinematics(model, g.state(v), kd);
        dr.points.push_back(at(kd.linkPose[static_cast<std::size_t>(tool)]));
        dr.types.push_back(g.type(v));
    }
    const auto edges = g.edges();
    const std::size_t step =
        std::max<std::size_t>(1, (edges.size() + c.maxEdges - 1) / std::max<std::size_t>(1, c.maxEdges));
    for (std::size_t k = 0; k < edges.size(); k += step)
        dr.edges.emplace_back(edges[k].u, edges[k].v);
    forwardKinematics(model, pose.data(), kd);
    for (std::size_t k = 0; k < model.links().size(); ++k)
        if (model.links()[k].parentLink >= 0)
            dr.skeleton.emplace_back(at(kd.linkPose[static_cast<std::size_t>(model.links()[k].parentLink)]),
                                     at(kd.linkPose[k]));
    std::ostringstream title;
    title << model.name() << ": " << g.numVertices() << " vertices, " << g.numEdges() << " edges"
          << (step > 1 ? " (1 in " + std::to_string(step) + " drawn)" : std::string()) << "; "
          << model.links()[static_cast<std::size_t>(tool)].name << " positions; links at pose " << poseName;
    dr.title = title.str();
    const Status s = renderWorkspace(c.out, dr);
    if (!s)
    {
        err << "bolt: error: " << s.toString() << "\n";
        return kExitFailure;
    }
    out << "wrote " << c.out << "\n";
    return kExitOk;
}
}  // namespace detail
}  // namespace bolt
