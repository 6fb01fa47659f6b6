#pragma once
// Helpers shared by the run layer's commands (not public API): the one-line bad-input exit, the
// arm a robot command plans on, the check that a roadmap was built for that arm's joints, and the
// robot-job halves of bolt verify and bolt render.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/eval/arm_verify.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt::detail
{
/// "[a, b, c]"
std::string joinNames(const std::vector<std::string> &names);
/// The names of the metric's continuous (wrapping) columns, in order ("column K" past `names`).
std::vector<std::string> continuousColumns(const L1Metric &metric, const std::vector<std::string> &names);

/// Prints "bolt: error: FILE: FIELD: MESSAGE" and returns kExitBadInput.
int badInput(std::ostream &err, const Status &s);

/// The job's arm, in `scene` instead of space.robot.scene when it is not empty (field "--scene"
/// when that file cannot be opened).
Result<LoadedArm> armInScene(const Job &job, const std::string &scene);

/// The roadmap (read from `file`) names the arm's planning joints, in order, and has the same
/// continuous columns; else an error naming `/roadmap/joint_names` (or `/roadmap/continuous`)
/// and the job file.
Status jointsMatch(const RoadmapFile &rf, const std::string &file, const LoadedArm &arm, const std::string &jobPath);

/// The robot-job halves of runVerify and runRender, given the job those loaded.
int runArmVerify(const VerifyCommand &c, const Job &job, std::ostream &out, std::ostream &err);
int runArmRender(const RenderCommand &c, const Job &job, std::ostream &out, std::ostream &err);

/// bolt verify on a composite roadmap file (run/composite_command.cpp), with the options the
/// robot half resolved from the flags and the job.
int runCompositeVerify(const VerifyCommand &c, const Job &job, const ArmVerifyOptions &options, std::ostream &out,
                       std::ostream &err);
/// The flags a composite roadmap refuses: --scene (it is planned in the scene its parts were
/// built in) and --search-weight (its product search has no weight). An error naming the first.
Status compositeRefusesFlags(const std::string &file, const std::string &scene,
                             const std::optional<double> &searchWeight, const std::optional<double> &quickWeight,
                             const std::optional<std::size_t> &shortcutRounds);
/// The composite (read from `file`) was built for the model files whose hash is `hash` (the
/// job's URDF, SRDF and scene): else an error naming /composite@robot_model_hash.
Status compositeModelMatches(const CompositeRoadmapFile &cf, const std::string &file, const std::string &hash,
                             const std::string &jobPath);
/// The arms of a composite's parts: the job's robot with each part's joints as the planning
/// joints and the other joints' links left out (ArmSpec::ignorePassiveLinks).
Result<std::vector<LoadedArm>> compositePartArms(const Job &job, const CompositeRoadmapFile &cf);

/// The arm verification's figures as bolt verify --json prints them (`trusted` is
/// roadmap_trusted; `jointNames` name the joints of the separating bands), and as its table.
nlohmann::json verifyReportJson(const ArmVerifyReport &r, const VerifyCommand &c, bool trusted,
                                std::size_t referenceRuns, const std::vector<std::string> &jointNames);
void printVerifyText(const ArmVerifyReport &r, const std::string &file, const std::vector<std::string> &jointNames,
                     std::ostream &out);
/// verify.separation_sets by joint index in `jointNames` (the planning joints) into `o`; an
/// unknown joint is an error naming the job and the key.
Status resolveSeparationSets(const Job &job, const std::string &jobPath, const std::vector<std::string> &jointNames,
                             SeparationOptions &o);
/// bolt verify --records: one CSV row per query (written atomically; an error names the file).
Status writeVerifyRecords(const ArmVerifyReport &r, const std::vector<std::string> &jointNames,
                          const std::string &path);
/// The verification's re-check: the arm's world at a fifth of its motion resolution.
std::unique_ptr<ArmSpace> fineRecheck(const LoadedArm &arm);
}  // namespace bolt::detail
