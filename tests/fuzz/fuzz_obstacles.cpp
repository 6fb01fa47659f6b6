// Fuzz target: added-obstacle files of `bolt query --obstacles` (YAML boxes of cells;
// src/run/internal/query_files.hpp), on a 64 x 48 map.
#include "fuzz_support.hpp"
#include "internal/query_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const bolt::GridMap map = []
    {
        bolt::GridMap m;
        m.width = 64;
        m.height = 48;
        m.obstacle.assign(static_cast<std::size_t>(m.width * m.height), 0);
        return m;
    }();
    const std::string path = bolt_fuzz::writeInput(data, size, "obstacles.yaml");
    auto boxes = bolt::detail::loadObstacleFile(path, map);
    if (!boxes)
        bolt_fuzz::checkRefusal(boxes.status(), path);
    return 0;
}
