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

int badInput(std::ostream &err, const Status &s)
{
    err << "bolt: error: " << s.toString() << "\n";
    return kExitBadInput;
}

Result<collision::LoadedArm> armInScene(const Job &job, const std::string &scene)
{
    if (scene.empty())
        return makeArm(job);
    if (!std::ifstream(scene))
        return Status::error(scene, "--scene", "cannot open");
    Job current = job;
    current.robotSpec.scene = scene;
    return makeArm(current);
}

Status jointNamesMatch(const RoadmapFile &rf, const std::string &file, const collision::LoadedArm &arm,
                       const std::string &jobPath)
{
    if (rf.meta.jointNames == arm.jointNames)
        return Status::ok();
    return Status::error(file, "/roadmap/joint_names",
                         (rf.meta.jointNames.empty() ? std::string("missing") : joinNames(rf.meta.jointNames)) +
                             " does not match the planning joints of " + jobPath + " " + joinNames(arm.jointNames));
}
}  // namespace bolt::detail
