#include "bolt/omplbridge/ompl_space.hpp"

#include <cmath>

#include "bolt/util/l1.hpp"

namespace ob = ompl::base;

namespace bolt
{
double L1RealVectorStateSpace::distance(const ob::State *a, const ob::State *b) const
{
    return l1Distance(a->as<StateType>()->values, b->as<StateType>()->values, dimension_);
}

double L1RealVectorStateSpace::getMaximumExtent() const
{
    double s = 0;
    for (unsigned i = 0; i < dimension_; ++i)
        s += bounds_.high[i] - bounds_.low[i];
    return s;
}

bool CSpaceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
{
    const bool ok = space_.checkMotion(s1->as<ob::RealVectorStateSpace::StateType>()->values,
                                       s2->as<ob::RealVectorStateSpace::StateType>()->values);
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool CSpaceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                        std::pair<ob::State *, double> &lastValid) const
{
    // Walk from s1 at the space's fine resolution to report the last valid point.
    if (checkMotion(s1, s2))
        return true;
    const auto *a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto *b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    const std::size_t d = space_.dimension();
    std::vector<double> q(d), prev(a, a + d);
    const int n = 200;
    double lastT = 0;
    for (int i = 1; i <= n; ++i)
    {
        const double t = static_cast<double>(i) / n;
        space_.interpolate(a, b, t, q.data());
        if (!space_.checkMotion(prev.data(), q.data()))
            break;
        prev = q;
        lastT = t;
    }
    if (lastValid.first)
        si_->getStateSpace()->interpolate(s1, s2, lastT, lastValid.first);
    lastValid.second = lastT;
    return false;
}

ob::SpaceInformationPtr makeSpaceInformation(const CSpace &space)
{
    const auto d = static_cast<unsigned>(space.dimension());
    auto ss = std::make_shared<L1RealVectorStateSpace>(d);
    ob::RealVectorBounds bounds(d);
    for (unsigned i = 0; i < d; ++i)
    {
        bounds.setLow(i, space.lower()[i]);
        bounds.setHigh(i, space.upper()[i]);
    }
    ss->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(ss);
    si->setStateValidityChecker([&space](const ob::State *s)
                                { return space.isValid(s->as<ob::RealVectorStateSpace::StateType>()->values); });
    si->setMotionValidator(std::make_shared<CSpaceMotionValidator>(si.get(), space));
    si->setup();
    return si;
}
}  // namespace bolt
