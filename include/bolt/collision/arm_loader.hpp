#pragma once
// Everything a job needs to plan for an arm, from files: the URDF model with its planning
// joints, the SRDF's allowed collisions, an optional scene, the collision world and ArmSpace.
// Errors name the file and the element, or the spec field (as the job key it came from).
#include <memory>
#include <string>
#include <vector>

#include "bolt/collision/arm_space.hpp"
#include "bolt/collision/world.hpp"
#include "bolt/robot/model.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
struct ArmSpec
{
    std::string urdf;   ///< required
    std::string srdf;   ///< optional: allowed collisions, and groups for `group`
    std::string scene;  ///< optional scene file (docs/FORMAT.md "Scene")
    /// Planning joints, first that is set: an SRDF group, a chain "BASE:TIP", a joint list;
    /// none: every movable non-mimic joint.
    std::string group, chain;
    std::vector<std::string> joints;
    double resolution = 0.02;  ///< ArmSpaceOptions::resolution (rad)
    bool convexHulls = false;  ///< WorldOptions::convexHulls
    bool selfCollision = true;
    /// Leave out of every check the links that a movable joint outside the planning joints
    /// moves (WorldOptions::ignoredLinks): one arm of a multi-arm robot on its own, a part of a
    /// composite roadmap; the arm-arm pairs are then the composite's to check. Default false:
    /// the other joints hold their passive values and their links are checked where they are.
    bool ignorePassiveLinks = false;
    std::string fieldPrefix = "space.robot";  ///< how errors name the spec's fields
};

struct LoadedArm
{
    std::shared_ptr<const RobotModel> model;
    std::shared_ptr<const CollisionWorld> world;
    std::shared_ptr<ArmSpace> space;
    std::vector<std::string> jointNames;  ///< planning joints in configuration order
    /// FNV-1a over the URDF, SRDF and scene file bytes (16 hex digits): which model a roadmap is for.
    std::string modelHash;
};

Result<LoadedArm> loadArm(const ArmSpec &spec);

/// The links that a movable joint outside the planning variables moves: every link below such a
/// joint (a mimic joint counts as its source joint). Sorted link indices.
std::vector<int> passiveLinks(const RobotModel &model);

/// LoadedArm::modelHash of the spec's files without loading them: FNV-1a over the bytes of the
/// URDF, SRDF and scene, in that order, skipping empty paths. Lets a caller that plans in another
/// scene check a roadmap against the files it was built from. Errors name the spec field of the
/// unreadable file (and its path), as loadArm's do for a file it cannot open.
Result<std::string> modelHash(const ArmSpec &spec);
}  // namespace bolt
