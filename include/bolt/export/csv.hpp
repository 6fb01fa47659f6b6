#pragma once
// CSV export of a stored roadmap (layout in docs/FORMAT.md, "CSV export"): two files with a
// header row, PREFIX.vertices.csv (id, type, one column per configuration coordinate) and
// PREFIX.edges.csv (u, v, weight; each undirected edge once, u < v, sorted). Numbers are the
// shortest decimals that parse back to the same doubles (std::to_chars).
#include <string>
#include <utility>

#include "bolt/storage/roadmap_file.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// The two file names for an --out value: a trailing ".csv" is dropped, then
/// ".vertices.csv" and ".edges.csv" are appended ("out/r" and "out/r.csv" -> "out/r.vertices.csv").
std::pair<std::string, std::string> csvPaths(const std::string &out);

/// Writes both files crash-safely: both temp files are written and fsynced before either is
/// renamed, so a failed write leaves neither new file and the old ones untouched (only a
/// failure of the second rename could leave a new vertices file next to an old edges file).
/// Errors name the file and the field "file".
Status writeCsv(const std::string &out, const RoadmapFile &rf);
}  // namespace bolt
