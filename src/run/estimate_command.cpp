// `bolt estimate JOB.yaml` (issue 13): before a long build, what it will cost. The geometry
// (lattice points, Delta balls, the thinning's kept fraction) is arithmetic; the costs are
// measured on the job's own checker (a few thousand states and motions); memory and file size
// use the per-vertex and per-edge figures measured by bolt_bench_memory and docs/FORMAT.md.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bolt/run/commands.hpp"
#include "bolt/spanner/sizing.hpp"
#include "bolt/util/rng.hpp"
#include "internal/build_setup.hpp"
#include "internal/command_support.hpp"

namespace bolt
{
namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t)
{
    return std::chrono::duration<double>(Clock::now() - t).count();
}

/// In-memory roadmap bytes per vertex and per edge (bolt_bench_memory, docs/BENCHMARKS.md
/// "Memory": 209 B per vertex at 6-D, 576 at 12-D, 114 and 110 B per edge), interpolated
/// linearly in d and never below the 6-D figure's state-free part.
double bytesPerVertex(std::size_t d)
{
    return std::max(161.0 + 8.0 * d, 209.0 + (576.0 - 209.0) / 6.0 * (double(d) - 6.0));
}
constexpr double kBytesPerEdge = 114.0;
/// Roadmap file: 8 d + 1 bytes per vertex, 24 per edge (docs/FORMAT.md).
double fileBytes(std::size_t d, double vertices, double edges)
{
    return vertices * (8.0 * d + 1) + 24.0 * edges;
}

std::string human(double bytes)
{
    const char *units[] = {"B", "KB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000 && u < 5)
    {
        bytes /= 1000;
        ++u;
    }
    std::ostringstream s;
    s << std::setprecision(3) << bytes << " " << units[u];
    return s.str();
}

std::string seconds(double s)
{
    std::ostringstream o;
    o << std::setprecision(3);
    if (s < 120)
        o << s << " s";
    else if (s < 7200)
        o << s / 60 << " min";
    else if (s < 3 * 86400)
        o << s / 3600 << " h";
    else if (s < 3 * 365 * 86400)
        o << s / 86400 << " days";
    else
        o << s / (365 * 86400) << " years";
    return o.str();
}
}  // namespace

