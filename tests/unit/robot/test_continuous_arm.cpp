// Continuous joints on an arm (robots/arm6c: arm6 with continuous shoulder pan and wrist joints):
// the space wraps round at +-pi, a roadmap built on it is exported as OMPL PlannerData in the
// compound joint space (SO2 for continuous joints, named components), and OMPL's PRM and LazyPRM
// load it in a space built the way an OMPL user builds one and solve queries whose paths are
// re-checked by Bolt's own motion check; the Bolt planner plans in the same compound space.
#include <gtest/gtest.h>

#include <cmath>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/omplbridge/bolt_planner.hpp"
#include "bolt/omplbridge/ompl_space.hpp"
#include "bolt/omplbridge/planner_data_file.hpp"
#include "bolt/space/shortcut.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/rng.hpp"
#include "test_support.hpp"

using namespace bolt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
const std::string kArm6c = bolt::test::sourceDir() + "/robots/arm6c/arm6c";

LoadedArm loadArm6c()
{
    ArmSpec spec;
    spec.urdf = kArm6c + ".urdf";
    spec.srdf = kArm6c + ".srdf";
    spec.group = "arm";
    spec.resolution = 0.05;
    auto arm = loadArm(spec);
    EXPECT_TRUE(arm.isOk()) << arm.status().toString();
    return arm.isOk() ? *arm : LoadedArm{};
}

/// jobs/arm6/arm6c-small.yaml's parameters: seconds to build.
SpannerParams smallParams()
{
    SpannerParams p;
    p.deltaFraction = 0.15;
    p.maxFailures = 300;
    p.coverageFailures = 150;
    p.switches.latticeEdges = true;
    p.latticeSpacing = {1.5};
    p.tileSize = {2};
    p.maxSamples = 20000;
    p.seed = 1;
    return p;
}

/// Built once for the suite.
struct Built
{
    LoadedArm arm;
    Roadmap roadmap{1};
    double delta = 0;
};
const Built &built()
{
    static const Built b = []
    {
        Built out;
        out.arm = loadArm6c();
        if (!out.arm.space)
            return out;
        SpannerBuilder builder(*out.arm.space, smallParams());
        builder.build();
        out.roadmap = builder.roadmap();
        out.delta = builder.derived().delta;
        return out;
    }();
    return b;
}

/// The space an OMPL user writes for this arm: one component per joint, SO2 for the continuous
/// ones, named after the joints.
ob::StateSpacePtr userJointSpace(const LoadedArm &arm)
{
    auto joints = std::make_shared<ob::CompoundStateSpace>();
    const auto wraps = arm.model->wrappingVariables();
    for (std::size_t i = 0; i < arm.jointNames.size(); ++i)
    {
        ob::StateSpacePtr c;
        if (wraps[i])
            c = std::make_shared<ob::SO2StateSpace>();
        else
        {
            auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
            rv->setBounds(arm.space->lower()[i], arm.space->upper()[i]);
            c = rv;
        }
        c->setName(arm.jointNames[i]);
        joints->addSubspace(c, 1.0);
    }
    return joints;
}

ob::SpaceInformationPtr userSpaceInformation(const LoadedArm &arm)
{
    auto si = std::make_shared<ob::SpaceInformation>(userJointSpace(arm));
    const ArmSpace *space = arm.space.get();
    const ob::StateSpace *ss = si->getStateSpace().get();
    si->setStateValidityChecker([space, ss](const ob::State *s)
                                { return space->isValid(stateToColumns(*ss, s).data()); });
    si->setStateValidityCheckingResolution(0.005);
    si->setup();
    return si;
}

/// Valid query pairs drawn uniformly in the joint limits, half of them with a continuous joint
/// set across the seam (start near pi, goal near -pi), where the short way round is through pi.
using Queries = std::vector<std::pair<std::vector<double>, std::vector<double>>>;
Queries queries(const ArmSpace &space, std::size_t n)
{
    Rng rng(17, 0);
    const std::size_t d = space.dimension();
    Queries out;
    std::vector<double> a(d), b(d);
    while (out.size() < n)
    {
        space.sampleUniform(rng, a.data());
        space.sampleUniform(rng, b.data());
        if (out.size() % 2 == 0)
        {
            a[0] = 2.9 + 0.2 * rng.uniform01();
            b[0] = -2.9 - 0.2 * rng.uniform01();
        }
        if (space.isValid(a.data()) && space.isValid(b.data()))
            out.emplace_back(a, b);
    }
    return out;
}

/// Every segment of the path is a valid motion of Bolt's space; returns the path's L1 length.
double recheck(const ArmSpace &space, const std::vector<std::vector<double>> &path, bool &ok)
{
    ok = path.size() >= 2;
    double len = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        ok = ok && space.checkMotion(path[i].data(), path[i + 1].data());
        len += space.distance(path[i].data(), path[i + 1].data());
    }
    return len;
}

