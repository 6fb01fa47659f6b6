// Fuzz target: tile spool files (bolt/storage/tile_spool_file.hpp). The build identity and the
// dimension are taken from the input's own header (docs/FORMAT.md, "Tile spool"), so that inputs
// get past them; the last byte says how many records the checkpoint counts on. Every record
// kept is then read back.
#include <cstring>

#include "bolt/storage/tile_spool_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    std::string identity = "0123456789abcdef";
    std::uint32_t dim = 6;
    if (size >= 48)
    {
        std::memcpy(&dim, data + 12, 4);
        identity.assign(reinterpret_cast<const char *>(data + 16), 32);
        identity.resize(identity.find('\0') == std::string::npos ? 32 : identity.find('\0'));
    }
    const std::uint64_t tiles = data[size - 1] % 64;
    const std::string path = bolt_fuzz::writeInput(data, size - 1, "spool.tiles");
    auto spool = bolt::TileSpoolFile::open(path, identity, dim, tiles);
    if (!spool)
    {
        bolt_fuzz::checkRefusal(spool.status(), path);
        return 0;
    }
    for (std::uint64_t i = 0; i < (*spool)->size(); ++i)
    {
        auto t = (*spool)->read(i);
        if (!t)
            bolt_fuzz::checkRefusal(t.status(), path);
    }
    return 0;
}
