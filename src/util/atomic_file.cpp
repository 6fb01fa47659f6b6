#include "bolt/util/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cstdio>
#include <filesystem>

namespace bolt
{
namespace
{
std::filesystem::path folderOf(const std::filesystem::path &p)
{
    return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}
std::string tempPrefixFor(const std::filesystem::path &target)
{
    return "." + target.filename().string() + ".tmp.";
}
}  // namespace

bool fsyncPath(const std::string &path, bool directory)
{
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0)
        return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

std::string tempFileFor(const std::string &target)
{
    const std::filesystem::path t(target);
    return (folderOf(t) / (tempPrefixFor(t) + std::to_string(::getpid()))).string();
}

Status commitTempFile(const std::string &tmp, const std::string &target)
{
    if (!fsyncPath(tmp, false))
    {
        std::remove(tmp.c_str());
        return Status::error(target, "file", "fsync failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec)
    {
        std::remove(tmp.c_str());
        return Status::error(target, "file", "rename failed: " + ec.message());
    }
    fsyncPath(folderOf(std::filesystem::path(target)).string(), true);
    return Status::ok();
}

void removeStaleTempFiles(const std::string &target)
{
    namespace fs = std::filesystem;
    const fs::path t(target);
    const std::string prefix = tempPrefixFor(t);
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(folderOf(t), ec))
    {
        const std::string name = entry.path().filename().string();
        if (name.rfind(prefix, 0) != 0)
            continue;
        const std::string pid = name.substr(prefix.size());
        if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const long p = std::stol(pid);
        if (p != ::getpid() && ::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH)
            fs::remove(entry.path(), ec);
    }
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path))
{
    tmp_ = tempFileFor(path_);
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    opened_ = out_.is_open();
}

AtomicFile::~AtomicFile()
{
    if (!committed_)
    {
        if (out_.is_open())
            out_.close();
        if (opened_)
            std::remove(tmp_.c_str());
    }
}

Status AtomicFile::status() const
{
    if (!error_.empty())
        return Status::error(path_, "file", error_);
    if (!opened_)
        return Status::error(path_, "file", "cannot create (folder missing or not writable?)");
    if (!finished_ && !out_.good())
        return Status::error(path_, "file", "write failed (disk full?)");
    return Status::ok();
}

Status AtomicFile::fail(const std::string &message)
{
    if (out_.is_open())
        out_.close();
    if (opened_)
        std::remove(tmp_.c_str());
    opened_ = false;
    error_ = message;
    return Status::error(path_, "file", message);
}

Status AtomicFile::finish()
{
    if (finished_)
        return Status::ok();
    Status s = status();
    if (!s)
        return opened_ ? fail(s.message()) : s;
    out_.flush();
    const bool good = out_.good();
    out_.close();
    if (!good || out_.fail())
        return fail("write failed (disk full?)");
    if (!fsyncPath(tmp_, false))
        return fail("fsync failed");
    finished_ = true;
    return Status::ok();
}

Status AtomicFile::commit()
{
    Status s = finish();
    if (!s)
        return s;
    // finish() fsynced the file already; the second fsync of commitTempFile is cheap.
    s = commitTempFile(tmp_, path_);
    if (!s)
    {
        opened_ = false;  // commitTempFile removed it
        error_ = s.message();
        return s;
    }
    committed_ = true;
    return Status::ok();
}
}  // namespace bolt
