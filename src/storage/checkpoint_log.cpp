#include "bolt/storage/checkpoint_log.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <xxhash.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <vector>

#include "bolt/util/atomic_file.hpp"
#include "bolt/util/bytes.hpp"
#include "interface_flags.hpp"
#include "raw_io.hpp"
#include "xxh3_stream.hpp"

namespace bolt
{
namespace
{
using detail::errnoText;
using detail::getRaw;
using detail::readAll;
using detail::writeAll;
constexpr char kMagic[8] = {'B', 'O', 'L', 'T', 'C', 'L', 'O', 'G'};
constexpr std::uint32_t kVersion = kCheckpointLogVersion;
constexpr std::uint32_t kRecordMagic = 0x5245474c;  // "LGER" little-endian
constexpr std::size_t kIdentityBytes = 32;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + kIdentityBytes + 8 + 8 + 8;  // 72, checksum last
constexpr std::size_t kRecordHead = 4 + 4 + 8;                                // magic, reserved, payload bytes

std::uint64_t checksum(const void *data, std::size_t bytes)
{
    return XXH3_64bits(data, bytes);
}

Bytes headerBytes(const CheckpointLogHeader &h)
{
    ByteWriter w;
    w.putArray(kMagic, 8);
    w.put<std::uint32_t>(h.version);
    w.put<std::uint32_t>(h.dimension);
    std::array<char, kIdentityBytes> id{};
    std::memcpy(id.data(), h.identity.data(), std::min(h.identity.size(), kIdentityBytes));
    w.putArray(id.data(), id.size());
    w.put<std::uint64_t>(h.snapshotWrites);
    w.put<double>(h.snapshotWrittenAt);
    Bytes b = w.take();
    const std::uint64_t sum = checksum(b.data(), b.size());
    const auto *p = reinterpret_cast<const std::uint8_t *>(&sum);
    b.insert(b.end(), p, p + 8);
    return b;
}

/// Where a record's payload goes: counted only (its size, known before anything is written), or
/// written to the log's file from an offset a chunk at a time, the checksum taken over every byte,
/// so that a record of gigabytes (a quality phase's interface records) is never whole in memory.
class RecordSink : public BytePutter<RecordSink>
{
public:
    RecordSink() = default;  // counting only
    RecordSink(int fd, std::uint64_t offset, detail::Xxh3Stream *sum) : fd_(fd), offset_(offset), sum_(sum)
    {
        buf_.reserve(kChunk);
    }
    std::uint64_t size() const { return count_; }
    /// Writes what is buffered; false when a write failed (now or before).
    bool flush()
    {
        if (ok_ && !buf_.empty())
        {
            sum_->update(buf_.data(), buf_.size());
            ok_ = writeAll(fd_, buf_.data(), buf_.size(), offset_);
            offset_ += buf_.size();
            buf_.clear();
        }
        return ok_;
    }

