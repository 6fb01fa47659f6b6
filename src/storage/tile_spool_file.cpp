#include "bolt/storage/tile_spool_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bolt/util/hash.hpp"
#include "raw_io.hpp"

namespace bolt
{
namespace
{
using detail::errnoText;
using detail::getRaw;
using detail::readAll;
using detail::writeAll;
constexpr char kMagic[8] = {'B', 'O', 'L', 'T', 'T', 'S', 'P', 'L'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kRecordMagic = 0x454c4954;  // "TILE" little-endian
constexpr std::size_t kIdentityBytes = 32;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + kIdentityBytes + 8 + 8;  // 64
constexpr std::size_t kRecordHead = 4 + 4 + 8 + 8 + 8;                    // magic, n, tile, points, motions

struct Header
{
    std::uint32_t version = kVersion, dimension = 0;
    char identity[kIdentityBytes] = {};
};

template <typename T>
void put(std::vector<char> &b, const T &v)
{
    const auto *p = reinterpret_cast<const char *>(&v);
    b.insert(b.end(), p, p + sizeof(T));
}

std::uint64_t checksum(const char *data, std::size_t bytes)
{
    Fnv1a h;
    h.update(data, bytes);
    return h.digest();
}

std::vector<char> headerBytes(const std::string &identity, std::size_t dimension)
{
    std::vector<char> b(kMagic, kMagic + 8);
    put<std::uint32_t>(b, kVersion);
    put<std::uint32_t>(b, static_cast<std::uint32_t>(dimension));
    std::array<char, kIdentityBytes> id{};
    std::memcpy(id.data(), identity.data(), std::min(identity.size(), kIdentityBytes));
    b.insert(b.end(), id.begin(), id.end());
    put<std::uint64_t>(b, 0);  // reserved
    put<std::uint64_t>(b, checksum(b.data(), b.size()));
    return b;
}

/// Record bytes up to the end of lowerEdges, padded to 8, then the checksum.
std::size_t recordBytes(std::uint32_t n)
{
    const std::size_t body = kRecordHead + 8 * std::size_t{n} + 4 * std::size_t{n};
    return (body + 7) / 8 * 8 + 8;
}
}  // namespace

TileSpoolFile::TileSpoolFile(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}

TileSpoolFile::~TileSpoolFile()
{
    if (fd_ >= 0)
        ::close(fd_);
}

Result<std::unique_ptr<TileSpoolFile>> TileSpoolFile::create(const std::string &path, const std::string &identity,
                                                             std::size_t dimension)
{
    if (identity.size() > kIdentityBytes)
        return Status::error(path, "identity", "longer than " + std::to_string(kIdentityBytes) + " bytes");
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return Status::error(path, "file", "cannot create the tile spool: " + errnoText());
    std::unique_ptr<TileSpoolFile> s(new TileSpoolFile(path, fd));
    const std::vector<char> h = headerBytes(identity, dimension);
    if (!writeAll(fd, h.data(), h.size(), 0))
        return Status::error(path, "header", "cannot write: " + errnoText());
    s->end_ = h.size();
    return s;
}

Result<std::unique_ptr<TileSpoolFile>> TileSpoolFile::open(const std::string &path, const std::string &identity,
                                                           std::size_t dimension, std::uint64_t tiles)
{
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0)
        return Status::error(path, "file", "cannot open the tile spool: " + errnoText());
    std::unique_ptr<TileSpoolFile> s(new TileSpoolFile(path, fd));
    const off_t size = ::lseek(fd, 0, SEEK_END);
    char h[kHeaderBytes];
    if (size < static_cast<off_t>(kHeaderBytes) || !readAll(fd, h, kHeaderBytes, 0))
        return Status::error(path, "header", "missing or cut short: not a tile spool");
    if (std::memcmp(h, kMagic, 8) != 0)
        return Status::error(path, "header", "not a tile spool (no BOLTTSPL signature)");
    if (getRaw<std::uint64_t>(h + kHeaderBytes - 8) != checksum(h, kHeaderBytes - 8))
        return Status::error(path, "header", "checksum mismatch: the file is damaged");
    if (getRaw<std::uint32_t>(h + 8) != kVersion)
        return Status::error(path, "header", "unsupported version " + std::to_string(getRaw<std::uint32_t>(h + 8)));
    if (getRaw<std::uint32_t>(h + 12) != dimension)
        return Status::error(
            path, "dimension",
            std::to_string(getRaw<std::uint32_t>(h + 12)) + " joints, the build has " + std::to_string(dimension));
    const std::vector<char> expected = headerBytes(identity, dimension);
    if (std::memcmp(h + 16, expected.data() + 16, kIdentityBytes) != 0)
        return Status::error(path, "identity", "belongs to another build (this one is " + identity + ")");
    std::uint64_t at = kHeaderBytes;
    const auto fileSize = static_cast<std::uint64_t>(size);
    for (std::uint64_t i = 0; i < tiles; ++i)
    {
        const std::string field = "record " + std::to_string(i);
        char head[kRecordHead];
        if (at + kRecordHead > fileSize || !readAll(fd, head, kRecordHead, at))
            return Status::error(path, field,
                                 "missing: the spool holds " + std::to_string(i) + " tiles, the checkpoint counts " +
                                     std::to_string(tiles));
        const auto n = getRaw<std::uint32_t>(head + 4);
        const std::size_t bytes = recordBytes(n);
        if (getRaw<std::uint32_t>(head) != kRecordMagic || getRaw<std::uint64_t>(head + 8) != i ||
            at + bytes > fileSize)
            return Status::error(path, field, "damaged or cut short (tile " + std::to_string(i) + " expected)");
        std::vector<char> rec(bytes);
        if (!readAll(fd, rec.data(), bytes, at) ||
            getRaw<std::uint64_t>(rec.data() + bytes - 8) != checksum(rec.data(), bytes - 8))
            return Status::error(path, field, "checksum mismatch: the record is damaged");
        s->offsets_.push_back(at);
        at += bytes;
    }
    if (at < fileSize && ::ftruncate(fd, static_cast<off_t>(at)) != 0)
        return Status::error(path, "file",
                             "cannot drop the records after tile " + std::to_string(tiles) + ": " + errnoText());
    s->end_ = at;
    return s;
}

Status TileSpoolFile::append(const TileResult &t)
{
    if (t.tile != offsets_.size())
        throw std::logic_error("TileSpoolFile::append: tile " + std::to_string(t.tile) + " after " +
                               std::to_string(offsets_.size()) + " tiles");
    if (t.lowerEdges.size() != t.points.size() || t.points.size() > 0xffffffffu)
        throw std::logic_error("TileSpoolFile::append: malformed tile result");
    const auto n = static_cast<std::uint32_t>(t.points.size());
    std::vector<char> b;
    b.reserve(recordBytes(n));
    put<std::uint32_t>(b, kRecordMagic);
    put<std::uint32_t>(b, n);
    put<std::uint64_t>(b, t.tile);
    put<std::uint64_t>(b, t.pointsChecked);
    put<std::uint64_t>(b, t.motionsChecked);
    const auto *pp = reinterpret_cast<const char *>(t.points.data());
    b.insert(b.end(), pp, pp + 8 * std::size_t{n});
    const auto *pe = reinterpret_cast<const char *>(t.lowerEdges.data());
    b.insert(b.end(), pe, pe + 4 * std::size_t{n});
    b.resize(recordBytes(n) - 8, 0);
    put<std::uint64_t>(b, checksum(b.data(), b.size()));
    if (!writeAll(fd_, b.data(), b.size(), end_))
        return Status::error(path_, "record " + std::to_string(t.tile),
                             "cannot append the tile to the tile spool: " + errnoText());
    offsets_.push_back(end_);
    end_ += b.size();
    return Status::ok();
}

Result<TileResult> TileSpoolFile::read(std::uint64_t i) const
{
    if (i >= offsets_.size())
        throw std::out_of_range("TileSpoolFile::read: tile " + std::to_string(i) + " of " +
                                std::to_string(offsets_.size()));
    const std::uint64_t at = offsets_[i];
    char head[kRecordHead];
    if (!readAll(fd_, head, kRecordHead, at))
        return Status::error(path_, "record " + std::to_string(i), "cannot read the tile back: " + errnoText());
    const auto n = getRaw<std::uint32_t>(head + 4);
    const std::size_t bytes = recordBytes(n);
    std::vector<char> rec(bytes);
    if (!readAll(fd_, rec.data(), bytes, at) || getRaw<std::uint32_t>(rec.data()) != kRecordMagic ||
        getRaw<std::uint64_t>(rec.data() + bytes - 8) != checksum(rec.data(), bytes - 8))
        return Status::error(path_, "record " + std::to_string(i), "damaged (checksum mismatch)");
    TileResult t;
    t.tile = getRaw<std::uint64_t>(rec.data() + 8);
    t.pointsChecked = getRaw<std::uint64_t>(rec.data() + 16);
    t.motionsChecked = getRaw<std::uint64_t>(rec.data() + 24);
    t.points.resize(n);
    t.lowerEdges.resize(n);
    if (n > 0)  // an empty tile's vectors have no storage: memcpy from or to null is undefined
    {
        std::memcpy(t.points.data(), rec.data() + kRecordHead, 8 * std::size_t{n});
        std::memcpy(t.lowerEdges.data(), rec.data() + kRecordHead + 8 * std::size_t{n}, 4 * std::size_t{n});
    }
    return t;
}

Status TileSpoolFile::sync() const
{
    if (::fdatasync(fd_) != 0)
        return Status::error(path_, "file", "cannot flush the tile spool to disk: " + errnoText());
    return Status::ok();
}
}  // namespace bolt