/// Plans each query with `planner` (2 s each); returns each solved path's columns (empty when not
/// solved). Every path is re-checked with Bolt's motion check and its OMPL length (the compound
/// space's distance) must equal Bolt's L1 length.
std::vector<std::vector<std::vector<double>>> planAll(ob::Planner &planner, const ob::SpaceInformationPtr &si,
                                                      const ArmSpace &space, const Queries &qs, const std::string &name)
{
    std::vector<std::vector<std::vector<double>>> out;
    for (const auto &[a, g] : qs)
    {
        ob::ScopedState<> s(si), t(si);
        columnsToState(*si->getStateSpace(), a.data(), s.get());
        columnsToState(*si->getStateSpace(), g.data(), t.get());
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(s, t);
        planner.setProblemDefinition(pdef);
        out.emplace_back();
        if (planner.solve(ob::timedPlannerTerminationCondition(2.0)) == ob::PlannerStatus::EXACT_SOLUTION)
        {
            auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            for (std::size_t k = 0; k < path->getStateCount(); ++k)
                out.back().push_back(stateToColumns(*si->getStateSpace(), path->getState(k)));
            bool ok = false;
            const double len = recheck(space, out.back(), ok);
            EXPECT_TRUE(ok) << name << ": a returned path fails Bolt's motion check";
            EXPECT_NEAR(len, path->length(), 1e-9) << name;
        }
        planner.clearQuery();
    }
    return out;
}

std::size_t solvedCount(const std::vector<std::vector<std::vector<double>>> &paths)
{
    std::size_t n = 0;
    for (const auto &p : paths)
        n += !p.empty();
    return n;
}
}  // namespace

TEST(ContinuousArm, ModelSpaceAndMotions)
{
    const LoadedArm arm = loadArm6c();
    ASSERT_TRUE(arm.space);
    EXPECT_EQ(arm.model->wrappingVariables(), (std::vector<std::uint8_t>{1, 0, 0, 1, 1, 1}));
    const ArmSpace &space = *arm.space;
    EXPECT_TRUE(space.metric().wraps(0));
    EXPECT_FALSE(space.metric().wraps(1));
    EXPECT_EQ(space.lower()[0], -M_PI);
    EXPECT_EQ(space.upper()[0], M_PI);
    // Across the seam: 0.2 rad the short way, checked in a few steps, and every checked state
    // inside the limits (the interpolation wraps).
    std::vector<double> a(6, 0.3), b(6, 0.3);
    a[0] = 3.04;
    b[0] = -3.04;
    EXPECT_NEAR(space.distance(a.data(), b.data()), kTwoPi - 6.08, 1e-12);
    EXPECT_EQ(space.motionSteps(a.data(), b.data()), 6u);  // ceil(0.2032 / 0.05) + 1 (the long way: 123)
    std::vector<double> q(6);
    for (double s : {0.25, 0.5, 0.75})
    {
        space.interpolate(a.data(), b.data(), s, q.data());
        EXPECT_TRUE(space.inBounds(q.data())) << s;
        EXPECT_GT(std::fabs(q[0]), 3.04 - 1e-12) << s;
    }
    // The same arm with the joint revolute would go the long way: 6.08 rad.
    const LoadedArm plain = [&]
    {
        ArmSpec spec;
        spec.urdf = bolt::test::sourceDir() + "/robots/arm6/arm6.urdf";
        spec.srdf = bolt::test::sourceDir() + "/robots/arm6/arm6.srdf";
        spec.group = "arm";
        spec.resolution = 0.05;
        return *loadArm(spec);
    }();
    EXPECT_FALSE(plain.space->metric().anyWraps());
    EXPECT_NEAR(plain.space->distance(a.data(), b.data()), 6.08, 1e-12);
}

TEST(ContinuousArm, RoadmapUsesTheSeamAndRoundTrips)
{
    const Built &b = built();
    ASSERT_TRUE(b.arm.space);
    const Roadmap &g = b.roadmap;
    EXPECT_TRUE(g.metric() == b.arm.space->metric());
    // Some edges cross the seam of a continuous joint (plain difference above pi).
    std::size_t crossing = 0;
    for (const Edge &e : g.edges())
        for (std::size_t i = 0; i < g.dimension(); ++i)
            if (g.metric().wraps(i) && std::fabs(g.state(e.u)[i] - g.state(e.v)[i]) > M_PI)
            {
                ++crossing;
                EXPECT_DOUBLE_EQ(e.weight, g.distance(e.u, e.v));
                break;
            }
    EXPECT_GT(crossing, 0u);
    for (VertexId v = 0; v < g.numVertices(); ++v)
        ASSERT_TRUE(b.arm.space->inBounds(g.state(v))) << v;

    bolt::test::TempDir dir;
    const std::string file = dir.file("c.h5");
    RoadmapMetadata meta;
    meta.algorithm = "bolt";
    meta.delta = b.delta;
    meta.jointNames = b.arm.jointNames;
    meta.lower = b.arm.space->lower();
    meta.upper = b.arm.space->upper();
    meta.robotModel = kArm6c + ".urdf";
    ASSERT_TRUE(writeRoadmapFile(file, g, meta).isOk());
    auto rf = readRoadmapFile(file);
    ASSERT_TRUE(rf.isOk()) << rf.status().toString();
    EXPECT_TRUE(rf->roadmap.metric() == g.metric());
    EXPECT_EQ(rf->contentHash, roadmapContentHash(g));
    // The hash covers the flags: the same graph read as plain L1 would not match.
    EXPECT_NE(roadmapContentHash(g), roadmapContentHash(Roadmap(g.dimension())));
}

