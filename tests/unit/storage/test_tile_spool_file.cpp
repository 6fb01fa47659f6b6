// The tile spool file (storage/tile_spool_file.hpp): records round-trip bit for bit; a reopened spool
// keeps exactly the records the checkpoint counts and drops a torn tail; a missing, cut,
// damaged, foreign or non-spool file is refused with the file and the field named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_support.hpp"
#include "bolt/storage/tile_spool_file.hpp"
#include "bolt/util/rng.hpp"

using namespace bolt;

namespace
{
TileResult randomTile(std::uint64_t index, Rng &rng)
{
    TileResult t;
    t.tile = index;
    const std::size_t n = rng.below(40);  // empty tiles too
    t.pointsChecked = n + rng.below(10);
    t.motionsChecked = rng.next() % 1000;
    std::uint64_t p = rng.below(100);
    for (std::size_t k = 0; k < n; ++k)
    {
        p += 1 + rng.below(5);
        t.points.push_back(p);
        t.lowerEdges.push_back(static_cast<std::uint32_t>(rng.next()));
    }
    return t;
}

std::vector<TileResult> writeSpool(const std::string &path, std::size_t tiles)
{
    auto s = TileSpoolFile::create(path, "0123456789abcdef", 6);
    EXPECT_TRUE(s.isOk()) << s.status().toString();
    Rng rng(5, 0);
    std::vector<TileResult> all;
    for (std::size_t i = 0; i < tiles; ++i)
    {
        all.push_back(randomTile(i, rng));
        EXPECT_TRUE((*s)->append(all.back()).isOk());
    }
    EXPECT_TRUE((*s)->sync());
    return all;
}

void flipByte(const std::string &path, std::uint64_t at)
{
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    char c = 0;
    f.get(c);
    f.seekp(static_cast<std::streamoff>(at));
    f.put(static_cast<char>(c ^ 0x40));
}
}  // namespace

TEST(TileSpool, RecordsRoundTripAndReopenKeepsTheCountedOnes)
{
    test::TempDir dir;
    const std::string path = dir.file("s.tiles");
    const std::vector<TileResult> all = writeSpool(path, 60);
    const auto full = std::filesystem::file_size(path);
    {
        auto s = TileSpoolFile::open(path, "0123456789abcdef", 6, 60);
        ASSERT_TRUE(s.isOk()) << s.status().toString();
        ASSERT_EQ((*s)->size(), 60u);
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            const TileResult t = *(*s)->read(i);
            EXPECT_EQ(t, all[i]) << "tile " << i;
            EXPECT_EQ(t.pointsChecked, all[i].pointsChecked);
            EXPECT_EQ(t.motionsChecked, all[i].motionsChecked);
        }
        EXPECT_EQ((*s)->bytes(), full);
    }
    // A checkpoint that counts 25 tiles: the rest is dropped, and appending goes on from 25.
    {
        auto s = TileSpoolFile::open(path, "0123456789abcdef", 6, 25);
        ASSERT_TRUE(s.isOk()) << s.status().toString();
        EXPECT_EQ((*s)->size(), 25u);
        EXPECT_LT(std::filesystem::file_size(path), full);
        EXPECT_THROW((*s)->append(all[30]), std::logic_error);  // out of order
        ASSERT_TRUE((*s)->append(all[25]).isOk());
        EXPECT_EQ(*(*s)->read(25), all[25]);
    }
    auto s = TileSpoolFile::open(path, "0123456789abcdef", 6, 26);
    ASSERT_TRUE(s.isOk()) << s.status().toString();
    EXPECT_EQ(*(*s)->read(24), all[24]);
}

TEST(TileSpool, ATornTailIsDroppedButMissingRecordsAreRefused)
{
    test::TempDir dir;
    const std::string path = dir.file("s.tiles");
    writeSpool(path, 10);
    const auto full = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, full - 3);  // the last record torn
    auto tooMany = TileSpoolFile::open(path, "0123456789abcdef", 6, 10);
    ASSERT_FALSE(tooMany.isOk());
    EXPECT_EQ(tooMany.status().file(), path);
    EXPECT_EQ(tooMany.status().field(), "record 9");
    auto counted = TileSpoolFile::open(path, "0123456789abcdef", 6, 9);
    ASSERT_TRUE(counted.isOk()) << counted.status().toString();
    EXPECT_EQ((*counted)->size(), 9u);
}

TEST(TileSpool, DamagedForeignOrOtherFilesAreRefusedNamingTheField)
{
    test::TempDir dir;
    const std::string path = dir.file("s.tiles");
    writeSpool(path, 10);
    const auto full = std::filesystem::file_size(path);
    auto fieldOf = [&](const std::string &identity, std::size_t dim, std::uint64_t tiles)
    {
        auto s = TileSpoolFile::open(path, identity, dim, tiles);
        return s.isOk() ? std::string("ok") : s.status().field();
    };
    EXPECT_EQ(fieldOf("0123456789abcdef", 6, 10), "ok");
    EXPECT_EQ(fieldOf("fedcba9876543210", 6, 10), "identity");
    EXPECT_EQ(fieldOf("0123456789abcdef", 7, 10), "dimension");
    // a byte flipped in the middle: that record, found by its checksum or its header
    flipByte(path, full / 2);
    const std::string f = fieldOf("0123456789abcdef", 6, 10);
    EXPECT_EQ(f.rfind("record ", 0), 0u) << f;
    flipByte(path, full / 2);
    EXPECT_EQ(fieldOf("0123456789abcdef", 6, 10), "ok");
    flipByte(path, 20);  // inside the header
    EXPECT_EQ(fieldOf("0123456789abcdef", 6, 10), "header");
    std::ofstream(path, std::ios::trunc) << "not a spool at all, just some text that is long enough to be read";
    EXPECT_EQ(fieldOf("0123456789abcdef", 6, 0), "header");
    std::filesystem::remove(path);
    EXPECT_EQ(fieldOf("0123456789abcdef", 6, 0), "file");
}
