#pragma once
// Small fixtures shared by the unit tests: maps written from ASCII art, temp folders.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bolt/space/map_space.hpp"

namespace bolt::test
{
/// A temp folder removed at the end of the test.
struct TempDir
{
    std::filesystem::path path;
    TempDir()
    {
        path = std::filesystem::temp_directory_path() /
               ("bolt-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string &name) const { return (path / name).string(); }
    static int &counter()
    {
        static int c = 0;
        return c;
    }
};

/// '#' = obstacle, anything else free; rows top to bottom.
inline std::shared_ptr<const GridMap> mapFromArt(const std::vector<std::string> &rows)
{
    auto m = std::make_shared<GridMap>();
    m->height = static_cast<int>(rows.size());
    m->width = static_cast<int>(rows[0].size());
    m->obstacle.assign(static_cast<std::size_t>(m->width * m->height), 0);
    for (int y = 0; y < m->height; ++y)
        for (int x = 0; x < m->width; ++x)
            m->obstacle[static_cast<std::size_t>(y * m->width + x)] = rows[y][x] == '#';
    return m;
}

inline std::string writeFile(const std::string &path, const std::string &bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

inline std::string paperMap(int level)
{
    return std::string(BOLT_SOURCE_DIR) + "/robots/maps/paper/level" + std::to_string(level) + ".ppm";
}
}  // namespace bolt::test
