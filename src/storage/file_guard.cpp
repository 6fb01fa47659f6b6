// The file guard (include/bolt/storage/file_guard.hpp): XXH3 over the raw bytes of an HDF5 file,
// kept in its user block. xxHash (Debian libxxhash-dev) is used only here.
#include "bolt/storage/file_guard.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <memory>
#include <new>
#include <vector>

#include "xxh3_stream.hpp"

namespace bolt
{
namespace
{
constexpr char kMagic[8] = {'B', 'O', 'L', 'T', 'H', 'D', 'F', '5'};
constexpr char kHdf5Signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
constexpr std::uint32_t kGuardVersion = 1;
constexpr std::size_t kRecordBytes = 40;  ///< magic, version, block, length, data hash, record hash

struct Fd
{
    int fd = -1;
    ~Fd()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

void putU32(unsigned char *p, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        p[i] = static_cast<unsigned char>(v >> (8 * i));
}
void putU64(unsigned char *p, std::uint64_t v)
{
    for (int i = 0; i < 8; ++i)
        p[i] = static_cast<unsigned char>(v >> (8 * i));
}
std::uint64_t getU(const unsigned char *p, int bytes)
{
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = (v << 8) | p[i];
    return v;
}

/// Reads exactly n bytes at off (false on a short read or an error).
bool readAt(int fd, void *buf, std::size_t n, std::uint64_t off)
{
    auto *p = static_cast<char *>(buf);
    while (n > 0)
    {
        const ssize_t r = ::pread(fd, p, n, static_cast<off_t>(off));
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return false;
        p += r;
        n -= static_cast<std::size_t>(r);
        off += static_cast<std::uint64_t>(r);
    }
    return true;
}

/// XXH3-64 of the bytes [from, to) of fd; false on a read error.
bool hashRange(int fd, std::uint64_t from, std::uint64_t to, std::uint64_t &out)
{
    std::unique_ptr<detail::Xxh3Stream> st;
    try
    {
        st = std::make_unique<detail::Xxh3Stream>();
    }
    catch (const std::bad_alloc &)
    {
        return false;
    }
    std::vector<char> buf(std::size_t{1} << 20);
    bool ok = true;
    for (std::uint64_t off = from; off < to && ok;)
    {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), to - off));
        ok = readAt(fd, buf.data(), n, off) && st->update(buf.data(), n);
        off += n;
    }
    out = st->digest();
    return ok;
}

std::uint64_t fileSize(int fd)
{
    struct stat s
    {
    };
    return ::fstat(fd, &s) == 0 ? static_cast<std::uint64_t>(s.st_size) : 0;
}

bool hdf5SignatureAt(int fd, std::uint64_t off)
{
    char sig[8];
    return readAt(fd, sig, 8, off) && std::memcmp(sig, kHdf5Signature, 8) == 0;
}
}  // namespace

Status sealFile(const std::string &path)
{
    Fd f;
    f.fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (f.fd < 0)
        return Status::error(path, "file_guard", std::string("cannot open to seal: ") + std::strerror(errno));
    const std::uint64_t size = fileSize(f.fd);
    if (size < kFileGuardBlock + 8 || !hdf5SignatureAt(f.fd, kFileGuardBlock))
        return Status::error(path, "file_guard",
                             "not an HDF5 file with a " + std::to_string(kFileGuardBlock) + "-byte user block");
    std::uint64_t dataHash = 0;
    if (!hashRange(f.fd, kFileGuardBlock, size, dataHash))
        return Status::error(path, "file_guard", "read failed while hashing");
    unsigned char rec[kRecordBytes] = {};
    std::memcpy(rec, kMagic, 8);
    putU32(rec + 8, kGuardVersion);
    putU32(rec + 12, static_cast<std::uint32_t>(kFileGuardBlock));
    putU64(rec + 16, size);
    putU64(rec + 24, dataHash);
    putU64(rec + 32, XXH3_64bits(rec, 32));
    if (::pwrite(f.fd, rec, kRecordBytes, 0) != static_cast<ssize_t>(kRecordBytes))
        return Status::error(path, "file_guard", std::string("write failed: ") + std::strerror(errno));
    if (::fdatasync(f.fd) != 0)
        return Status::error(path, "file_guard", std::string("fdatasync failed: ") + std::strerror(errno));
    return Status::ok();
}

Status checkFileGuard(const std::string &path)
{
    Fd f;
    f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (f.fd < 0)
        return Status::error(path, "file", errno == ENOENT ? "does not exist" : std::string(std::strerror(errno)));
    struct stat s
    {
    };
    if (::fstat(f.fd, &s) != 0 || !S_ISREG(s.st_mode))
        return Status::error(path, "file", "not a regular file");
    const std::uint64_t size = static_cast<std::uint64_t>(s.st_size);
    unsigned char rec[kRecordBytes] = {};
    const bool haveRecord = size >= kRecordBytes && readAt(f.fd, rec, kRecordBytes, 0);
    if (!haveRecord || std::memcmp(rec, kMagic, 8) != 0)
    {
        if (hdf5SignatureAt(f.fd, 0) || hdf5SignatureAt(f.fd, kFileGuardBlock))
            return Status::error(path, "file_guard",
                                 "HDF5 without Bolt's file guard (written by another program or an older Bolt, "
                                 "or edited; tools/h5seal.py accepts a file you trust: docs/FORMAT.md)");
        return Status::error(path, "file", "not an HDF5 file written by Bolt (or truncated)");
    }
    if (getU(rec + 32, 8) != XXH3_64bits(rec, 32))
        return Status::error(path, "file_guard", "damaged guard record");
    if (getU(rec + 8, 4) != kGuardVersion)
        return Status::error(path, "file_guard",
                             "guard version " + std::to_string(getU(rec + 8, 4)) + " (this build reads " +
                                 std::to_string(kGuardVersion) + ")");
    const std::uint64_t length = getU(rec + 16, 8);
    if (getU(rec + 12, 4) != kFileGuardBlock || length < kFileGuardBlock + 8)
        return Status::error(path, "file_guard", "damaged guard record");
    if (size != length)
        return Status::error(path, "file_guard",
                             (size < length ? "truncated: " : "grown: ") + std::to_string(size) +
                                 " bytes, written as " + std::to_string(length));
    std::uint64_t dataHash = 0;
    if (!hashRange(f.fd, kFileGuardBlock, size, dataHash))
        return Status::error(path, "file", std::string("read failed: ") + std::strerror(errno));
    if (dataHash != getU(rec + 24, 8))
        return Status::error(path, "file_guard",
                             "the bytes do not match the guard's hash (damaged, or edited since Bolt wrote it)");
    if (!hdf5SignatureAt(f.fd, kFileGuardBlock))
        return Status::error(path, "file", "no HDF5 superblock after the guard");
    return Status::ok();
}
}  // namespace bolt
