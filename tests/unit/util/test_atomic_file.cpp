// AtomicFile (util/atomic_file.hpp): nothing appears at the target until commit(), an
// abandoned or failed write leaves no temp file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../test_support.hpp"
#include "bolt/util/atomic_file.hpp"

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
