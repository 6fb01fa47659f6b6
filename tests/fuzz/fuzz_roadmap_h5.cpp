// Fuzz target: roadmap files and composite roadmap files (HDF5; bolt/storage/roadmap_file.hpp).
// HDF5 sees only bytes that match the file guard (docs/FORMAT.md, "File guard"). The first byte
// picks the reader, the rest is the file.
#include "bolt/storage/roadmap_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::string path = bolt_fuzz::writeInput(data + 1, size - 1, "roadmap.h5");
    if (data[0] % 2 == 0)
    {
        auto r = bolt::readRoadmapFile(path);
        if (!r)
            bolt_fuzz::checkRefusal(r.status(), path);
    }
    else
    {
        auto r = bolt::readCompositeRoadmapFile(path);
        if (!r)
            bolt_fuzz::checkRefusal(r.status(), path);
    }
    return 0;
}
