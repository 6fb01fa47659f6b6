#pragma once
// Helpers shared by the text exports: exact number formatting and column names.
#include <charconv>
#include <ostream>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "bolt/storage/roadmap_file.hpp"

namespace bolt::detail
{
/// Appends the shortest decimal that parses back to exactly `x` (round trip, no locale).
inline void appendDouble(std::string &out, double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), x);
    out.append(buf, r.ec == std::errc() ? r.ptr : buf);
}

/// Names of the configuration columns: the file's joint names when there is one per column,
/// each non-empty, distinct and not one of `reserved`; otherwise q0, q1, ...
inline std::vector<std::string> coordinateNames(const RoadmapFile &rf, const std::set<std::string> &reserved)
{
    const std::size_t d = rf.roadmap.dimension();
    const auto &names = rf.meta.jointNames;
    bool usable = names.size() == d;
    std::set<std::string> seen;
    for (std::size_t i = 0; usable && i < d; ++i)
        usable = !names[i].empty() && !reserved.count(names[i]) && seen.insert(names[i]).second;
    if (usable)
        return names;
    std::vector<std::string> out;
    for (std::size_t i = 0; i < d; ++i)
        out.push_back("q" + std::to_string(i));
    return out;
}

/// Writes a stream in blocks of about 1 MiB rather than one string for the whole graph.
class BlockWriter
{
public:
    explicit BlockWriter(std::ostream &out) : out_(out) {}
    ~BlockWriter() { flush(); }
    std::string &buffer() { return buf_; }
    void maybeFlush()
    {
        if (buf_.size() >= (1u << 20))
            flush();
    }
    void flush()
    {
        out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        buf_.clear();
    }

private:
    std::ostream &out_;
    std::string buf_;
};
}  // namespace bolt::detail
