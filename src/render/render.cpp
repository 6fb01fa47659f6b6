#include "bolt/render/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <cairo.h>

#include "bolt/util/atomic_file.hpp"

namespace bolt
{
Status writePng(cairo_surface_t *surf, const std::string &pngPath);

namespace
{
void typeColor(VertexType t, double &r, double &g, double &b)
{
    switch (t)
    {
        case VertexType::Lattice:
            r = 0.1, g = 0.4, b = 0.9;
            break;
        case VertexType::Coverage:
            r = 0.1, g = 0.7, b = 0.2;
            break;
        case VertexType::Connectivity:
            r = 0.9, g = 0.6, b = 0.0;
            break;
        case VertexType::Interface:
            r = 0.6, g = 0.2, b = 0.8;
            break;
        case VertexType::Quality:
            r = 0.9, g = 0.1, b = 0.1;
            break;
        default:
            r = g = b = 0.3;
            break;
    }
}
}  // namespace

Status renderRoadmaps(const std::string &pngPath, const GridMap &map, const std::vector<RenderPanel> &panels,
                      const RenderOptions &o)
{
    if (panels.empty())
        return Status::error(pngPath, "panels", "nothing to draw");
    const int s = o.pixelsPerCell, margin = 10, titleH = 24;
    const int pw = map.width * s, ph = map.height * s;
    const int W = static_cast<int>(panels.size()) * (pw + margin) + margin, H = ph + titleH + 2 * margin;
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (std::size_t k = 0; k < panels.size(); ++k)
    {
        const double ox = margin + static_cast<double>(k) * (pw + margin), oy = margin + titleH;
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, 14);
        cairo_move_to(cr, ox, margin + 16);
        cairo_show_text(cr, panels[k].title.c_str());
        // map: cell (x, y) is the square centred on (x, y), so pixel x covers [x-0.5, x+0.5]
        cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
        cairo_rectangle(cr, ox, oy, pw, ph);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
        for (int y = 0; y < map.height; ++y)
            for (int x = 0; x < map.width; ++x)
                if (map.isObstacle(x, y))
                    cairo_rectangle(cr, ox + x * s, oy + y * s, s, s);
        cairo_fill(cr);
        auto px = [&](double x) { return ox + (x + 0.5) * s; };
        auto py = [&](double y) { return oy + (y + 0.5) * s; };
        const Roadmap &g = *panels[k].roadmap;
        cairo_set_line_width(cr, 1.2);
        cairo_set_source_rgba(cr, 0.15, 0.15, 0.55, 0.8);
        for (const Edge &e : g.edges())
        {
            cairo_move_to(cr, px(g.state(e.u)[0]), py(g.state(e.u)[1]));
            cairo_line_to(cr, px(g.state(e.v)[0]), py(g.state(e.v)[1]));
        }
        cairo_stroke(cr);
        if (o.drawVertices)
            for (VertexId v = 0; v < g.numVertices(); ++v)
            {
                double r, gg, b;
                typeColor(g.type(v), r, gg, b);
                cairo_set_source_rgb(cr, r, gg, b);
                cairo_arc(cr, px(g.state(v)[0]), py(g.state(v)[1]), 0.25 * s, 0, 6.2831853);
                cairo_fill(cr);
            }
    }
    cairo_destroy(cr);
    return writePng(surf, pngPath);
}

Status writePng(cairo_surface_t *surf, const std::string &pngPath)
{
    namespace fs = std::filesystem;
    const fs::path target(pngPath);
    const std::string tmp = tempFileFor(pngPath);
    const cairo_status_t st = cairo_surface_write_to_png(surf, tmp.c_str());
    cairo_surface_destroy(surf);
    if (st != CAIRO_STATUS_SUCCESS)
    {
        std::remove(tmp.c_str());
        return Status::error(pngPath, "file", std::string("cannot write PNG: ") + cairo_status_to_string(st));
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
    {
        std::remove(tmp.c_str());
        return Status::error(pngPath, "file", "rename failed: " + ec.message());
    }
    return Status::ok();
}

Status renderBarChart(const std::string &pngPath, const std::string &title, const std::string &yLabel,
                      const std::vector<std::string> &categories, const std::vector<BarSeries> &series)
{
    const int W = 900, H = 420, left = 70, right = 160, top = 40, bottom = 60;
    double lo = 0, hi = 0;
    for (const auto &s : series)
        for (double v : s.values)
        {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (hi - lo < 1e-9)
        hi = lo + 1;
    hi += 0.05 * (hi - lo);
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const double plotW = W - left - right, plotH = H - top - bottom;
    auto y = [&](double v) { return top + plotH * (hi - v) / (hi - lo); };
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 15);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left, 24);
    cairo_show_text(cr, title.c_str());
    cairo_set_font_size(cr, 11);
    // horizontal grid lines and labels
    const double step = std::pow(10.0, std::floor(std::log10((hi - lo) / 2)));
    for (double v = std::ceil(lo / step) * step; v <= hi; v += step)
    {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, left, y(v));
        cairo_line_to(cr, left + plotW, y(v));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        cairo_move_to(cr, 8, y(v) + 4);
        cairo_show_text(cr, buf);
    }
    cairo_move_to(cr, 8, top - 8);
    cairo_show_text(cr, yLabel.c_str());
    const double colors[6][3] = {{0.2, 0.4, 0.8}, {0.9, 0.5, 0.1}, {0.2, 0.7, 0.3},
                                 {0.8, 0.2, 0.2}, {0.5, 0.3, 0.7}, {0.4, 0.4, 0.4}};
    const std::size_t nc = categories.size(), ns = series.size();
    const double groupW = plotW / std::max<std::size_t>(1, nc), barW = groupW * 0.8 / std::max<std::size_t>(1, ns);
    for (std::size_t c = 0; c < nc; ++c)
    {
        for (std::size_t k = 0; k < ns; ++k)
        {
            const double v = c < series[k].values.size() ? series[k].values[c] : 0;
            const double x0 = left + c * groupW + groupW * 0.1 + k * barW;
            cairo_set_source_rgb(cr, colors[k % 6][0], colors[k % 6][1], colors[k % 6][2]);
            cairo_rectangle(cr, x0, std::min(y(v), y(0)), barW * 0.9, std::fabs(y(v) - y(0)));
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, left + c * groupW + groupW * 0.1, H - bottom + 18);
        cairo_show_text(cr, categories[c].c_str());
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left, y(0));
    cairo_line_to(cr, left + plotW, y(0));
    cairo_stroke(cr);
    for (std::size_t k = 0; k < ns; ++k)
    {
        cairo_set_source_rgb(cr, colors[k % 6][0], colors[k % 6][1], colors[k % 6][2]);
        cairo_rectangle(cr, W - right + 15, top + 20 * k, 12, 12);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, W - right + 32, top + 20 * k + 11);
        cairo_show_text(cr, series[k].name.c_str());
    }
    cairo_destroy(cr);
    return writePng(surf, pngPath);
}

