// A full checkpoint of a large synthetic roadmap, timed, and then the incremental checkpoints
// that follow it (issue 16): V vertices uniform in [-pi, pi]^d, each joined to the K vertices
// before it (V x K edges), then writeCheckpointFile and readCheckpointFile (which verifies both
// hashes and rebuilds the roadmap), with the peak RSS. With --incremental, the build then goes on
// through CheckpointedBuild in an obstacle-free box (a real Bolt sampling phase; Delta chosen so
// that samples add interface edges and coverage vertices): the resume of the file (read, restore, the neighbour index
// rebuilt), periodic checkpoints every INTERVAL seconds (log records, each with the growth it
// holds), a stop once the roadmap's checkpoint size (checkpointBytes) has grown by GROWTH (the time from the stop
// request to the build's return: the last record; then the builder freed, as a process does before it exits), then the
// last record torn in half as a kill -9 during its write leaves it, and a resume that drops it (its content hash
// checked against a resume of the log cut cleanly before that record). Usage: bolt_bench_big_checkpoint OUT.h5
// [VERTICES] [EDGES_PER_VERTEX] [DIM]
//            [--incremental [INTERVAL [GROWTH]]]   (JSON on stdout)
// bolt_bench_big_checkpoint OUT.h5 --from CHECKPOINT.h5 [REPEATS]: a real checkpoint read (in its
// format), written (in the current one) and read back, timed (fromFile below).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bolt/checkpoint/checkpointed_build.hpp"
#include "bolt/graph/roadmap.hpp"
#include "bolt/storage/checkpoint_file.hpp"
#include "bolt/storage/checkpoint_log.hpp"
#include "bolt/util/clock.hpp"
#include "bolt/util/rng.hpp"

