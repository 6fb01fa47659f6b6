#include "bolt/util/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

namespace bolt
{
std::string OutputLock::lockFileFor(const std::string &target)
{
    const std::filesystem::path p(target);
    return (p.parent_path() / ("." + p.filename().string() + ".lock")).string();
}

Result<OutputLock> OutputLock::acquire(const std::string &target, const std::string &label, const std::string &field)
{
    const std::string path = lockFileFor(target);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        return Status::error(target, field, "cannot create the lock file " + path + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
    {
        const int e = errno;
        std::string holder;
        char buf[512];
        const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
        if (n > 0)
        {
            holder.assign(buf, static_cast<std::size_t>(n));
            while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0'))
                holder.pop_back();
            for (char &ch : holder)
                if (ch == '\n')
                    ch = ' ';
        }
        ::close(fd);
        if (e == EWOULDBLOCK)
            return Status::error(target, field,
                                 "is being written by another build (" + (holder.empty() ? "unknown" : holder) +
                                     "); left alone (lock " + path + ")");
        return Status::error(target, field, "cannot lock " + path + ": " + std::strerror(e));
    }
    // Ours: say who we are (best effort; the lock, not the text, is what excludes).
    const std::time_t now = std::time(nullptr);
    char when[32] = {0};
    std::tm tm{};
    if (::gmtime_r(&now, &tm))
        std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
    const std::string text = "pid " + std::to_string(::getpid()) + ", started " + when + ", " + label + "\n";
    if (::ftruncate(fd, 0) == 0)
    {
        const ssize_t w = ::pwrite(fd, text.data(), text.size(), 0);
        (void)w;
    }
    return OutputLock(fd);
}

OutputLock::OutputLock(OutputLock &&o) noexcept : fd_(o.fd_)
{
    o.fd_ = -1;
}

OutputLock &OutputLock::operator=(OutputLock &&o) noexcept
{
    if (this != &o)
    {
        if (fd_ >= 0)
            ::close(fd_);
        fd_ = o.fd_;
        o.fd_ = -1;
    }
    return *this;
}

void OutputLock::closeInChild()
{
    if (fd_ >= 0)
        ::close(fd_);  // the parent's descriptor still holds the flock of the shared description
    fd_ = -1;
}

OutputLock::~OutputLock()
{
    if (fd_ >= 0)
        ::close(fd_);  // releases the flock
}
}  // namespace bolt
