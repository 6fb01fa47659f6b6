#include "bolt/util/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace bolt
{
namespace
{
bool fsyncPath(const std::string &path, bool directory)
{
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0)
        return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

std::filesystem::path folderOf(const std::filesystem::path &p)
{
    return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path))
{
    const std::filesystem::path target(path_);
    tmp_ = (folderOf(target) / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();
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
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec)
        return fail("rename failed: " + ec.message());
    committed_ = true;
    fsyncPath(folderOf(std::filesystem::path(path_)).string(), true);
    return Status::ok();
}
}  // namespace bolt
