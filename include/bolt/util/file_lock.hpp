#pragma once
// One writer per output file: an advisory lock (flock) on `.NAME.lock` beside the target, held
// for the writer's life and released by the kernel when the process ends, however it ends (a
// crash or kill -9 leaves no stale lock). The lock file holds the holder's pid, start time and
// a free-form label, so a refused second writer can say who has the file. The lock file itself
// is left in place (removing it would race with a writer about to take it).
//
// A forked child shares the lock (the open file description is shared) until it closes its copy
// with closeInChild(): a checkpoint writer child does at once, so that a build killed with -9
// frees its file as soon as it is gone, not when its writer has finished.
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

    /// In a forked child: drops the child's copy of the descriptor (the parent keeps the lock).
    void closeInChild();

    /// `.NAME.lock` in the target's folder.
    static std::string lockFileFor(const std::string &target);

private:
    explicit OutputLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};
}  // namespace bolt
