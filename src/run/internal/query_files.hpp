#pragma once
// The input files of `bolt query`: query batches and added box obstacles (docs/FORMAT.md, "Query
// files" and "Added obstacles"). Errors name the file and the field (line, box, key); a reader
// never throws, whatever the bytes (tests/fuzz).
#include <string>
#include <vector>

#include "bolt/space/added_obstacles.hpp"
#include "bolt/space/grid_map.hpp"
#include "bolt/util/status.hpp"

namespace bolt::detail
{
/// Comma-separated coordinates, `dim` of them, each finite; errors name `file` and `field`.
Result<std::vector<double>> parseState(const std::string &text, std::size_t dim, const std::string &file,
                                       const std::string &field);

/// docs/FORMAT.md "Added obstacles": boxes of cells of `map`.
Result<std::vector<CellBox>> loadObstacleFile(const std::string &path, const GridMap &map);

struct Query
{
    std::vector<std::vector<double>> waypoints;  ///< start, via..., goal
    std::vector<std::string> names;              ///< for errors: "--from", "--via", "line 3: start", ...
    std::string file;                            ///< the batch file, or empty
};

/// docs/FORMAT.md "Query files": one query a line, states of `dim` coordinates.
Result<std::vector<Query>> loadQueryFile(const std::string &path, std::size_t dim);
}  // namespace bolt::detail
