#include <gtest/gtest.h>

#include <tuple>

#include "bolt/run/commands.hpp"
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
    EXPECT_EQ(field("space:\n  map: a.ppm\nalgorithm:\n  switches:\n    lattice: maybe\n"),
              "algorithm.switches.lattice");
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
    // The job names a file that is not there: the job's field, and the path in the message.
    EXPECT_EQ(space.status().file(), "/jobs/x.yaml");
    EXPECT_EQ(space.status().field(), "space.map");
    EXPECT_EQ(space.status().message(), "cannot open /nonexistent/map.ppm");
}

TEST(Job, MissingModelFilesAreTheJobsFields)
{
    for (const std::string key : {"urdf", "srdf", "scene"})
    {
        std::string text = "space:\n  robot:\n    urdf: /nonexistent/a.urdf\n";
        if (key != "urdf")  // a URDF that is there (the test's own source will not parse, unread)
            text = "space:\n  robot:\n    urdf: " + std::string(__FILE__) + "\n    " + key + ": /nonexistent/a." + key +
                   "\n";
        auto job = parseJob(text, "/jobs/x.yaml");
        ASSERT_TRUE(job.isOk()) << job.status().toString();
        auto arm = makeArm(*job);
        ASSERT_FALSE(arm.isOk());
        EXPECT_EQ(arm.status().file(), "/jobs/x.yaml") << key;
        EXPECT_EQ(arm.status().field(), "space.robot." + key);
        EXPECT_EQ(arm.status().message(), "cannot open /nonexistent/a." + key);
        auto hash = modelHash(job->robotSpec);
        ASSERT_FALSE(hash.isOk());
        const Status st = inJob(*job, hash.status());
        EXPECT_EQ(st.file(), "/jobs/x.yaml");
        EXPECT_EQ(st.field(), "space.robot." + key);
    }
    // What is wrong inside a file that opens stays that file's.
    auto job = parseJob("space:\n  robot:\n    urdf: " + std::string(__FILE__) + "\n", "/jobs/x.yaml");
    ASSERT_TRUE(job.isOk());
    auto arm = makeArm(*job);
    ASSERT_FALSE(arm.isOk());
    EXPECT_EQ(arm.status().file(), __FILE__);
}

