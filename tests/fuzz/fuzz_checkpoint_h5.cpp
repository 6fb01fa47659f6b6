// Fuzz target: checkpoint files (HDF5; bolt/storage/checkpoint_file.hpp), both the full reader
// (bolt build's resume) and the summary (bolt status). The first byte picks the reader.
#include "bolt/storage/checkpoint_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::string path = bolt_fuzz::writeInput(data + 1, size - 1, "checkpoint.h5");
    if (data[0] % 2 == 0)
    {
        auto c = bolt::readCheckpointFile(path);
        if (!c)
            bolt_fuzz::checkRefusal(c.status(), path);
    }
    else
    {
        auto c = bolt::readCheckpointSummary(path);
        if (!c)
            bolt_fuzz::checkRefusal(c.status(), path);
    }
    return 0;
}
