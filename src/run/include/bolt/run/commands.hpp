#pragma once
// The bolt command-line subcommands as library functions. Each returns the process exit
// code: 0 success, 1 a run-time failure (e.g. cannot write), 2 bad input (one line on stderr
// naming the file and the field). Output goes to `out`, errors to `err`.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace bolt
{
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
/// `bolt build` stopped by SIGTERM, SIGINT or SIGUSR1 after writing its checkpoint: run the
/// same command again to resume (EX_TEMPFAIL of sysexits.h; a job script can requeue on it).
constexpr int kExitInterrupted = 75;

struct BuildCommand
{
    std::string job, out;
    std::optional<std::uint64_t> seed;
    std::optional<int> threads;  ///< overrides parallel.threads
    bool json = false;
    bool fresh = false;                           ///< start over even when `out` holds a checkpoint
    std::optional<double> checkpointInterval;     ///< overrides checkpoint.interval (s)
    std::optional<double> checkpointMaxOverhead;  ///< overrides checkpoint.max_overhead
    std::string progress = "auto";                ///< auto, bar, lines or none
    /// Periodic checkpoints from a forked child (the build goes on meanwhile); false (default):
    /// on the build's thread. Off by default: after each fork the build ran slower for minutes
    /// (likely its transparent huge pages split on copy-on-write): +15.4 % over a 30-minute arm6
    /// build at the default interval, against +1.4 % writing in place (docs/BENCHMARKS.md).
    /// Phase-end, final and stop checkpoints are always written in process.
    bool backgroundWrites = false;
};
/// Builds, checkpointing into `out` (docs/FORMAT.md): periodically, at the end of the tile phase
/// and at the end. An existing checkpoint of the same build is resumed (one of another build, or
/// a file that is not a valid checkpoint, is refused and left alone, unless `fresh`).
int runBuild(const BuildCommand &c, std::ostream &out, std::ostream &err);

/// Prints the progress stored in a checkpoint (attributes only; fast on big files).
int runStatus(const std::string &file, bool json, std::ostream &out, std::ostream &err);

int runInfo(const std::string &file, bool json, std::ostream &out, std::ostream &err);

struct VerifyCommand
{
    std::string file, job;
    std::optional<std::size_t> queries;
    std::optional<std::uint64_t> seed;
    bool json = false;
    // Robot jobs only (bolt/eval/arm_verify.hpp):
    std::optional<std::size_t> blocked;                ///< blocked pairs wanted at least (verify.blocked)
    std::optional<std::size_t> referenceRuns;          ///< RRTConnect runs per blocked pair (verify.reference_runs)
    std::optional<std::size_t> coverageSamples;        ///< states of the coverage estimate (verify.coverage_samples)
    double timeLimit = 2.0;                            ///< seconds per Bolt query and per reference run
    std::string scene;                                 ///< scene replacing space.robot.scene, empty = the job's
    std::optional<double> searchWeight;                ///< the planner's A* weight (BoltPlannerOptions::searchWeight)
    std::optional<double> quickWeight;                 ///< BoltPlannerOptions::quickWeight (1: off)
    std::optional<std::size_t> shortcutRounds;         ///< BoltPlannerOptions::shortcutRounds
    std::optional<std::size_t> separationSamples;      ///< draws per bin, separated pairs (verify.separation_samples)
    std::optional<std::size_t> separationBins;         ///< bins per joint, separated pairs (verify.separation_bins)
    std::optional<std::size_t> separationPairSamples;  ///< draws per pair cell (verify.separation_pair_samples)
    std::string records;  ///< robot jobs: a CSV of every query (states, outcome, separation), empty = none
};
/// Map jobs: queries against the grid reference (eval/verify.hpp). Robot jobs: the arm
/// verification of eval/arm_verify.hpp (random and blocked queries, RRTConnect reference and
/// timings, coverage estimate), in the job's scene or `scene`.
int runVerify(const VerifyCommand &c, std::ostream &out, std::ostream &err);

struct RenderCommand
{
    std::vector<std::string> files;  ///< one panel per roadmap, side by side
    std::string job, out;
    // Robot jobs (src/run/arm_render_command.cpp): one roadmap, three orthographic views.
    std::string pose;               ///< SRDF group_state the links are drawn at; empty: mid-limits
    std::string link;               ///< the link whose positions are drawn; empty: the last joint's child
    std::size_t maxEdges = 200000;  ///< edges drawn at most (every k-th)
};
/// Map jobs: the roadmaps over their map. Robot jobs (src/run/arm_render_command.cpp): one
/// roadmap's tool positions and edges in three orthographic views.
int runRender(const RenderCommand &c, std::ostream &out, std::ostream &err);

/// `bolt query` (src/run/query_command.cpp): one query (--from, --via..., --to) or a batch file
/// (--queries; docs/FORMAT.md "Query files") on a stored roadmap with the Bolt planner. Map jobs:
/// in the map plus optional added box obstacles (--obstacles; docs/FORMAT.md "Added obstacles").
/// Robot jobs: states are joint values in the roadmap's joint order, checked against the arm in
/// the job's scene or in `scene` (docs/FORMAT.md "Scene"); the roadmap's joint names must be the
/// arm's planning joints, and a roadmap built from other URDF/SRDF bytes gets a warning.
struct QueryCommand
{
    std::string file, job, from, to;  ///< from/to: comma-separated coordinates
    bool json = false;
    std::vector<std::string> via;  ///< via points (mode switches), in order
    std::string queries;           ///< batch file; exclusive with from/to/via
    std::string obstacles;         ///< added obstacles file (YAML/JSON), empty = none; map jobs only
    std::string scene;             ///< scene file replacing space.robot.scene, empty = the job's; robot jobs only
    double timeLimit = 5.0;        ///< seconds per query
    std::optional<std::size_t> repairSamples;   ///< overrides BoltPlannerOptions::maxRepairSamples
    std::optional<double> searchWeight;         ///< overrides BoltPlannerOptions::searchWeight
    std::optional<double> quickWeight;          ///< overrides BoltPlannerOptions::quickWeight (1: off)
    std::optional<std::size_t> shortcutRounds;  ///< overrides BoltPlannerOptions::shortcutRounds
};
int runQuery(const QueryCommand &c, std::ostream &out, std::ostream &err);

/// `bolt export`: a stored roadmap as an OMPL PlannerDataStorage file, GraphML or two CSV files
/// (docs/FORMAT.md). The output is written crash-safely; bad input (unknown format, missing or
/// corrupt roadmap, output folder missing or not writable) exits 2 with no output written.
struct ExportCommand
{
    std::string file;    ///< roadmap file (HDF5)
    std::string format;  ///< "ompl", "graphml" or "csv"
    std::string out;     ///< output file; for csv the prefix of PREFIX.vertices.csv / PREFIX.edges.csv
    /// ompl only: "" (the default: "joints" for arm roadmaps, "real" for maps), "joints" (the
    /// compound of named SO2 / real vector components) or "real" (one real vector space; refused
    /// for a roadmap with continuous joints).
    std::string omplSpace;
};
int runExport(const ExportCommand &c, std::ostream &out, std::ostream &err);

/// `bolt estimate` (src/run/estimate_command.cpp): a build's cost predicted before it runs: lattice
/// points (valid and kept by lattice.thin), the job checker's state and motion check times
/// measured on `samples` states, the tile phase's time, memory and file size, the Delta balls
/// needed to cover the free space, and the least time the M-failure termination test takes.
struct EstimateCommand
{
    std::string job;
    std::size_t samples = 4000;  ///< states drawn for the measured costs
    std::uint64_t seed = 1;
    std::optional<int> threads;  ///< overrides parallel.threads
    bool json = false;
};
int runEstimate(const EstimateCommand &c, std::ostream &out, std::ostream &err);

/// `bolt compose` (src/run/composite_command.cpp): a composite roadmap file (docs/FORMAT.md
/// "Composite roadmap file") of part roadmaps of the job's robot: each part built for the same
/// URDF, SRDF and scene (robot_model_hash) over some of its planning joints, together every
/// joint once. `bolt verify` on the result searches the parts' product (spanner/composite.hpp).
struct ComposeCommand
{
    std::string job, out;
    std::vector<std::string> parts;
    bool json = false;
};
int runCompose(const ComposeCommand &c, std::ostream &out, std::ostream &err);

/// `bolt spars2-ompl` (src/run/spars2_command.cpp): OMPL's SPARStwo on the job's space with the
/// job's Delta, delta, t and M, stopped at M failures or after `seconds`, written to `out` as a
/// roadmap file (algorithm "ompl-spars2"), for comparisons at equal build time.
struct Spars2OmplCommand
{
    std::string job, out;
    double seconds = 60;
    bool json = false;
};
int runSpars2Ompl(const Spars2OmplCommand &c, std::ostream &out, std::ostream &err);

/// The default job: build, verify, render and print a summary into `outDir`.
int runJob(const std::string &job, const std::string &outDir, std::ostream &out, std::ostream &err);
}  // namespace bolt
