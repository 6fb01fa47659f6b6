#pragma once
// Small fixtures shared by the unit and robot tests: maps written from ASCII art, temp folders.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <stdlib.h>

#include "bolt/space/map_space.hpp"
#include "bolt/util/l1.hpp"

namespace bolt::test
{
/// A box space with a validity function; motions checked every `step` (L-infinity, the shorter
/// way round on circle columns: `wraps` as for CSpace).
class FnSpace : public CSpace
{
public:
    FnSpace(std::vector<double> lo, std::vector<double> hi, std::function<bool(const double *)> valid,
            double step = 0.02, std::vector<std::uint8_t> wraps = {})
        : CSpace(std::move(lo), std::move(hi), std::move(wraps)), valid_(std::move(valid)), step_(step)
    {
    }
    bool isValid(const double *q) const override { return inBounds(q) && valid_(q); }
    bool checkMotion(const double *a, const double *b) const override
    {
        double m = 0;
        for (std::size_t i = 0; i < dimension(); ++i)
            m = std::max(m, std::abs(l1Step(a[i], b[i], metric().wraps(i))));
        const int n = std::max(1, static_cast<int>(std::ceil(m / step_)));
        std::vector<double> q(dimension());
        for (int k = 0; k <= n; ++k)
        {
            interpolate(a, b, static_cast<double>(k) / n, q.data());
            if (!isValid(q.data()))
                return false;
        }
        return true;
    }

private:
    std::function<bool(const double *)> valid_;
    double step_;
};

/// A new, empty temp folder, removed at the end of the test. mkdtemp makes the name unique:
/// a name built from the pid and a counter was once reused by a later test process that got the
/// same pid, which then found the files a killed test had left in "its" folder.
struct TempDir
{
    std::filesystem::path path;
    TempDir()
    {
        std::string name = (std::filesystem::temp_directory_path() / "bolt-test-XXXXXX").string();
        if (!::mkdtemp(name.data()))
            throw std::runtime_error("TempDir: mkdtemp failed for " + name);
        path = name;
    }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;
    ~TempDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string &name) const { return (path / name).string(); }
    /// Writes `content` to NAME (parent folders made) and returns its path.
    std::string file(const std::string &name, const std::string &content) const
    {
        const std::filesystem::path p = path / name;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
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