int runEstimate(const EstimateCommand &c, std::ostream &out, std::ostream &err)
{
    if (c.samples < 100)
        return detail::badInput(err, Status::error("", "--samples", "must be at least 100"));
    auto b = detail::prepareBuild(c.job, std::nullopt, c.threads);
    if (!b)
        return detail::badInput(err, b.status());
    const CSpace &space = *b->cspace;
    const SpannerBuilder &builder = *b->builder;
    const DerivedParams &dp = builder.derived();
    const SpannerParams &p = b->job.params;
    const std::size_t d = space.dimension();
    const unsigned threads = b->executor->concurrency();

    // Geometry.
    double volume = 1.0;
    for (std::size_t i = 0; i < d; ++i)
        volume *= space.upper()[i] - space.lower()[i];
    const Lattice lat = builder.lattice();
    double points = 0;
    if (p.switches.lattice)
    {
        points = 1.0;
        for (std::size_t n : lat.counts())
            points *= static_cast<double>(n);
        if (dp.latticeBodyCentred)
            points = static_cast<double>(bodyCentredCount(lat.counts()));
    }
    const double thinFraction = p.switches.lattice ? thinnedFraction(lat.spacing(), dp.latticeThin * dp.delta) : 1.0;

    // Costs, measured on the job's checker: states from their own streams.
    std::vector<double> q(d), r(d);
    std::vector<std::vector<double>> valid;
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < c.samples; ++i)
    {
        Rng rng(c.seed, i);
        space.sampleUniform(rng, q.data());
        if (space.isValid(q.data()))
            valid.push_back(q);
    }
    const double stateSeconds = since(t0) / static_cast<double>(c.samples);
    const double validFraction = static_cast<double>(valid.size()) / static_cast<double>(c.samples);
    // Motions of the random phase's visibility checks: from a valid state to a state within Delta.
    const std::size_t motions = std::min<std::size_t>(valid.size(), std::max<std::size_t>(100, c.samples / 4));
    std::size_t visible = 0;
    const auto t1 = Clock::now();
    for (std::size_t i = 0; i < motions; ++i)
    {
        Rng rng(c.seed + 1, i);
        space.sampleL1Ball(rng, valid[i].data(), dp.delta, r.data());
        visible += space.checkMotion(valid[i].data(), r.data());
    }
    const double motionSeconds = motions ? since(t1) / static_cast<double>(motions) : 0.0;

    // Predictions.
    const double validPoints = points * validFraction;
    const double kept = thinFraction >= 0 ? validPoints * thinFraction : -1.0;
    const double latticeEdges = p.switches.latticeEdges ? validPoints * static_cast<double>(d) * validFraction : 0.0;
    // Lattice edges are motions of length beta, shorter than Delta: bound by the Delta motion cost.
    const double tileCpu = points * stateSeconds + latticeEdges * motionSeconds;
    const double tileWall = tileCpu / std::max(1u, threads);
    const double balls = coverBalls(volume * validFraction, static_cast<int>(d), dp.delta);
    const double tileVertices = kept >= 0 ? kept : validPoints;
    const double memory = tileVertices * bytesPerVertex(d) + latticeEdges * kBytesPerEdge;
    const double file = fileBytes(d, tileVertices, latticeEdges);
    // The random phase ends after M consecutive samples that added nothing; each costs at least
    // one valid draw and one visibility check.
    const double terminationFloor = static_cast<double>(p.maxFailures) *
                                    (stateSeconds / std::max(validFraction, 1e-9) + motionSeconds) /
                                    std::max(1u, threads);
    const double ballsVertexMemory = balls * bytesPerVertex(d);

    if (c.json)
    {
        nlohmann::json j{{"job", c.job},
                         {"dimension", d},
                         {"threads", threads},
                         {"delta", dp.delta},
                         {"lattice_step", dp.latticeStep},
                         {"stretch", dp.stretch},
                         {"lattice_thin", dp.latticeThin},
                         {"lattice_pattern", latticePatternName(dp.latticeBodyCentred)},
                         {"volume", volume},
                         {"samples", c.samples},
                         {"valid_fraction", validFraction},
                         {"state_check_us", stateSeconds * 1e6},
                         {"motion_check_us", motionSeconds * 1e6},
                         {"motion_visible_fraction", motions ? double(visible) / motions : 0.0},
                         {"lattice_points", points},
                         {"lattice_valid", validPoints},
                         {"lattice_thinned_fraction", thinFraction},
                         {"lattice_kept", kept},
                         {"lattice_edges", latticeEdges},
                         {"tile_phase_cpu_seconds", tileCpu},
                         {"tile_phase_seconds", tileWall},
                         {"tile_phase_memory_bytes", memory},
                         {"tile_phase_file_bytes", file},
                         {"delta_balls", balls},
                         {"delta_balls_memory_bytes", ballsVertexMemory},
                         {"termination_floor_seconds", terminationFloor}};
        out << j.dump(2) << "\n";
        return kExitOk;
    }
    out << std::setprecision(4);
    out << c.job << ": " << d << " joints, Delta " << dp.delta << ", beta " << dp.latticeStep << ", t " << dp.stretch
        << ", lattice.thin " << dp.latticeThin << ", lattice.pattern " << (latticePatternName(dp.latticeBodyCentred))
        << ", " << threads << " thread(s)\n";
    auto row = [&](const std::string &what, const std::string &value)
    { out << "  " << std::left << std::setw(52) << what << std::right << value << "\n"; };
    auto num = [](double v)
    {
        std::ostringstream s;
        s << std::setprecision(4) << v;
        return s.str();
    };
    row("valid fraction (" + std::to_string(c.samples) + " states)", num(validFraction));
    row("state check", num(stateSeconds * 1e6) + " us");
    row("motion check (to a state within Delta)", num(motionSeconds * 1e6) + " us");
    row("lattice points", num(points));
    row("  valid (predicted)", num(validPoints));
    row("  kept by lattice.thin (predicted)", kept >= 0 ? num(kept) + " (" + num(100 * thinFraction) + " %)"
                                                        : std::string("not simulated at this dimension"));
    row("  lattice edges (predicted)", num(latticeEdges));
    row("tile phase", seconds(tileWall) + " (" + seconds(tileCpu) + " of checks)");
    row("roadmap after the tile phase: memory", human(memory));
    row("roadmap after the tile phase: file", human(file));
    row("Delta balls to cover the free space (lower bound)", num(balls));
    row("  their vertices' memory", human(ballsVertexMemory));
    row("M failures at one check each (least time)", seconds(terminationFloor));
    return kExitOk;
}
}  // namespace bolt
