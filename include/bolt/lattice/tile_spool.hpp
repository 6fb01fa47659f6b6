#pragma once
// Tile results kept out of core: a spooled tile phase appends each tile's result here instead of
// merging it into the in-memory roadmap (SpannerBuilder::setTileSpool), so the phase's memory
// does not grow with the tiles done; the spool is merged in tile order when the last tile is in.
//
// The file that holds them is storage's TileSpoolFile (bolt/storage/tile_spool_file.hpp).
#include <cstdint>

#include "bolt/lattice/tile.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
class TileSpool
{
public:
    virtual ~TileSpool() = default;
    /// Appends the result of the next tile (tiles come in order: a tile out of order or a
    /// malformed result is a broken precondition, std::logic_error). A failed write is an error
    /// naming the file and the field.
    virtual Status append(const TileResult &t) = 0;
    /// Tiles held.
    virtual std::uint64_t size() const = 0;
    /// The i-th tile appended (i < size(), else std::out_of_range), or the error that kept it
    /// from being read back (naming the file and the record).
    virtual Result<TileResult> read(std::uint64_t i) const = 0;
};

}  // namespace bolt
