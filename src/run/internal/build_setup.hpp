#pragma once
// The set-up shared by the commands that start from a job: the job, its space (map or arm),
// the builder and its executor, without building (bolt build, bolt run, bolt estimate).
#include <memory>
#include <optional>
#include <string>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/parallel/tbb_executor.hpp"
#include "bolt/run/job.hpp"
#include "bolt/spanner/builder.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt::detail
{
struct Built
{
    Job job;
    std::shared_ptr<MapSpace> space;  ///< map jobs
    std::optional<LoadedArm> arm;     ///< robot jobs
    const CSpace *cspace = nullptr;   ///< whichever of the two
    std::unique_ptr<TbbExecutor> executor;
    std::unique_ptr<SpannerBuilder> builder;
    BuildStats stats;
};

/// Loads the job and its space and makes the builder, without building. Errors name the file
/// and the job key.
Result<Built> prepareBuild(const std::string &jobPath, std::optional<std::uint64_t> seed,
                           std::optional<int> threads = std::nullopt);
/// The folder of `path` exists and `path` is not a folder (field "--out"): checked before a
/// long computation whose result goes there.
Status checkOutput(const std::string &path);

/// The identity a checkpoint must match to be resumed (and every rank of a build must share):
/// the job's roadmap-deciding keys, the seed in force, the content of the map or robot model files.
std::string buildIdentity(const Built &b);

/// The roadmap file's metadata of a build (algorithm, parameters, job, model or map, bounds,
/// status and time from b.stats).
RoadmapMetadata metadataOf(const Built &b);
}  // namespace bolt::detail
