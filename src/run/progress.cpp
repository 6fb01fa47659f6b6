#include "bolt/run/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

namespace bolt
{
std::string formatDuration(double s)
{
    if (!std::isfinite(s) || s < 0)
        return "?";
    char buf[32];
    const auto t = static_cast<long long>(s + 0.5);
    if (t < 60)
        std::snprintf(buf, sizeof buf, "%llds", t);
    else if (t < 3600)
        std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
    else if (t < 86400)
        std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t % 3600) / 60);
    else
        std::snprintf(buf, sizeof buf, "%lldd%02lldh", t / 86400, (t % 86400) / 3600);
    return buf;
}

std::string formatCount(double n)
{
    char buf[32];
    if (n < 1e4)
        std::snprintf(buf, sizeof buf, "%.0f", n);
    else if (n < 1e6)
        std::snprintf(buf, sizeof buf, "%.1fk", n / 1e3);
    else if (n < 1e9)
        std::snprintf(buf, sizeof buf, "%.2fM", n / 1e6);
    else
        std::snprintf(buf, sizeof buf, "%.2fG", n / 1e9);
    return buf;
}

ProgressReporter::ProgressReporter(std::ostream &out, ProgressMode mode, double interval)
    : out_(out), mode_(mode), interval_(interval)
{
}

std::string ProgressReporter::barLine(const ProgressSnapshot &s, double rate, double eta)
{
    std::string line = "[" + s.phase + "] ";
    if (s.phase == "tiles")
    {
        const double f = s.tilesTotal ? static_cast<double>(s.tilesDone) / static_cast<double>(s.tilesTotal) : 0.0;
        constexpr int kWidth = 20;
        const int full = static_cast<int>(f * kWidth);
        line += "tiles " + std::to_string(s.tilesDone) + "/" + std::to_string(s.tilesTotal) + " |" +
                std::string(static_cast<std::size_t>(full), '#') +
                std::string(static_cast<std::size_t>(kWidth - full), '.') + "| ";
        char pct[16];
        std::snprintf(pct, sizeof pct, "%.1f%% ", 100.0 * f);
        line += pct;
    }
    else
        line += "samples " + formatCount(static_cast<double>(s.samples)) + " ";
    line += " V " + formatCount(static_cast<double>(s.vertices)) + "  E " + formatCount(static_cast<double>(s.edges));
    line += "  failures " + std::to_string(s.failures) + "/" + std::to_string(s.maxFailures);
    char r[48];
    std::snprintf(r, sizeof r, "  %.3g %s", rate, s.phase == "tiles" ? "tiles/s" : "samples/s");
    line += r;
    line += "  ETA " + (s.phase == "tiles" ? formatDuration(eta) : std::string("?"));
    line += "  elapsed " + formatDuration(s.elapsed);
    return line;
}

nlohmann::json ProgressReporter::jsonLine(const ProgressSnapshot &s, double rate, double eta)
{
    nlohmann::json j{{"event", "progress"},
                     {"phase", s.phase},
                     {"tiles_done", s.tilesDone},
                     {"tiles_total", s.tilesTotal},
                     {"vertices", s.vertices},
                     {"edges", s.edges},
                     {"samples", s.samples},
                     {"failures", s.failures},
                     {"max_failures", s.maxFailures},
                     {"rate", std::isfinite(rate) ? rate : 0.0},
                     {"rate_unit", s.phase == "tiles" ? "tiles/s" : "samples/s"},
                     {"elapsed_s", s.elapsed}};
    // The sampling phase ends after M consecutive failures: no honest ETA exists for it.
    j["eta_s"] = s.phase == "tiles" && std::isfinite(eta) ? nlohmann::json(eta) : nlohmann::json(nullptr);
    return j;
}

void ProgressReporter::update(const ProgressSnapshot &s, double now, bool force)
{
    if (mode_ == ProgressMode::None)
        return;
    const std::uint64_t units = s.phase == "tiles" ? s.tilesDone : s.samples;
    if (s.phase != ratePhase_)
    {
        ratePhase_ = s.phase;
        rateT0_ = now;
        rateU0_ = units;
    }
    if (!force && now - lastPrint_ < interval_)
        return;
    lastPrint_ = now;
    const double dt = now - rateT0_;
    const double rate = dt > 0 ? static_cast<double>(units - rateU0_) / dt : 0.0;
    const double eta = rate > 0 ? static_cast<double>(s.tilesTotal - std::min(s.tilesTotal, s.tilesDone)) / rate
                                : std::numeric_limits<double>::infinity();
    if (mode_ == ProgressMode::Bar)
    {
        out_ << "\r" << barLine(s, rate, eta) << "\x1b[K" << std::flush;
        barOpen_ = true;
    }
    else
        out_ << jsonLine(s, rate, eta).dump() << "\n" << std::flush;
}

void ProgressReporter::event(const nlohmann::json &e, const std::string &human, bool always)
{
    if (mode_ == ProgressMode::None)
    {
        if (always)
            out_ << human << "\n" << std::flush;
        return;
    }
    if (mode_ == ProgressMode::Bar)
    {
        if (barOpen_)
            out_ << "\r\x1b[K";
        out_ << human << "\n" << std::flush;
        lastPrint_ = -1e300;  // redraw the bar at the next update
        barOpen_ = false;
    }
    else
        out_ << e.dump() << "\n" << std::flush;
}

void ProgressReporter::finish()
{
    if (mode_ == ProgressMode::Bar && barOpen_)
        out_ << "\n" << std::flush;
    barOpen_ = false;
}
}  // namespace bolt
