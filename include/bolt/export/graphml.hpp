#pragma once
// GraphML export of a stored roadmap (layout in docs/FORMAT.md, "GraphML export"), for graph
// tools such as networkx, Gephi or igraph. Written by hand rather than with Boost's
// write_graphml, which prints doubles with 6 significant digits: every coordinate and weight
// here is the shortest decimal that parses back to the same double (std::to_chars), so a
// reader gets the HDF5 file's values bit for bit.
#include <string>

#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Writes `rf` to `path` crash-safely (temp file, fsync, rename; util/atomic_file.hpp).
/// Node ids are the vertex ids ("0" ... "N-1"); each edge appears once, u < v, with its L1
/// weight. Errors name `path` and the field "file".
Status writeGraphml(const std::string &path, const RoadmapFile &rf);
}  // namespace bolt
