#pragma once
// The file guard of Bolt's HDF5 files (roadmaps, composite roadmaps, checkpoints). HDF5 itself
// does not survive hostile bytes (a damaged file can crash or hang the library), so no reader
// hands HDF5 a file it has not verified first. Every such file is created with a 512-byte HDF5
// user block (which HDF5 and h5py skip) whose first 40 bytes are the guard: a magic, the guard
// version, the file's length and the XXH3-64 hash of every byte after the user block, and the
// hash of those fields. A reader checks length and hash over the raw bytes before HDF5 opens the
// file. Layout in docs/FORMAT.md, "File guard".
//
// What that protects: a file damaged in any way after Bolt wrote it (truncated, bit flips, a
// torn copy, bytes appended, edited with h5py and saved), and a file that Bolt did not write.
// What it does not: a file crafted to carry a valid guard over hostile HDF5 structures (whoever
// can write the guard can also write a file that crashes HDF5); only open files you trust.
#include <cstdint>
#include <string>

#include "bolt/util/status.hpp"

namespace bolt
{
/// Bytes of the HDF5 user block that holds the guard (a power of two, at least 512, as HDF5
/// requires).
constexpr std::uint64_t kFileGuardBlock = 512;

/// Writes the guard into the user block of `path`, an HDF5 file created with a user block of
/// kFileGuardBlock bytes and closed. Also the way to accept a file edited on purpose outside
/// Bolt (tools/h5seal.py does the same from Python). Errors name the file and "file_guard".
Status sealFile(const std::string &path);

/// Checks the guard of `path` over its raw bytes. Errors name the file and "file" (missing, not
/// a Bolt HDF5 file) or "file_guard" (no guard, wrong length, bytes that do not match it).
Status checkFileGuard(const std::string &path);
}  // namespace bolt
