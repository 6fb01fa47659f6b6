#pragma once
// Obstacles added to a map after its roadmap was built (bolt query --obstacles; the planner's
// repair tests and benchmark): axis-aligned boxes of map cells. File format: docs/FORMAT.md,
// "Added obstacles".
#include <vector>

#include "bolt/space/grid_map.hpp"

namespace bolt
{
/// Cells x0..x1 (columns) by y0..y1 (rows from the top), both ends included.
struct CellBox
{
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// A copy of `map` with every cell of every box marked as an obstacle (parts outside the map are
/// ignored). Its path is kept; its contentHash gets the suffix "+boxes".
GridMap withBoxes(const GridMap &map, const std::vector<CellBox> &boxes);
}  // namespace bolt
