#pragma once
// Occupancy maps read from Netpbm images (PGM P2/P5, PPM P3/P6). A pixel is an obstacle when
// its brightness (the mean of R, G and B for PPM) is below half of the image's maxval.
// Pixel (x, y) is column x, row y counted from the top of the image; it is the unit cell
// centred on the point (x, y) of the c-space.
#include <cstdint>
#include <string>
#include <vector>

#include "bolt/util/status.hpp"

namespace bolt
{
struct GridMap
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> obstacle;  ///< row-major, width * height, 1 = obstacle
    std::string path;                    ///< where it was read from
    std::string contentHash;             ///< FNV-1a of the file bytes

    bool isObstacle(int x, int y) const
    {
        return x >= 0 && y >= 0 && x < width && y < height && obstacle[static_cast<std::size_t>(y) * width + x] != 0;
    }
};

/// Reads a PGM/PPM file; errors name the file and the header field or the pixel data.
Result<GridMap> loadGridMap(const std::string &path);
}  // namespace bolt
