#include "bolt/omplbridge/baselines.hpp"

#include <algorithm>
#include <chrono>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "bolt/omplbridge/ompl_space.hpp"
#include "internal/ompl_support.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace bolt
{
using detail::Clock;
using detail::since;

namespace
{
/// PathSimplifier with its RNG seeded (it draws from an OMPL RNG seeded from OMPL's process-wide
/// seed sequence otherwise).
class SeededSimplifier : public og::PathSimplifier
{
public:
    using og::PathSimplifier::PathSimplifier;
    void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
};
}  // namespace

// ---- RrtConnectBaseline ----

struct RrtConnectBaseline::Impl
{
    ob::SpaceInformationPtr si;
};

RrtConnectBaseline::RrtConnectBaseline(const CSpace &space) : impl_(std::make_unique<Impl>())
{
    impl_->si = makeSpaceInformation(space);
}

RrtConnectBaseline::~RrtConnectBaseline() = default;

PlanResult RrtConnectBaseline::plan(const std::vector<double> &start, const std::vector<double> &goal, double seconds,
                                    bool simplify)
{
    const auto &si = impl_->si;
    ob::ScopedState<> s(si), g(si);
    detail::writeColumns(si, start.data(), s.get());
    detail::writeColumns(si, goal.data(), g.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    og::RRTConnect rrt(si);
    rrt.setProblemDefinition(pdef);
    rrt.setup();
    PlanResult r;
    const auto t0 = Clock::now();
    const ob::PlannerStatus st = rrt.solve(ob::timedPlannerTerminationCondition(seconds));
    r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
    r.status = st.asString();
    if (r.solved)
    {
        auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
        r.stats.rawLength = path->length();
        for (std::size_t k = 0; k < path->getStateCount(); ++k)
            r.rawPath.push_back(detail::readColumns(si, path->getState(k)));
        const auto ts = Clock::now();
        if (simplify)
        {
            og::PathSimplifier simplifier(si);
            simplifier.reduceVertices(*path);
            simplifier.shortcutPath(*path);
            simplifier.reduceVertices(*path);
        }
        r.stats.simplifySeconds = since(ts);
        r.stats.length = path->length();
        for (std::size_t k = 0; k < path->getStateCount(); ++k)
            r.path.push_back(detail::readColumns(si, path->getState(k)));
    }
    else
        r.failure = "RRTConnect found no solution in the time limit";
    r.stats.totalSeconds = since(t0);
    return r;
}

struct OmplSimplifierBaseline::Impl
{
    ob::SpaceInformationPtr si;
    std::unique_ptr<SeededSimplifier> simplifier;
};

OmplSimplifierBaseline::OmplSimplifierBaseline(const CSpace &space) : impl_(std::make_unique<Impl>())
{
    impl_->si = makeSpaceInformation(space);
    impl_->simplifier = std::make_unique<SeededSimplifier>(impl_->si);
}

OmplSimplifierBaseline::~OmplSimplifierBaseline() = default;

MotionCheck OmplSimplifierBaseline::motionCheck()
{
    auto a = std::make_shared<ob::ScopedState<>>(impl_->si), b = std::make_shared<ob::ScopedState<>>(impl_->si);
    ob::SpaceInformation *si = impl_->si.get();
    return [a, b, si](const double *p, const double *q)
    {
        detail::writeColumns(si, p, a->get());
        detail::writeColumns(si, q, b->get());
        return si->checkMotion(a->get(), b->get());
    };
}

MotionCheck OmplSimplifierBaseline::motionCheckBetweenValid()
{
    auto a = std::make_shared<ob::ScopedState<>>(impl_->si), b = std::make_shared<ob::ScopedState<>>(impl_->si);
    ob::SpaceInformation *si = impl_->si.get();
    const auto *validator = dynamic_cast<const CSpaceMotionValidator *>(si->getMotionValidator().get());
    return [a, b, si, validator](const double *p, const double *q)
    {
        detail::writeColumns(si, p, a->get());
        detail::writeColumns(si, q, b->get());
        return validator->checkMotionBetweenValid(a->get(), b->get());
    };
}

Path OmplSimplifierBaseline::simplify(const Path &path, std::uint32_t seed)
{
    og::PathGeometric p(impl_->si);
    ob::ScopedState<> st(impl_->si);
    for (const auto &q : path)
    {
        detail::writeColumns(impl_->si, q.data(), st.get());
        p.append(st.get());
    }
    SeededSimplifier &simplifier = *impl_->simplifier;
    simplifier.seed(seed);
    simplifier.reduceVertices(p);
    simplifier.shortcutPath(p);
    simplifier.reduceVertices(p);
    Path out;
    for (std::size_t k = 0; k < p.getStateCount(); ++k)
        out.push_back(detail::readColumns(impl_->si, p.getState(k)));
    return out;
}
}  // namespace bolt