    void putBytes(const void *data, std::size_t n)
    {
        count_ += n;
        if (fd_ < 0)
            return;
        const auto *p = static_cast<const std::uint8_t *>(data);
        while (n > 0)
        {
            const std::size_t take = std::min(n, kChunk - buf_.size());
            buf_.insert(buf_.end(), p, p + take);
            p += take;
            n -= take;
            if (buf_.size() == kChunk)
                flush();
        }
    }

private:
    static constexpr std::size_t kChunk = std::size_t(1) << 20;
    int fd_ = -1;
    std::uint64_t offset_ = 0, count_ = 0;
    detail::Xxh3Stream *sum_ = nullptr;
    std::vector<std::uint8_t> buf_;
    bool ok_ = true;
};

void putStats(RecordSink &w, const BuildStats &s)
{
    w.put<std::uint8_t>(static_cast<std::uint8_t>(s.status));
    for (std::uint64_t v : {s.samples, s.latticePoints, s.latticeVertices, s.latticeEdges, s.latticeMotions,
                            s.tilesTotal, s.tilesDone, s.qualityEnabledAt, s.consecutiveFailures, s.clearedEdges})
        w.put<std::uint64_t>(v);
    w.put<std::uint64_t>(s.outcomes.size());
    w.putArray(s.outcomes.data(), s.outcomes.size());
    w.put<double>(s.latticeSeconds);
    w.put<double>(s.samplingSeconds);
}

BuildStats getStats(ByteReader &r)
{
    BuildStats s;
    const auto status = r.get<std::uint8_t>("build status");
    if (status > static_cast<std::uint8_t>(BuildStatus::Interrupted))
        throw std::runtime_error("unknown build status " + std::to_string(status));
    s.status = static_cast<BuildStatus>(status);
    for (std::uint64_t *v : {&s.samples, &s.latticePoints, &s.latticeVertices, &s.latticeEdges, &s.latticeMotions,
                             &s.tilesTotal, &s.tilesDone, &s.qualityEnabledAt, &s.consecutiveFailures, &s.clearedEdges})
        *v = r.get<std::uint64_t>("counters");
    if (r.get<std::uint64_t>("outcome count") != s.outcomes.size())
        throw std::runtime_error("outcome count differs from this build's");
    r.getArray(s.outcomes.data(), s.outcomes.size(), "outcomes");
    s.latticeSeconds = r.get<double>("lattice seconds");
    s.samplingSeconds = r.get<double>("sampling seconds");
    return s;
}

/// A record's payload, to w.
void putPayload(RecordSink &w, const CheckpointLogRecord &rec, std::size_t d, std::uint32_t version)
{
    const SpannerDelta &x = rec.delta;
    w.put<std::uint64_t>(rec.writes);
    w.put<double>(rec.writtenAt);
    w.putString(rec.phase);
    w.putString(rec.status);
    putStats(w, x.now.stats);
    w.put<std::uint8_t>(x.now.qualityOn);
    w.put<std::uint8_t>(x.now.latticeDone);
    w.put<std::uint8_t>(x.now.complete);
    w.put<std::uint64_t>(x.now.nextSample);
    w.put<std::uint64_t>(x.now.spooledTiles);
    w.put<std::uint64_t>(x.firstVertex);
    w.putVector(x.types);
    w.putArray(x.coords.data(), x.coords.size());  // d per type
    w.put<std::uint64_t>(x.edges.size());
    for (const SpannerDelta::EdgeChange &e : x.edges)
    {
        w.put<std::uint32_t>(e.a);
        w.put<std::uint32_t>(e.b);
        w.put<std::uint8_t>(e.added);
    }
    w.putVector(x.interfaceVertices);
    w.put<std::uint64_t>(x.interfaces.size());
    const InterfaceRecords &t = x.interfaces;
    if (!t.empty() && t.dim != d)
        throw std::logic_error("CheckpointLog: the interface sides are not of the log's dimension");
    // A side not set, or bare, is written as zeros. Version 1 has no bare sides: there a bare side
    // is a set one of zeros, which the builder reads as bare again (its pair is settled).
    const std::vector<double> unset(2 * d, 0.0);
    for (const InterfaceRecord &ir : t.records)
    {
        w.put<std::uint32_t>(ir.v);
        w.put<std::uint32_t>(ir.r);
        w.put<std::uint32_t>(ir.rp);
        const std::uint8_t flags = detail::interfaceFlagsOf(ir, version >= 2);
        w.put<std::uint8_t>(flags);
        w.put<double>(ir.d);
        if (detail::interfaceFlagsKeepPoints(flags))
        {
            w.putArray(ir.pointsA() ? t.point(ir.a) : unset.data(), 2 * d);
            w.putArray(ir.pointsB() ? t.point(ir.b) : unset.data(), 2 * d);
        }
    }
    w.put<std::uint64_t>(x.bridged.size());
    for (const SpannerDelta::BridgedChange &b : x.bridged)
    {
        w.put<std::uint64_t>(b.key);
        w.put<std::uint8_t>(b.added);
    }
    w.put<std::uint8_t>(x.latticeIdsCleared);
    w.put<std::uint64_t>(x.latticeIdsAdded.size());
    for (const auto &[lin, v] : x.latticeIdsAdded)
    {
        w.put<std::uint64_t>(lin);
        w.put<std::uint32_t>(v);
    }
    w.put<std::uint64_t>(x.verticesAfter);
    w.put<std::uint64_t>(x.edgesAfter);
}

bool getFlag(ByteReader &r, const char *what)
{
    const auto b = r.get<std::uint8_t>(what);
    if (b > 1)
        throw std::runtime_error(std::string(what) + " is not 0 or 1");
    return b != 0;
}

/// Counts of elements that take at least `each` bytes must fit in what is left.
std::size_t getCount(ByteReader &r, std::size_t each, const char *what)
{
    const auto n = r.get<std::uint64_t>(what);
    if (n > r.remaining() / each)
        throw std::runtime_error(std::string("message: cut short while reading ") + what);
    return static_cast<std::size_t>(n);
}

CheckpointLogRecord decodePayload(ByteReader &r, std::size_t d, std::uint32_t version)
{
    CheckpointLogRecord rec;
    SpannerDelta &x = rec.delta;
    rec.writes = r.get<std::uint64_t>("writes");
    rec.writtenAt = r.get<double>("written at");
    rec.phase = r.getString("phase");
    rec.status = r.getString("status");
    x.now.stats = getStats(r);
    x.now.qualityOn = getFlag(r, "quality_on");
    x.now.latticeDone = getFlag(r, "lattice_done");
    x.now.complete = getFlag(r, "complete");
    x.now.nextSample = r.get<std::uint64_t>("next sample");
    x.now.spooledTiles = r.get<std::uint64_t>("spooled tiles");
    x.firstVertex = r.get<std::uint64_t>("first vertex");
    x.types = r.getVector<VertexType>("vertex types");
    if (d > 0 && x.types.size() > r.remaining() / (8 * d))
        throw std::runtime_error("message: cut short while reading vertex coordinates");
    x.coords.resize(d * x.types.size());
    r.getArray(x.coords.data(), x.coords.size(), "vertex coordinates");
    x.edges.resize(getCount(r, 9, "edge changes"));
    for (SpannerDelta::EdgeChange &e : x.edges)
    {
        e.a = r.get<std::uint32_t>("edge change");
        e.b = r.get<std::uint32_t>("edge change");
        e.added = getFlag(r, "edge change");
    }
    x.interfaceVertices = r.getVector<VertexId>("interface vertices");
    x.interfaces.dim = d;
    x.interfaces.records.resize(getCount(r, 21, "interface records"));
    std::vector<double> points(4 * d);
    InterfaceSideSharer<InterfaceRecords> share(x.interfaces,
                                                d);  // the log gives each record its own copy of its sides
    for (InterfaceRecord &ir : x.interfaces.records)
    {
        ir.v = r.get<std::uint32_t>("interface record");
        ir.r = r.get<std::uint32_t>("interface record");
        ir.rp = r.get<std::uint32_t>("interface record");
        const auto flags = r.get<std::uint8_t>("interface record");
        if (!detail::interfaceFlagsValid(flags, version >= 2))
            throw std::runtime_error(version >= 2 ? "an interface record's flags are not a set of sides (bit 2 needs "
                                                    "bit 0, bit 3 bit 1)"
                                                  : "an interface record's flags are not 0-3");
        ir.d = r.get<double>("interface record");
        const bool bareA = (flags & 4) != 0, bareB = (flags & 8) != 0;
        if (detail::interfaceFlagsKeepPoints(flags))
        {
            if (4 * d > r.remaining() / 8)
                throw std::runtime_error("message: cut short while reading interface points");
            r.getArray(points.data(), points.size(), "interface points");
        }
        if (flags & 1)
            ir.a = bareA ? kBareInterfaceSide : share.side(ir.v, points.data());
        if (flags & 2)
            ir.b = bareB ? kBareInterfaceSide : share.side(ir.v, points.data() + 2 * d);
    }
    x.bridged.resize(getCount(r, 9, "bridged changes"));
    for (SpannerDelta::BridgedChange &b : x.bridged)
    {
        b.key = r.get<std::uint64_t>("bridged change");
        b.added = getFlag(r, "bridged change");
    }
    x.latticeIdsCleared = getFlag(r, "lattice ids cleared");
    x.latticeIdsAdded.resize(getCount(r, 12, "lattice ids"));
    for (auto &[lin, v] : x.latticeIdsAdded)
    {
        lin = r.get<std::uint64_t>("lattice id");
        v = r.get<std::uint32_t>("lattice id");
    }
    x.verticesAfter = r.get<std::uint64_t>("vertices after");
    x.edgesAfter = r.get<std::uint64_t>("edges after");
    r.expectEnd("the record");
    return rec;
}

/// Record bytes for a payload: head, payload padded to 8, checksum.
std::uint64_t recordBytes(std::uint64_t payload)
{
    return kRecordHead + (payload + 7) / 8 * 8 + 8;
}
}  // namespace

std::string checkpointLogPath(const std::string &out)
{
    return out + ".log";
}

std::uint64_t checkpointLogRecordBytes(const SpannerDelta &x, std::size_t d)
{
    // 448: the counters, flags, counts and the phase and status strings; an interface record's
    // points only when a side keeps them (the current layout).
    std::uint64_t withPoints = 0;
    for (const InterfaceRecord &ir : x.interfaces.records)
        withPoints += ir.keepsPoints() ? 1 : 0;
    const std::uint64_t payload = 448 + x.types.size() * (1 + 8 * d) + 9 * x.edges.size() +
                                  4 * x.interfaceVertices.size() + x.interfaces.size() * 21 + withPoints * 32 * d +
                                  9 * x.bridged.size() + 12 * x.latticeIdsAdded.size();
    return recordBytes(payload);
}

CheckpointLog::CheckpointLog(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}

CheckpointLog::~CheckpointLog()
{
    if (fd_ >= 0)
        ::close(fd_);
}

Result<std::unique_ptr<CheckpointLog>> CheckpointLog::create(const std::string &path, const CheckpointLogHeader &h)
{
    if (h.identity.size() > kIdentityBytes)
        return Status::error(path, "identity", "longer than " + std::to_string(kIdentityBytes) + " bytes");
    if (h.version < 1 || h.version > kVersion)
        return Status::error(path, "version", "unsupported version " + std::to_string(h.version));
    const std::string tmp = tempFileFor(path);
    const int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return Status::error(path, "file", "cannot create the checkpoint log: " + errnoText());
    std::unique_ptr<CheckpointLog> log(new CheckpointLog(path, fd));
    const Bytes b = headerBytes(h);
    if (!writeAll(fd, b.data(), b.size(), 0))
    {
        const Status st = Status::error(path, "header", "cannot write: " + errnoText());
        ::unlink(tmp.c_str());
        return st;
    }
    if (const Status st = commitTempFile(tmp, path); !st)
        return st;
    log->header_ = h;
    log->end_ = log->fileSize_ = b.size();
    return log;
}

Result<std::unique_ptr<CheckpointLog>> CheckpointLog::open(const std::string &path)
{
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0)
        return Status::error(path, "file", "cannot open the checkpoint log: " + errnoText());
    std::unique_ptr<CheckpointLog> log(new CheckpointLog(path, fd));
    const off_t size = ::lseek(fd, 0, SEEK_END);
    std::uint8_t h[kHeaderBytes];
    if (size < static_cast<off_t>(kHeaderBytes) || !readAll(fd, h, kHeaderBytes, 0))
        return Status::error(path, "header", "missing or cut short: not a checkpoint log");
    if (std::memcmp(h, kMagic, 8) != 0)
        return Status::error(path, "header", "not a checkpoint log (no BOLTCLOG signature)");
    if (getRaw<std::uint64_t>(h + kHeaderBytes - 8) != checksum(h, kHeaderBytes - 8))
        return Status::error(path, "header", "checksum mismatch: the file is damaged");
    const auto version = getRaw<std::uint32_t>(h + 8);
    if (version < 1 || version > kVersion)
        return Status::error(path, "header",
                             "unsupported version " + std::to_string(version) + " (this build reads 1 to " +
                                 std::to_string(kVersion) + ")");
    CheckpointLogHeader &hd = log->header_;
    hd.version = version;
    hd.dimension = getRaw<std::uint32_t>(h + 12);
    const char *id = reinterpret_cast<const char *>(h + 16);
    hd.identity.assign(id, strnlen(id, kIdentityBytes));
    hd.snapshotWrites = getRaw<std::uint64_t>(h + 16 + kIdentityBytes);
    hd.snapshotWrittenAt = getRaw<double>(h + 24 + kIdentityBytes);
    log->end_ = kHeaderBytes;
    log->fileSize_ = static_cast<std::uint64_t>(size);
    return log;
}

