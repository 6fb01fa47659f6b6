#include <gtest/gtest.h>

#include <sstream>

#include "bolt/run/progress.hpp"

using namespace bolt;

namespace
{
ProgressSnapshot tiles(std::uint64_t done)
{
    ProgressSnapshot s;
    s.phase = "tiles";
    s.tilesDone = done;
    s.tilesTotal = 100;
    s.vertices = 123456;
    s.edges = 4567890;
    s.maxFailures = 15000;
    s.elapsed = 75;
    return s;
}
}  // namespace

TEST(Progress, FormatsDurationsAndCounts)
{
    EXPECT_EQ(formatDuration(5), "5s");
    EXPECT_EQ(formatDuration(108), "1m48s");
    EXPECT_EQ(formatDuration(3 * 3600 + 125), "3h02m");
    EXPECT_EQ(formatDuration(2 * 86400 + 4 * 3600 + 59), "2d04h");
    EXPECT_EQ(formatDuration(-1), "?");
    EXPECT_EQ(formatCount(987), "987");
    EXPECT_EQ(formatCount(12345), "12.3k");
    EXPECT_EQ(formatCount(4567890), "4.57M");
}

TEST(Progress, LinesAreJsonWithRateAndEtaMeasuredOverThisRun)
{
    std::ostringstream out;
    ProgressReporter r(out, ProgressMode::Lines, 10);
    r.update(tiles(20), 100.0);  // first: printed, rate unknown yet
    r.update(tiles(25), 105.0);  // within the interval: not printed
    r.update(tiles(40), 110.0);  // 20 tiles in 10 s: 2 tiles/s, 60 left: 30 s
    std::istringstream in(out.str());
    std::string l1, l2, l3;
    std::getline(in, l1);
    std::getline(in, l2);
    EXPECT_FALSE(std::getline(in, l3));
    const auto a = nlohmann::json::parse(l1), b = nlohmann::json::parse(l2);
    EXPECT_EQ(a["event"], "progress");
    EXPECT_EQ(a["tiles_done"], 20);
    EXPECT_TRUE(a["eta_s"].is_null());
    EXPECT_EQ(b["tiles_done"], 40);
    EXPECT_DOUBLE_EQ(b["rate"].get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(b["eta_s"].get<double>(), 30.0);
    EXPECT_EQ(b["rate_unit"], "tiles/s");
    EXPECT_EQ(b["vertices"], 123456);
    // Sampling has no honest ETA (it ends after M consecutive failures).
    ProgressSnapshot s = tiles(100);
    s.phase = "sampling";
    s.samples = 5000;
    out.str("");
    r.update(s, 200.0, true);
    EXPECT_TRUE(nlohmann::json::parse(out.str())["eta_s"].is_null());
}

TEST(Progress, TheBarShowsPhaseTilesSizesFailuresRateAndEta)
{
    const std::string line = ProgressReporter::barLine(tiles(25), 2.0, 37.5);
    for (const char *part : {"[tiles]", "tiles 25/100", "|#####...............|", "25.0%", "V 123.5k", "E 4.57M",
                             "failures 0/15000", "2 tiles/s", "ETA 38s", "elapsed 1m15s"})
        EXPECT_NE(line.find(part), std::string::npos) << part << " not in: " << line;
    std::ostringstream out;
    ProgressReporter r(out, ProgressMode::Bar, 0.5);
    r.update(tiles(1), 0.0);
    r.event({{"event", "checkpoint"}}, "bolt: checkpoint 1 written");
    r.finish();
    EXPECT_EQ(out.str().rfind("\r[tiles]", 0), 0u);
    EXPECT_NE(out.str().find("\r\x1b[Kbolt: checkpoint 1 written\n"), std::string::npos);
    std::ostringstream quiet;
    ProgressReporter none(quiet, ProgressMode::None, 1);
    none.update(tiles(1), 0.0, true);
    none.event({}, "x");
    EXPECT_EQ(quiet.str(), "");
    none.event({}, "resuming", true);
    EXPECT_EQ(quiet.str(), "resuming\n");
}
