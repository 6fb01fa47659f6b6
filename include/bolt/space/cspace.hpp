#pragma once
// The configuration space seen by the spanner: a box in R^d with the L1 (Manhattan) metric,
// a state validity test and a straight-line motion test. States are plain arrays of
// `dimension()` doubles owned by the caller.
//
// Continuous joints: columns flagged in the metric (bolt/util/l1.hpp) are circles with bounds
// [-pi, pi]; their distance is the shorter arc, motions go the shorter way round, and samples
// drawn near pi or -pi wrap to the other end instead of being refused.
//
// Thread safety: every const member is safe to call from many threads at once; an
// implementation that needs scratch space keeps it per thread.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bolt/util/l1.hpp"

namespace bolt
{
class Rng;

class CSpace
{
public:
    /// `wraps`: empty, or d flags (1 = continuous joint, whose bounds must be exactly
    /// [-pi, pi]); throws std::invalid_argument otherwise.
    CSpace(std::vector<double> lower, std::vector<double> upper, std::vector<std::uint8_t> wraps = {});
    virtual ~CSpace() = default;

    std::size_t dimension() const { return lower_.size(); }
    const std::vector<double> &lower() const { return lower_; }
    const std::vector<double> &upper() const { return upper_; }

    /// True when q is inside the bounds and collision-free (with the space's clearance).
    virtual bool isValid(const double *q) const = 0;
    /// True when the straight segment a->b is valid (a and b included). The resolution is the
    /// implementation's; it must be at least as fine as documented for that space.
    virtual bool checkMotion(const double *a, const double *b) const = 0;
    /// checkMotion for a caller that knows a and b valid (isValid true: roadmap vertices,
    /// checked samples): the same answer, and an implementation may skip checking the two ends
    /// again. The builder's motions are all of this kind. This default checks them.
    virtual bool checkMotionBetweenValid(const double *a, const double *b) const { return checkMotion(a, b); }

    /// The metric: dimension and circle columns.
    const L1Metric &metric() const { return metric_; }
    /// L1 distance (the shorter arc on circle columns).
    double distance(const double *a, const double *b) const { return metric_.distance(a, b); }
    /// L2 diagonal of the bounds (OMPL's getMaximumExtent of a real vector space).
    double maximumExtent() const;
    bool inBounds(const double *q) const;

    /// Uniform in the bounds.
    void sampleUniform(Rng &rng, double *out) const;
    /// Uniform in the L1 ball of `radius` around `center`, intersected with the bounds
    /// (drawn inside the ball directly, so the acceptance rate does not fall with d; circle
    /// columns wrapped into [-pi, pi], never out of bounds).
    /// Returns false when `maxTries` draws all fell outside the bounds.
    bool sampleL1Ball(Rng &rng, const double *center, double radius, double *out, int maxTries = 100) const;
    /// out = a + s (b - a), the shorter way round on circle columns.
    void interpolate(const double *a, const double *b, double s, double *out) const
    {
        metric_.interpolate(a, b, s, out);
    }

private:
    std::vector<double> lower_, upper_;
    L1Metric metric_;
};

/// Uniform in the L1 ball of `radius` around `center` in R^d, bounds ignored (the draws of one
/// CSpace::sampleL1Ball attempt; the Bolt planner's repair samples).
void sampleInL1Ball(Rng &rng, const double *center, double radius, std::size_t d, double *out);
}  // namespace bolt
