#include "bolt/omplbridge/planner_data_file.hpp"

#include <exception>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/SpaceInformation.h>

#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/util/atomic_file.hpp"

namespace ob = ompl::base;

namespace bolt
{
Status writePlannerDataFile(const std::string &path, const Roadmap &g, const std::vector<double> &lower,
                            const std::vector<double> &upper, const std::vector<std::string> &names)
{
    const auto d = static_cast<unsigned>(g.dimension());
    const bool bounded = lower.size() == d && upper.size() == d;
    if (bounded)
        for (VertexId v = 0; v < g.numVertices(); ++v)
            for (unsigned i = 0; i < d; ++i)
                if (g.state(v)[i] < lower[i] || g.state(v)[i] > upper[i])
                    return Status::error(path, "/roadmap/vertices",
                                         "vertex " + std::to_string(v) + " lies outside /roadmap/lower..upper");

    const bool compound = !names.empty() || g.metric().anyWraps();
    if (!names.empty() && names.size() != d)
        return Status::error(path, "/roadmap/joint_names",
                             "has " + std::to_string(names.size()) + " names for dimension " + std::to_string(d));
    if (compound && !bounded)
        return Status::error(path, "/roadmap/lower", "missing (the joint space of an arm roadmap needs its limits)");
    ob::StateSpacePtr space;
    if (compound)
        space = makeJointStateSpace(g.metric(), lower, upper, names);
    else
    {
        auto rv = std::make_shared<L1RealVectorStateSpace>(d);
        if (bounded)
        {
            ob::RealVectorBounds b(d);
            b.low = lower;
            b.high = upper;
            rv->setBounds(b);
        }
        space = rv;
    }
    auto si = std::make_shared<ob::SpaceInformation>(space);

    // PlannerData tells vertices apart by their State pointer and does not copy the states it
    // is given: keep one state per vertex alive until the data is stored.
    std::vector<ob::State *> states(g.numVertices());
    si->allocStates(states);
    Status result;
    try
    {
        ob::PlannerData pd(si);
        for (VertexId v = 0; v < g.numVertices(); ++v)
        {
            columnsToState(*space, g.state(v), states[v]);
            pd.addVertex(ob::PlannerDataVertex(states[v], static_cast<int>(g.type(v))));
        }
        for (const Edge &e : g.edges())
        {
            pd.addEdge(e.u, e.v, ob::PlannerDataEdge(), ob::Cost(e.weight));
            pd.addEdge(e.v, e.u, ob::PlannerDataEdge(), ob::Cost(e.weight));
        }
        AtomicFile file(path);
        result = file.status();
        if (result)
        {
            ob::PlannerDataStorage().store(pd, file.stream());
            result = file.commit();
        }
    }
    catch (const std::exception &ex)  // Boost.Serialization reports stream errors by throwing
    {
        result = Status::error(path, "file", std::string("OMPL could not store the planner data: ") + ex.what());
    }
    si->freeStates(states);
    return result;
}
}  // namespace bolt
