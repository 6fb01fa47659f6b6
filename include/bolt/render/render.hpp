#pragma once
// PNG pictures of 2-D (or, projected onto x-y, 3-D) roadmaps drawn over their map, one panel
// per roadmap side by side (the paper's Figure 1: SPARS2 next to Bolt). cairo only here.
#include <string>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/space/grid_map.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
struct RenderPanel
{
    const Roadmap *roadmap = nullptr;
    std::string title;  ///< printed above the panel, e.g. "Bolt: 173 vertices, 262 edges"
};

struct RenderOptions
{
    int pixelsPerCell = 12;
    bool drawVertices = true;
};

/// Writes the PNG crash-safely (temp file + rename). Errors name the output file.
Status renderRoadmaps(const std::string &pngPath, const GridMap &map, const std::vector<RenderPanel> &panels,
                      const RenderOptions &options = {});
}  // namespace bolt

namespace bolt
{
/// A grouped bar chart (one group per category, one bar per series) as PNG.
struct BarSeries
{
    std::string name;
    std::vector<double> values;  ///< one per category
};
Status renderBarChart(const std::string &pngPath, const std::string &title, const std::string &yLabel,
                      const std::vector<std::string> &categories, const std::vector<BarSeries> &series);
}  // namespace bolt
