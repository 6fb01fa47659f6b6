#pragma once
// ArmSpace: a robot arm as the spanner's configuration space (bolt::CSpace): the box of the
// planning joints' limits with the L1 metric, validity = inside the limits and collision-free
// (self and scene), motions checked by interpolation.
//
// Motion check: a straight joint-space segment a->b is split into n = ceil(max_i |b_i - a_i| /
// resolution) equal steps (so no joint moves more than `resolution` between checked states; a
// continuous joint moves the shorter way round, |b_i - a_i| its shorter arc);
// the n + 1 states are checked endpoints first, then in bisection order (midpoint, quarter
// points, ...), and the first invalid state stops the check.
//
// Thread safety: isValid and checkMotion may be called from many threads at once. Each call
// borrows a CollisionContext from a pool owned by the space (a thread that calls again gets a
// warm one back; the pool grows to the peak number of concurrent callers).
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "bolt/collision/world.hpp"
#include "bolt/space/cspace.hpp"

namespace bolt
{
struct ArmSpaceOptions
{
    /// Largest joint step (radians, or metres for prismatic joints) between checked states of a
    /// motion (default 0.02 rad, about 1.1 degrees).
    double resolution = 0.02;
    /// Throws std::invalid_argument when the resolution is not positive.
    void validate() const;
};

class ArmSpace : public CSpace
{
public:
    /// Throws std::invalid_argument when world is null or the options are invalid
    /// (broken preconditions throw at construction).
    explicit ArmSpace(std::shared_ptr<const CollisionWorld> world, ArmSpaceOptions options = {});
    ~ArmSpace() override;

    bool isValid(const double *q) const override;
    bool checkMotion(const double *a, const double *b) const override;
    /// The interior states only (a and b known valid; their bounds are still checked).
    bool checkMotionBetweenValid(const double *a, const double *b) const override;

    const CollisionWorld &world() const { return *world_; }
    const ArmSpaceOptions &options() const { return options_; }
    /// Number of states checkMotion(a, b) would check at most (n + 1).
    std::size_t motionSteps(const double *a, const double *b) const;

private:
    class Lease;
    bool motion(const double *a, const double *b, bool ends) const;
    std::unique_ptr<CollisionContext> acquire() const;
    void release(std::unique_ptr<CollisionContext> ctx) const;

    std::shared_ptr<const CollisionWorld> world_;
    ArmSpaceOptions options_;
    mutable std::mutex poolMutex_;
    mutable std::vector<std::unique_ptr<CollisionContext>> pool_;
};

/// The order in which checkMotion visits the states 0..n: 0, n, then bisection order
/// (checkMotionBetweenValid: the same without 0 and n).
/// Exposed for tests.
std::vector<std::size_t> bisectionOrder(std::size_t n);
}  // namespace bolt
