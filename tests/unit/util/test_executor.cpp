// The executors' contracts (bolt/util/executor.hpp): every item once, overlap's foreground on
// the calling thread, and both halves finished on return, for the serial, the TBB and the
// std::thread executor; the ordered stream's order, window and stop.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bolt/parallel/tbb_executor.hpp"
#include "bolt/parallel/thread_executor.hpp"
#include "bolt/util/executor.hpp"

namespace bolt
{
namespace
{
void expectOverlapContract(const Executor &ex)
{
    const std::size_t n = 5000;
    std::vector<std::atomic<int>> hits(n);
    std::thread::id fgThread;
    std::atomic<bool> fgDone{false};
    ex.overlap(
        [&]
        {
            fgThread = std::this_thread::get_id();
            fgDone = true;
        },
        n, [&](std::size_t i) { ++hits[i]; });
    EXPECT_TRUE(fgDone);
    EXPECT_EQ(fgThread, std::this_thread::get_id());
    for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(hits[i].load(), 1) << i;
}

TEST(Executor, OverlapRunsTheForegroundHereAndEveryItemOnce)
{
    expectOverlapContract(SerialExecutor());
    expectOverlapContract(TbbExecutor(2));
    expectOverlapContract(TbbExecutor(1));
    expectOverlapContract(ThreadExecutor(3));
    expectOverlapContract(ThreadExecutor(1));
}

/// The ordered stream: finish sees items 0, 1, ... in order on one thread at a time, no two
/// live items share a slot, at most `window` are live, and a false from finish stops it.
void expectOrderedStreamContract(const Executor &ex)
{
    const std::uint64_t n = 3000;
    const std::size_t window = 7;
    std::vector<std::atomic<std::int64_t>> slotOwner(window);
    for (auto &o : slotOwner)
        o = -1;
    std::atomic<int> live{0}, maxLive{0}, clash{0};
    std::vector<std::uint64_t> order;
    std::atomic<int> inFinish{0};
    auto work = [&](std::uint64_t i, std::size_t slot)
    {
        const int l = ++live;
        int m = maxLive.load();
        while (l > m && !maxLive.compare_exchange_weak(m, l))
        {
        }
        std::int64_t expected = -1;
        if (slot != i % window || !slotOwner[slot].compare_exchange_strong(expected, static_cast<std::int64_t>(i)))
            ++clash;
    };
    auto finish = [&](std::uint64_t i, std::size_t slot)
    {
        if (++inFinish != 1)
            ++clash;
        order.push_back(i);
        slotOwner[slot] = -1;
        --live;
        --inFinish;
        return true;
    };
    EXPECT_EQ(ex.orderedStream(n, window, work, finish), n);
    EXPECT_EQ(clash.load(), 0);
    EXPECT_LE(maxLive.load(), static_cast<int>(window));
    ASSERT_EQ(order.size(), n);
    for (std::uint64_t i = 0; i < n; ++i)
        ASSERT_EQ(order[i], i);
    // Stop after item 100: no further finish call.
    order.clear();
    EXPECT_EQ(ex.orderedStream(
                  n, window, [](std::uint64_t, std::size_t) {},
                  [&](std::uint64_t i, std::size_t)
                  {
                      order.push_back(i);
                      return i < 100;
                  }),
              101u);
    EXPECT_EQ(order.size(), 101u);
}

TEST(Executor, OrderedStreamKeepsOrderWindowAndStop)
{
    expectOrderedStreamContract(SerialExecutor());
    expectOrderedStreamContract(TbbExecutor(2));
    expectOrderedStreamContract(ThreadExecutor(4));
    expectOrderedStreamContract(ThreadExecutor(1));
}

TEST(Executor, ThreadExecutorRunsEveryItemOnceAndPassesErrorsOn)
{
    ThreadExecutor ex(3);
    EXPECT_EQ(ex.concurrency(), 3u);
    std::vector<std::atomic<int>> hits(10000);
    ex.parallelFor(hits.size(), [&](std::size_t i) { ++hits[i]; });
    for (const auto &h : hits)
        ASSERT_EQ(h.load(), 1);
    EXPECT_THROW(ex.parallelFor(100,
                                [](std::size_t i)
                                {
                                    if (i == 42)
                                        throw std::runtime_error("item 42");
                                }),
                 std::runtime_error);
    EXPECT_THROW(ThreadExecutor(-1), std::invalid_argument);
}

TEST(Executor, OverlapRunsTheItemsWhileTheForegroundWaits)
{
    // The foreground waits (bounded) for the background to make progress: it can only see any
    // when the items run on another thread at the same time.
    TbbExecutor ex(2);
    std::atomic<std::size_t> done{0};
    bool sawProgress = false;
    ex.overlap(
        [&]
        {
            for (int spin = 0; spin < 2000 && done.load() == 0; ++spin)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            sawProgress = done.load() > 0;
        },
        64, [&](std::size_t) { ++done; });
    EXPECT_TRUE(sawProgress);
    EXPECT_EQ(done.load(), 64u);
}

TEST(Executor, OverlapJoinsTheItemsBeforeAForegroundErrorLeaves)
{
    TbbExecutor ex(2);
    std::atomic<std::size_t> done{0};
    EXPECT_THROW(ex.overlap([] { throw std::runtime_error("stop"); }, 2000,
                            [&](std::size_t)
                            {
                                std::this_thread::sleep_for(std::chrono::microseconds(50));
                                ++done;
                            }),
                 std::runtime_error);
    EXPECT_EQ(done.load(), 2000u);  // nothing still running against the caller's buffers
}
}  // namespace
}  // namespace bolt
