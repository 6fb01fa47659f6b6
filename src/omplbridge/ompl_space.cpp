#include "bolt/omplbridge/ompl_space.hpp"

#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/SO2StateSpace.h>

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

ob::StateSpacePtr makeJointStateSpace(const L1Metric &metric, const std::vector<double> &lower,
                                      const std::vector<double> &upper, const std::vector<std::string> &names)
{
    const std::size_t d = metric.dimension();
    if (lower.size() != d || upper.size() != d || (!names.empty() && names.size() != d))
        throw std::invalid_argument("makeJointStateSpace: bounds or names do not have one entry per column");
    if (!metric.anyWraps() && names.empty())
    {
        auto rv = std::make_shared<L1RealVectorStateSpace>(static_cast<unsigned>(d));
        ob::RealVectorBounds b(static_cast<unsigned>(d));
        b.low = lower;
        b.high = upper;
        rv->setBounds(b);
        return rv;
    }
    auto joints = std::make_shared<ob::CompoundStateSpace>();
    joints->setName("joints");
    for (std::size_t i = 0; i < d; ++i)
    {
        const std::string name = names.empty() ? "column_" + std::to_string(i) : names[i];
        if (metric.wraps(i))
        {
            auto so2 = std::make_shared<ob::SO2StateSpace>();
            so2->setName(name);
            joints->addSubspace(so2, 1.0);
            continue;
        }
        auto rv = std::make_shared<L1RealVectorStateSpace>(1);
        rv->setBounds(lower[i], upper[i]);
        rv->setName(name);
        rv->setDimensionName(0, name);
        joints->addSubspace(rv, 1.0);
    }
    joints->lock();
    return joints;
}

Status checkJointStateSpace(const ob::StateSpace &space, const L1Metric &metric)
{
    const std::size_t d = metric.dimension();
    if (space.getDimension() != d)
        return Status::error(
            "", "state space",
            "dimension " + std::to_string(space.getDimension()) + " does not match the roadmap's " + std::to_string(d));
    if (space.getType() == ob::STATE_SPACE_REAL_VECTOR)
    {
        if (metric.anyWraps())
            return Status::error("", "state space",
                                 "a real vector space cannot hold a roadmap with continuous joints (use a compound "
                                 "with SO2 components: bolt::makeJointStateSpace)");
        return Status::ok();
    }
    if (!space.isCompound())
        return Status::error("", "state space",
                             "neither a real vector space nor a compound of SO2 and real vector spaces");
    std::size_t col = 0;
    for (const ob::StateSpacePtr &c : space.as<ob::CompoundStateSpace>()->getSubspaces())
    {
        const bool so2 = c->getType() == ob::STATE_SPACE_SO2;
        if (!so2 && c->getType() != ob::STATE_SPACE_REAL_VECTOR)
            return Status::error("", "state space",
                                 "component '" + c->getName() + "' is neither SO2 nor a real vector space");
        for (unsigned k = 0; k < c->getDimension(); ++k, ++col)
            if (so2 != metric.wraps(col))
                return Status::error("", "state space",
                                     "component '" + c->getName() + "' (column " + std::to_string(col) + ") is " +
                                         (so2 ? "SO2 but the roadmap's column is not continuous"
                                              : "a real vector space but the roadmap's column is continuous"));
    }
    return Status::ok();
}

void columnBounds(const ob::StateSpace &space, std::vector<double> &lower, std::vector<double> &upper)
{
    lower.clear();
    upper.clear();
    auto add = [&](const ob::StateSpace &c)
    {
        if (c.getType() == ob::STATE_SPACE_SO2)
        {
            lower.push_back(-kPi);
            upper.push_back(kPi);
            return;
        }
        const auto &b = c.as<ob::RealVectorStateSpace>()->getBounds();
        lower.insert(lower.end(), b.low.begin(), b.low.end());
        upper.insert(upper.end(), b.high.begin(), b.high.end());
    };
    if (space.isCompound())
        for (const ob::StateSpacePtr &c : space.as<ob::CompoundStateSpace>()->getSubspaces())
            add(*c);
    else
        add(space);
}

