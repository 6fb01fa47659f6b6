// The executors' contracts (bolt/util/executor.hpp): every item once, overlap's foreground on
// the calling thread, and both halves finished on return, for the serial and the TBB executor.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bolt/parallel/tbb_executor.hpp"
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
