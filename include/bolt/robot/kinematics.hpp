#pragma once
// Forward kinematics into per-thread buffers (Pinocchio-style Model/Data split).
//
// Thread safety: forwardKinematics reads the model only; each thread owns its KinematicsData.
// Units: metres, radians. No heap allocation after the KinematicsData is constructed.
#include <Eigen/Geometry>

#include <vector>

#include "bolt/robot/model.hpp"

namespace bolt
{
/// Scratch and output buffers of forward kinematics for one model. Owned by one thread.
struct KinematicsData
{
    explicit KinematicsData(const RobotModel &model);
    /// Joint values indexed by joint (planning variables, mimics and passive joints filled in).
    std::vector<double> jointValue;
    /// World pose of every link frame (index as RobotModel::links()); the root is the identity.
    std::vector<Eigen::Isometry3d> linkPose;
};

/// Fills data.jointValue and data.linkPose for the planning configuration q
/// (model.numVariables() values, not range-checked).
void forwardKinematics(const RobotModel &model, const double *q, KinematicsData &data);

/// Motion of a single joint for value v: rotation about or translation along the joint axis.
Eigen::Isometry3d jointMotion(const Joint &joint, double v);
}  // namespace bolt
