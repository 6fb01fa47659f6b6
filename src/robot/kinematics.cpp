#include "bolt/robot/kinematics.hpp"

namespace bolt
{
KinematicsData::KinematicsData(const RobotModel &model)
    : jointValue(model.joints().size(), 0.0), linkPose(model.links().size(), Eigen::Isometry3d::Identity())
{
}

Eigen::Isometry3d jointMotion(const Joint &joint, double v)
{
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    switch (joint.type)
    {
        case JointType::Revolute:
        case JointType::Continuous:
            m.linear() = Eigen::AngleAxisd(v, joint.axis).toRotationMatrix();
            break;
        case JointType::Prismatic:
            m.translation() = v * joint.axis;
            break;
        case JointType::Fixed:
            break;
    }
    return m;
}

void forwardKinematics(const RobotModel &model, const double *q, KinematicsData &data)
{
    const std::vector<Joint> &joints = model.joints();
    const auto &mimic = model.mimicSources();
    const std::size_t nj = joints.size();
    // Values of independent joints first, then mimics (whose sources are independent).
    for (std::size_t j = 0; j < nj; ++j)
    {
        const Joint &jt = joints[j];
        data.jointValue[j] =
            jt.variable >= 0 ? q[jt.variable] : (jt.isMovable() ? model.passiveValue(static_cast<int>(j)) : 0.0);
    }
    for (std::size_t j = 0; j < nj; ++j)
        if (mimic[j].joint >= 0)
            data.jointValue[j] =
                mimic[j].multiplier * data.jointValue[static_cast<std::size_t>(mimic[j].joint)] + mimic[j].offset;
    // Links are in topological order: the parent pose is always ready.
    const std::vector<Link> &links = model.links();
    data.linkPose[0].setIdentity();
    for (std::size_t l = 1; l < links.size(); ++l)
    {
        const Link &lk = links[l];
        const Joint &jt = joints[static_cast<std::size_t>(lk.parentJoint)];
        Eigen::Isometry3d &out = data.linkPose[l];
        out = data.linkPose[static_cast<std::size_t>(lk.parentLink)] * jt.origin;
        if (jt.isMovable())
            out = out * jointMotion(jt, data.jointValue[static_cast<std::size_t>(lk.parentJoint)]);
    }
}
}  // namespace bolt
