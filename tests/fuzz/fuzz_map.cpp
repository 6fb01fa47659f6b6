// Fuzz target: PGM/PPM maps (bolt/space/grid_map.hpp loadGridMap).
#include "bolt/space/grid_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = bolt_fuzz::writeInput(data, size, "map.pgm");
    auto map = bolt::loadGridMap(path);
    if (!map)
        bolt_fuzz::checkRefusal(map.status(), path);
    return 0;
}
