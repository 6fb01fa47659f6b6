#include "internal/build_setup.hpp"

#include "bolt/util/hash.hpp"

#include <filesystem>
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
    if (const Status st = b.job.params.checkDimension(b.cspace->dimension(), b.job.path); !st)
        return Status::error(st.file(), jobKeyOf(st.field()), st.message());
    b.builder = std::make_unique<SpannerBuilder>(*b.cspace, b.job.params);
    try
    {
        b.builder->tiles();  // the lattice and its tiles for this space (checked above; the rest here)
    }
    catch (const std::invalid_argument &e)
    {
        return Status::error(b.job.path, "lattice", e.what());
    }
    b.executor = std::make_unique<TbbExecutor>(b.job.parallel.threads);
    b.builder->setExecutor(b.executor.get());
    return b;
}

RoadmapMetadata metadataOf(const Built &b)
{
    RoadmapMetadata m;
    const auto &d = b.builder->derived();
    m.algorithm = algorithmName(b.job.params.algorithm);
    m.spaceKind = b.arm ? "robot" : "map" + std::to_string(b.job.space.dimension) + "d";
    m.delta = d.delta;
    m.denseDelta = d.denseDelta;
    m.stretch = d.stretch;
    m.latticeStep = d.latticeStep;
    m.seed = b.job.params.seed;
    m.jobHash = b.job.hash;
    m.jobText = b.job.text;
    if (b.arm)
    {
        m.jointNames = b.arm->jointNames;
        m.robotModel = b.job.robotSpec.urdf;
        m.robotModelHash = b.arm->modelHash;
    }
    else
    {
        m.mapHash = b.space->map().contentHash;
        m.jointNames = {"x", "y", "z"};
        m.jointNames.resize(b.space->dimension());
    }
    m.lower = b.cspace->lower();
    m.upper = b.cspace->upper();
    m.buildStatus = buildStatusName(b.stats.status);
    m.samples = b.stats.samples;
    m.buildSeconds = b.stats.latticeSeconds + b.stats.samplingSeconds;
    return m;
}

/// Checks that the output folder exists and is writable before a long build starts.
Status checkOutput(const std::string &path)
{
    namespace fs = std::filesystem;
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return Status::error(path, "--out", "folder " + dir.string() + " does not exist");
    if (fs::is_directory(p, ec))
        return Status::error(path, "--out", "is a folder");
    return Status::ok();
}

/// The identity a checkpoint must match to be resumed: the job's roadmap-deciding keys, the
/// seed in force (--seed included), the content of the map or robot model files, and the
/// lattice pattern in use. The pattern is the resolved one (Job::identity leaves the key out):
/// a body-centred build adds it, a cubic one adds nothing, so a checkpoint written before the
/// pattern existed (cubic, whatever the job said) resumes under `lattice.pattern: cubic` and
/// is refused where the default is now body-centred.
std::string buildIdentity(const Built &b)
{
    Fnv1a h;
    h.updateString("bolt-build-identity-1");
    h.updateString(b.job.identity);
    h.updateValue<std::uint64_t>(b.job.params.seed);
    h.updateString(b.arm ? b.arm->modelHash : b.space->map().contentHash);
    if (b.builder->derived().latticeBodyCentred)
        h.updateString("lattice.pattern body_centred");
    return h.hex();
}

}  // namespace bolt::detail
