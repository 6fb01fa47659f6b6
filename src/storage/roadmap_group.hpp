#pragma once
// Private to the storage module: the /roadmap group, written and read inside an open file, so
// that roadmap files and checkpoints (a roadmap file with a /checkpoint group) share it.
#include <string>
#include <vector>

#include <hdf5.h>

#include "bolt/graph/roadmap.hpp"
#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt::h5
{
/// The content hash of g (roadmapContentHash), its edges hashed one vertex at a time.
std::string contentHash(const Roadmap &g);

/// Writes /roadmap and /metadata, the edges streamed in blocks (no copy of them all). `file`
/// may be a group: the two groups are created inside it, and errors name the fields under
/// `root` (the group's path, "" for the file's root).
Status writeRoadmapGroup(hid_t file, const Roadmap &g, const RoadmapMetadata &meta, const std::string &root = "");

/// /roadmap as stored, checked for shape and range but not yet turned into a Roadmap.
struct RawRoadmap
{
    std::size_t dimension = 0;
    std::vector<std::uint8_t> continuous;  ///< /roadmap/continuous: empty or one flag per column
    std::vector<double> states;
    std::vector<std::uint8_t> types;
    std::vector<std::uint64_t> edges;  ///< [E, 2] row-major, as stored (u < v, sorted)
    std::vector<double> weights;       ///< [E] as stored (checked against the states)
    RoadmapMetadata meta;
    std::string contentHash;
    int formatVersion = 0;
    std::size_t numVertices() const { return types.size(); }
    std::size_t numEdges() const { return edges.size() / 2; }
};
/// Errors name `path` and the dataset or attribute (under `root`, the path of the group `file`
/// stands for, "" for the file's root).
Result<RawRoadmap> readRoadmapGroup(hid_t file, const std::string &path, const std::string &root = "");

/// Builds the roadmap, adding the edges in the given order of rows (empty: file order), and
/// checks the stored content hash.
/// readRoadmapGroup then makeRoadmap (file order): the roadmap file in the group `loc`.
Result<RoadmapFile> readRoadmapAt(hid_t loc, const std::string &path, const std::string &root);

Result<Roadmap> makeRoadmap(const RawRoadmap &raw, const std::string &path, const std::vector<std::uint64_t> &rowOrder,
                            const std::string &root = "");
}  // namespace bolt::h5
