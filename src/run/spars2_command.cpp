// `bolt spars2-ompl JOB.yaml --out F.h5 --seconds S` (issue 13): OMPL's own SPARStwo on the job's
// space (same checker, Delta, delta, t and M as the job), stopped at M consecutive failures or
// after S seconds, written as a roadmap file that bolt verify and bolt query read. The baseline of
// the equal-build-time comparison; OMPL's RNG is process-wide, so runs are not reproducible.
#include <ostream>

#include <nlohmann/json.hpp>

#include "bolt/omplbridge/roadmap_planner.hpp"
#include "bolt/omplbridge/spars2_ompl.hpp"
#include "bolt/run/commands.hpp"
#include "bolt/util/hash.hpp"
#include "internal/build_setup.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
int runSpars2Ompl(const Spars2OmplCommand &c, std::ostream &out, std::ostream &err)
{
    if (!(c.seconds > 0))
        return detail::badInput(err, Status::error("", "--seconds", "must be a positive number of seconds"));
    if (const Status o = detail::checkOutput(c.out); !o)
        return detail::badInput(err, o);
    auto b = detail::prepareBuild(c.job, std::nullopt, 1);
    if (!b)
        return detail::badInput(err, b.status());
    const SpannerParams &p = b->job.params;
    const DerivedParams &dp = b->builder->derived();
    OmplSpars2Options o;
    o.sparseDeltaFraction = p.deltaFraction;
    o.denseDeltaFraction = p.deltaFraction * p.denseDeltaFraction;
    o.stretch = dp.stretch;
    o.maxFailures = static_cast<unsigned>(p.maxFailures);
    o.timeCapSeconds = c.seconds;
    silenceOmpl();
    setOmplSeed(p.seed);
    OmplSpars2Result r = runOmplSpars2(*b->cspace, o);
    RoadmapMetadata m = detail::metadataOf(*b);
    m.algorithm = "ompl-spars2";
    m.buildStatus = r.terminated ? "complete" : "time cap";
    m.buildSeconds = r.seconds;
    m.samples = 0;
    m.stretch = dp.stretch;
    m.latticeStep = 0;
    const Status w = writeRoadmapFile(c.out, r.roadmap, m);
    if (!w)
    {
        err << "bolt: error: " << w.toString() << "\n";
        return w.field() == "--out" ? kExitBadInput : kExitFailure;
    }
    const std::string hash = roadmapContentHash(r.roadmap);
    if (c.json)
        out << nlohmann::json{{"job", c.job},
                              {"out", c.out},
                              {"algorithm", "ompl-spars2"},
                              {"status", m.buildStatus},
                              {"vertices", r.roadmap.numVertices()},
                              {"edges", r.roadmap.numEdges()},
                              {"components", r.roadmap.numComponents()},
                              {"seconds", r.seconds},
                              {"delta", dp.delta},
                              {"stretch", dp.stretch},
                              {"content_hash", hash}}
                   .dump(2)
            << "\n";
    else
        out << c.job << ": OMPL SPARStwo, " << m.buildStatus << " after " << r.seconds << " s, "
            << r.roadmap.numVertices() << " vertices, " << r.roadmap.numEdges() << " edges, "
            << r.roadmap.numComponents() << " component(s)\n  wrote " << c.out << " (content hash " << hash << ")\n";
    return kExitOk;
}
}  // namespace bolt
