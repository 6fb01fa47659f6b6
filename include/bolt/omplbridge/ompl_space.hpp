#pragma once
// OMPL adapters for a Bolt c-space: an L1 real vector state space (getMaximumExtent stays the
// L2 diagonal of the bounds, as OMPL's), a state validity checker and a motion validator that
// call the CSpace. This header includes OMPL: include it only where OMPL is used.
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "bolt/space/cspace.hpp"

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

class CSpaceMotionValidator : public ompl::base::MotionValidator
{
public:
    CSpaceMotionValidator(ompl::base::SpaceInformation *si, const CSpace &space) : MotionValidator(si), space_(space) {}
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &lastValid) const override;

private:
    const CSpace &space_;
};

/// SpaceInformation over `space` (which must outlive it), set up and ready.
ompl::base::SpaceInformationPtr makeSpaceInformation(const CSpace &space);
}  // namespace bolt
