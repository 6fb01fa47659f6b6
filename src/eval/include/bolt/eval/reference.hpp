#pragma once
// Optimal-length reference for the map spaces, independent of every roadmap: Dijkstra on a
// 4-connected grid of spacing h over the planar part of the c-space, with the same validity
// and motion checks. On a 4-connected grid every monotone staircase has the L1 length of the
// straight segment, so grid geodesics approach L1 geodesics as h -> 0 (error O(h) per turn).
// The grid is offset by h/2 from the integer coordinates so it never runs exactly along a
// zero-width gap. In 3-D the obstacles are extruded along z, so the L1 geodesic is the planar
// one plus |dz|.
#include <limits>
#include <vector>

#include "bolt/space/map_space.hpp"

namespace bolt
{
class GridReference
{
public:
    explicit GridReference(const MapSpace &space, double spacing = 0.25);
    /// Length of the shortest L1 path from a to b, or +infinity when there is none.
    double shortestLength(const double *a, const double *b) const;
    double spacing() const { return h_; }

private:
    std::size_t node(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
    double planar(double ax, double ay, double bx, double by) const;
    /// Grid nodes near (x, y) that (x, y) can see, with their L1 distance.
    std::vector<std::pair<std::size_t, double>> attach(double x, double y) const;

    const MapSpace &space_;
    double h_;
    double offset_;
    int nx_ = 0, ny_ = 0;
    std::vector<char> valid_;
    std::vector<char> right_, down_;  ///< edge (i,j)-(i+1,j) and (i,j)-(i,j+1) valid
};
}  // namespace bolt
