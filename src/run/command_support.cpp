#include "internal/command_support.hpp"

#include <fstream>
#include <ostream>

namespace bolt::detail
{
std::string joinNames(const std::vector<std::string> &names)
{
    std::string s = "[";
    for (std::size_t i = 0; i < names.size(); ++i)
        s += (i ? ", " : "") + names[i];
    return s + "]";
}

std::vector<std::string> continuousColumns(const L1Metric &metric, const std::vector<std::string> &names)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < metric.dimension(); ++i)
        if (metric.wraps(i))
            out.push_back(i < names.size() ? names[i] : "column " + std::to_string(i));
    return out;
}

int badInput(std::ostream &err, const Status &s)
{
    err << "bolt: error: " << s.toString() << "\n";
    return kExitBadInput;
}

Result<LoadedArm> armInScene(const Job &job, const std::string &scene)
{
    if (scene.empty())
        return makeArm(job);
    if (!std::ifstream(scene))
        return Status::error(scene, "--scene", "cannot open");
    Job current = job;
    current.robotSpec.scene = scene;
    return makeArm(current);
}

Status jointsMatch(const RoadmapFile &rf, const std::string &file, const LoadedArm &arm, const std::string &jobPath)
{
    if (rf.meta.jointNames != arm.jointNames)
        return Status::error(file, "/roadmap/joint_names",
                             (rf.meta.jointNames.empty() ? std::string("missing") : joinNames(rf.meta.jointNames)) +
                                 " does not match the planning joints of " + jobPath + " " + joinNames(arm.jointNames));
    if (rf.roadmap.metric().wrapFlags() != arm.space->metric().wrapFlags())
        return Status::error(file, "/roadmap/continuous",
                             "continuous columns " + joinNames(continuousColumns(rf.roadmap.metric(), arm.jointNames)) +
                                 " do not match the continuous joints of " + jobPath + " " +
                                 joinNames(continuousColumns(arm.space->metric(), arm.jointNames)));
    return Status::ok();
}
}  // namespace bolt::detail
