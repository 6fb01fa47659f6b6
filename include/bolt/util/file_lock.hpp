#pragma once
// One writer per output file: an advisory lock (flock) on `.NAME.lock` beside the target, held
// for the writer's life and released by the kernel when the process ends, however it ends (a
// crash or kill -9 leaves no stale lock). The lock file holds the holder's pid, start time and
// a free-form label, so a refused second writer can say who has the file. The lock file itself
// is left in place (removing it would race with a writer about to take it).
//
// A forked child inherits the lock (the open file description is shared): a checkpoint writer
// running in a child keeps the file locked until it exits too.
#include <string>

#include "bolt/util/status.hpp"

namespace bolt
{
class OutputLock
{
public:
    /// Takes the lock of `target` without waiting. Fails (field "--out", or `field`) when
    /// another process holds it, naming that process; or when the lock file cannot be created.
    static Result<OutputLock> acquire(const std::string &target, const std::string &label,
                                      const std::string &field = "--out");
    OutputLock(OutputLock &&o) noexcept;
    OutputLock &operator=(OutputLock &&o) noexcept;
    OutputLock(const OutputLock &) = delete;
    OutputLock &operator=(const OutputLock &) = delete;
    ~OutputLock();

    /// `.NAME.lock` in the target's folder.
    static std::string lockFileFor(const std::string &target);

private:
    explicit OutputLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};
}  // namespace bolt
