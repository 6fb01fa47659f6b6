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
    {
        auto continuous = [&](const L1Metric &m)
        {
            std::vector<std::string> names;
            for (std::size_t i = 0; i < arm.jointNames.size(); ++i)
                if (m.wraps(i))
                    names.push_back(arm.jointNames[i]);
            return joinNames(names);
        };
        return Status::error(file, "/roadmap/continuous",
                             "continuous columns " + continuous(rf.roadmap.metric()) +
                                 " do not match the continuous joints of " + jobPath + " " +
                                 continuous(arm.space->metric()));
    }
    return Status::ok();
}
}  // namespace bolt::detail