Status renderWorkspace(const std::string &pngPath, const WorkspaceDrawing &dr, int pp)
{
    // Views: (horizontal axis, vertical axis, name); vertical axes point up.
    const int views[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    const char *names[3] = {"top (x right, y up)", "front (x right, z up)", "side (y right, z up)"};
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    auto grow = [&](const std::array<double, 3> &p)
    {
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    };
    for (const auto &p : dr.points)
        grow(p);
    for (const auto &[a, b] : dr.skeleton)
    {
        grow(a);
        grow(b);
    }
    double span = 1e-6;
    for (int a = 0; a < 3; ++a)
    {
        if (lo[a] > hi[a])
            lo[a] = hi[a] = 0;
        span = std::max(span, hi[a] - lo[a]);
    }
    span *= 1.08;
    const int margin = 20, titleH = 44, legendH = 26;
    const int W = 3 * (pp + margin) + margin, H = pp + titleH + legendH + 2 * margin;
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    cairo_t *cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 15);
    cairo_move_to(cr, margin, margin + 14);
    cairo_show_text(cr, dr.title.c_str());
    for (int v = 0; v < 3; ++v)
    {
        const int ha = views[v][0], va = views[v][1];
        const double ox = margin + v * (pp + margin), oy = margin + titleH;
        const double cx = 0.5 * (lo[ha] + hi[ha]), cy = 0.5 * (lo[va] + hi[va]);
        auto X = [&](const std::array<double, 3> &p) { return ox + pp * (0.5 + (p[ha] - cx) / span); };
        auto Y = [&](const std::array<double, 3> &p) { return oy + pp * (0.5 - (p[va] - cy) / span); };
        cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
        cairo_rectangle(cr, ox, oy, pp, pp);
        cairo_fill(cr);
        cairo_save(cr);
        cairo_rectangle(cr, ox, oy, pp, pp);
        cairo_clip(cr);
        cairo_set_line_width(cr, 0.4);
        cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.15);
        // One stroke per few hundred segments: cairo's cost for one path grows faster than its length.
        std::size_t inPath = 0;
        for (const auto &[a, b] : dr.edges)
        {
            cairo_move_to(cr, X(dr.points[a]), Y(dr.points[a]));
            cairo_line_to(cr, X(dr.points[b]), Y(dr.points[b]));
            if (++inPath == 256)
            {
                cairo_stroke(cr);
                inPath = 0;
            }
        }
        cairo_stroke(cr);
        for (std::size_t k = 0; k < dr.points.size(); ++k)
        {
            double r, g, b;
            typeColor(dr.types[k], r, g, b);
            cairo_set_source_rgba(cr, r, g, b, 0.55);
            cairo_rectangle(cr, X(dr.points[k]) - 0.8, Y(dr.points[k]) - 0.8, 1.6, 1.6);
            cairo_fill(cr);
        }
        cairo_set_line_width(cr, 3.0);
        cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
        for (const auto &[a, b] : dr.skeleton)
        {
            cairo_move_to(cr, X(a), Y(a));
            cairo_line_to(cr, X(b), Y(b));
        }
        cairo_stroke(cr);
        cairo_restore(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, ox, oy - 6);
        cairo_show_text(cr, names[v]);
    }
    const std::pair<VertexType, const char *> legend[] = {{VertexType::Lattice, "lattice"},
                                                          {VertexType::Coverage, "coverage"},
                                                          {VertexType::Connectivity, "connectivity"},
                                                          {VertexType::Interface, "interface"},
                                                          {VertexType::Quality, "quality"}};
    double lx = margin;
    const double ly = margin + titleH + pp + 18;
    for (const auto &[t, name] : legend)
    {
        double r, g, b;
        typeColor(t, r, g, b);
        cairo_set_source_rgb(cr, r, g, b);
        cairo_rectangle(cr, lx, ly - 9, 10, 10);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, lx + 14, ly);
        cairo_show_text(cr, name);
        lx += 110;
    }
    cairo_move_to(cr, lx, ly);
    cairo_show_text(cr, "black: the robot's links at the drawn pose");
    cairo_destroy(cr);
    return writePng(surf, pngPath);
}
}  // namespace bolt
