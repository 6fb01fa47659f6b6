#include "bolt/parallel/thread_executor.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace bolt
{
namespace
{
/// Runs fn(k) on `threads` threads (k = 0 on the caller's), joins them all, then rethrows the
/// first exception any of them threw.
void onThreads(unsigned threads, const std::function<void()> &fn)
{
    std::mutex m;
    std::exception_ptr first;
    auto guarded = [&]
    {
        try
        {
            fn();
        }
        catch (...)
        {
            std::lock_guard<std::mutex> lock(m);
            if (!first)
                first = std::current_exception();
        }
    };
    std::vector<std::thread> others;
    for (unsigned k = 1; k < threads; ++k)
        others.emplace_back(guarded);
    guarded();
    for (std::thread &t : others)
        t.join();
    if (first)
        std::rethrow_exception(first);
}

void forAll(unsigned threads, std::size_t n, const std::function<void(std::size_t)> &body)
{
    std::atomic<std::size_t> next{0};
    onThreads(std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::min<std::size_t>(n, 1u << 16)))),
              [&]
              {
                  for (std::size_t i = next++; i < n; i = next++)
                      body(i);
              });
}
}  // namespace

ThreadExecutor::ThreadExecutor(int threads)
{
    if (threads < 0)
        throw std::invalid_argument("ThreadExecutor: negative thread count");
    threads_ = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
}

void ThreadExecutor::parallelFor(std::size_t n, const std::function<void(std::size_t)> &body) const
{
    if (n > 0)
        forAll(threads_, n, body);
}

void ThreadExecutor::overlap(const std::function<void()> &fg, std::size_t n,
                             const std::function<void(std::size_t)> &body) const
{
    // The items on the other threads while fg runs here; the background is joined before an
    // error of fg leaves (the items write into the caller's buffers).
    std::exception_ptr bgError;
    std::thread bg(
        [&]
        {
            try
            {
                forAll(std::max(1u, threads_ - 1), n, body);
            }
            catch (...)
            {
                bgError = std::current_exception();
            }
        });
    try
    {
        fg();
    }
    catch (...)
    {
        bg.join();
        throw;
    }
    bg.join();
    if (bgError)
        std::rethrow_exception(bgError);
}

std::uint64_t ThreadExecutor::orderedStream(std::uint64_t n, std::size_t window,
                                            const std::function<void(std::uint64_t, std::size_t)> &work,
                                            const std::function<bool(std::uint64_t, std::size_t)> &finish) const
{
    if (window == 0)
        window = 1;
    std::mutex m;
    std::condition_variable cv;
    std::uint64_t next = 0;      // the next item to start
    std::uint64_t retired = 0;   // items 0 .. retired-1 are finished or dropped: their slots are free
    std::uint64_t finished = 0;  // finish calls made
    bool stopped = false;
    onThreads(threads_,
              [&]
              {
                  std::unique_lock<std::mutex> lock(m);
                  for (;;)
                  {
                      cv.wait(lock, [&] { return stopped || next >= n || next < retired + window; });
                      if (stopped || next >= n)
                          return;
                      const std::uint64_t i = next++;
                      const auto slot = static_cast<std::size_t>(i % window);
                      lock.unlock();
                      try
                      {
                          work(i, slot);
                      }
                      catch (...)
                      {
                          lock.lock();
                          stopped = true;
                          retired = std::max(retired, i + 1);
                          cv.notify_all();
                          throw;
                      }
                      lock.lock();
                      cv.wait(lock, [&] { return retired == i || stopped; });
                      if (!stopped)
                      {
                          ++finished;
                          bool more = true;
                          try
                          {
                              more = finish(i, slot);
                          }
                          catch (...)
                          {
                              stopped = true;
                              cv.notify_all();
                              throw;
                          }
                          if (!more)
                              stopped = true;
                      }
                      retired = std::max(retired, i + 1);
                      cv.notify_all();
                  }
              });
    return finished;
}
}  // namespace bolt
