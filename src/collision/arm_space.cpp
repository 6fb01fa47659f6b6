#include "bolt/collision/arm_space.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace bolt
{
void ArmSpaceOptions::validate() const
{
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw std::invalid_argument("ArmSpaceOptions::resolution must be positive");
}

namespace
{
const CollisionWorld &checkedWorld(const std::shared_ptr<const CollisionWorld> &w)
{
    if (!w)
        throw std::invalid_argument("ArmSpace: null CollisionWorld");
    return *w;
}
}  // namespace

ArmSpace::ArmSpace(std::shared_ptr<const CollisionWorld> world, ArmSpaceOptions options)
    : CSpace(checkedWorld(world).model().lowerBounds(), checkedWorld(world).model().upperBounds(),
             checkedWorld(world).model().wrappingVariables()),
      world_(std::move(world)),
      options_(options)
{
    options_.validate();
}

ArmSpace::~ArmSpace() = default;

std::unique_ptr<CollisionContext> ArmSpace::acquire() const
{
    {
        std::lock_guard<std::mutex> lock(poolMutex_);
        if (!pool_.empty())
        {
            auto ctx = std::move(pool_.back());
            pool_.pop_back();
            return ctx;
        }
    }
    return world_->makeContext();
}

void ArmSpace::release(std::unique_ptr<CollisionContext> ctx) const
{
    std::lock_guard<std::mutex> lock(poolMutex_);
    pool_.push_back(std::move(ctx));
}

/// Returns the borrowed context to the pool on scope exit.
class ArmSpace::Lease
{
public:
    explicit Lease(const ArmSpace &s) : space_(s), ctx_(s.acquire()) {}
    ~Lease() { space_.release(std::move(ctx_)); }
    CollisionContext &operator*() { return *ctx_; }

private:
    const ArmSpace &space_;
    std::unique_ptr<CollisionContext> ctx_;
};

bool ArmSpace::isValid(const double *q) const
{
    if (!inBounds(q))
        return false;
    Lease ctx(*this);
    return !world_->inCollision(q, *ctx);
}

std::size_t ArmSpace::motionSteps(const double *a, const double *b) const
{
    double m = 0.0;
    for (std::size_t i = 0; i < dimension(); ++i)
        m = std::max(m, std::abs(l1Step(a[i], b[i], metric().wraps(i))));
    return static_cast<std::size_t>(std::ceil(m / options_.resolution)) + 1;
}

std::vector<std::size_t> bisectionOrder(std::size_t n)
{
    std::vector<std::size_t> out;
    out.push_back(0);
    if (n == 0)
        return out;
    out.push_back(n);
    std::deque<std::pair<std::size_t, std::size_t>> q{{0, n}};
    while (!q.empty())
    {
        auto [lo, hi] = q.front();
        q.pop_front();
        if (hi - lo < 2)
            continue;
        std::size_t mid = lo + (hi - lo) / 2;
        out.push_back(mid);
        q.emplace_back(lo, mid);
        q.emplace_back(mid, hi);
    }
    return out;
}

bool ArmSpace::checkMotion(const double *a, const double *b) const
{
    return motion(a, b, true);
}

bool ArmSpace::checkMotionBetweenValid(const double *a, const double *b) const
{
    return motion(a, b, false);
}

bool ArmSpace::motion(const double *a, const double *b, bool ends) const
{
    if (!inBounds(a) || !inBounds(b))
        return false;
    const std::size_t n = motionSteps(a, b) - 1;
    Lease ctx(*this);
    std::vector<double> q(dimension());
    // Endpoints, then bisection order, without materialising the order for long motions.
    auto check = [&](std::size_t k)
    {
        const double s = n == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(n);
        interpolate(a, b, s, q.data());
        return !world_->inCollision(q.data(), *ctx);
    };
    if (ends && !check(0))
        return false;
    if (n == 0)
        return true;
    if (ends && !check(n))
        return false;
    std::deque<std::pair<std::size_t, std::size_t>> intervals{{0, n}};
    while (!intervals.empty())
    {
        auto [lo, hi] = intervals.front();
        intervals.pop_front();
        if (hi - lo < 2)
            continue;
        std::size_t mid = lo + (hi - lo) / 2;
        if (!check(mid))
            return false;
        intervals.emplace_back(lo, mid);
        intervals.emplace_back(mid, hi);
    }
    return true;
}
}  // namespace bolt