Result<bool> CheckpointLog::next(CheckpointLogRecord &out)
{
    const std::uint64_t at = end_;
    if (torn_ > 0 || at >= fileSize_)
        return false;
    const std::string field = "record " + std::to_string(records_);
    auto tornHere = [&]
    {
        torn_ = fileSize_ - at;
        return false;
    };
    std::uint8_t head[kRecordHead];
    if (at + kRecordHead > fileSize_ || !readAll(fd_, head, kRecordHead, at))
        return tornHere();
    if (getRaw<std::uint32_t>(head) != kRecordMagic)
        return tornHere();  // no length to go by: nothing after it can be found
    const std::uint64_t payload = getRaw<std::uint64_t>(head + 8);
    if (payload > fileSize_ || at + recordBytes(payload) > fileSize_)
        return tornHere();
    const std::uint64_t bytes = recordBytes(payload);
    Bytes rec(static_cast<std::size_t>(bytes));
    if (!readAll(fd_, rec.data(), rec.size(), at))
        return Status::error(path_, field, "cannot read: " + errnoText());
    if (getRaw<std::uint64_t>(rec.data() + bytes - 8) != checksum(rec.data(), bytes - 8))
    {
        if (at + bytes == fileSize_)
            return tornHere();  // the last record, cut off by a crash before its flush
        return Status::error(path_, field, "checksum mismatch with records after it: the log is damaged");
    }
    try
    {
        ByteReader r(rec.data() + kRecordHead, static_cast<std::size_t>(payload));
        out = decodePayload(r, header_.dimension, header_.version);
    }
    catch (const std::exception &e)
    {
        return Status::error(path_, field, std::string("does not decode: ") + e.what());
    }
    end_ = at + bytes;
    ++records_;
    return true;
}

