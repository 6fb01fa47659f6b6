#pragma once
// Stop requests for long builds. While a StopSignals lives, SIGTERM, SIGINT and SIGUSR1 ask the
// build to stop at the next unit boundary (it then writes a checkpoint and exits with
// kExitInterrupted); a second SIGINT exits at once (exit code 130), removing the temp file of a
// checkpoint being written, so the last complete checkpoint stays as it was. SIGXFSZ is
// ignored, so that a file-size limit shows up as a failed write (reported) rather than a kill.
// Once a stop was requested the handlers outlive the instance (the process is exiting; more
// SIGTERMs must not change its exit status). One instance at a time; POSIX only.
#include "bolt/checkpoint/checkpointed_build.hpp"

namespace bolt
{
class StopSignals
{
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals &) = delete;
    StopSignals &operator=(const StopSignals &) = delete;

    /// True once a stop signal arrived.
    bool requested() const;
    /// The first stop signal (0 = none).
    int signal() const;
    /// "SIGTERM", ...
    static const char *name(int sig);

    /// Exit code of a checkpoint writer stopped by a signal (not a failed write: a scheduler's
    /// SIGTERM reaches every process of the job; the build then writes its own checkpoint).
    static constexpr int kWriterStopped = kCheckpointWriterStopped;

    /// In a forked checkpoint writer: SIGTERM, SIGINT, SIGUSR1 and SIGHUP remove the temp file
    /// being written and exit(kWriterStopped) at once, and the child gets SIGTERM when its parent dies
    /// (even by kill -9), so no writer outlives the build or leaves a temp file behind.
    /// Returns false when the parent is already gone (then exit).
    static bool becomeWriterChild(int parentPid);
};
}  // namespace bolt