namespace
{
double since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double peakRssGb()
{
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return static_cast<double>(r.ru_maxrss) * 1024 / 1e9;
}

class FreeBox : public bolt::CSpace
{
public:
    explicit FreeBox(std::size_t d)
        : CSpace(std::vector<double>(d, -3.141592653589793), std::vector<double>(d, 3.141592653589793))
    {
    }
    bool isValid(const double *q) const override { return inBounds(q); }
    bool checkMotion(const double *a, const double *b) const override { return isValid(a) && isValid(b); }
};

struct Event
{
    bool incremental;
    double seconds, bytes;
    std::uint64_t vertices, edges, grown, grownEdges;
};

/// Resumes `out` (its log as it is) and stops at once: the resume event and the content hash of
/// the state resumed.
std::pair<bolt::ResumeEvent, std::string> resumeOnly(const bolt::CSpace &space, const bolt::SpannerParams &p,
                                                     const bolt::CheckpointedBuildOptions &o, double &seconds)
{
    const double t0 = bolt::monotonicSeconds();
    bolt::SpannerBuilder b(space, p);
    bolt::ResumeEvent resumed;
    std::string hash;
    bolt::CheckpointedBuildHooks h;
    h.onResume = [&](const bolt::ResumeEvent &e)
    {
        resumed = e;
        hash = bolt::roadmapContentHash(b.roadmap());
    };
    h.stopRequested = [] { return true; };
    const bolt::BuildReport r = bolt::CheckpointedBuild(b, o, h).run();
    if (r.outcome != bolt::BuildReport::Outcome::Interrupted)
        std::fprintf(stderr, "bolt_bench_big_checkpoint: a resume failed: %s\n", r.error.toString().c_str());
    seconds = bolt::monotonicSeconds() - t0;
    return {resumed, r.outcome == bolt::BuildReport::Outcome::Interrupted ? hash : std::string()};
}

/// The incremental part (see the top); JSON fields appended to `json`.
int incremental(const std::string &out, std::size_t d, double interval, double growth, std::string &json)
{
    FreeBox space(d);
    bolt::SpannerParams p;
    p.algorithm = bolt::Algorithm::Bolt;
    p.switches = bolt::BoltSwitches::allOn();
    // Delta = 0.8 rad (L1): a sample sees about 4 of the 10^7 vertices, so the growth is interface
    // edges between them and, where none is in reach, coverage vertices.
    p.deltaFraction = 0.8 / (2 * 3.141592653589793 * static_cast<double>(d));
    p.seed = 1;
    // The synthetic edges join random far-apart vertices: a spanner search (clearing edges, the
    // quality criterion) over them explores much of the 10^7-vertex graph per sample. Off, the
    // growth is coverage and connectivity, which is what the checkpoints are measured on.
    p.switches.clearEdges = false;
    p.coverageFailures = ~std::uint64_t{0} / 2;  // delayed quality never starts
    bolt::CheckpointedBuildOptions o;
    o.out = out;
    o.identity = "bench_big_checkpoint";
    o.interval = interval;
    o.maxOverhead = 0;  // every INTERVAL, as asked
    std::vector<Event> events;
    bolt::ResumeEvent first;
    std::uint64_t lastV = 0, lastE = 0;
    double bytes0 = 0;  // the roadmap's checkpoint size at the resume (growth is measured on it)
    auto sizeOf = [&](const bolt::Roadmap &g) { return bolt::checkpointBytes(d, g.numVertices(), g.numEdges()); };
    double stopAt = 0;
    auto owned = std::make_unique<bolt::SpannerBuilder>(space, p);
    bolt::SpannerBuilder &b = *owned;
    bolt::CheckpointedBuildHooks h;
    h.onResume = [&](const bolt::ResumeEvent &e)
    {
        first = e;
        lastV = e.vertices;
        lastE = b.roadmap().numEdges();
        bytes0 = sizeOf(b.roadmap());
    };
    h.onCheckpoint = [&](const bolt::CheckpointEvent &e)
    {
        const auto &g = b.roadmap();
        events.push_back({e.incremental, e.seconds, static_cast<double>(e.bytes), g.numVertices(), g.numEdges(),
                          g.numVertices() - lastV, g.numEdges() - lastE});
        lastV = g.numVertices();
        lastE = g.numEdges();
    };
    h.stopRequested = [&]
    {
        const bool stop = sizeOf(b.roadmap()) >= bytes0 * (1.0 + growth);
        if (stop && stopAt == 0)
            stopAt = bolt::monotonicSeconds();
        return stop;
    };
    const bolt::BuildReport r = bolt::CheckpointedBuild(b, o, h).run();
    const double stopSeconds = bolt::monotonicSeconds() - stopAt;
    // What a process does after that before it exits: the builder freed (roadmap, index, tables).
    const double t1 = bolt::monotonicSeconds();
    const std::uint64_t vertices = b.roadmap().numVertices();
    owned.reset();
    const double teardownSeconds = bolt::monotonicSeconds() - t1;
    if (r.outcome != bolt::BuildReport::Outcome::Interrupted || events.empty() || !events.back().incremental)
    {
        std::fprintf(stderr, "bolt_bench_big_checkpoint: the build did not stop with a log record: %s\n",
                     r.error.toString().c_str());
        return 1;
    }
    // A kill -9 in the middle of the last record's write leaves half of it on disk; the resume
    // must drop it and give the state of the records before it, as a log cut cleanly there does.
    const std::string log = bolt::checkpointLogPath(out), keep = log + ".keep";
    std::filesystem::copy_file(log, keep, std::filesystem::copy_options::overwrite_existing);
    const auto logBytes = std::filesystem::file_size(log);
    const auto lastBytes = static_cast<std::uintmax_t>(events.back().bytes);
    std::filesystem::resize_file(log, logBytes - lastBytes / 2);
    double tornSeconds = 0, cleanSeconds = 0;
    const auto [torn, tornHash] = resumeOnly(space, p, o, tornSeconds);
    std::filesystem::copy_file(keep, log, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(log, logBytes - lastBytes);
    const auto [clean, cleanHash] = resumeOnly(space, p, o, cleanSeconds);
    std::filesystem::remove(keep);
    std::size_t records = 0;
    for (const Event &e : events)
        records += e.incremental ? 1 : 0;
    const bool tornOk = !tornHash.empty() && tornHash == cleanHash && torn.logRecords == records - 1 &&
                        clean.logRecords == records - 1 && torn.logTornBytes == lastBytes - lastBytes / 2 &&
                        clean.logTornBytes == 0;

    char buf[768];
    std::snprintf(buf, sizeof buf,
                  ", \"incremental\": {\"interval_s\": %.1f, \"growth\": %.3f, \"resume_read_s\": %.3f, "
                  "\"resume_restore_s\": %.3f, \"resume_vertices\": %llu, \"stop_s\": %.3f, \"teardown_s\": %.3f, "
                  "\"stop_vertices\": %llu, "
                  "\"torn_resume\": {\"read_s\": %.3f, \"restore_s\": %.3f, \"records_replayed\": %llu, "
                  "\"torn_bytes\": %llu, \"vertices\": %llu, \"run_s\": %.3f, "
                  "\"same_hash_as_the_log_cut_before_it\": %s, \"hash\": \"%s\"}, "
                  "\"peak_rss_gb\": %.3f, \"checkpoints\": [",
                  interval, growth, first.readSeconds, first.restoreSeconds,
                  static_cast<unsigned long long>(first.vertices), stopSeconds, teardownSeconds,
                  static_cast<unsigned long long>(vertices), torn.readSeconds, torn.restoreSeconds,
                  static_cast<unsigned long long>(torn.logRecords), static_cast<unsigned long long>(torn.logTornBytes),
                  static_cast<unsigned long long>(torn.vertices), tornSeconds, tornOk ? "true" : "false",
                  tornHash.c_str(), peakRssGb());
    json += buf;
    for (std::size_t i = 0; i < events.size(); ++i)
    {
        const Event &e = events[i];
        std::snprintf(buf, sizeof buf,
                      "%s{\"incremental\": %s, \"seconds\": %.3f, \"bytes\": %.0f, \"vertices\": %llu, "
                      "\"edges\": %llu, \"new_vertices\": %llu, \"new_edges\": %llu}",
                      i ? ", " : "", e.incremental ? "true" : "false", e.seconds, e.bytes,
                      static_cast<unsigned long long>(e.vertices), static_cast<unsigned long long>(e.edges),
                      static_cast<unsigned long long>(e.grown), static_cast<unsigned long long>(e.grownEdges));
        json += buf;
    }
    json += "]}";
    return tornOk ? 0 : 1;
}
}  // namespace

/// --from: a real checkpoint read (its own format, e.g. 2), written (the current format) and the
/// written file read, each timed, REPEATS times alternating (the page cache holds both files after
/// the first round; the fastest of each counts).
int fromFile(const std::string &out, const std::string &from, int repeats)
{
    double readFrom = 1e300, write = 1e300, readWritten = 1e300;
    int fromVersion = 0, writtenVersion = 0;
    std::size_t records = 0, vertices = 0;
    for (int rep = 0; rep < repeats; ++rep)
    {
        {  // one state in memory at a time
            double t0 = bolt::monotonicSeconds();
            auto c = bolt::readCheckpointFile(from);
            if (!c.isOk())
            {
                std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", c.status().toString().c_str());
                return 1;
            }
            readFrom = std::min(readFrom, bolt::monotonicSeconds() - t0);
            records = c->state.interfaces.size();
            vertices = c->file.roadmap.numVertices();
            t0 = bolt::monotonicSeconds();
            const bolt::Status st = bolt::writeCheckpointFile(out, c->file.roadmap, c->file.meta, c->info, c->state);
            if (!st)
            {
                std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", st.toString().c_str());
                return 1;
            }
            write = std::min(write, bolt::monotonicSeconds() - t0);
        }
        const double t0 = bolt::monotonicSeconds();
        auto w = bolt::readCheckpointFile(out);
        if (!w.isOk())
        {
            std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", w.status().toString().c_str());
            return 1;
        }
        readWritten = std::min(readWritten, bolt::monotonicSeconds() - t0);
    }
    fromVersion = bolt::readCheckpointSummary(from)->formatVersion;
    writtenVersion = bolt::readCheckpointSummary(out)->formatVersion;
    std::printf(
        "{\"from\": \"%s\", \"from_format\": %d, \"written_format\": %d, \"repeats\": %d, "
        "\"vertices\": %zu, \"interface_records\": %zu, \"file_bytes\": %ju, "
        "\"read_from_seconds\": %.3f, \"write_seconds\": %.3f, \"read_written_seconds\": %.3f, "
        "\"read_ratio\": %.3f, \"peak_rss_gb\": %.2f}\n",
        from.c_str(), fromVersion, writtenVersion, repeats, vertices, records,
        static_cast<std::uintmax_t>(std::filesystem::file_size(out)), readFrom, write, readWritten,
        readFrom / readWritten, peakRssGb());
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::fprintf(stderr,
                     "usage: bolt_bench_big_checkpoint OUT.h5 [VERTICES] [EDGES_PER_VERTEX] [DIM] "
                     "[--incremental [INTERVAL [GROWTH]]]\n"
                     "       bolt_bench_big_checkpoint OUT.h5 --from CHECKPOINT.h5 [REPEATS]\n");
        return 2;
    }
    if (argc >= 4 && std::strcmp(argv[2], "--from") == 0)
        return fromFile(argv[1], argv[3], argc > 4 ? std::atoi(argv[4]) : 2);
    int inc = 0;
    for (int i = 2; i < argc; ++i)
        if (std::strcmp(argv[i], "--incremental") == 0)
            inc = i;
    const double interval = inc && inc + 1 < argc ? std::strtod(argv[inc + 1], nullptr) : 2.0;
    const double growth = inc && inc + 2 < argc ? std::strtod(argv[inc + 2], nullptr) : 0.02;
    if (inc)
        argc = inc;
    const std::string out = argv[1];
    const std::size_t n = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 10000000;
    const std::size_t k = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 5;
    const std::size_t d = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 6;
    auto t0 = std::chrono::steady_clock::now();
    bolt::Roadmap g(d);
    g.reserve(n);
    bolt::Rng rng(1, 0);
    std::vector<double> q(d);
    for (std::size_t v = 0; v < n; ++v)
    {
        for (double &x : q)
            x = rng.uniform(-3.141592653589793, 3.141592653589793);
        const auto id = g.addVertex(q.data(), bolt::VertexType::Coverage);
        for (std::size_t j = 1; j <= k && j <= v; ++j)
            g.addNewEdge(static_cast<bolt::VertexId>(v - j), id);
    }
    const double buildSeconds = since(t0);
    const double rssBuilt = peakRssGb();

