#pragma once
// Crash-safe file output (STYLE.md 6): the bytes go to a temp file `.NAME.tmp.PID` in the
// target's folder; finish() flushes, closes and fsyncs it, commit() renames it over the target
// and fsyncs the folder. An AtomicFile destroyed before commit() removes its temp file, so a
// failed or interrupted write leaves no partial output and the previous target untouched.
// Several files that belong together (the CSV export's pair) are all finished before the first
// is committed, so only the renames remain once any target changes.
//
// Not thread-safe; one object per output file.
#include <fstream>
#include <string>

#include "bolt/util/status.hpp"

namespace bolt
{
// The crash-safe write protocol, shared by AtomicFile and the writers that create their file by
// path themselves (HDF5 in bolt/storage, PNG in bolt/render).

/// The temp file of this process's write of `target`: `.NAME.tmp.PID` in the same folder.
std::string tempFileFor(const std::string &target);
/// fsyncs `tmp`, renames it over `target` and fsyncs the folder; on failure `tmp` is removed and
/// `target` is untouched. Errors name `target` and the field "file".
Status commitTempFile(const std::string &tmp, const std::string &target);
/// fsync of a file or a folder; false when it cannot be opened or synced.
bool fsyncPath(const std::string &path, bool directory);
/// Removes the temp files of `target` left by writers that died (kill -9 during a write);
/// a live process's temp file is left alone.
void removeStaleTempFiles(const std::string &target);

class AtomicFile
{
public:
    /// Opens the temp file (binary). Check status() before writing.
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    /// Ok while the temp file is open and every write so far succeeded; otherwise names the
    /// target path and the field "file".
    Status status() const;
    std::ostream &stream() { return out_; }
    const std::string &path() const { return path_; }

    /// Flushes, closes and fsyncs the temp file; fails when any write failed (disk full).
    Status finish();
    /// finish() if not done yet, then renames the temp file over the target.
    Status commit();

private:
    Status fail(const std::string &message);
    std::string path_, tmp_;
    std::string error_;  ///< why the write failed (the temp file is then gone)
    std::ofstream out_;
    bool opened_ = false, finished_ = false, committed_ = false;
};
}  // namespace bolt
