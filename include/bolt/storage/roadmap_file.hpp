#pragma once
// The roadmap file (HDF5; layout in docs/FORMAT.md). The only module that includes HDF5.
// Writes are crash-safe: a temp file in the same folder, flushed and fsynced, renamed over the
// target, then the folder is fsynced; a failed write leaves no file behind and the previous
// file untouched.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
constexpr int kRoadmapFormatVersion = 1;

struct RoadmapMetadata
{
    std::string algorithm;  ///< "bolt" or "spars2"
    std::string spaceKind;  ///< "map"
    double delta = 0, denseDelta = 0, stretch = 0, latticeStep = 0;
    std::uint64_t seed = 0;
    std::string jobHash;  ///< FNV-1a of the job file bytes
    std::string jobText;  ///< the job file itself, for reproducibility
    std::string mapHash;
    std::string buildStatus;
    std::uint64_t samples = 0;
    double buildSeconds = 0;
    std::map<std::string, std::string> extra;  ///< free-form string attributes (/metadata)
    /// Names of the configuration columns (/roadmap/joint_names): planning joints in column
    /// order for arms, "x", "y", "z" for maps. Empty: not written (older files have none).
    std::vector<std::string> jointNames;
    std::string robotModel;      ///< URDF path the roadmap was built for (arms; /roadmap@robot_model)
    std::string robotModelHash;  ///< FNV-1a of its URDF, SRDF and scene bytes (/roadmap@robot_model_hash)
    /// Bounds of the c-space, one value per column (/roadmap/lower, /roadmap/upper): the map's
    /// box or the joint limits, as the build's CSpace had them. Both empty: not written (files
    /// written before them have none); otherwise both must have d values, lower <= upper.
    std::vector<double> lower, upper;
};

struct RoadmapFile
{
    Roadmap roadmap{1};
    RoadmapMetadata meta;
    std::string contentHash;  ///< as stored (verified on read)
    int formatVersion = 0;
};

/// FNV-1a over dimension, vertices, types, edges and weights (little-endian as stored).
std::string roadmapContentHash(const Roadmap &g);

Status writeRoadmapFile(const std::string &path, const Roadmap &g, const RoadmapMetadata &meta);
/// Errors name the file and the dataset or attribute that is missing or wrong.
Result<RoadmapFile> readRoadmapFile(const std::string &path);

/// A composite roadmap (docs/FORMAT.md "Composite roadmap file"): the roadmaps of a robot's
/// parts (one per arm, each over some of its planning joints and built with the other arms'
/// links left out), searched as their product (spanner/composite.hpp). One file a query loads.
struct CompositeRoadmapFile
{
    /// The robot's planning joints in the composite's column order (/composite/joint_names).
    std::vector<std::string> jointNames;
    /// The parts (/composite/part_K); each part's meta.jointNames is a subset of jointNames.
    std::vector<RoadmapFile> parts;
    /// columns[k][i]: the composite column of part k's column i (from the joint names).
    std::vector<std::vector<std::size_t>> columns;
    /// /composite attributes: robot_model, robot_model_hash; /metadata: job_yaml.
    RoadmapMetadata meta;
    std::string contentHash;  ///< FNV-1a over the joint names and the parts' content hashes
    int formatVersion = 0;
};

/// True when the file has a /composite group (an HDF5 file that cannot be opened: false).
bool isCompositeRoadmapFile(const std::string &path);
/// Writes a composite of `parts` (each with joint names; together they must name every one of
/// `jointNames` exactly once). meta: robotModel, robotModelHash, jobText are stored. Crash-safe
/// like writeRoadmapFile. Errors name the part and the field.
Status writeCompositeRoadmapFile(const std::string &path, const std::vector<std::string> &jointNames,
                                 const std::vector<const RoadmapFile *> &parts, const RoadmapMetadata &meta);
/// Errors name the file and the dataset or attribute (/composite/part_K/roadmap/... in a part).
Result<CompositeRoadmapFile> readCompositeRoadmapFile(const std::string &path);
/// The content hash of a composite: FNV-1a over the joint names and the parts' content hashes.
std::string compositeContentHash(const std::vector<std::string> &jointNames,
                                 const std::vector<std::string> &partHashes);

/// Removes the temp file of a write in progress, if any: async-signal-safe, for a handler that
/// exits at once (the target file is never touched before the final rename).
void removePendingTempFile() noexcept;
}  // namespace bolt
