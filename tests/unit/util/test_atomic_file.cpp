// AtomicFile (util/atomic_file.hpp): nothing appears at the target until commit(), an
// abandoned or failed write leaves no temp file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../test_support.hpp"
#include "bolt/util/atomic_file.hpp"
#include "bolt/util/file_lock.hpp"

#include <sys/wait.h>
#include <unistd.h>

using namespace bolt;

namespace
{
std::string bytesOf(const std::string &p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(AtomicFile, NothingAppearsUntilCommitAndAnAbandonedFileLeavesNoTrace)
{
    bolt::test::TempDir dir;
    const std::string path = dir.file("a.txt");
    {
        AtomicFile f(path);
        ASSERT_TRUE(f.status().isOk());
        f.stream() << "partial";
        ASSERT_TRUE(f.finish().isOk());
        EXPECT_FALSE(std::filesystem::exists(path));
    }  // destroyed before commit: as if the process had failed mid-way
    EXPECT_TRUE(std::filesystem::is_empty(dir.path));
    AtomicFile g(path);
    g.stream() << "done";
    ASSERT_TRUE(g.commit().isOk());
    EXPECT_EQ(bytesOf(path), "done");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), std::filesystem::directory_iterator()), 1);
    AtomicFile h(dir.file("missing/a.txt"));
    EXPECT_FALSE(h.status().isOk());
    EXPECT_FALSE(h.commit().isOk());
}

TEST(OutputLock, OneHolderAtATimeAndTheRefusalNamesIt)
{
    bolt::test::TempDir dir;
    const std::string target = dir.file("out.h5");
    auto first = bolt::OutputLock::acquire(target, "bolt build job-a.yaml");
    ASSERT_TRUE(first.isOk()) << first.status().toString();
    EXPECT_TRUE(std::filesystem::exists(bolt::OutputLock::lockFileFor(target)));
    EXPECT_FALSE(std::filesystem::exists(target));  // the lock never creates the target
    auto second = bolt::OutputLock::acquire(target, "bolt build job-b.yaml");
    ASSERT_FALSE(second.isOk());
    EXPECT_EQ(second.status().file(), target);
    EXPECT_EQ(second.status().field(), "--out");
    EXPECT_NE(second.status().message().find("pid " + std::to_string(::getpid())), std::string::npos)
        << second.status().message();
    EXPECT_NE(second.status().message().find("job-a.yaml"), std::string::npos) << second.status().message();
    // Another target is not affected.
    EXPECT_TRUE(bolt::OutputLock::acquire(dir.file("other.h5"), "x").isOk());
    // Released with its holder: the next writer gets it.
    {
        auto gone = std::move(*first);
    }
    auto third = bolt::OutputLock::acquire(target, "bolt build job-c.yaml");
    EXPECT_TRUE(third.isOk()) << third.status().toString();
    // A forked child that closes its copy does not release the parent's lock.
    const pid_t child = ::fork();
    if (child == 0)
    {
        third->closeInChild();
        ::_exit(0);
    }
    ASSERT_GT(child, 0);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_FALSE(bolt::OutputLock::acquire(target, "after the child").isOk());
    // A folder that does not exist: a one-line error naming the target.
    auto nowhere = bolt::OutputLock::acquire(dir.file("missing/out.h5"), "x");
    ASSERT_FALSE(nowhere.isOk());
    EXPECT_EQ(nowhere.status().file(), dir.file("missing/out.h5"));
}