TEST(ContinuousArm, OmplPrmAndLazyPrmLoadTheExportInTheJointSpace)
{
    const Built &b = built();
    ASSERT_TRUE(b.arm.space);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    bolt::test::TempDir dir;
    const std::string file = dir.file("c.ompl");
    const Status w =
        writePlannerDataFile(file, b.roadmap, b.arm.space->lower(), b.arm.space->upper(), b.arm.jointNames);
    ASSERT_TRUE(w.isOk()) << w.toString();
    const auto qs = queries(*b.arm.space, 12);
    for (const char *name : {"PRM", "LazyPRM"})
    {
        auto si = userSpaceInformation(b.arm);
        ob::PlannerData data(si);
        ob::PlannerDataStorage().load(file.c_str(), data);
        ASSERT_EQ(data.numVertices(), b.roadmap.numVertices()) << name;
        // The states are the roadmap's columns; the compound's distance is Bolt's L1.
        const std::vector<double> q7 = stateToColumns(*si->getStateSpace(), data.getVertex(7).getState());
        EXPECT_EQ(q7, std::vector<double>(b.roadmap.state(7), b.roadmap.state(7) + 6)) << name;
        EXPECT_NEAR(si->distance(data.getVertex(3).getState(), data.getVertex(9).getState()), b.roadmap.distance(3, 9),
                    1e-12);
        ob::PlannerPtr planner;
        if (std::string(name) == "PRM")
            planner = std::make_shared<og::PRM>(data);
        else
            planner = std::make_shared<og::LazyPRM>(data);
        const auto paths = planAll(*planner, si, *b.arm.space, qs, name);
        std::size_t seam = 0;
        for (const auto &cols : paths)
            for (std::size_t k = 0; k + 1 < cols.size(); ++k)
                if (std::fabs(cols[k][0] - cols[k + 1][0]) > M_PI)
                {
                    ++seam;
                    break;
                }
        const std::size_t solved = solvedCount(paths);
        EXPECT_GE(solved, qs.size() * 3 / 4) << name;
        EXPECT_GT(seam, 0u) << name << ": no path went the short way round across the seam";
        planner->clear();
    }
}

TEST(ContinuousArm, BoltPlannerPlansInTheCompoundSpace)
{
    const Built &b = built();
    ASSERT_TRUE(b.arm.space);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto si = userSpaceInformation(b.arm);
    si->setMotionValidator(std::make_shared<CSpaceMotionValidator>(si.get(), *b.arm.space));
    si->setup();
    BoltPlannerOptions o;
    o.seed = 5;
    auto planner = std::make_shared<BoltPlanner>(si, b.roadmap, b.delta, o);
    planner->setup();
    const auto qs = queries(*b.arm.space, 10);
    const auto paths = planAll(*planner, si, *b.arm.space, qs, "Bolt");
    EXPECT_GE(solvedCount(paths), qs.size() * 3 / 4);
    // Where the straight motion across the seam is free, that is the path: 2 pi - |a - b| on the
    // pan joint, not the long way round.
    std::size_t straight = 0;
    for (std::size_t i = 0; i < qs.size(); ++i)
        if (!paths[i].empty() && b.arm.space->checkMotion(qs[i].first.data(), qs[i].second.data()))
        {
            ++straight;
            EXPECT_EQ(paths[i].size(), 2u) << i;
            EXPECT_NEAR(pathLength(b.arm.space->metric(), paths[i]),
                        b.arm.space->distance(qs[i].first.data(), qs[i].second.data()), 1e-9)
                << i;
        }
    EXPECT_GT(straight, 0u);

    // A real vector space cannot hold this roadmap: refused with a reason.
    auto rv = std::make_shared<ob::RealVectorStateSpace>(6);
    rv->setBounds(-M_PI, M_PI);
    auto siRv = std::make_shared<ob::SpaceInformation>(rv);
    BoltPlanner wrong(siRv);
    const Status s = wrong.setRoadmap(b.roadmap, b.delta);
    EXPECT_FALSE(s.isOk());
    EXPECT_NE(s.message().find("continuous"), std::string::npos) << s.toString();
}
