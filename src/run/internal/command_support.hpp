#pragma once
// Helpers shared by the run layer's commands (not public API): the one-line bad-input exit, the
// arm a robot command plans on, the check that a roadmap was built for that arm's joints, and the
// robot-job halves of bolt verify and bolt render.
#include <iosfwd>
#include <string>
#include <vector>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt::detail
{
/// "[a, b, c]"
std::string joinNames(const std::vector<std::string> &names);

/// Prints "bolt: error: FILE: FIELD: MESSAGE" and returns kExitBadInput.
int badInput(std::ostream &err, const Status &s);

/// The job's arm, in `scene` instead of space.robot.scene when it is not empty (field "--scene"
/// when that file cannot be opened).
Result<collision::LoadedArm> armInScene(const Job &job, const std::string &scene);

/// The roadmap (read from `file`) names the arm's planning joints, in order; else an error
/// naming `/roadmap/joint_names` and the job file.
Status jointNamesMatch(const RoadmapFile &rf, const std::string &file, const collision::LoadedArm &arm,
                       const std::string &jobPath);

/// The robot-job halves of runVerify and runRender, given the job those loaded.
int runArmVerify(const VerifyCommand &c, const Job &job, std::ostream &out, std::ostream &err);
int runArmRender(const RenderCommand &c, const Job &job, std::ostream &out, std::ostream &err);
}  // namespace bolt::detail
