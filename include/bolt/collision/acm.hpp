#pragma once
// Allowed-collision-matrix generation, as MoveIt's setup assistant does it, and a robot summary
// for `bolt robot-info`. Library functions; the CLI in tools/robot_commands.cpp only prints.
// Both build their own CollisionWorld and run on the calling thread; results are values.
// Deterministic for a given seed (the timing fields of RobotInfo aside).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bolt/robot/model.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
struct AcmOptions
{
    /// Random configurations for the "Always" and "Never" tests (default 10000, MoveIt's).
    int samples = 10000;
    std::uint64_t seed = 1;  ///< stream 1 of this seed draws the samples
    /// Throws std::invalid_argument when samples < 0.
    void validate() const;
};

struct AcmResult
{
    /// Reasons: "Adjacent" (joined by a joint, across links without geometry), "Default"
    /// (colliding in the default configuration), "Always" (colliding in all samples),
    /// "Never" (colliding in none). Each link pair appears once, first reason wins, in that order.
    std::vector<DisabledPair> pairs;
    std::size_t adjacent = 0, defaultPose = 0, always = 0, never = 0;
    std::size_t linkPairs = 0;  ///< pairs of links with geometry considered
    int samples = 0;
};

/// Planning variables are sampled uniformly in their limits; other joints stay at their
/// default. The default configuration is RobotModel::defaultConfiguration() (every variable at
/// 0 clamped into its limits). Deterministic for a given seed. Errors: meshes that cannot be
/// loaded.
Result<AcmResult> generateAcm(std::shared_ptr<const RobotModel> model, const AcmOptions &options = {});

struct RobotInfoOptions
{
    std::string srdfPath;      ///< optional; its disabled pairs and named states are used
    PlanningJoints planning;   ///< default: every movable non-mimic joint
    std::string scenePath;     ///< optional scene file (static obstacles, docs/FORMAT.md)
    int timingSamples = 1000;  ///< random configurations timed (default 1000; negative counts as 0)
    std::uint64_t seed = 1;    ///< stream 2 of this seed draws them
    bool convexHulls = false;
};

struct RobotInfo
{
    struct JointInfo
    {
        std::string name, type, parent, child, mimicOf;
        double lower = 0, upper = 0;
        int variable = -1;
    };
    std::string name, file, srdf;
    std::vector<JointInfo> joints;
    std::vector<std::string> links;
    std::size_t linksWithGeometry = 0;
    std::size_t boxes = 0, spheres = 0, cylinders = 0, meshes = 0, meshTriangles = 0;
    std::size_t allowedPairs = 0, checkedPairs = 0;
    std::size_t obstacles = 0;
    std::size_t variables = 0;
    /// Named states of the SRDF and whether each is collision-free (joints a state does not
    /// name stay at their defaults).
    std::vector<std::pair<std::string, bool>> namedStates;
    int timingSamples = 0;
    double checkMicroseconds = 0;  ///< mean wall time of one check (FK, self and scene)
    double collidingFraction = 0;  ///< fraction of the timed random configurations in collision
};

Result<RobotInfo> describeRobot(const std::string &urdfPath, const RobotInfoOptions &options = {});
}  // namespace bolt
