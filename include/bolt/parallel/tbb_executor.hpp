#pragma once
// The oneTBB executor (TBB stays behind this module). Each executor owns a task arena of the
// requested size, so a build's thread count is its own and not a process-wide setting. In a
// ThreadSanitizer build it runs on ThreadExecutor instead (bolt/parallel/thread_executor.hpp).
#include <memory>

#include "bolt/util/executor.hpp"

namespace bolt
{
class TbbExecutor final : public Executor
{
public:
    /// threads = 0: all hardware threads. Throws std::invalid_argument for threads < 0.
    explicit TbbExecutor(int threads = 0);
    ~TbbExecutor() override;

    unsigned concurrency() const override;
    void parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const override;
    /// A tbb::task_group runs body's parallel_for while the caller runs fg, then joins it.
    void overlap(const std::function<void()> &fg, std::size_t n,
                 const std::function<void(std::size_t)> &body) const override;
    /// tbb::parallel_pipeline: a serial input filter, a parallel work filter and a serial
    /// in-order finish filter, with at most `window` live tokens.
    std::uint64_t orderedStream(std::uint64_t n, std::size_t window,
                                const std::function<void(std::uint64_t, std::size_t)> &work,
                                const std::function<bool(std::uint64_t, std::size_t)> &finish) const override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