TEST(Job, CheckpointAndProgressKeys)
{
    const std::string base = "space:\n  map: a.ppm\n";
    auto j = parseJob(base + "checkpoint:\n  interval: 60\n  max_overhead: 0.05\nprogress:\n  interval: 5\n",
                      "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk()) << j.status().toString();
    EXPECT_DOUBLE_EQ(j->run.checkpointInterval, 60);
    EXPECT_DOUBLE_EQ(j->run.checkpointMaxOverhead, 0.05);
    EXPECT_DOUBLE_EQ(j->run.progressInterval, 5);
    auto d = parseJob(base, "/jobs/x.yaml");
    ASSERT_TRUE(d.isOk());
    EXPECT_DOUBLE_EQ(d->run.checkpointInterval, 300);  // the documented defaults
    EXPECT_DOUBLE_EQ(d->run.progressInterval, 30);
    EXPECT_DOUBLE_EQ(d->run.checkpointMaxOverhead, 0.01);
    EXPECT_EQ(field(base + "checkpoint:\n  max_overhead: 0\n"), "checkpoint.max_overhead");
    EXPECT_EQ(field(base + "checkpoint:\n  max_overhead: 2\n"), "checkpoint.max_overhead");
    EXPECT_EQ(field(base + "checkpoint:\n  interval: -1\n"), "checkpoint.interval");
    EXPECT_EQ(field(base + "checkpoint:\n  every: 3\n"), "checkpoint.every");
    EXPECT_EQ(field(base + "progress:\n  interval: 0\n"), "progress.interval");
}

TEST(Job, IdentityHoldsWhatDecidesTheRoadmapOnly)
{
    // A checkpoint resumes only a build of the same identity. Budgets, threads, tiles in
    // flight, intervals, verify settings, the name, key order and comments do not change it;
    // any key that changes the roadmap does.
    const std::string a =
        "space:\n  map: a.ppm\nalgorithm:\n  name: bolt\n  max_failures: 100\nseed: 3\n"
        "lattice:\n  spacing: 1.5\n";
    auto identity = [](const std::string &text)
    {
        auto j = parseJob(text, "/jobs/x.yaml");
        EXPECT_TRUE(j.isOk()) << j.status().toString();
        return j.isOk() ? j->identity : std::string();
    };
    const std::string id = identity(a);
    EXPECT_FALSE(id.empty());
    EXPECT_EQ(identity(a + "budget:\n  max_samples: 10\nparallel:\n  threads: 2\nname: other\n"), id);
    EXPECT_EQ(identity(a + "checkpoint:\n  interval: 5\nprogress:\n  interval: 1\nverify:\n  queries: 3\n"), id);
    EXPECT_EQ(
        identity("# comment\nseed: 3\nlattice:\n  tiles_in_flight: 9\n  spacing: 1.5\nalgorithm:\n  max_failures: 100\n"
                 "  name: bolt\nspace:\n  map: a.ppm\n"),
        id);
    // lattice.spool: how the tile phase keeps its results, not what they are
    EXPECT_EQ(identity(a + "  spool: true\n"), id);
    // lattice.pattern: the build identity holds the resolved one (bolt/run/build_setup)
    EXPECT_EQ(identity(a + "  pattern: cubic\n"), id);
    auto spooled = parseJob(a + "  spool: true\n", "/jobs/x.yaml");
    ASSERT_TRUE(spooled.isOk());
    EXPECT_TRUE(spooled->run.spoolTiles);
    EXPECT_FALSE(parseJob(a, "/jobs/x.yaml")->run.spoolTiles);
    auto badSpool = parseJob(a + "  spool: maybe\n", "/jobs/x.yaml");
    ASSERT_FALSE(badSpool.isOk());
    EXPECT_EQ(badSpool.status().field(), "lattice.spool");
    EXPECT_NE(identity("space:\n  map: a.ppm\nalgorithm:\n  name: bolt\n  max_failures: 101\nseed: 3\n"
                       "lattice:\n  spacing: 1.5\n"),
              id);
    EXPECT_NE(identity("space:\n  map: a.ppm\nalgorithm:\n  name: bolt\n  max_failures: 100\nseed: 4\n"
                       "lattice:\n  spacing: 1.5\n"),
              id);
    EXPECT_NE(identity("space:\n  map: a.ppm\nalgorithm:\n  name: bolt\n  max_failures: 100\nseed: 3\n"
                       "lattice:\n  spacing: 1.5\n  tile_size: 3\n"),
              id);
}

TEST(Job, LatticeThinAndArmVerifyKeys)
{
    const std::string base = "space:\n  map: a.ppm\n";
    auto j = parseJob(base, "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk());
    EXPECT_LT(j->params.latticeThin, 0.0);  // auto
    EXPECT_EQ(j->params.latticePattern, LatticePattern::Auto);
    for (const auto &[text, pattern] :
         {std::pair{"auto", LatticePattern::Auto}, std::pair{"cubic", LatticePattern::Cubic},
          std::pair{"body_centred", LatticePattern::BodyCentred}})
    {
        auto k = parseJob(base + "lattice:\n  pattern: " + text + "\n", "/jobs/x.yaml");
        ASSERT_TRUE(k.isOk()) << k.status().toString();
        EXPECT_EQ(k->params.latticePattern, pattern) << text;
    }
    EXPECT_EQ(field(base + "lattice:\n  pattern: hexagonal\n"), "lattice.pattern");
    EXPECT_EQ(field(base + "lattice:\n  pattern: body_centred\nalgorithm:\n  switches:\n    lattice_edges: true\n"),
              "lattice.pattern");
    EXPECT_EQ(j->verify.blocked, 200u);
    EXPECT_EQ(j->verify.referenceRuns, 3u);
    EXPECT_EQ(j->verify.coverageSamples, 1000u);
    j = parseJob(base + "lattice:\n  thin: 0.5\nverify:\n  blocked: 7\n  reference_runs: 2\n  coverage_samples: 9\n",
                 "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk()) << j.status().toString();
    EXPECT_DOUBLE_EQ(j->params.latticeThin, 0.5);
    EXPECT_EQ(j->verify.blocked, 7u);
    EXPECT_EQ(j->verify.referenceRuns, 2u);
    EXPECT_EQ(j->verify.coverageSamples, 9u);
    // The separation estimate's counts: defaults, then each key read.
    const std::vector<std::tuple<std::string, std::size_t VerifySpec::*, std::size_t, std::size_t>> counts = {
        {"separation_samples", &VerifySpec::separationSamples, 1000, 5},
        {"separation_bins", &VerifySpec::separationBins, 256, 64},
        {"separation_pair_samples", &VerifySpec::separationPairSamples, 200, 0},
        {"separation_pair_bins", &VerifySpec::separationPairBins, 32, 8},
        {"separation_triple_bins", &VerifySpec::separationTripleBins, 0, 4},
        {"separation_triple_samples", &VerifySpec::separationTripleSamples, 200, 3},
        {"separation_set_bins", &VerifySpec::separationSetBins, 128, 64},
        {"separation_set_samples", &VerifySpec::separationSetSamples, 200, 7}};
    std::string keys = "verify:\n";
    for (const auto &[key, member, fallback, value] : counts)
    {
        EXPECT_EQ(j->verify.*member, fallback) << key;
        keys += "  " + key + ": " + std::to_string(value) + "\n";
    }
    j = parseJob(base + keys, "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk()) << j.status().toString();
    for (const auto &[key, member, fallback, value] : counts)
        EXPECT_EQ(j->verify.*member, value) << key;
    EXPECT_EQ(field(base + "verify:\n  separation_bins: 1\n"), "verify.separation_bins");
    j = parseJob(base + "verify:\n  separation_sets: [[a, b, c], [d]]\n", "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk()) << j.status().toString();
    EXPECT_EQ(j->verify.separationSets, (std::vector<std::vector<std::string>>{{"a", "b", "c"}, {"d"}}));
    EXPECT_EQ(field(base + "verify:\n  separation_sets: [[a, b, c, d]]\n"), "verify.separation_sets");
    EXPECT_EQ(field(base + "verify:\n  separation_sets: [[a, a]]\n"), "verify.separation_sets");
    EXPECT_EQ(field(base + "verify:\n  separation_sets: [[]]\n"), "verify.separation_sets");
    EXPECT_EQ(field(base + "verify:\n  separation_sets: a\n"), "verify.separation_sets");
    EXPECT_EQ(field(base + "verify:\n  separation_set_bins: 1\n"), "verify.separation_set_bins");
    EXPECT_EQ(field(base + "verify:\n  separation_set_samples: 0\n"), "verify.separation_set_samples");
    EXPECT_EQ(field(base + "verify:\n  separation_pair_bins: 0\n"), "verify.separation_pair_bins");
    EXPECT_EQ(field(base + "verify:\n  separation_triple_bins: 1\n"), "verify.separation_triple_bins");
    EXPECT_EQ(field(base + "verify:\n  separation_samples: -3\n"), "verify.separation_samples");
    j = parseJob(base + "lattice:\n  thin: auto\n", "/jobs/x.yaml");
    ASSERT_TRUE(j.isOk());
    EXPECT_LT(j->params.latticeThin, 0.0);
    EXPECT_EQ(field(base + "lattice:\n  thin: -1\n"), "lattice.thin");
    EXPECT_EQ(field(base + "lattice:\n  thin: 5\n"), "lattice.thin");
    EXPECT_EQ(field(base + "lattice:\n  thin: lots\n"), "lattice.thin");
    EXPECT_EQ(field(base + "lattice:\n  thin: 1\nalgorithm:\n  switches:\n    lattice_edges: true\n"), "lattice.thin");
    EXPECT_EQ(field(base + "verify:\n  blocks: 3\n"), "verify.blocks");
    // the thinning decides the roadmap: part of the identity
    auto a = parseJob(base + "lattice:\n  thin: 0.5\n", "/jobs/x.yaml");
    auto b = parseJob(base + "lattice:\n  thin: 0.6\n", "/jobs/x.yaml");
    ASSERT_TRUE(a.isOk() && b.isOk());
    EXPECT_NE(a->identity, b->identity);
}

TEST(Job, InterfaceAndQualityStretch)
{
    const std::string base = "space:\n  map: a.ppm\n";
    for (const auto &[key, member] : {std::pair{"interface_stretch", &SpannerParams::interfaceStretch},
                                      std::pair{"quality_stretch", &SpannerParams::qualityStretch}})
    {
        const std::string k = key;
        auto j = parseJob(base, "/jobs/x.yaml");
        ASSERT_TRUE(j.isOk());
        EXPECT_LT(j->params.*member, 0.0) << k;  // auto
        j = parseJob(base + "algorithm:\n  " + k + ": 2.5\n", "/jobs/x.yaml");
        ASSERT_TRUE(j.isOk()) << j.status().toString();
        EXPECT_DOUBLE_EQ(j->params.*member, 2.5) << k;
        j = parseJob(base + "algorithm:\n  " + k + ": auto\n", "/jobs/x.yaml");
        ASSERT_TRUE(j.isOk());
        EXPECT_LT(j->params.*member, 0.0) << k;
        for (const char *v : {"0.5", "-1", "lots", ".nan"})
            EXPECT_EQ(field(base + "algorithm:\n  " + k + ": " + v + "\n"), "algorithm." + k) << v;
    }
}

TEST(Job, EveryParameterTheSpannerChecksHasAJobKey)
{
    // Each failure SpannerParams::validate / checkDimension can report names a member; the job
    // layer must turn every one into a job key (a dotted path), or users would see C++ names.
    std::vector<SpannerParams> bad(19);
    bad[0].deltaFraction = 0;
    bad[1].denseDeltaFraction = 1;
    bad[2].penetrationFraction = 0.5;
    bad[3].stretch = 1;
    bad[4].maxFailures = 0;
    bad[5].coverageFailures = 0;
    bad[6].nearSampleTries = 0;
    bad[7].maxSeconds = -1;
    bad[8].latticeSpacing = {-1};
    bad[9].latticeOffset = {-1};
    bad[10].tileSize = {0};
    bad[11].sampleBatch = 0;
    bad[12].switches.lattice = false;
    bad[12].switches.latticeEdges = true;
    bad[13].latticeThin = 3;
    bad[14].tileSize = {2, 2, 2};
    bad[15].maxTotalSeconds = -1;
    bad[16].interfaceStretch = 0.5;
    bad[17].qualityStretch = 0.5;
    bad[18].latticePattern = LatticePattern::BodyCentred;
    bad[18].switches.latticeEdges = true;
    for (std::size_t i = 0; i < bad.size(); ++i)
    {
        const Status st = i == 14 ? bad[i].checkDimension(2, "j.yaml") : bad[i].validate("j.yaml");
        ASSERT_FALSE(st.isOk()) << i;
        const std::string key = jobKeyOf(st.field());
        EXPECT_NE(key.find('.'), std::string::npos) << st.field();
        EXPECT_NE(key, st.field()) << st.field();
    }
}
