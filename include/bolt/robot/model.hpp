#pragma once
// RobotModel: the constant part of a robot (Pinocchio-style Model/Data split; the per-thread
// buffers are KinematicsData in kinematics.hpp). Loaded from URDF by loadRobotModel.
//
// Units: metres and radians. Poses are Eigen isometries (child frame in parent frame).
// Ownership: a RobotModel is a value; share it as std::shared_ptr<const RobotModel>.
// Thread safety: every const member may be called from many threads at once.
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bolt/util/status.hpp"

namespace bolt
{
enum class JointType
{
    Fixed,
    Revolute,
    Continuous,
    Prismatic
};
const char *toString(JointType t);

/// A collision element of a link (URDF <collision>).
struct Geometry
{
    enum class Type
    {
        Box,
        Sphere,
        Cylinder,
        Mesh
    };
    Type type = Type::Box;
    /// Box: full side lengths; Sphere: radius in x; Cylinder: radius in x, length (along z) in y.
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    /// Mesh only: absolute path of the mesh file (package:// resolved) and its scale.
    std::string meshPath;
    Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
    /// Pose of the geometry in its link frame.
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};
const char *toString(Geometry::Type t);

struct Link
{
    std::string name;
    int parentJoint = -1;  ///< index into joints(); -1 for the root
    int parentLink = -1;   ///< index into links(); -1 for the root
    std::vector<Geometry> collision;
};

struct Joint
{
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1, childLink = -1;
    /// Pose of the joint frame in the parent link frame (URDF <origin>).
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit vector, joint frame
    /// Position limits. Continuous joints get [-pi, pi] (a planning convention: their
    /// configuration space is the circle, Bolt plans on one turn of it).
    double lower = 0.0, upper = 0.0;
    double velocity = 0.0;  ///< URDF velocity limit (0 when not given)
    /// Mimic: value = multiplier * value(mimicJoint) + offset. mimicJoint = -1 when not a mimic.
    int mimicJoint = -1;
    double multiplier = 1.0, offset = 0.0;
    /// Index of this joint in the planning variables, -1 when not a planning joint.
    int variable = -1;
    bool isMovable() const { return type != JointType::Fixed; }
};

/// How to choose the planning joints (the variables of the configuration space).
struct PlanningJoints
{
    /// When both are set, the movable non-mimic joints on the chain from base to tip.
    std::string chainBase, chainTip;
    /// Otherwise, when non-empty, exactly these joints in this order.
    std::vector<std::string> joints;
    /// Otherwise (default): every movable non-mimic joint, in the depth-first order of links().
};

struct LoadOptions
{
    PlanningJoints planning;
    /// Extra roots for package://NAME/... (besides the URDF's folder and its parents).
    /// Default: the colon-separated environment variable BOLT_PACKAGE_PATH.
    std::vector<std::string> packagePath;
    bool usePackagePathEnv = true;
    /// Fail when a mesh file cannot be found (default true).
    bool requireMeshFiles = true;
};

class RobotModel
{
public:
    const std::string &name() const { return name_; }
    const std::string &sourceFile() const { return file_; }
    /// Links in depth-first preorder of the tree (children in URDF order): a parent always comes
    /// before its children and every branch is contiguous; index 0 is the root.
    const std::vector<Link> &links() const { return links_; }
    /// Joints in the order their child links appear in links().
    const std::vector<Joint> &joints() const { return joints_; }
    /// Planning variables: variableJoints()[i] is the joint index of variable i.
    const std::vector<int> &variableJoints() const { return variableJoints_; }
    std::size_t numVariables() const { return variableJoints_.size(); }
    std::vector<double> lowerBounds() const;
    std::vector<double> upperBounds() const;
    /// One flag per variable: 1 for a continuous joint (a circle: bounds [-pi, pi], distance the
    /// shorter arc), else 0.
    std::vector<std::uint8_t> wrappingVariables() const;
    std::vector<std::string> variableNames() const;
    /// Value of every movable joint that is not a planning variable and not a mimic
    /// (indexed by joint): 0 clamped into its limits.
    double passiveValue(int joint) const { return passive_[static_cast<std::size_t>(joint)]; }
    /// Each variable at 0 clamped into its limits.
    std::vector<double> defaultConfiguration() const;

    int findLink(const std::string &name) const;   ///< -1 when absent
    int findJoint(const std::string &name) const;  ///< -1 when absent
    /// Mimic joints resolved to (source joint, multiplier, offset) of a non-mimic joint,
    /// indexed by joint; source = -1 for non-mimic joints.
    struct MimicSource
    {
        int joint = -1;
        double multiplier = 1.0, offset = 0.0;
    };
    const std::vector<MimicSource> &mimicSources() const { return mimic_; }

    /// Builds the derived tables and validates the tree; used by the loaders and by tests
    /// that build a model by hand. `file` names the source in errors.
    static Result<RobotModel> build(std::string name, std::string file, std::vector<Link> links,
                                    std::vector<Joint> joints, const PlanningJoints &planning);

private:
    std::string name_, file_;
    std::vector<Link> links_;
    std::vector<Joint> joints_;
    std::vector<int> variableJoints_;
    std::vector<double> passive_;
    std::vector<MimicSource> mimic_;
};

/// Loads a URDF. Errors name the file and the element (e.g. `joint 'elbow': no <limit>`).
/// Not for concurrent use with other urdfdom users: urdfdom's console log (a process-wide
/// setting) is switched off while it parses, because its messages become the Status instead.
Result<RobotModel> loadRobotModel(const std::string &urdfPath, const LoadOptions &options = {});

/// Resolves package://NAME/rest (and file://) against the URDF's folder, its parent folders and
/// `searchPath`: the first existing of DIR/NAME/rest. Plain relative paths resolve against the
/// URDF's folder. Returns the empty string when nothing exists.
std::string resolveResource(const std::string &uri, const std::string &urdfPath,
                            const std::vector<std::string> &searchPath);
}  // namespace bolt