namespace
{
/// Calls f(value pointer) for each column of s, in order (no set-up of the space needed: the
/// compound's components are walked directly).
template <typename State, typename F>
void forEachColumn(const ob::StateSpace &space, State *s, F &&f)
{
    if (space.getType() == ob::STATE_SPACE_SO2)
    {
        f(&s->template as<ob::SO2StateSpace::StateType>()->value);
        return;
    }
    if (!space.isCompound())
    {
        auto *v = s->template as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned k = 0; k < space.getDimension(); ++k)
            f(&v[k]);
        return;
    }
    const auto &subs = space.as<ob::CompoundStateSpace>()->getSubspaces();
    auto *cs = s->template as<ob::CompoundState>();
    for (std::size_t j = 0; j < subs.size(); ++j)
        forEachColumn(*subs[j], cs->components[j], f);
}
}  // namespace

void stateToColumns(const ob::StateSpace &space, const ob::State *s, double *out)
{
    std::size_t i = 0;
    forEachColumn(space, s, [&](const double *v) { out[i++] = *v; });
}

void columnsToState(const ob::StateSpace &space, const double *q, ob::State *s)
{
    std::size_t i = 0;
    forEachColumn(space, s, [&](double *v) { *v = q[i++]; });
}

std::vector<double> stateToColumns(const ob::StateSpace &space, const ob::State *s)
{
    std::vector<double> q(space.getDimension());
    stateToColumns(space, s, q.data());
    return q;
}

namespace
{
/// The columns of s for a check: a real vector state's own values, else copied into `scratch`
/// (one per thread and use: the checks run on many threads).
const double *columnsForCheck(const ob::StateSpace &space, const ob::State *s, std::vector<double> &scratch)
{
    if (space.getType() == ob::STATE_SPACE_REAL_VECTOR)
        return s->as<ob::RealVectorStateSpace::StateType>()->values;
    scratch.resize(space.getDimension());
    stateToColumns(space, s, scratch.data());
    return scratch.data();
}
}  // namespace

bool CSpaceMotionValidator::check(const ob::State *s1, const ob::State *s2, bool ends) const
{
    const ob::StateSpace &ss = *si_->getStateSpace();
    thread_local std::vector<double> a, b;
    const double *pa = columnsForCheck(ss, s1, a), *pb = columnsForCheck(ss, s2, b);
    const bool ok = ends ? space_.checkMotion(pa, pb) : space_.checkMotionBetweenValid(pa, pb);
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool CSpaceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
{
    return check(s1, s2, true);
}

bool CSpaceMotionValidator::checkMotionBetweenValid(const ob::State *s1, const ob::State *s2) const
{
    return check(s1, s2, false);
}

bool CSpaceMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                        std::pair<ob::State *, double> &lastValid) const
{
    // Walk from s1 at the space's fine resolution to report the last valid point.
    if (checkMotion(s1, s2))
        return true;
    const ob::StateSpace &ss = *si_->getStateSpace();
    const std::vector<double> a = stateToColumns(ss, s1), b = stateToColumns(ss, s2);
    const std::size_t d = space_.dimension();
    std::vector<double> q(d), prev = a;
    const int n = 200;
    double lastT = 0;
    for (int i = 1; i <= n; ++i)
    {
        const double t = static_cast<double>(i) / n;
        space_.interpolate(a.data(), b.data(), t, q.data());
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

ob::SpaceInformationPtr makeSpaceInformation(const CSpace &space, const std::vector<std::string> &names)
{
    auto ss = makeJointStateSpace(space.metric(), space.lower(), space.upper(), names);
    auto si = std::make_shared<ob::SpaceInformation>(ss);
    const ob::StateSpace *raw = ss.get();
    si->setStateValidityChecker(
        [&space, raw](const ob::State *s)
        {
            thread_local std::vector<double> q;
            return space.isValid(columnsForCheck(*raw, s, q));
        });
    si->setMotionValidator(std::make_shared<CSpaceMotionValidator>(si.get(), space));
    si->setup();
    return si;
}
}  // namespace bolt
