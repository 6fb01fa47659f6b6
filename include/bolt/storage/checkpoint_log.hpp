#pragma once
// The checkpoint log (docs/FORMAT.md, "Checkpoint log"): incremental checkpoints beside a full
// one. OUT.log belongs to the checkpoint OUT that its header names (the build and that
// checkpoint's write number); each record is one incremental checkpoint, a SpannerDelta from the
// record before it (the first from the checkpoint), with its own checksum. A build appends a
// record instead of rewriting OUT when little has changed, and folds the log into a new OUT now
// and then (bolt/checkpoint/checkpointed_build.hpp). Resuming reads OUT, then replays the log's
// records in order.
//
// Crash safety: records are appended with write(2) and flushed with fdatasync before the build
// counts them, so a crash can leave at most one torn record, the last; it is dropped on reading
// (with the bytes it took) and the build resumes from the record before it. A log whose header
// names another checkpoint than OUT is stale (the process died between writing a new OUT and
// starting its log) and is not used. A damaged record followed by others is an error.
#include <cstdint>
#include <memory>
#include <string>

#include "bolt/spanner/state.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// Where the log of the checkpoint `out` lives.
std::string checkpointLogPath(const std::string &out);

/// The record layout written. 2: an interface record's flags may mark a side bare (bits 2 and 3,
/// as the checkpoint's interface_flags from format 4), and its points follow only when a side
/// keeps them. Version 1 logs are read, and appended to in their own layout.
constexpr std::uint32_t kCheckpointLogVersion = 2;

struct CheckpointLogHeader
{
    std::string identity;              ///< the build (CheckpointInfo::buildHash; at most 32 bytes)
    std::uint32_t dimension = 0;       ///< joints
    std::uint64_t snapshotWrites = 0;  ///< CheckpointInfo::writes of the checkpoint the log follows
    double snapshotWrittenAt = 0;      ///< and its CheckpointInfo::writtenAt
    /// The layout of its records: a new log is written in the current one; open() gives the
    /// file's (1 or 2), which records appended to it then keep.
    std::uint32_t version = kCheckpointLogVersion;

    /// Whether the log follows the checkpoint of `build` written as `writes` at `writtenAt` (else
    /// it is stale: it follows another checkpoint of that file).
    bool follows(const std::string &build, std::uint64_t writes, double writtenAt) const
    {
        return identity == build && snapshotWrites == writes && snapshotWrittenAt == writtenAt;
    }
};

/// One incremental checkpoint.
struct CheckpointLogRecord
{
    std::uint64_t writes = 0;  ///< the build's checkpoints, this one included
    double writtenAt = 0;      ///< Unix time
    std::string phase;         ///< "tiles", "sampling" or "done"
    std::string status;        ///< the build status written (e.g. "in progress", "interrupted")
    SpannerDelta delta;
};

class CheckpointLog
{
public:
    /// A new log with no records at `path`, replacing any log there crash-safely (a temp file
    /// renamed over it). Errors name the file and the field.
    static Result<std::unique_ptr<CheckpointLog>> create(const std::string &path, const CheckpointLogHeader &header);
    /// Opens a log to read its records (next) and then append to it. Errors name the file and
    /// "header".
    static Result<std::unique_ptr<CheckpointLog>> open(const std::string &path);
    ~CheckpointLog();
    CheckpointLog(const CheckpointLog &) = delete;
    CheckpointLog &operator=(const CheckpointLog &) = delete;

    const CheckpointLogHeader &header() const { return header_; }
    const std::string &path() const { return path_; }

    /// The next record into `out`; false at the end of the valid records (a torn last record
    /// ends them: tornBytes() says how many bytes it held). Errors name the file and
    /// "record N": a damaged record that is not the last, or one whose contents do not decode.
    Result<bool> next(CheckpointLogRecord &out);
    /// Appends a record and flushes it to disk (fdatasync); a torn tail left by a crash is cut
    /// off first. On an error the file is cut back to its valid records. Errors name the file
    /// and "record N".
    Status append(const CheckpointLogRecord &record);

    std::uint64_t records() const { return records_; }  ///< valid records read or appended
    std::uint64_t bytes() const { return end_; }        ///< bytes of the header and those records
    std::uint64_t tornBytes() const { return torn_; }   ///< bytes of a torn last record found by next()

private:
    CheckpointLog(std::string path, int fd);
    std::string path_;
    int fd_ = -1;
    CheckpointLogHeader header_;
    std::uint64_t end_ = 0;       ///< end of the valid records
    std::uint64_t fileSize_ = 0;  ///< bytes in the file (more than end_ while a torn tail is there)
    std::uint64_t records_ = 0;
    std::uint64_t torn_ = 0;
};

/// Bytes a record of `delta` takes in the log (for predicting a write).
std::uint64_t checkpointLogRecordBytes(const SpannerDelta &delta, std::size_t dimension);
}  // namespace bolt