Status CheckpointLog::append(const CheckpointLogRecord &record)
{
    const std::string field = "record " + std::to_string(records_);
    if (fileSize_ > end_)
    {
        if (::ftruncate(fd_, static_cast<off_t>(end_)) != 0)
            return Status::error(path_, "file", "cannot cut off the torn last record: " + errnoText());
        fileSize_ = end_;
        torn_ = 0;
    }
    RecordSink counted;
    putPayload(counted, record, header_.dimension,
               header_.version);  // throws (before anything is written) on a malformed delta
    const std::uint64_t payload = counted.size();
    const std::uint64_t bytes = recordBytes(payload);
    detail::Xxh3Stream sum;
    RecordSink out(fd_, end_, &sum);
    out.put<std::uint32_t>(kRecordMagic);
    out.put<std::uint32_t>(0);
    out.put<std::uint64_t>(payload);
    putPayload(out, record, header_.dimension, header_.version);
    const std::array<std::uint8_t, 8> zeros{};
    out.putArray(zeros.data(), static_cast<std::size_t>(bytes - 8 - kRecordHead - payload));  // padded to 8
    bool ok = out.flush();
    const std::uint64_t digest = sum.digest();
    ok = ok && writeAll(fd_, &digest, 8, end_ + bytes - 8);
    if (!ok || ::fdatasync(fd_) != 0)
    {
        const Status st = Status::error(path_, field, "cannot append the checkpoint (disk full?): " + errnoText());
        if (::ftruncate(fd_, static_cast<off_t>(end_)) == 0)
            fileSize_ = end_;
        return st;
    }
    end_ += bytes;
    fileSize_ = end_;
    ++records_;
    return Status::ok();
}
}  // namespace bolt
