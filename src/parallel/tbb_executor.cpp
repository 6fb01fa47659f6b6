#include "bolt/parallel/tbb_executor.hpp"

// Under ThreadSanitizer the executor runs on std::threads (bolt/parallel/thread_executor.hpp):
// TSan cannot see inside libtbb.so, so TBB's own hand-overs would read as races and bury any
// of Bolt's.
#if defined(__SANITIZE_THREAD__)
#define BOLT_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define BOLT_TSAN 1
#endif
#endif

#ifdef BOLT_TSAN
#include <stdexcept>

#include "bolt/parallel/thread_executor.hpp"

namespace bolt
{
struct TbbExecutor::Impl
{
    explicit Impl(int threads) : ex(threads) {}
    ThreadExecutor ex;
};

TbbExecutor::TbbExecutor(int threads)
{
    if (threads < 0)
        throw std::invalid_argument("TbbExecutor: negative thread count");
    impl_ = std::make_unique<Impl>(threads);
}

TbbExecutor::~TbbExecutor() = default;

unsigned TbbExecutor::concurrency() const
{
    return impl_->ex.concurrency();
}

void TbbExecutor::parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const
{
    impl_->ex.parallelFor(n, body);
}

void TbbExecutor::overlap(const std::function<void()> &fg, std::size_t n,
                          const std::function<void(std::size_t)> &body) const
{
    impl_->ex.overlap(fg, n, body);
}

std::uint64_t TbbExecutor::orderedStream(std::uint64_t n, std::size_t window,
                                         const std::function<void(std::uint64_t, std::size_t)> &work,
                                         const std::function<bool(std::uint64_t, std::size_t)> &finish) const
{
    return impl_->ex.orderedStream(n, window, work, finish);
}
}  // namespace bolt
#else

#include <atomic>
#include <stdexcept>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_group.h>
#include <tbb/task_arena.h>

namespace bolt
{
struct TbbExecutor::Impl
{
    explicit Impl(int threads) : arena(threads) {}
    mutable tbb::task_arena arena;
};

TbbExecutor::TbbExecutor(int threads)
{
    if (threads < 0)
        throw std::invalid_argument("TbbExecutor: negative thread count");
    impl_ = std::make_unique<Impl>(threads == 0 ? tbb::info::default_concurrency() : threads);
}

TbbExecutor::~TbbExecutor() = default;

unsigned TbbExecutor::concurrency() const
{
    return static_cast<unsigned>(impl_->arena.max_concurrency());
}

void TbbExecutor::parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const
{
    if (n == 0)
        return;
    impl_->arena.execute(
        [&]
        {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                              [&](const tbb::blocked_range<std::size_t> &r)
                              {
                                  for (std::size_t i = r.begin(); i != r.end(); ++i)
                                      body(i);
                              });
        });
}

void TbbExecutor::overlap(const std::function<void()> &fg, std::size_t n,
                          const std::function<void(std::size_t)> &body) const
{
    impl_->arena.execute(
        [&]
        {
            tbb::task_group background;
            background.run(
                [&]
                {
                    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                                      [&](const tbb::blocked_range<std::size_t> &r)
                                      {
                                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                                              body(i);
                                      });
                });
            try
            {
                fg();
            }
            catch (...)
            {
                background.wait();
                throw;
            }
            background.wait();
        });
}

std::uint64_t TbbExecutor::orderedStream(std::uint64_t n, std::size_t window,
                                         const std::function<void(std::uint64_t, std::size_t)> &work,
                                         const std::function<bool(std::uint64_t, std::size_t)> &finish) const
{
    if (window == 0)
        window = 1;
    std::uint64_t next = 0, finished = 0;
    std::atomic<bool> stopped{false};  // set by the finish filter, read by the input filter
    impl_->arena.execute(
        [&]
        {
            tbb::parallel_pipeline(
                window,
                tbb::make_filter<void, std::uint64_t>(tbb::filter_mode::serial_in_order,
                                                      [&](tbb::flow_control &fc) -> std::uint64_t
                                                      {
                                                          if (stopped || next >= n)
                                                          {
                                                              fc.stop();
                                                              return 0;
                                                          }
                                                          return next++;
                                                      }) &
                    tbb::make_filter<std::uint64_t, std::uint64_t>(tbb::filter_mode::parallel,
                                                                   [&](std::uint64_t i)
                                                                   {
                                                                       work(i, static_cast<std::size_t>(i % window));
                                                                       return i;
                                                                   }) &
                    tbb::make_filter<std::uint64_t, void>(tbb::filter_mode::serial_in_order,
                                                          [&](std::uint64_t i)
                                                          {
                                                              if (stopped)
                                                                  return;
                                                              ++finished;
                                                              if (!finish(i, static_cast<std::size_t>(i % window)))
                                                                  stopped = true;
                                                          }));
        });
    return finished;
}
}  // namespace bolt
#endif  // BOLT_TSAN
