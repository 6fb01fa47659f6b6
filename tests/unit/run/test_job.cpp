#include <gtest/gtest.h>

#include "bolt/run/job.hpp"

using namespace bolt;

namespace
{
const char *kGood = R"(name: t
space:
  map: maps/level3.ppm
  dimension: 3
  clearance: 1.5
algorithm:
  name: spars2
  delta_fraction: 0.2
  stretch: 2.5
  max_failures: 100
  switches:
    lattice: true
budget:
  max_samples: 1000
seed: 4
verify:
  queries: 50
)";

std::string field(const std::string &text)
{
    auto j = parseJob(text, "/jobs/x.yaml");
    EXPECT_FALSE(j.isOk()) << text;
    EXPECT_EQ(j.status().file(), "/jobs/x.yaml");
    return j.status().field();
}
}  // namespace

TEST(Job, ParsesEveryKey)
{
    auto j = parseJob(kGood, "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk()) << j.status().toString();
    EXPECT_EQ(j->name, "t");
    EXPECT_EQ(j->space.map, "/jobs/maps/level3.ppm");  // relative to the job's folder
    EXPECT_EQ(j->space.dimension, 3);
    EXPECT_DOUBLE_EQ(j->space.clearance, 1.5);
    EXPECT_EQ(j->params.algorithm, Algorithm::Spars2);
    EXPECT_TRUE(j->params.switches.lattice);  // override on top of the spars2 preset
    EXPECT_FALSE(j->params.switches.l1Relaxation);
    EXPECT_FALSE(j->params.switches.computedStretch);  // a number given
    EXPECT_DOUBLE_EQ(j->params.stretch, 2.5);
    EXPECT_DOUBLE_EQ(j->params.deltaFraction, 0.2);
    EXPECT_EQ(j->params.maxFailures, 100u);
    EXPECT_EQ(j->params.maxSamples, 1000u);
    EXPECT_EQ(j->params.seed, 4u);
    EXPECT_EQ(j->verify.queries, 50u);
    EXPECT_EQ(j->hash.size(), 16u);
}

TEST(Job, BadInputNamesTheKey)
{
    EXPECT_EQ(field("space:\n  map: a.ppm\n  colour: red\n"), "space.colour");
    EXPECT_EQ(field("space:\n  map: a.ppm\n  dimension: 4\n"), "space.dimension");
    EXPECT_EQ(field("space:\n  map: a.ppm\n  dimension: two\n"), "space.dimension");
    EXPECT_EQ(field("space:\n  map: a.ppm\n  clearance: -1\n"), "space.clearance");
    EXPECT_EQ(field("space:\n  map: a.ppm\n  clearance: 0\n"), "space.clearance");
    EXPECT_EQ(field("space:\n  dimension: 2\n"), "space.map");
    EXPECT_EQ(field("algorithm:\n  name: bolt\n"), "space");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  name: prm\n"), "algorithm.name");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  delta_fraction: 0\n"), "algorithm.delta_fraction");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  delta_fraction: -0.1\n"), "algorithm.delta_fraction");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  max_failures: -3\n"), "algorithm.max_failures");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  switches:\n    lattice: maybe\n"), "algorithm.switches.lattice");
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  switches:\n    warp: true\n"), "algorithm.switches.warp");
    EXPECT_EQ(field("space:\n  map: a.ppm\nseed: x\n"), "seed");
    EXPECT_EQ(field("space: [1, 2\n").rfind("line ", 0), 0u);
    EXPECT_EQ(field("- a\n- b\n"), "(top level)");
}

TEST(Job, MissingJobFileAndMissingMap)
{
    auto j = loadJob("/nonexistent/job.yaml");
    ASSERT_FALSE(j.isOk());
    EXPECT_EQ(j.status().file(), "/nonexistent/job.yaml");
    auto ok = parseJob("space:\n  map: /nonexistent/map.ppm\n", "/jobs/x.yaml");
    ASSERT_TRUE(ok.isOk());
    auto space = makeSpace(*ok);
    ASSERT_FALSE(space.isOk());
    EXPECT_EQ(space.status().file(), "/nonexistent/map.ppm");
}
