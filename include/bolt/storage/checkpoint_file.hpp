#pragma once
// Checkpoints (layout in docs/FORMAT.md): a roadmap file (bolt/storage/roadmap_file.hpp) plus a
// /checkpoint group holding the builder state (bolt/spanner/state.hpp SpannerState), the
// insertion order of the edges, and the identity of the build. Any roadmap reader can read a
// checkpoint as the roadmap built so far. Written crash-safely like roadmap files.
#include <cstdint>
#include <string>

#include "bolt/spanner/state.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// The version written. 4: interface records may hold bare sides (interface_flags bits 2 and 3),
/// and interface_points has a row only for the records with a side that keeps its points (at 6
/// joints in the quality phase, 0.05 % of them). 3: the state hash is XXH3-64 (FNV-1a 64 in 2,
/// byte at a time: 7 s of the 10 s write of a 6.5 GB checkpoint). 2 added
/// /checkpoint@spooled_tiles. Versions 2 to 4 are read; format 1 checkpoints are refused: start
/// them over.
constexpr int kCheckpointFormatVersion = 4;
/// The oldest version read.
constexpr int kCheckpointOldestReadVersion = 2;

/// What a checkpoint says about itself (attributes of /checkpoint).
struct CheckpointInfo
{
    std::string buildHash;          ///< identity of the build: a checkpoint only resumes the same build
    std::string phase;              ///< "tiles", "sampling" or "done"
    std::uint64_t writes = 0;       ///< checkpoints this build has written, this one included
    double writtenAt = 0;           ///< Unix time of this write
    std::uint64_t maxFailures = 0;  ///< M, for progress displays
    std::uint64_t coverageFailures = 0;
};

struct Checkpoint
{
    RoadmapFile file;  ///< the roadmap, edges added in their insertion order
    CheckpointInfo info;
    SpannerState state;
};

/// The phase a state is in ("tiles", "sampling", "done").
std::string checkpointPhase(const SpannerState &s);

/// Writes roadmap + state crash-safely; the previous file at `path` stays valid until the final
/// rename. Errors name the file and the field that failed (a full disk shows as a failed write).
Status writeCheckpointFile(const std::string &path, const Roadmap &g, const RoadmapMetadata &meta,
                           const CheckpointInfo &info, const SpannerState &state);

/// Reads and verifies everything (content hash of the roadmap, state hash of the rest, shapes,
/// ranges, format versions). Errors name the file and the dataset or attribute.
Result<Checkpoint> readCheckpointFile(const std::string &path);

/// Attributes only (fast, for `bolt status`): nothing large is read from the file and nothing is
/// verified. When the checkpoint log OUT.log follows it, the summary is of its last record (the
/// log is read and its records verified).
struct CheckpointSummary
{
    RoadmapMetadata meta;
    std::uint64_t vertices = 0, edges = 0;
    bool hasCheckpoint = false;  ///< false: a roadmap file without /checkpoint
    int formatVersion = 0;       ///< /checkpoint@format_version
    CheckpointInfo info;
    BuildStats stats;
    std::uint64_t spooledTiles = 0;  ///< SpannerState::spooledTiles (in FILE.tiles, not /roadmap)
    std::uint64_t logRecords = 0;    ///< incremental checkpoints in FILE.log after the file's own
};
Result<CheckpointSummary> readCheckpointSummary(const std::string &path);
}  // namespace bolt
