#include "bolt/storage/checkpoint_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <optional>

#include "bolt/storage/checkpoint_log.hpp"
#include "bolt/util/hash.hpp"
#include "h5.hpp"
#include "interface_flags.hpp"
#include "roadmap_group.hpp"
#include "xxh3_stream.hpp"

namespace bolt
{
namespace
{
using namespace h5;

constexpr std::size_t kOutcomes = static_cast<std::size_t>(SampleOutcome::Count);

/// The u64 counters of BuildStats, in their stored order (attribute name, member).
struct Counter
{
    const char *name;
    std::uint64_t BuildStats::*member;
};
const std::array<Counter, 10> kCounters{{{"samples", &BuildStats::samples},
                                         {"lattice_points", &BuildStats::latticePoints},
                                         {"lattice_vertices", &BuildStats::latticeVertices},
                                         {"lattice_edges", &BuildStats::latticeEdges},
                                         {"lattice_motions", &BuildStats::latticeMotions},
                                         {"tiles_total", &BuildStats::tilesTotal},
                                         {"tiles_done", &BuildStats::tilesDone},
                                         {"quality_enabled_at", &BuildStats::qualityEnabledAt},
                                         {"consecutive_failures", &BuildStats::consecutiveFailures},
                                         {"cleared_edges", &BuildStats::clearedEdges}}};

/// The checkpoint as stored: scalar attributes and flat arrays. The state hash is computed over
/// this one representation on both sides, so writer and reader cannot disagree about it.
struct Flat
{
    int formatVersion = kCheckpointFormatVersion;
    CheckpointInfo info;
    std::string status;
    std::uint64_t nextSample = 0;
    int qualityOn = 0, latticeDone = 0;
    std::uint64_t spooledTiles = 0;
    std::array<std::uint64_t, 10> counters{};
    double latticeSeconds = 0, samplingSeconds = 0;
    std::vector<std::uint64_t> outcomes, edgeRank, bridged, latticeIndex;
    std::vector<std::uint32_t> interfaceIds, latticeVertex;  // [I, 3], [L]
    std::vector<std::uint8_t> interfaceFlags;                // [I]: interfaceFlags()
    std::vector<double> interfacePoints, interfaceD;         // [P, 4, d], [I]
    /// Writer side: the records interface_points is drawn from, a chunk at a time (then
    /// interfacePoints stays empty: a build's 10 M records would be 2 GB more at d = 6).
    const InterfaceRecords *pointSource = nullptr;
    std::size_t pointRows = 0;  ///< P: records with a side that keeps its points (writer side)
};

constexpr std::size_t kPointChunk = 1 << 16;  // records per chunk of interface_points

/// The interface_points rows of records [first, first + count) that keep points: each
/// one's pointA, sigmaA, pointB, sigmaB (a side not set, or bare, is zeros), into out (resized).
void pointRows(const InterfaceRecords &t, std::size_t first, std::size_t count, std::vector<double> &out)
{
    const std::size_t d = t.dim;
    out.clear();
    for (std::size_t i = 0; i < count; ++i)
    {
        const InterfaceRecord &r = t.records[first + i];
        if (!r.keepsPoints())
            continue;
        out.resize(out.size() + 4 * d, 0.0);
        double *row = out.data() + out.size() - 4 * d;
        if (r.pointsA())
            std::copy(t.point(r.a), t.point(r.a) + 2 * d, row);
        if (r.pointsB())
            std::copy(t.point(r.b), t.point(r.b) + 2 * d, row + 2 * d);
    }
}

/// interface_points' values in order, a chunk at a time, to `use(count, values)`; false when use is.
template <typename Use>
bool forEachPointChunk(const Flat &f, Use use)
{
    if (!f.pointSource)
        return use(f.interfacePoints.size(), f.interfacePoints.data());
    const std::size_t n = f.pointSource->size();
    std::vector<double> buf;
    for (std::size_t first = 0; first < n; first += kPointChunk)
    {
        const std::size_t count = std::min(kPointChunk, n - first);
        pointRows(*f.pointSource, first, count, buf);
        if (!use(buf.size(), buf.data()))
            return false;
    }
    return true;
}

/// The state hash's function, by format version: FNV-1a 64 up to 2, XXH3-64 from 3 (the same
/// bytes in the same order either way; 16 lower-case hex digits).
class StateHasher : public HashUpdates<StateHasher>
{
public:
    explicit StateHasher(int formatVersion)
    {
        if (formatVersion >= 3)
            xxh_.emplace();
    }
    void update(const void *data, std::size_t bytes)
    {
        if (xxh_)
            xxh_->update(data, bytes);
        else
            fnv_.update(data, bytes);
    }
    std::string hex() const { return xxh_ ? toHex64(xxh_->digest()) : fnv_.hex(); }

private:
    std::optional<detail::Xxh3Stream> xxh_;
    Fnv1a fnv_;
};

template <typename T>
void hashArray(StateHasher &h, const std::vector<T> &v)
{
    h.updateValue<std::uint64_t>(v.size());
    h.update(v.data(), v.size() * sizeof(T));
}

std::string stateHash(const Flat &f)
{
    StateHasher h(f.formatVersion);
    h.updateValue<std::int32_t>(f.formatVersion);
    h.updateString(f.info.buildHash);
    h.updateString(f.info.phase);
    h.updateString(f.status);
    h.updateValue<std::uint64_t>(f.info.writes);
    h.updateValue<double>(f.info.writtenAt);
    h.updateValue<std::uint64_t>(f.info.maxFailures);
    h.updateValue<std::uint64_t>(f.info.coverageFailures);
    h.updateValue<std::uint64_t>(f.nextSample);
    h.updateValue<std::int32_t>(f.qualityOn);
    h.updateValue<std::int32_t>(f.latticeDone);
    h.updateValue<std::uint64_t>(f.spooledTiles);
    for (std::uint64_t c : f.counters)
        h.updateValue<std::uint64_t>(c);
    h.updateValue<double>(f.latticeSeconds);
    h.updateValue<double>(f.samplingSeconds);
    hashArray(h, f.outcomes);
    hashArray(h, f.edgeRank);
    hashArray(h, f.interfaceIds);
    hashArray(h, f.interfaceFlags);
    // As hashArray of the whole array.
    h.updateValue<std::uint64_t>(f.pointSource ? 4 * f.pointSource->dim * f.pointRows : f.interfacePoints.size());
    forEachPointChunk(f,
                      [&](std::size_t count, const double *values)
                      {
                          h.update(values, count * sizeof(double));
                          return true;
                      });
    hashArray(h, f.interfaceD);
    hashArray(h, f.bridged);
    hashArray(h, f.latticeIndex);
    hashArray(h, f.latticeVertex);
    return h.hex();
}

std::string outcomeNames()
{
    std::string s;
    for (std::size_t i = 0; i < kOutcomes; ++i)
        s += std::string(i ? "," : "") + sampleOutcomeName(static_cast<SampleOutcome>(i));
    return s;
}

Flat flatten(const CheckpointInfo &info, const SpannerState &s, std::vector<std::uint64_t> edgeRank, std::size_t d)
{
    Flat f;
    f.info = info;
    f.status = buildStatusName(s.stats.status);
    f.nextSample = s.nextSample;
    f.qualityOn = s.qualityOn;
    f.latticeDone = s.latticeDone;
    f.spooledTiles = s.spooledTiles;
    for (std::size_t i = 0; i < kCounters.size(); ++i)
        f.counters[i] = s.stats.*(kCounters[i].member);
    f.latticeSeconds = s.stats.latticeSeconds;
    f.samplingSeconds = s.stats.samplingSeconds;
    f.outcomes.assign(s.stats.outcomes.begin(), s.stats.outcomes.end());
    f.edgeRank = std::move(edgeRank);
    const std::size_t n = s.interfaces.size();
    const InterfaceRecords &t = s.interfaces;
    if (n > 0 && t.dim != d)
        throw std::logic_error("writeCheckpointFile: the interface sides are not of the roadmap's dimension");
    f.pointSource = &t;
    f.interfaceIds.reserve(3 * n);
    f.interfaceFlags.reserve(n);
    f.interfaceD.reserve(n);
    for (const InterfaceRecord &r : t.records)
    {
        f.interfaceIds.insert(f.interfaceIds.end(), {r.v, r.r, r.rp});
        f.interfaceFlags.push_back(detail::interfaceFlagsOf(r));
        f.interfaceD.push_back(r.d);
        f.pointRows += r.keepsPoints() ? 1 : 0;
    }
    f.bridged = s.bridged;
    for (const auto &[lin, v] : s.latticeIds)
    {
        f.latticeIndex.push_back(lin);
        f.latticeVertex.push_back(v);
    }
    return f;
}

bool parseStatus(const std::string &s, BuildStatus &out)
{
    for (BuildStatus b : {BuildStatus::Complete, BuildStatus::BudgetReached, BuildStatus::Interrupted})
        if (s == buildStatusName(b))
        {
            out = b;
            return true;
        }
    return false;
}

/// Writes a 1-D or 2-D array (rows x cols; cols 0 = 1-D).
template <typename T>
bool writeArray(hid_t g, const char *name, hid_t type, const std::vector<T> &v, std::size_t cols = 0)
{
    if (cols == 0)
    {
        const hsize_t dims[1] = {v.size()};
        return writeDataset(g, name, type, 1, dims, v.data());
    }
    const hsize_t dims[2] = {v.size() / cols, cols};
    return writeDataset(g, name, type, 2, dims, v.data());
}

/// Reads a 1-D (cols 0) or 2-D array with `cols` columns; `why` says what is wrong.
template <typename T>
bool readArray(hid_t g, const char *name, hid_t memType, std::vector<T> &out, std::string &why, std::size_t cols = 0)
{
    std::vector<hsize_t> dims;
    if (!readDataset(g, name, memType, cols ? 2 : 1, dims, out, why))
        return false;
    if (cols && dims[1] != cols)
    {
        why = "expected " + std::to_string(cols) + " columns, found " + std::to_string(dims[1]);
        return false;
    }
    return true;
}

Status writeCheckpointGroup(hid_t file, const Flat &f, std::size_t d)
{
    auto fail = [](const std::string &field) { return Status::error("", field, "write failed (disk full?)"); };
    Handle grp(H5Gcreate2(file, "checkpoint", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return fail("/checkpoint");
    const hid_t c = grp.get();
    bool ok = writeAttrI(c, "format_version", f.formatVersion) && writeAttr(c, "build_hash", f.info.buildHash) &&
              writeAttr(c, "phase", f.info.phase) && writeAttr(c, "status", f.status) &&
              writeAttrU64(c, "writes", f.info.writes) && writeAttr(c, "written_at", f.info.writtenAt) &&
              writeAttrU64(c, "max_failures", f.info.maxFailures) &&
              writeAttrU64(c, "coverage_failures", f.info.coverageFailures) &&
              writeAttrU64(c, "next_sample", f.nextSample) && writeAttrI(c, "quality_on", f.qualityOn) &&
              writeAttrI(c, "lattice_done", f.latticeDone) && writeAttrU64(c, "spooled_tiles", f.spooledTiles) &&
              writeAttr(c, "lattice_seconds", f.latticeSeconds) &&
              writeAttr(c, "sampling_seconds", f.samplingSeconds) && writeAttr(c, "outcome_names", outcomeNames());
    for (std::size_t i = 0; i < kCounters.size() && ok; ++i)
        ok = writeAttrU64(c, kCounters[i].name, f.counters[i]);
    if (!ok)
        return fail("/checkpoint attributes");
    struct Out
    {
        const char *name;
        std::function<bool()> write;
    };
    const Out outs[] = {
        {"outcomes", [&] { return writeArray(c, "outcomes", H5T_STD_U64LE, f.outcomes); }},
        {"edge_rank", [&] { return writeArray(c, "edge_rank", H5T_STD_U64LE, f.edgeRank); }},
        {"interface_ids", [&] { return writeArray(c, "interface_ids", H5T_STD_U32LE, f.interfaceIds, 3); }},
        {"interface_flags", [&] { return writeArray(c, "interface_flags", H5T_STD_U8LE, f.interfaceFlags); }},
        {"interface_points",
         [&]
         {
             const hsize_t dims[3] = {f.pointRows, 4, d};
             RowWriter w(c, "interface_points", H5T_IEEE_F64LE, 3, dims);
             return forEachPointChunk(f, [&](std::size_t count, const double *values)
                                      { return w.write(H5T_NATIVE_DOUBLE, count / (4 * d), values); }) &&
                    w.done();
         }},
        {"interface_d", [&] { return writeArray(c, "interface_d", H5T_IEEE_F64LE, f.interfaceD); }},
        {"bridged", [&] { return writeArray(c, "bridged", H5T_STD_U64LE, f.bridged); }},
        {"lattice_index", [&] { return writeArray(c, "lattice_index", H5T_STD_U64LE, f.latticeIndex); }},
        {"lattice_vertex", [&] { return writeArray(c, "lattice_vertex", H5T_STD_U32LE, f.latticeVertex); }},
    };
    for (const Out &o : outs)
        if (!o.write())
            return fail(std::string("/checkpoint/") + o.name);
    // Last, so that a checkpoint with every part written is the only one that verifies.
    if (!writeAttr(c, "state_hash", stateHash(f)))
        return fail("/checkpoint@state_hash");
    return Status::ok();
}

/// Reads /checkpoint attributes into f (no datasets). Errors name the attribute.
Status readCheckpointAttrs(hid_t file, const std::string &path, Flat &f, std::string &storedHash)
{
    if (H5Lexists(file, "checkpoint", H5P_DEFAULT) <= 0)
        return Status::error(path, "/checkpoint", "missing group (a roadmap file, not a checkpoint)");
    Handle grp(H5Gopen2(file, "checkpoint", H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return Status::error(path, "/checkpoint", "cannot open group");
    const hid_t c = grp.get();
    auto missing = [&](const std::string &a)
    { return Status::error(path, "/checkpoint@" + a, "missing or unreadable"); };
    if (!readAttr(c, "format_version", H5T_NATIVE_INT, &f.formatVersion))
        return missing("format_version");
    if (f.formatVersion < kCheckpointOldestReadVersion || f.formatVersion > kCheckpointFormatVersion)
        return Status::error(path, "/checkpoint@format_version",
                             "unsupported version " + std::to_string(f.formatVersion) + " (this build reads " +
                                 std::to_string(kCheckpointOldestReadVersion) + " to " +
                                 std::to_string(kCheckpointFormatVersion) + ")");
    struct S
    {
        const char *name;
        std::string *out;
    };
    for (const S &s : {S{"build_hash", &f.info.buildHash}, S{"phase", &f.info.phase}, S{"status", &f.status},
                       S{"state_hash", &storedHash}})
        if (!readAttr(c, s.name, *s.out))
            return missing(s.name);
    struct U
    {
        const char *name;
        std::uint64_t *out;
    };
    for (const U &u : {U{"writes", &f.info.writes}, U{"max_failures", &f.info.maxFailures},
                       U{"coverage_failures", &f.info.coverageFailures}, U{"next_sample", &f.nextSample}})
        if (!readAttr(c, u.name, H5T_NATIVE_UINT64, u.out))
            return missing(u.name);
    for (std::size_t i = 0; i < kCounters.size(); ++i)
        if (!readAttr(c, kCounters[i].name, H5T_NATIVE_UINT64, &f.counters[i]))
            return missing(kCounters[i].name);
    if (!readAttr(c, "quality_on", H5T_NATIVE_INT, &f.qualityOn))
        return missing("quality_on");
    if (!readAttr(c, "lattice_done", H5T_NATIVE_INT, &f.latticeDone))
        return missing("lattice_done");
    if (!readAttr(c, "spooled_tiles", H5T_NATIVE_UINT64, &f.spooledTiles))
        return missing("spooled_tiles");
    struct D
    {
        const char *name;
        double *out;
    };
    for (const D &x : {D{"written_at", &f.info.writtenAt}, D{"lattice_seconds", &f.latticeSeconds},
                       D{"sampling_seconds", &f.samplingSeconds}})
        if (!readAttr(c, x.name, H5T_NATIVE_DOUBLE, x.out))
            return missing(x.name);
    return Status::ok();
}

BuildStats statsOf(const Flat &f)
{
    BuildStats st;
    parseStatus(f.status, st.status);
    for (std::size_t i = 0; i < kCounters.size(); ++i)
        st.*(kCounters[i].member) = f.counters[i];
    st.latticeSeconds = f.latticeSeconds;
    st.samplingSeconds = f.samplingSeconds;
    for (std::size_t i = 0; i < std::min(kOutcomes, f.outcomes.size()); ++i)
        st.outcomes[i] = f.outcomes[i];
    return st;
}
}  // namespace

namespace
{
/// The summary of the last record of the log that follows the checkpoint `path`, if there is one.
Result<CheckpointSummary> summarizeLog(const std::string &path, CheckpointSummary out)
{
    std::error_code ec;
    const std::string logPath = checkpointLogPath(path);
    if (!std::filesystem::exists(logPath, ec))
        return out;
    auto log = CheckpointLog::open(logPath);
    if (!log)
        return log.status();
    const CheckpointLogHeader &h = (*log)->header();
    if (!h.follows(out.info.buildHash, out.info.writes, out.info.writtenAt))
        return out;  // stale: it follows an older checkpoint of this file
    CheckpointLogRecord rec;
    for (;;)
    {
        Result<bool> got = (*log)->next(rec);
        if (!got)
            return got.status();
        if (!*got)
            break;
        out.info.writes = rec.writes;
        out.info.writtenAt = rec.writtenAt;
        out.info.phase = rec.phase;
        out.stats = rec.delta.now.stats;
        out.spooledTiles = rec.delta.now.spooledTiles;
        out.meta.buildStatus = rec.status;
        out.meta.samples = rec.delta.now.stats.samples;
        out.meta.buildSeconds = rec.delta.now.stats.latticeSeconds + rec.delta.now.stats.samplingSeconds;
        out.vertices = rec.delta.verticesAfter;
        out.edges = rec.delta.edgesAfter;
        ++out.logRecords;
    }
    return out;
}
}  // namespace

std::string checkpointPhase(const SpannerState &s)
{
    if (!s.latticeDone)
        return "tiles";
    return s.complete ? "done" : "sampling";
}

Status writeCheckpointFile(const std::string &path, const Roadmap &g, const RoadmapMetadata &meta,
                           const CheckpointInfo &info, const SpannerState &state)
{
    // /roadmap/edges is sorted; edge_rank gives each sorted row its place in insertion order
    // (8 bytes per edge: the only per-edge array a checkpoint write holds).
    const Flat f = flatten(info, state, g.insertionRanks(), g.dimension());
    return atomicWrite(path,
                       [&](hid_t file)
                       {
                           const Status r = writeRoadmapGroup(file, g, meta);
                           return r ? writeCheckpointGroup(file, f, g.dimension()) : r;
                       });
}

Result<Checkpoint> readCheckpointFile(const std::string &path)
{
    auto file = openForRead(path);
    if (!file)
        return file.status();
    auto raw = readRoadmapGroup(file->get(), path);
    if (!raw)
        return raw.status();
    Flat f;
    std::string storedHash;
    if (const Status st = readCheckpointAttrs(file->get(), path, f, storedHash); !st)
        return st;
    Handle grp(H5Gopen2(file->get(), "checkpoint", H5P_DEFAULT), H5Gclose);
    const hid_t c = grp.get();
    std::string why;
    auto bad = [&](const char *name) { return Status::error(path, std::string("/checkpoint/") + name, why); };
    const std::size_t d = raw->dimension;
    if (!readArray(c, "outcomes", H5T_NATIVE_UINT64, f.outcomes, why))
        return bad("outcomes");
    if (!readArray(c, "edge_rank", H5T_NATIVE_UINT64, f.edgeRank, why))
        return bad("edge_rank");
    if (!readArray(c, "interface_ids", H5T_NATIVE_UINT32, f.interfaceIds, why, 3))
        return bad("interface_ids");
    if (!readArray(c, "interface_flags", H5T_NATIVE_UINT8, f.interfaceFlags, why))
        return bad("interface_flags");
    {
        std::vector<hsize_t> dims;
        if (!readDataset(c, "interface_points", H5T_NATIVE_DOUBLE, 3, dims, f.interfacePoints, why))
            return bad("interface_points");
        if (dims[1] != 4 || dims[2] != d)
        {
            why = "expected shape [I, 4, " + std::to_string(d) + "]";
            return bad("interface_points");
        }
    }
    if (!readArray(c, "interface_d", H5T_NATIVE_DOUBLE, f.interfaceD, why))
        return bad("interface_d");
    if (!readArray(c, "bridged", H5T_NATIVE_UINT64, f.bridged, why))
        return bad("bridged");
    if (!readArray(c, "lattice_index", H5T_NATIVE_UINT64, f.latticeIndex, why))
        return bad("lattice_index");
    if (!readArray(c, "lattice_vertex", H5T_NATIVE_UINT32, f.latticeVertex, why))
        return bad("lattice_vertex");
    if (stateHash(f) != storedHash)
        return Status::error(path, "/checkpoint@state_hash", "does not match the data (file corrupt or edited)");

    // Shapes and ranges (a matching hash does not make a hand-made file sane).
    const std::size_t n = raw->numVertices(), e = raw->numEdges(), ni = f.interfaceD.size();
    auto wrong = [&](const char *name, const std::string &msg)
    { return Status::error(path, std::string("/checkpoint/") + name, msg); };
    if (f.outcomes.size() != kOutcomes)
        return wrong("outcomes", "expected " + std::to_string(kOutcomes) + " entries");
    if (f.edgeRank.size() != e)
        return wrong("edge_rank", "length differs from the edge count");
    std::vector<std::uint64_t> rowOrder(e, e);
    for (std::size_t i = 0; i < e; ++i)
    {
        if (f.edgeRank[i] >= e || rowOrder[f.edgeRank[i]] != e)
            return wrong("edge_rank", "is not a permutation of the edge rows");
        rowOrder[f.edgeRank[i]] = i;
    }
    if (f.interfaceIds.size() != 3 * ni || f.interfaceFlags.size() != ni)
        return wrong("interface_ids", "interface arrays differ in length");
    // Formats 2 and 3: a row of interface_points per record, flags 0-3. Format 4: bits 2 and 3
    // (a side set without points) need bits 0 and 1, and only a record with a side that keeps
    // its points has a row.
    auto hasRow = [&](std::uint8_t fl) { return f.formatVersion < 4 || detail::interfaceFlagsKeepPoints(fl); };
    std::size_t rows = 0;
    for (std::size_t i = 0; i < ni; ++i)
    {
        const std::uint8_t fl = f.interfaceFlags[i];
        if (!detail::interfaceFlagsValid(fl, f.formatVersion >= 4))
            return wrong(
                "interface_flags",
                "row " + std::to_string(i) + " holds " + std::to_string(fl) +
                    (f.formatVersion >= 4 ? ", not a set of sides (bit 2 needs bit 0, bit 3 bit 1)" : ", not 0-3"));
        rows += hasRow(fl) ? 1 : 0;
    }
    if (f.interfacePoints.size() != 4 * d * rows)
        return wrong("interface_points", "holds " + std::to_string(d ? f.interfacePoints.size() / (4 * d) : 0) +
                                             " rows, the flags call for " + std::to_string(rows));
    if (f.latticeIndex.size() != f.latticeVertex.size())
        return wrong("lattice_vertex", "length differs from lattice_index");
    BuildStatus status;
    if (!parseStatus(f.status, status))
        return Status::error(path, "/checkpoint@status", "unknown build status '" + f.status + "'");
    if (f.info.phase != "tiles" && f.info.phase != "sampling" && f.info.phase != "done")
        return Status::error(path, "/checkpoint@phase", "unknown phase '" + f.info.phase + "'");

    Checkpoint out;
    auto g = makeRoadmap(*raw, path, rowOrder);
    if (!g)
        return g.status();
    out.file.roadmap = std::move(*g);
    out.file.meta = std::move(raw->meta);
    out.file.contentHash = raw->contentHash;
    out.file.formatVersion = raw->formatVersion;
    out.info = f.info;
    SpannerState &s = out.state;
    s.stats = statsOf(f);
    s.qualityOn = f.qualityOn != 0;
    s.latticeDone = f.latticeDone != 0;
    s.spooledTiles = f.spooledTiles;
    s.complete = f.info.phase == "done";
    s.nextSample = f.nextSample;
    s.interfaces.dim = d;
    s.interfaces.records.resize(ni);
    // The file gives each record its own copy of its sides.
    InterfaceSideSharer<InterfaceRecords> share(s.interfaces, d);
    std::size_t row = 0;
    for (std::size_t i = 0; i < ni; ++i)
    {
        InterfaceRecord &r = s.interfaces.records[i];
        r.v = f.interfaceIds[3 * i];
        r.r = f.interfaceIds[3 * i + 1];
        r.rp = f.interfaceIds[3 * i + 2];
        if (r.v >= n || r.r >= n || r.rp >= n || r.r >= r.rp)
            return wrong("interface_ids", "row " + std::to_string(i) + " is not (v, r, r') with r < r' < N");
        const std::uint8_t fl = f.interfaceFlags[i];
        const double *p = hasRow(fl) ? f.interfacePoints.data() + 4 * d * row++ : nullptr;
        if ((fl & 1) != 0)
            r.a = (fl & 4) ? kBareInterfaceSide : share.side(r.v, p);
        if ((fl & 2) != 0)
            r.b = (fl & 8) ? kBareInterfaceSide : share.side(r.v, p + 2 * d);
        r.d = f.interfaceD[i];
    }
    for (std::uint64_t key : f.bridged)
        if ((key >> 32) >= (key & 0xffffffffu) || (key & 0xffffffffu) >= n)
            return wrong("bridged", "holds a pair that is not r < r' < N");
    s.bridged = f.bridged;
    for (std::size_t i = 0; i < f.latticeIndex.size(); ++i)
    {
        if (f.latticeVertex[i] >= n)
            return wrong("lattice_vertex", "row " + std::to_string(i) + " is not a vertex");
        s.latticeIds.emplace_back(f.latticeIndex[i], f.latticeVertex[i]);
    }
    return out;
}

Result<CheckpointSummary> readCheckpointSummary(const std::string &path)
{
    auto file = openForRead(path);
    if (!file)
        return file.status();
    CheckpointSummary out;
    {
        if (H5Lexists(file->get(), "roadmap", H5P_DEFAULT) <= 0)
            return Status::error(path, "/roadmap", "missing group");
        Handle r(H5Gopen2(file->get(), "roadmap", H5P_DEFAULT), H5Gclose);
        if (!r.ok())
            return Status::error(path, "/roadmap", "cannot open group");
        auto rows = [&](const char *name, std::uint64_t &outRows)
        {
            if (H5Lexists(r.get(), name, H5P_DEFAULT) <= 0)
                return false;
            Handle ds(H5Dopen2(r.get(), name, H5P_DEFAULT), H5Dclose);
            Handle sp(ds.ok() ? H5Dget_space(ds.get()) : -1, H5Sclose);
            hsize_t dims[2] = {0, 0};
            if (!sp.ok() || H5Sget_simple_extent_ndims(sp.get()) != 2)
                return false;
            H5Sget_simple_extent_dims(sp.get(), dims, nullptr);
            outRows = dims[0];
            return true;
        };
        if (!rows("vertices", out.vertices))
            return Status::error(path, "/roadmap/vertices", "missing or not 2-D");
        if (!rows("edges", out.edges))
            return Status::error(path, "/roadmap/edges", "missing or not 2-D");
        auto &m = out.meta;
        readAttr(r.get(), "algorithm", m.algorithm);
        readAttr(r.get(), "space", m.spaceKind);
        readAttr(r.get(), "job_hash", m.jobHash);
        readAttr(r.get(), "build_status", m.buildStatus);
        readAttr(r.get(), "seed", H5T_NATIVE_UINT64, &m.seed);
        readAttr(r.get(), "samples", H5T_NATIVE_UINT64, &m.samples);
        readAttr(r.get(), "build_seconds", H5T_NATIVE_DOUBLE, &m.buildSeconds);
        readAttr(r.get(), "robot_model", m.robotModel);
    }
    if (H5Lexists(file->get(), "checkpoint", H5P_DEFAULT) <= 0)
        return out;
    Flat f;
    std::string storedHash;
    if (const Status st = readCheckpointAttrs(file->get(), path, f, storedHash); !st)
        return st;
    out.hasCheckpoint = true;
    out.formatVersion = f.formatVersion;
    out.info = f.info;
    out.stats = statsOf(f);
    out.spooledTiles = f.spooledTiles;
    Handle grp(H5Gopen2(file->get(), "checkpoint", H5P_DEFAULT), H5Gclose);
    std::string why;
    std::vector<std::uint64_t> outcomes;
    if (readArray(grp.get(), "outcomes", H5T_NATIVE_UINT64, outcomes, why))
        for (std::size_t i = 0; i < std::min(kOutcomes, outcomes.size()); ++i)
            out.stats.outcomes[i] = outcomes[i];
    return summarizeLog(path, out);
}
}  // namespace bolt
