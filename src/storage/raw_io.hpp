#pragma once
// Positioned whole reads and writes of a file descriptor, for the append-only files of storage
// (the tile spool, the checkpoint log): short transfers and EINTR retried.
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

namespace bolt::detail
{
/// pwrite or pread of all `bytes` at `offset`; false on an error or the end of the file.
template <typename Byte, typename Io>
bool transferAll(Io io, int fd, Byte *p, std::size_t bytes, std::uint64_t offset)
{
    while (bytes > 0)
    {
        const ssize_t n = io(fd, p, bytes, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        p += n;
        bytes -= static_cast<std::size_t>(n);
        offset += static_cast<std::uint64_t>(n);
    }
    return true;
}

inline bool writeAll(int fd, const void *data, std::size_t bytes, std::uint64_t offset)
{
    return transferAll(::pwrite, fd, static_cast<const char *>(data), bytes, offset);
}

inline bool readAll(int fd, void *data, std::size_t bytes, std::uint64_t offset)
{
    return transferAll(::pread, fd, static_cast<char *>(data), bytes, offset);
}

/// A value of type T copied out of raw bytes (no alignment needed).
template <typename T, typename Byte>
T getRaw(const Byte *p)
{
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

inline std::string errnoText()
{
    return std::strerror(errno);
}
}  // namespace bolt::detail
