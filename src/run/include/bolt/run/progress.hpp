#pragma once
// Build progress for people and for logs. On a terminal: one live line (phase, tiles done of
// total with a bar, vertices, edges, failures against M, rate, ETA), redrawn in place. Off a
// terminal: one JSON object per line every `interval` seconds, for cluster logs, e.g.
//   {"event":"progress","phase":"tiles","tiles_done":12,"tiles_total":100,"vertices":4021,
//    "edges":11873,"samples":0,"failures":0,"max_failures":15000,"rate":3.2,"rate_unit":"tiles/s",
//    "eta_s":27.5,"elapsed_s":3.8}
// Other events (checkpoints written, resumes, stops) go through event() as JSON lines too.
#include <cstdint>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

namespace bolt
{
struct ProgressSnapshot
{
    std::string phase;  ///< "tiles", "sampling" or "done"
    std::uint64_t tilesDone = 0, tilesTotal = 0;
    std::uint64_t vertices = 0, edges = 0;
    std::uint64_t samples = 0, failures = 0, maxFailures = 0;
    double elapsed = 0;  ///< build seconds so far, earlier runs of a resumed build included
};

enum class ProgressMode
{
    None,
    Bar,   ///< a live line on a terminal
    Lines  ///< JSON lines
};

class ProgressReporter
{
public:
    /// `interval`: seconds between lines (Lines) or redraws (Bar).
    ProgressReporter(std::ostream &out, ProgressMode mode, double interval);
    /// Prints when `interval` has passed since the last print (or `force`). `now` is a
    /// monotonic clock in seconds (rates and ETA are measured over this run).
    void update(const ProgressSnapshot &s, double now, bool force = false);
    /// A JSON event line (Lines) or a plain message line (Bar, clearing the live line first;
    /// None: only when `always`).
    void event(const nlohmann::json &e, const std::string &human, bool always = false);
    /// Ends the live line.
    void finish();

    /// The live line for a snapshot (exposed for tests).
    static std::string barLine(const ProgressSnapshot &s, double rate, double eta);
    static nlohmann::json jsonLine(const ProgressSnapshot &s, double rate, double eta);

private:
    std::ostream &out_;
    ProgressMode mode_;
    double interval_;
    double lastPrint_ = -1e300;
    // rate over this run: units (tiles or samples) and time at the first update of the phase
    std::string ratePhase_;
    double rateT0_ = 0;
    std::uint64_t rateU0_ = 0;
    bool barOpen_ = false;
};

/// "1m48s", "3h02m", "2d04h".
std::string formatDuration(double seconds);
/// "987", "12.3k", "4.56M".
std::string formatCount(double n);
}  // namespace bolt
