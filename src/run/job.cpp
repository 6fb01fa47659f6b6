#include "bolt/run/job.hpp"

#include <filesystem>
#include <fstream>
#include <cmath>
#include <iterator>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "bolt/util/hash.hpp"

namespace bolt
{
namespace
{
struct JobError
{
    std::string field, message;
};

class Reader
{
public:
    Reader(const YAML::Node &node, std::string prefix) : node_(node), prefix_(std::move(prefix)) {}

    /// Fails on any key not in `allowed`.
    void allow(const std::set<std::string> &allowed) const
    {
        if (!node_.IsMap())
            throw JobError{prefix_.empty() ? "(top level)" : prefix_, "must be a mapping"};
        for (const auto &kv : node_)
        {
            const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(a non-scalar key)";
            if (!allowed.count(key))
                throw JobError{key_(key), "unknown key"};
        }
    }
    bool has(const std::string &k) const { return node_[k].IsDefined() && !node_[k].IsNull(); }
    Reader sub(const std::string &k) const { return Reader(node_[k], key_(k)); }

    template <typename T>
    T get(const std::string &k, T fallback, const char *what) const
    {
        if (!has(k))
            return fallback;
        try
        {
            return node_[k].as<T>();
        }
        catch (const YAML::Exception &)
        {
            throw JobError{key_(k), std::string("must be ") + what};
        }
    }
    std::uint64_t getCount(const std::string &k, std::uint64_t fallback) const
    {
        if (!has(k))
            return fallback;
        const auto s = node_[k].Scalar();
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
            throw JobError{key_(k), "must be a non-negative integer"};
        try
        {
            return std::stoull(s);
        }
        catch (...)
        {
            throw JobError{key_(k), "out of range"};
        }
    }
    /// `auto` (returned as -1, the parameters' mark for it) or a number of at least `minimum`;
    /// `what` words the error. Absent: fallback.
    double getAutoOr(const std::string &k, double fallback, double minimum, const char *what) const
    {
        if (!has(k))
            return fallback;
        if (node_[k].IsScalar() && node_[k].Scalar() == "auto")
            return -1.0;
        const double v = get<double>(k, 0.0, what);
        if (!(v >= minimum))
            throw JobError{key_(k), std::string("must be ") + what};
        return v;
    }
    std::string key_(const std::string &k) const
    {
        const std::string name = k.empty() ? "''" : k;  // an empty key still names a field
        return prefix_.empty() ? name : prefix_ + "." + name;
    }
    const YAML::Node &node() const { return node_; }

private:
    YAML::Node node_;
    std::string prefix_;
};
}  // namespace

namespace
{
/// A node as canonical text: mappings with sorted keys, every scalar length-prefixed (so no
/// two different trees print alike).
void canonical(const YAML::Node &n, std::string &out)
{
    if (n.IsMap())
    {
        std::map<std::string, YAML::Node> sorted;
        for (const auto &kv : n)
            sorted.emplace(kv.first.as<std::string>(), kv.second);
        out += '{';
        for (const auto &[k, v] : sorted)
        {
            out += std::to_string(k.size()) + ':' + k + '=';
            canonical(v, out);
            out += ';';
        }
        out += '}';
    }
    else if (n.IsSequence())
    {
        out += '[';
        for (const auto &v : n)
        {
            canonical(v, out);
            out += ',';
        }
        out += ']';
    }
    else if (n.IsScalar())
        out += std::to_string(n.Scalar().size()) + ':' + n.Scalar();
    else
        out += '~';
}

/// The keys that decide the roadmap (Job::identity).
std::string canonicalIdentity(const YAML::Node &root)
{
    YAML::Node copy = YAML::Clone(root);
    for (const char *k : {"name", "budget", "parallel", "checkpoint", "progress", "verify"})
        copy.remove(k);
    for (auto kv : copy)  // (a lookup of a missing key would make an invalid node)
        if (kv.first.as<std::string>() == "lattice" && kv.second.IsMap())
        {
            kv.second.remove("tiles_in_flight");
            kv.second.remove("spool");
            kv.second.remove("pattern");  // the resolved pattern is in the build identity
        }
    std::string out;
    canonical(copy, out);
    return out;
}
}  // namespace

Result<Job> loadJob(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Status::error(path, "file", "cannot open job file");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parseJob(text, path);
}

Result<Job> parseJob(const std::string &text, const std::string &path)
{
    Job job;
    job.path = path;
    job.text = text;
    Fnv1a h;
    h.update(text.data(), text.size());
    job.hash = h.hex();
    job.name = std::filesystem::path(path).stem().string();
    YAML::Node root;
    try
    {
        root = YAML::Load(text);
    }
    catch (const YAML::Exception &e)
    {
        return Status::error(path, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
    }
    try
    {
        if (!root.IsMap())
            throw JobError{"(top level)", "must be a mapping with space: and algorithm:"};
        Reader top(root, "");
        top.allow({"name", "space", "algorithm", "lattice", "parallel", "budget", "seed", "verify", "checkpoint",
                   "progress"});
        job.identity = canonicalIdentity(root);
        job.name = top.get<std::string>("name", job.name, "a string");
        if (!top.has("space"))
            throw JobError{"space", "missing"};
        const Reader sp = top.sub("space");
        const auto base = std::filesystem::path(path).parent_path();
        auto resolve = [&](const std::string &rel)
        { return std::filesystem::path(rel).is_absolute() ? rel : (base / rel).lexically_normal().string(); };
        if (sp.has("robot"))
        {
            sp.allow({"robot"});
            const Reader rb = sp.sub("robot");
            rb.allow({"urdf", "srdf", "scene", "group", "chain", "joints", "motion_resolution", "convex_hulls",
                      "self_collision", "ignore_passive_links"});
            job.robot = true;
            auto &r = job.robotSpec;
            if (!rb.has("urdf"))
                throw JobError{"space.robot.urdf", "missing"};
            r.urdf = resolve(rb.get<std::string>("urdf", "", "a path"));
            if (rb.has("srdf"))
                r.srdf = resolve(rb.get<std::string>("srdf", "", "a path"));
            if (rb.has("scene"))
                r.scene = resolve(rb.get<std::string>("scene", "", "a path"));
            r.group = rb.get<std::string>("group", "", "a group name");
            r.chain = rb.get<std::string>("chain", "", "BASE_LINK:TIP_LINK");
            r.joints = rb.get<std::vector<std::string>>("joints", {}, "a list of joint names");
            if ((!r.group.empty()) + (!r.chain.empty()) + (!r.joints.empty()) > 1)
                throw JobError{"space.robot", "give at most one of group, chain and joints"};
            r.resolution = rb.get<double>("motion_resolution", r.resolution, "a number (rad)");
            if (!(r.resolution > 0 && r.resolution <= 0.5))
                throw JobError{"space.robot.motion_resolution", "must be in (0, 0.5] rad"};
            r.convexHulls = rb.get<bool>("convex_hulls", r.convexHulls, "true or false");
            r.selfCollision = rb.get<bool>("self_collision", r.selfCollision, "true or false");
            r.ignorePassiveLinks = rb.get<bool>("ignore_passive_links", r.ignorePassiveLinks, "true or false");
        }
        else
        {
            sp.allow({"map", "dimension", "clearance", "motion_resolution"});
            if (!sp.has("map"))
                throw JobError{"space.map", "missing (or give space.robot)"};
            job.space.map = resolve(sp.get<std::string>("map", "", "a path"));
            job.space.dimension = sp.get<int>("dimension", 2, "2 or 3");
            if (job.space.dimension != 2 && job.space.dimension != 3)
                throw JobError{"space.dimension", "must be 2 or 3 for a map space"};
            job.space.clearance = sp.get<double>("clearance", 1.0, "a number");
            if (!(job.space.clearance > 0))
                throw JobError{"space.clearance", "must be positive"};
            job.space.motionResolution = sp.get<double>("motion_resolution", 0.25, "a number");
            if (!(job.space.motionResolution > 0 && job.space.motionResolution <= 0.5))
                throw JobError{"space.motion_resolution", "must be in (0, 0.5] cells"};
        }

        SpannerParams &p = job.params;
        if (top.has("algorithm"))
        {
            const Reader al = top.sub("algorithm");
            al.allow({"name", "delta_fraction", "dense_delta_fraction", "penetration_fraction", "stretch",
                      "interface_stretch", "quality_stretch", "max_failures", "coverage_failures", "near_samples",
                      "near_sample_tries", "switches"});
            const auto name = al.get<std::string>("name", "bolt", "bolt or spars2");
            if (name == "bolt")
            {
                p.algorithm = Algorithm::Bolt;
                p.switches = BoltSwitches::allOn();
            }
            else if (name == "spars2")
            {
                p.algorithm = Algorithm::Spars2;
                p.switches = BoltSwitches::allOff();
            }
            else
                throw JobError{"algorithm.name", "must be bolt or spars2"};
            p.deltaFraction = al.get<double>("delta_fraction", p.deltaFraction, "a number");
            p.denseDeltaFraction = al.get<double>("dense_delta_fraction", p.denseDeltaFraction, "a number");
            p.penetrationFraction = al.get<double>("penetration_fraction", p.penetrationFraction, "a number");
            if (al.has("stretch"))
            {
                const auto s = al.node()["stretch"].Scalar();
                if (s == "auto")
                    p.switches.computedStretch = true;
                else
                {
                    p.stretch = al.get<double>("stretch", p.stretch, "a number or auto");
                    p.switches.computedStretch = false;
                }
            }
            p.interfaceStretch =
                al.getAutoOr("interface_stretch", p.interfaceStretch, 1.0, "auto or a number of at least 1");
            p.qualityStretch = al.getAutoOr("quality_stretch", p.qualityStretch, 1.0, "auto or a number of at least 1");
            p.maxFailures = al.getCount("max_failures", p.maxFailures);
            p.coverageFailures = al.getCount("coverage_failures", p.coverageFailures);
            p.nearSamples = static_cast<unsigned>(al.getCount("near_samples", p.nearSamples));
            p.nearSampleTries = static_cast<unsigned>(al.getCount("near_sample_tries", p.nearSampleTries));
            if (al.has("switches"))
            {
                const Reader sw = al.sub("switches");
                sw.allow({"lattice", "lattice_edges", "computed_stretch", "delayed_quality", "clear_edges",
                          "direct_connectivity", "smoothed_path_check", "l1_relaxation"});
                auto &s = p.switches;
                s.lattice = sw.get<bool>("lattice", s.lattice, "true or false");
                s.latticeEdges = sw.get<bool>("lattice_edges", s.latticeEdges, "true or false");
                s.computedStretch = sw.get<bool>("computed_stretch", s.computedStretch, "true or false");
                s.delayedQuality = sw.get<bool>("delayed_quality", s.delayedQuality, "true or false");
                s.clearEdges = sw.get<bool>("clear_edges", s.clearEdges, "true or false");
                s.directConnectivity = sw.get<bool>("direct_connectivity", s.directConnectivity, "true or false");
                s.smoothedPathCheck = sw.get<bool>("smoothed_path_check", s.smoothedPathCheck, "true or false");
                s.l1Relaxation = sw.get<bool>("l1_relaxation", s.l1Relaxation, "true or false");
            }
        }
        if (top.has("budget"))
        {
            const Reader b = top.sub("budget");
            b.allow({"max_samples", "max_seconds", "max_total_seconds", "max_tiles"});
            p.maxSamples = b.getCount("max_samples", 0);
            p.maxSeconds = b.get<double>("max_seconds", 0.0, "a number of seconds");
            p.maxTotalSeconds = b.get<double>("max_total_seconds", 0.0, "a number of seconds");
            p.maxTiles = b.getCount("max_tiles", 0);
        }
        if (top.has("lattice"))
        {
            const Reader la = top.sub("lattice");
            la.allow({"spacing", "offset", "tile_size", "tiles_in_flight", "spool", "thin", "pattern"});
            p.latticeThin = la.getAutoOr("thin", p.latticeThin, 0.0, "auto or a fraction of Delta in [0, 2]");
            if (la.has("pattern"))
            {
                const auto pattern = la.get<std::string>("pattern", "auto", "auto, cubic or body_centred");
                if (pattern == "auto")
                    p.latticePattern = LatticePattern::Auto;
                else if (pattern == "cubic")
                    p.latticePattern = LatticePattern::Cubic;
                else if (pattern == "body_centred")
                    p.latticePattern = LatticePattern::BodyCentred;
                else
                    throw JobError{"lattice.pattern", "must be auto, cubic or body_centred"};
            }
            // A number (every joint) or a list (one per joint).
            auto numbers = [&](const char *k, const char *what)
            {
                std::vector<double> v;
                if (!la.has(k))
                    return v;
                if (la.node()[k].IsSequence())
                    return la.get<std::vector<double>>(k, {}, what);
                v.push_back(la.get<double>(k, 0.0, what));
                return v;
            };
            p.latticeSpacing = numbers("spacing", "a number or a list of numbers (rad), 0 = beta");
            p.latticeOffset = numbers("offset", "a number or a list of numbers (rad)");
            if (la.has("tile_size"))
            {
                if (la.node()["tile_size"].IsSequence())
                {
                    for (const auto &v : la.get<std::vector<long long>>("tile_size", {}, "a list of integers"))
                    {
                        if (v < 1)
                            throw JobError{"lattice.tile_size", "must be at least 1"};
                        p.tileSize.push_back(static_cast<std::uint64_t>(v));
                    }
                }
                else
                    p.tileSize = {la.getCount("tile_size", 0)};
            }
            p.tilesInFlight = la.getCount("tiles_in_flight", 0);
            job.run.spoolTiles = la.get<bool>("spool", false, "true or false");
        }
        if (top.has("parallel"))
        {
            const Reader pa = top.sub("parallel");
            pa.allow({"threads", "sample_batch", "worker_timeout", "leader_timeout"});
            job.parallel.threads = static_cast<int>(pa.getCount("threads", 0));
            if (job.parallel.threads > 1024)
                throw JobError{"parallel.threads", "must be at most 1024"};
            for (auto [key, value] : {std::pair{"worker_timeout", &job.parallel.workerTimeout},
                                      std::pair{"leader_timeout", &job.parallel.leaderTimeout}})
            {
                *value = pa.get<double>(key, *value, "a number of seconds");
                if (!(*value > 0) || !std::isfinite(*value))
                    throw JobError{std::string("parallel.") + key, "must be a number of seconds > 0"};
            }
            p.sampleBatch = static_cast<unsigned>(pa.getCount("sample_batch", p.sampleBatch));
        }
        p.seed = top.getCount("seed", 1);
        if (top.has("checkpoint"))
        {
            const Reader c = top.sub("checkpoint");
            c.allow({"interval", "max_overhead", "log_fraction"});
            job.run.checkpointInterval = c.get<double>("interval", job.run.checkpointInterval, "a number of seconds");
            if (!(job.run.checkpointInterval >= 0) || !std::isfinite(job.run.checkpointInterval))
                throw JobError{"checkpoint.interval", "must be a number of seconds >= 0"};
            job.run.checkpointMaxOverhead =
                c.get<double>("max_overhead", job.run.checkpointMaxOverhead, "a fraction of build time");
            if (!(job.run.checkpointMaxOverhead > 0 && job.run.checkpointMaxOverhead <= 1))
                throw JobError{"checkpoint.max_overhead", "must be in (0, 1]"};
            job.run.checkpointLogFraction =
                c.get<double>("log_fraction", job.run.checkpointLogFraction, "a fraction of the checkpoint's size");
            if (!(job.run.checkpointLogFraction >= 0 && job.run.checkpointLogFraction <= 10))
                throw JobError{"checkpoint.log_fraction", "must be in [0, 10] (0: every checkpoint is a full one)"};
        }
        if (top.has("progress"))
        {
            const Reader pr = top.sub("progress");
            pr.allow({"interval"});
            job.run.progressInterval = pr.get<double>("interval", job.run.progressInterval, "a number of seconds");
            if (!(job.run.progressInterval > 0) || !std::isfinite(job.run.progressInterval))
                throw JobError{"progress.interval", "must be a positive number of seconds"};
        }
        if (top.has("verify"))
        {
            const Reader v = top.sub("verify");
            v.allow({"queries", "seed", "blocked", "reference_runs", "coverage_samples", "separation_samples",
                     "separation_bins", "separation_pair_samples", "separation_pair_bins", "separation_triple_bins",
                     "separation_triple_samples", "separation_sets", "separation_set_bins", "separation_set_samples"});
            job.verify.queries = v.getCount("queries", job.verify.queries);
            job.verify.seed = v.getCount("seed", job.verify.seed);
            job.verify.blocked = v.getCount("blocked", job.verify.blocked);
            job.verify.referenceRuns = v.getCount("reference_runs", job.verify.referenceRuns);
            job.verify.coverageSamples = v.getCount("coverage_samples", job.verify.coverageSamples);
            job.verify.separationSamples = v.getCount("separation_samples", job.verify.separationSamples);
            job.verify.separationBins = v.getCount("separation_bins", job.verify.separationBins);
            job.verify.separationPairSamples = v.getCount("separation_pair_samples", job.verify.separationPairSamples);
            job.verify.separationPairBins = v.getCount("separation_pair_bins", job.verify.separationPairBins);
            job.verify.separationTripleBins = v.getCount("separation_triple_bins", job.verify.separationTripleBins);
            job.verify.separationTripleSamples =
                v.getCount("separation_triple_samples", job.verify.separationTripleSamples);
            job.verify.separationSets = v.get<std::vector<std::vector<std::string>>>(
                "separation_sets", {}, "a list of joint sets, each a list of 1 to 3 joint names");
            for (const auto &set : job.verify.separationSets)
                if (set.empty() || set.size() > 3 || std::set<std::string>(set.begin(), set.end()).size() != set.size())
                    throw JobError{"verify.separation_sets", "each set names 1 to 3 different joints"};
            job.verify.separationSetBins = v.getCount("separation_set_bins", job.verify.separationSetBins);
            job.verify.separationSetSamples = v.getCount("separation_set_samples", job.verify.separationSetSamples);
            if (job.verify.separationSetBins < 2)
                throw JobError{"verify.separation_set_bins", "must be at least 2"};
            if (job.verify.separationSetSamples == 0)
                throw JobError{"verify.separation_set_samples", "must be at least 1"};
            if (job.verify.separationTripleBins == 1)
                throw JobError{"verify.separation_triple_bins", "must be 0 (no triples) or at least 2"};
            if (job.verify.separationBins < 2)
                throw JobError{"verify.separation_bins", "must be at least 2"};
            if (job.verify.separationPairBins < 2)
                throw JobError{"verify.separation_pair_bins", "must be at least 2"};
        }
    }
    catch (const JobError &e)
    {
        return Status::error(path, e.field, e.message);
    }
    catch (const YAML::Exception &e)
    {
        return Status::error(path, "line " + std::to_string(e.mark.line + 1), e.msg);
    }
    const Status st = job.params.validate(path);
    if (!st)
        return Status::error(st.file(), jobKeyOf(st.field()), st.message());
    return job;
}

std::string jobKeyOf(const std::string &parameter)
{
    static const std::map<std::string, std::string> keys = {
        {"deltaFraction", "algorithm.delta_fraction"},
        {"denseDeltaFraction", "algorithm.dense_delta_fraction"},
        {"penetrationFraction", "algorithm.penetration_fraction"},
        {"stretch", "algorithm.stretch"},
        {"maxFailures", "algorithm.max_failures"},
        {"coverageFailures", "algorithm.coverage_failures"},
        {"nearSampleTries", "algorithm.near_sample_tries"},
        {"maxSeconds", "budget.max_seconds"},
        {"maxTotalSeconds", "budget.max_total_seconds"},
        {"latticeSpacing", "lattice.spacing"},
        {"latticeOffset", "lattice.offset"},
        {"tileSize", "lattice.tile_size"},
        {"sampleBatch", "parallel.sample_batch"},
        {"switches.latticeEdges", "algorithm.switches.lattice_edges"},
        {"latticeThin", "lattice.thin"},
        {"latticePattern", "lattice.pattern"},
        {"interfaceStretch", "algorithm.interface_stretch"},
        {"qualityStretch", "algorithm.quality_stretch"}};
    const auto it = keys.find(parameter);
    return it == keys.end() ? parameter : it->second;
}

Result<LoadedArm> makeArm(const Job &job)
{
    if (!job.robot)
        return Status::error(job.path, "space.robot", "missing: this job plans on a map");
    auto arm = loadArm(job.robotSpec);
    if (!arm)
        return inJob(job, arm.status());
    return arm;
}

Status inJob(const Job &job, const Status &st)
{
    if (st.isOk() || !st.file().empty())
        return st;
    return Status::error(job.path, st.field(), st.message());
}

Result<std::shared_ptr<MapSpace>> makeSpace(const Job &job)
{
    if (job.robot)
        return Status::error(job.path, "space.map", "missing: this job plans for a robot (space.robot)");
    if (!std::ifstream(job.space.map))  // the job names a file that is not there: the job's error
        return Status::error(job.path, "space.map", "cannot open " + job.space.map);
    auto map = loadGridMap(job.space.map);
    if (!map)
        return map.status();
    auto shared = std::make_shared<const GridMap>(std::move(*map));
    try
    {
        return std::make_shared<MapSpace>(shared, job.space.dimension, job.space.clearance, job.space.motionResolution);
    }
    catch (const std::invalid_argument &e)
    {
        return Status::error(job.path, "space", e.what());
    }
}
}  // namespace bolt
