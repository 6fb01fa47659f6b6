#include "bolt/omplbridge/spars2_ompl.hpp"

#include <chrono>
#include <map>
#include <set>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/util/Console.h>

#include "bolt/omplbridge/ompl_space.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace bolt
{
namespace
{
/// Exposes whether the failure limit was reached (protected in OMPL).
class ProbedSPARStwo : public og::SPARStwo
{
public:
    using og::SPARStwo::reachedFailureLimit;
    using og::SPARStwo::SPARStwo;
};
}  // namespace

OmplSpars2Result runOmplSpars2(const CSpace &space, const OmplSpars2Options &o)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto si = makeSpaceInformation(space);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ProbedSPARStwo planner(si);
    // OMPL scales the fractions by its space's maximum extent (the L1 one); Bolt's Delta and delta
    // are fractions of CSpace::maximumExtent (the L2 diagonal, as in the paper): the same radii.
    const double scale = space.maximumExtent() / si->getMaximumExtent();
    planner.setSparseDeltaFraction(o.sparseDeltaFraction * scale);
    planner.setDenseDeltaFraction(o.denseDeltaFraction * scale);
    planner.setStretchFactor(o.stretch);
    planner.setMaxFailures(o.maxFailures);
    planner.setProblemDefinition(pdef);
    planner.setup();
    const auto t0 = std::chrono::steady_clock::now();
    planner.constructRoadmap(ob::timedPlannerTerminationCondition(o.timeCapSeconds), true);
    OmplSpars2Result r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.terminated = planner.reachedFailureLimit();
    ob::PlannerData pd(si);
    planner.getPlannerData(pd);
    r.roadmap = Roadmap(space.metric());
    for (unsigned i = 0; i < pd.numVertices(); ++i)
        r.roadmap.addVertex(stateToColumns(*si->getStateSpace(), pd.getVertex(i).getState()).data(),
                            VertexType::Coverage);
    for (unsigned i = 0; i < pd.numVertices(); ++i)
    {
        std::vector<unsigned> out;
        pd.getEdges(i, out);
        for (unsigned j : out)
            r.roadmap.addEdge(i, j);  // duplicates (both directions) are ignored
    }
    return r;
}
}  // namespace bolt
