#pragma once
// Where parallel work runs. The algorithms (lattice tiles, sample batches) are written against
// this interface so that they stay free of any threading library; the TBB implementation
// lives in the parallel module (bolt/parallel/tbb_executor.hpp). Results never depend on the
// executor: work items write only their own outputs, and everything that changes shared state
// runs in a fixed order on one thread.
#include <cstddef>
#include <cstdint>
#include <functional>

namespace bolt
{
class Executor
{
public:
    virtual ~Executor() = default;
    /// Threads the executor may use (1 for the serial one).
    virtual unsigned concurrency() const = 0;
    /// Calls body(i) for every i in [0, n), possibly concurrently; returns when all are done.
    virtual void parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const = 0;
    /// Runs fg() on the calling thread while body(i), i in [0, n), runs on the other threads (and
    /// on this one once fg has returned); returns when both are done.
    virtual void overlap(const std::function<void()> &fg, std::size_t n,
                         const std::function<void(std::size_t)> &body) const = 0;
    /// Streams n items through work, at most `window` at a time, and hands them to finish in
    /// item order 0, 1, ... on one thread at a time. Item i uses slot i % window of buffers the
    /// caller owns: no two live items share a slot. When finish returns false no further item is
    /// started and the ones already started are dropped without a finish call.
    /// Returns the number of items finished.
    virtual std::uint64_t orderedStream(
        std::uint64_t n, std::size_t window, const std::function<void(std::uint64_t item, std::size_t slot)> &work,
        const std::function<bool(std::uint64_t item, std::size_t slot)> &finish) const = 0;
};

/// Runs everything on the calling thread, in order.
class SerialExecutor final : public Executor
{
public:
    unsigned concurrency() const override { return 1; }
    void parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const override
    {
        for (std::size_t i = 0; i < n; ++i)
            body(i);
    }
    void overlap(const std::function<void()> &fg, std::size_t n,
                 const std::function<void(std::size_t)> &body) const override
    {
        fg();
        parallelFor(n, body);
    }
    std::uint64_t orderedStream(std::uint64_t n, std::size_t window,
                                const std::function<void(std::uint64_t, std::size_t)> &work,
                                const std::function<bool(std::uint64_t, std::size_t)> &finish) const override
    {
        if (window == 0)
            window = 1;
        for (std::uint64_t i = 0; i < n; ++i)
        {
            work(i, static_cast<std::size_t>(i % window));
            if (!finish(i, static_cast<std::size_t>(i % window)))
                return i + 1;
        }
        return n;
    }
};
}  // namespace bolt
