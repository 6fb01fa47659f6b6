#pragma once
// Job files (YAML). Reference: README.md "Job file reference". Every key is checked: unknown
// keys and bad values are errors naming the key ("space.clearance"). Relative paths are
// resolved against the job file's folder.
#include <cstdint>
#include <memory>
#include <string>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/space/map_space.hpp"
#include "bolt/spanner/params.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
struct SpaceSpec
{
    std::string map;         ///< resolved path of the PGM/PPM map
    int dimension = 2;       ///< 2 or 3
    double clearance = 1.0;  ///< cells
    double motionResolution = 0.25;
};

struct ParallelSpec
{
    int threads = 0;  ///< 0 = all hardware threads; the roadmap does not depend on it
    /// Builds over MPI ranks (README "Running on a cluster"): seconds a worker rank may hold work
    /// without a word before rank 0 counts it lost and stops the build (exit 75).
    double workerTimeout = 30;
    /// Seconds a worker rank waits for a word from rank 0 (which may be writing a long
    /// checkpoint) before it gives up (exit 75).
    double leaderTimeout = 1800;
};

/// Checkpoints and progress of `bolt build` (none of it changes the roadmap).
struct RunSpec
{
    double checkpointInterval = 300;  ///< s between periodic checkpoints; 0 = phase ends and exit only
    /// The interval is stretched so that writing takes at most this fraction of build time
    /// (a checkpoint's cost grows with the roadmap; see checkpointDelay in commands.hpp).
    double checkpointMaxOverhead = 0.01;
    /// Periodic and stop checkpoints append to OUT.log while it is below this fraction of OUT's
    /// size (CheckpointedBuildOptions::logFraction); 0: every checkpoint is a full one.
    double checkpointLogFraction = 0.25;
    double progressInterval = 30;  ///< s between progress lines when not on a terminal
    /// lattice.spool: tile results go to OUT.tiles during the tile phase and are merged when
    /// the last tile is in (flat memory in the tile phase; the same roadmap).
    bool spoolTiles = false;
};

struct VerifySpec
{
    std::size_t queries = 1000;
    std::uint64_t seed = 7;
    // robot jobs (bolt verify, eval/arm_verify.hpp)
    std::size_t blocked = 200;                             ///< blocked pairs wanted at least
    std::size_t referenceRuns = 3;                         ///< RRTConnect + simplify runs per blocked pair
    std::size_t coverageSamples = 1000;                    ///< states of the coverage estimate
    std::size_t separationSamples = 1000;                  ///< draws per bin of the separated pairs' estimate (0: none)
    std::size_t separationBins = 256;                      ///< bins per joint of that estimate
    std::size_t separationPairSamples = 200;               ///< draws per cell of a pair of joints (0: no pairs)
    std::size_t separationPairBins = 32;                   ///< bins per joint of a pair's grid
    std::size_t separationTripleBins = 0;                  ///< bins per joint of a triple's grid (0: no triples)
    std::size_t separationTripleSamples = 200;             ///< draws per cell of a triple of joints
    std::vector<std::vector<std::string>> separationSets;  ///< joint sets (1-3 names) looked at closer
    std::size_t separationSetBins = 128;                   ///< bins per joint of their grids
    std::size_t separationSetSamples = 200;                ///< draws per cell of them
};

struct Job
{
    std::string path;  ///< the job file
    std::string text;  ///< its bytes
    std::string hash;  ///< FNV-1a of its bytes
    std::string name;  ///< optional `name:`; defaults to the file stem
    SpaceSpec space;
    bool robot = false;  ///< space.robot: an arm (robot, below), else a map (space)
    ArmSpec robotSpec;   ///< paths resolved against the job's folder
    SpannerParams params;
    ParallelSpec parallel;
    RunSpec run;
    VerifySpec verify;
    /// The job's keys that decide the roadmap, in a canonical text (keys sorted): everything but
    /// name, budget, parallel, lattice.tiles_in_flight, lattice.spool, checkpoint, progress and verify. A
    /// checkpoint resumes only a build with the same identity (see buildIdentity in commands);
    /// budgets may change between runs, since a build continued with a larger budget ends
    /// exactly as one started with it.
    std::string identity;
};

Result<Job> loadJob(const std::string &path);
/// Parses job text; `path` names the file in errors and anchors relative paths.
Result<Job> parseJob(const std::string &text, const std::string &path);

/// Loads the job's map and makes its space; errors name the map file or the job key.
Result<std::shared_ptr<MapSpace>> makeSpace(const Job &job);
/// Loads the job's arm (robot jobs only); errors name the model file or the job key.
Result<LoadedArm> makeArm(const Job &job);
/// An error of the job's arm spec (loadArm, modelHash) names no file: it is the job file's.
/// Errors that name a file (inside a model file) are returned as they are.
Status inJob(const Job &job, const Status &st);
/// The job-file key of a SpannerParams member as its checks name it (validate, checkDimension):
/// "deltaFraction" -> "algorithm.delta_fraction"; other names are returned as they are.
std::string jobKeyOf(const std::string &parameter);
}  // namespace bolt