    bolt::RoadmapMetadata meta;
    meta.algorithm = "bolt";
    meta.spaceKind = "synthetic";
    meta.delta = 0.1;
    meta.stretch = 3;
    bolt::CheckpointInfo info;
    info.buildHash = "bench_big_checkpoint";
    info.phase = "sampling";
    info.writes = 1;
    info.writtenAt = bolt::unixSeconds();                   // what a log that follows this checkpoint names
    std::filesystem::remove(bolt::checkpointLogPath(out));  // of an earlier run
    bolt::SpannerState state;
    state.latticeDone = true;
    state.qualityOn = false;  // delayed quality (see incremental())
    state.nextSample = n;
    t0 = std::chrono::steady_clock::now();
    if (const bolt::Status st = bolt::writeCheckpointFile(out, g, meta, info, state); !st)
    {
        std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", st.toString().c_str());
        return 1;
    }
    const double writeSeconds = since(t0);
    const double rssWritten = peakRssGb();
    const auto bytes = std::filesystem::file_size(out);
    const std::string hash = bolt::roadmapContentHash(g);
    const std::size_t edges = g.numEdges();
    g = bolt::Roadmap(d);  // the resume below starts without the roadmap in memory, as a new process would
    t0 = std::chrono::steady_clock::now();
    auto back = bolt::readCheckpointFile(out);
    const double readSeconds = since(t0);
    if (!back)
    {
        std::fprintf(stderr, "bolt_bench_big_checkpoint: %s\n", back.status().toString().c_str());
        return 1;
    }
    const bool same = back->file.contentHash == hash && back->file.roadmap.numEdges() == edges;
    back = bolt::Status::ok();  // drops the roadmap read back
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"dimension\": %zu, \"vertices\": %zu, \"edges\": %zu, \"build_seconds\": %.3f, "
                  "\"write_seconds\": %.3f, \"file_bytes\": %llu, \"read_seconds\": %.3f, \"same_hash\": %s, "
                  "\"peak_rss_gb_built\": %.3f, \"peak_rss_gb_written\": %.3f, \"peak_rss_gb_read\": %.3f",
                  d, n, edges, buildSeconds, writeSeconds, static_cast<unsigned long long>(bytes), readSeconds,
                  same ? "true" : "false", rssBuilt, rssWritten, peakRssGb());
    std::string json = buf;
    int rc = same ? 0 : 1;
    if (inc && incremental(out, d, interval, growth, json) != 0)
        rc = 1;
    std::printf("%s}\n", json.c_str());
    return rc;
}
