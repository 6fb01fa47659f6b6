#pragma once
// OMPL adapters for a Bolt c-space: the state space of its columns, a state validity checker and
// a motion validator that call the CSpace. This header includes OMPL: include it only where
// OMPL is used.
//
// The joint state space (makeJointStateSpace):
// - a map, or an arm without continuous joints and without joint names: L1RealVectorStateSpace
//   of dimension d (OMPL's real vector space with Bolt's L1 distance; getMaximumExtent the sum of
//   the bounds' extents);
// - otherwise a CompoundStateSpace named "joints" of one component per column, in column order,
//   each named after its joint (/roadmap/joint_names; "column_i" without names) and of weight 1:
//   an SO2StateSpace for a continuous joint, a one-dimensional L1RealVectorStateSpace with the
//   joint's limits for the others. Its distance (the weighted sum of the components') is Bolt's
//   L1 with the shorter arc on continuous joints, term for term, and its interpolation goes the
//   shorter way round as Bolt's does, so OMPL planners walk the roadmap's edges as Bolt does.
//   This is the space of MoveIt-style named joints that `bolt export --format ompl` writes arm
//   roadmaps in and that BoltPlanner accepts.
//
// stateToColumns / columnsToState read and write a state of either kind as d doubles (OMPL's
// value locations, i.e. StateSpace::copyToReals order: the columns).
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "bolt/space/cspace.hpp"
#include "bolt/util/l1.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
class L1RealVectorStateSpace : public ompl::base::RealVectorStateSpace
{
public:
    explicit L1RealVectorStateSpace(unsigned dim) : RealVectorStateSpace(dim) {}
    double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
    /// The largest L1 distance: the sum of the bounds' extents (RealVectorStateSpace's is the L2
    /// diagonal, which is smaller, so OMPL's sanity checks failed and planners scaled their
    /// default ranges from it).
    double getMaximumExtent() const override;
};

/// The state space of a roadmap's columns (see above). `names`: empty or d names; throws
/// std::invalid_argument on a size mismatch.
ompl::base::StateSpacePtr makeJointStateSpace(const L1Metric &metric, const std::vector<double> &lower,
                                              const std::vector<double> &upper,
                                              const std::vector<std::string> &names = {});
/// Whether `space` is a space of these columns: a real vector space of dimension d for a metric
/// without continuous columns, or a compound whose components are, in column order, SO2 (for
/// each continuous column) and real vector spaces (the other columns). The error names the field
/// "state space".
Status checkJointStateSpace(const ompl::base::StateSpace &space, const L1Metric &metric);
/// The bounds of the columns of such a space ([-pi, pi] for SO2 components).
void columnBounds(const ompl::base::StateSpace &space, std::vector<double> &lower, std::vector<double> &upper);

/// The d columns of state `s` of `space` (a real vector space or a compound of SO2 and real
/// vector components), and back.
void stateToColumns(const ompl::base::StateSpace &space, const ompl::base::State *s, double *out);
void columnsToState(const ompl::base::StateSpace &space, const double *q, ompl::base::State *s);
std::vector<double> stateToColumns(const ompl::base::StateSpace &space, const ompl::base::State *s);

class CSpaceMotionValidator : public ompl::base::MotionValidator
{
public:
    CSpaceMotionValidator(ompl::base::SpaceInformation *si, const CSpace &space) : MotionValidator(si), space_(space) {}
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &lastValid) const override;
    /// CSpace::checkMotionBetweenValid: s1 and s2 are known valid (not checked again).
    bool checkMotionBetweenValid(const ompl::base::State *s1, const ompl::base::State *s2) const;

private:
    bool check(const ompl::base::State *s1, const ompl::base::State *s2, bool ends) const;
    const CSpace &space_;
};

/// SpaceInformation over `space` (which must outlive it), set up and ready: its state space is
/// makeJointStateSpace(space.metric(), bounds, names).
ompl::base::SpaceInformationPtr makeSpaceInformation(const CSpace &space, const std::vector<std::string> &names = {});
}  // namespace bolt
