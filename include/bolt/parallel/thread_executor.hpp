#pragma once
// An executor on plain std::threads, with TbbExecutor's contract (bolt/util/executor.hpp). It
// exists for ThreadSanitizer: TSan cannot see the synchronisation inside libtbb.so (which is
// not instrumented), so under TSan every hand-over of work between TBB's threads reads as a race.
// A build with -fsanitize=thread runs TbbExecutor on this (tbb_executor.cpp), so that TSan checks
// all of Bolt's own sharing. Threads are started per call; fine for tests, not tuned for speed.
#include "bolt/util/executor.hpp"

namespace bolt
{
class ThreadExecutor final : public Executor
{
public:
    /// threads = 0: std::thread::hardware_concurrency(). Throws std::invalid_argument for < 0.
    explicit ThreadExecutor(int threads = 0);

    unsigned concurrency() const override { return threads_; }
    void parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const override;
    void overlap(const std::function<void()> &fg, std::size_t n,
                 const std::function<void(std::size_t)> &body) const override;
    std::uint64_t orderedStream(std::uint64_t n, std::size_t window,
                                const std::function<void(std::uint64_t, std::size_t)> &work,
                                const std::function<bool(std::uint64_t, std::size_t)> &finish) const override;

private:
    unsigned threads_;
};
}  // namespace bolt
