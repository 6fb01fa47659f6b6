#include "internal/build_setup.hpp"

#include <stdexcept>

namespace bolt::detail
{
/// Loads the job and its space and makes the builder, without building.
Result<Built> prepareBuild(const std::string &jobPath, std::optional<std::uint64_t> seed, std::optional<int> threads)
{
    auto job = loadJob(jobPath);
    if (!job)
        return job.status();
    if (seed)
        job->params.seed = *seed;
    if (threads)
        job->parallel.threads = *threads;
    Built b;
    if (job->robot)
    {
        auto arm = makeArm(*job);
        if (!arm)
            return arm.status();
        b.arm = std::move(*arm);
        b.cspace = b.arm->space.get();
    }
    else
    {
        auto space = makeSpace(*job);
        if (!space)
            return space.status();
        b.space = *space;
        b.cspace = b.space.get();
    }
    b.job = std::move(*job);
    try
    {
        b.builder = std::make_unique<SpannerBuilder>(*b.cspace, b.job.params);
        b.builder->tiles();  // checks lattice.spacing / offset / tile_size against the space
    }
    catch (const std::invalid_argument &e)
    {
        std::string msg = e.what();
        const std::string key = msg.find("tile_size") != std::string::npos ? "lattice.tile_size"
                                : msg.find("offset") != std::string::npos ? "lattice.offset"
                                                                          : "lattice.spacing";
        return Status::error(b.job.path, key, msg);
    }
    b.executor = std::make_unique<TbbExecutor>(b.job.parallel.threads);
    b.builder->setExecutor(b.executor.get());
    return b;
}

}  // namespace bolt::detail
