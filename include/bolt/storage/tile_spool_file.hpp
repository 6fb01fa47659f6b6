#pragma once
// The tile spool file: an append-only file, one record per tile in tile order, each with its own
// checksum (format in docs/FORMAT.md, "Tile spool"). A record is complete and verified or it is
// not used: a crash can leave at most a torn last record, and the checkpoint that resumes the
// build says how many records it counts on (the records after those are dropped and their tiles
// checked again). Not HDF5: an HDF5 file that is being appended to when its writer is killed can
// be left unreadable as a whole, while a torn record here loses one tile.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bolt/lattice/tile_spool.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
class TileSpoolFile final : public TileSpool
{
public:
    /// Creates `path` (replacing any file there) for the build `identity` in `dimension` joints.
    static Result<std::unique_ptr<TileSpoolFile>> create(const std::string &path, const std::string &identity,
                                                         std::size_t dimension);
    /// Opens the spool of build `identity`, verifies its first `tiles` records (record i must be
    /// tile i) and drops whatever follows them. Errors name the file and the field: "header",
    /// "identity", "dimension", "record N".
    static Result<std::unique_ptr<TileSpoolFile>> open(const std::string &path, const std::string &identity,
                                                       std::size_t dimension, std::uint64_t tiles);
    ~TileSpoolFile() override;
    TileSpoolFile(const TileSpoolFile &) = delete;
    TileSpoolFile &operator=(const TileSpoolFile &) = delete;

    Status append(const TileResult &t) override;
    std::uint64_t size() const override { return offsets_.size(); }
    Result<TileResult> read(std::uint64_t i) const override;
    /// Every tile appended so far is on disk when this returns (fdatasync; the file is written
    /// with plain write(2) calls, no user-space buffer, so a forked child may call it too).
    Status sync() const;
    const std::string &path() const { return path_; }
    /// Bytes on disk.
    std::uint64_t bytes() const { return end_; }

private:
    TileSpoolFile(std::string path, int fd);
    std::string path_;
    int fd_ = -1;
    std::uint64_t end_ = 0;               ///< file size: the next record starts here
    std::vector<std::uint64_t> offsets_;  ///< where each record starts (8 bytes per tile)
};
}  // namespace bolt
