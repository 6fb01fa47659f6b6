#pragma once
// PNG pictures of 2-D (or, projected onto x-y, 3-D) roadmaps drawn over their map, one panel
// per roadmap side by side (the paper's Figure 1: SPARS2 next to Bolt). cairo only here.
#include <array>
#include <string>
#include <utility>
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

namespace bolt
{
/// An arm roadmap as a person can see it (bolt render on robot jobs): the tool-frame position of
/// every vertex (metres, the robot's root frame) coloured by vertex type, its edges as straight
/// lines between those positions, and the robot's links at one pose as a skeleton (one polyline
/// per parent-child link pair).
struct WorkspaceDrawing
{
    std::string title;
    std::vector<std::array<double, 3>> points;         ///< one per vertex
    std::vector<VertexType> types;                     ///< one per vertex
    std::vector<std::pair<VertexId, VertexId>> edges;  ///< the ones to draw
    std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> skeleton;
};
/// Three orthographic views (top x-y, front x-z, side y-z) side by side, with a legend; the PNG
/// written crash-safely. Errors name the output file.
Status renderWorkspace(const std::string &pngPath, const WorkspaceDrawing &drawing, int panelPixels = 460);
}  // namespace bolt
