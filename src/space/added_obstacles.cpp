#include "bolt/space/added_obstacles.hpp"

#include <algorithm>

namespace bolt
{
GridMap withBoxes(const GridMap &map, const std::vector<CellBox> &boxes)
{
    GridMap out = map;
    for (const CellBox &b : boxes)
        for (int y = std::max(0, b.y0); y <= std::min(map.height - 1, b.y1); ++y)
            for (int x = std::max(0, b.x0); x <= std::min(map.width - 1, b.x1); ++x)
                out.obstacle[static_cast<std::size_t>(y) * map.width + x] = 1;
    if (!boxes.empty())
        out.contentHash += "+boxes";
    return out;
}
}  // namespace bolt
