// `bolt query` (issue 6): the Bolt planner (omplbridge/roadmap_planner.hpp) on a stored roadmap,
// one query or a batch file: on a map job in the map plus optional added box obstacles, on a robot
// job in the arm's scene or the one given with --scene. Kept apart from commands.cpp so that the
// query path and the build path change independently.
#include <cmath>
#include <fstream>
#include <functional>
#include <ostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "bolt/collision/arm_loader.hpp"
#include "bolt/eval/arm_verify.hpp"
#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/run/job.hpp"
#include "bolt/space/added_obstacles.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "internal/command_support.hpp"
#include "internal/query_files.hpp"

namespace bolt
{
namespace
{
using detail::badInput;
using detail::loadObstacleFile;
using detail::loadQueryFile;
using detail::parseState;
using detail::Query;

/// The environment a query runs in, and how to say why a state is not valid in it.
struct QuerySpace
{
    std::shared_ptr<const CSpace> space;  ///< outlives the planner; keeps its map or world alive
    /// Empty when q is valid, else why not ("outside ...", "state is in collision ...").
    std::function<std::string(const std::vector<double> &)> whyInvalid;
    std::string warning;  ///< printed (one line) once every input is checked; empty: none
};

/// Map jobs: the map plus the --obstacles boxes.
Result<QuerySpace> mapQuerySpace(const QueryCommand &c, const Job &job, const RoadmapFile &rf)
{
    if (!c.scene.empty())
        return Status::error("", "--scene", "works on robot jobs only (space.robot); for a map job use --obstacles");
    auto base = makeSpace(job);
    if (!base)
        return base.status();
    const std::size_t d = (*base)->dimension();
    if (rf.roadmap.dimension() != d)
        return Status::error(c.file, "/roadmap@dimension",
                             std::to_string(rf.roadmap.dimension()) + " does not match space.dimension " +
                                 std::to_string(d) + " of " + c.job);
    std::shared_ptr<const MapSpace> space = *base;
    std::string env;
    if (!c.obstacles.empty())
    {
        auto boxes = loadObstacleFile(c.obstacles, (*base)->map());
        if (!boxes)
            return boxes.status();
        if (!boxes->empty())
            env = " (with the added obstacles)";
        space = std::make_shared<MapSpace>(std::make_shared<const GridMap>(withBoxes((*base)->map(), *boxes)),
                                           job.space.dimension, job.space.clearance, job.space.motionResolution);
    }
    QuerySpace qs;
    qs.space = space;
    qs.whyInvalid = [space, env](const std::vector<double> &q) -> std::string
    {
        if (!space->inBounds(q.data()))
            return "outside the bounds of the space";
        if (!space->isValid(q.data()))
            return "state is in collision" + env;
        return "";
    };
    return qs;
}

/// Robot jobs: the job's arm, in the --scene file when given (instead of space.robot.scene).
/// The roadmap must name the arm's planning joints; other model bytes only warn (below).
Result<QuerySpace> armQuerySpace(const QueryCommand &c, const Job &job, const RoadmapFile &rf)
{
    if (!c.obstacles.empty())
        return Status::error("", "--obstacles", "works on map jobs only; for a robot job use --scene SCENE.xml");
    auto loaded = detail::armInScene(job, c.scene);
    if (!loaded)
        return loaded.status();
    auto arm = std::make_shared<const LoadedArm>(std::move(*loaded));
    if (const Status names = detail::jointsMatch(rf, c.file, *arm, c.job); !names)
        return names;

    QuerySpace qs;
    // robot_model_hash covers the URDF, SRDF and scene bytes of the build; the build's scene may
    // be the job's, none, or the one given now, and a different scene is what --scene is for. So
    // the URDF and SRDF count as unchanged when the hash matches any of the three. Otherwise a
    // warning, not an error: the roadmap is still usable (every returned path is checked against
    // the current model; vertices outside its limits or in collision are dropped), only less
    // of it survives.
    if (!rf.meta.robotModelHash.empty())
    {
        bool same = false;
        std::string unreadable;
        for (const std::string &scene : {job.robotSpec.scene, std::string(), c.scene})
        {
            ArmSpec spec = job.robotSpec;
            spec.scene = scene;
            auto h = modelHash(spec);
            if (h)
                same = same || *h == rf.meta.robotModelHash;
            else if (unreadable.empty())
                unreadable = inJob(job, h.status()).toString();
        }
        if (!same)
            qs.warning = c.file + ": /roadmap@robot_model_hash: " + rf.meta.robotModelHash +
                         " is not the hash of the URDF and SRDF of " + c.job +
                         " with its scene, no scene or --scene: the roadmap was built for other model files" +
                         (unreadable.empty() ? "" : " (" + unreadable + ")") +
                         "; every returned path is checked against the current model";
    }
    const std::string sceneFile = c.scene.empty() ? job.robotSpec.scene : c.scene;
    qs.space = std::shared_ptr<const CSpace>(arm, arm->space.get());
    qs.whyInvalid = [arm, sceneFile](const std::vector<double> &q) -> std::string
    {
        const ArmSpace &space = *arm->space;
        for (std::size_t i = 0; i < q.size(); ++i)
            if (!(q[i] >= space.lower()[i] && q[i] <= space.upper()[i]))
            {
                std::ostringstream s;
                s << "outside the joint limits (" << arm->jointNames[i] << " = " << q[i] << " not in ["
                  << space.lower()[i] << ", " << space.upper()[i] << "])";
                return s.str();
            }
        if (space.isValid(q.data()))
            return "";
        const auto &links = arm->model->links();
        const auto ctx = arm->world->makeContext();
        const auto pairs = arm->world->collidingPairs(q.data(), *ctx);
        if (pairs.empty())
            return "state is in collision";
        const auto [a, b] = pairs.front();
        const std::string what = b < 0 ? links[a].name + " hits the scene " + sceneFile
                                       : links[a].name + " hits " + links[b].name + " (self collision)";
        return "state is in collision: " + what;
    };
    return qs;
}

nlohmann::json resultJson(const PlanResult &r, const Query &q)
{
    const BoltQueryStats &s = r.stats;
    nlohmann::json j{{"solved", r.solved},
                     {"status", r.status},
                     {"start", q.waypoints.front()},
                     {"goal", q.waypoints.back()},
                     {"via", std::vector<std::vector<double>>(q.waypoints.begin() + 1, q.waypoints.end() - 1)},
                     {"length", s.length},
                     {"raw_length", s.rawLength},
                     {"path", r.path},
                     {"raw_path", r.rawPath},
                     {"timings_ms",
                      {{"total", s.totalSeconds * 1e3},
                       {"connect", s.connectSeconds * 1e3},
                       {"search", s.searchSeconds * 1e3},
                       {"validate", s.validateSeconds * 1e3},
                       {"repair", s.repairSeconds * 1e3},
                       {"simplify", s.simplifySeconds * 1e3}}},
                     {"searches", s.searches},
                     {"invalidated_edges", s.invalidatedEdges},
                     {"invalidated_vertices", s.invalidatedVertices},
                     {"repair_draws", s.repairDraws},
                     {"repair_vertices", s.repairVertices}};
    if (!r.solved)
        j["failure"] = r.failure;
    return j;
}
}  // namespace

int runQuery(const QueryCommand &c, std::ostream &out, std::ostream &err)
{
    const bool single = !c.from.empty() || !c.to.empty() || !c.via.empty();
    if (single == !c.queries.empty())
        return badInput(err,
                        Status::error("", "--queries", "give either --from and --to (and --via) or --queries FILE"));
    if (single && (c.from.empty() || c.to.empty()))
        return badInput(err,
                        Status::error("", c.from.empty() ? "--from" : "--to", "is required with --from/--to/--via"));
    if (!(c.timeLimit > 0) || !std::isfinite(c.timeLimit))
        return badInput(err, Status::error("", "--time-limit", "must be positive"));
    if (c.searchWeight && !BoltPlannerOptions::validSearchWeight(*c.searchWeight))
        return badInput(err, Status::error("", "--search-weight", "must be a finite number >= 1"));
    if (c.quickWeight && !BoltPlannerOptions::validSearchWeight(*c.quickWeight))
        return badInput(err, Status::error("", "--quick-weight", "must be a finite number >= 1"));

    auto job = loadJob(c.job);
    if (!job)
        return badInput(err, job.status());
    // A composite roadmap (one roadmap per arm, bolt compose): the parts' product is searched.
    const bool composite = isCompositeRoadmapFile(c.file);
    std::optional<CompositeRoadmapFile> cf;
    std::vector<LoadedArm> partArms;
    std::optional<RoadmapFile> rf;
    if (composite)
    {
        if (!job->robot)
            return badInput(err,
                            Status::error(c.job, "space.robot", "a composite roadmap is of a robot job (missing)"));
        if (const Status st =
                detail::compositeRefusesFlags(c.file, c.scene, c.searchWeight, c.quickWeight, c.shortcutRounds);
            !st)
            return badInput(err, st);
        auto read = readCompositeRoadmapFile(c.file);
        if (!read)
            return badInput(err, read.status());
        cf = std::move(*read);
        auto hash = modelHash(job->robotSpec);
        if (!hash)
            return badInput(err, inJob(*job, hash.status()));
        if (const Status st = detail::compositeModelMatches(*cf, c.file, *hash, c.job); !st)
            return badInput(err, st);
        auto arms = detail::compositePartArms(*job, *cf);
        if (!arms)
            return badInput(err, arms.status());
        partArms = std::move(*arms);
        rf.emplace();  // what armQuerySpace checks: the joint names and the model hash
        rf->meta.jointNames = cf->jointNames;
        rf->meta.robotModelHash = cf->meta.robotModelHash;
    }
    else
    {
        auto read = readRoadmapFile(c.file);
        if (!read)
            return badInput(err, read.status());
        rf = std::move(*read);
    }
    auto env = job->robot ? armQuerySpace(c, *job, *rf) : mapQuerySpace(c, *job, *rf);
    if (!env)
    {
        if (composite && env.status().field() == "/roadmap/joint_names")
            return badInput(err, Status::error(c.file, "/composite/joint_names", env.status().message()));
        return badInput(err, env.status());
    }
    const CSpace &space = *env->space;
    const std::size_t d = space.dimension();

    std::vector<Query> queries;
    if (single)
    {
        Query q;
        std::vector<std::pair<std::string, std::string>> items{{c.from, "--from"}};
        for (std::size_t k = 0; k < c.via.size(); ++k)
            items.emplace_back(c.via[k], c.via.size() == 1 ? "--via" : "--via " + std::to_string(k + 1));
        items.emplace_back(c.to, "--to");
        for (const auto &[text, flag] : items)
        {
            auto s = parseState(text, d, "", flag);
            if (!s)
                return badInput(err, Status::error("", flag, s.status().message()));
            q.waypoints.push_back(std::move(*s));
            q.names.push_back(flag);
        }
        queries.push_back(std::move(q));
    }
    else
    {
        auto qs = loadQueryFile(c.queries, d);
        if (!qs)
            return badInput(err, qs.status());
        queries = std::move(*qs);
    }
    for (const Query &q : queries)
        for (std::size_t k = 0; k < q.waypoints.size(); ++k)
            if (const std::string why = env->whyInvalid(q.waypoints[k]); !why.empty())
                return badInput(err, Status::error(q.file, q.names[k], why));
    if (!env->warning.empty())
        err << "bolt: warning: " << env->warning << "\n";

    BoltPlannerOptions options;
    if (c.repairSamples)
        options.maxRepairSamples = *c.repairSamples;
    if (c.searchWeight)
        options.searchWeight = *c.searchWeight;
    if (c.quickWeight)
        options.quickWeight = *c.quickWeight;
    if (c.shortcutRounds)
        options.shortcutRounds = *c.shortcutRounds;
    std::unique_ptr<RoadmapPlanner> planner;
    std::unique_ptr<CompositePlanner> compositePlanner;
    if (composite)
    {
        std::vector<CompositePart> parts;
        for (std::size_t k = 0; k < cf->parts.size(); ++k)
            parts.push_back({&cf->parts[k].roadmap, partArms[k].space.get(), cf->columns[k], cf->parts[k].meta.delta});
        compositePlanner = std::make_unique<CompositePlanner>(space, parts);
    }
    else
    {
        options.stretch = rf->meta.stretch;  // the quick search keeps the file's promise (0: none)
        planner = std::make_unique<RoadmapPlanner>(space, rf->roadmap, rf->meta.delta, options);
    }
    std::size_t solved = 0;
    double totalMs = 0;
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
        const PlanResult r = composite ? planComposite(*compositePlanner, queries[i].waypoints, c.timeLimit)
                                       : planner->plan(queries[i].waypoints, c.timeLimit);
        solved += r.solved;
        totalMs += r.stats.totalSeconds * 1e3;
        if (c.json)
        {
            nlohmann::json j = resultJson(r, queries[i]);
            if (!single)
                j["query"] = i;
            out << j.dump() << "\n";
        }
        else
        {
            out << (single ? "" : "query " + std::to_string(i) + ": ");
            if (r.solved)
                out << "solved: length " << r.stats.length << " (roadmap path " << r.stats.rawLength << "), "
                    << r.path.size() << " states, " << r.stats.totalSeconds * 1e3 << " ms";
            else
                out << "not solved: " << r.failure;
            if (r.stats.invalidatedEdges || r.stats.invalidatedVertices || r.stats.repairDraws)
                out << " [" << r.stats.invalidatedEdges << " edges and " << r.stats.invalidatedVertices
                    << " vertices invalidated, " << r.stats.repairVertices << " repair vertices]";
            out << "\n";
        }
    }
    if (!single)
    {
        if (c.json)
            out << nlohmann::json{{"summary", {{"queries", queries.size()}, {"solved", solved}, {"total_ms", totalMs}}}}
                       .dump()
                << "\n";
        else
            out << "solved " << solved << " of " << queries.size() << " queries in " << totalMs << " ms\n";
    }
    return solved == queries.size() ? kExitOk : kExitFailure;
}
}  // namespace bolt
