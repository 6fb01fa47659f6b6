#pragma once
// The paper's point-robot c-spaces: a 2-D map gives [0, W-1] x [0, H-1]; in 3-D the obstacles
// are extruded along a third axis [0, W-1]. A state is valid when its Euclidean distance to
// every obstacle cell (the unit square centred on the pixel) is at least `clearance`.
// Motions are checked at interpolated points no more than `motionResolution` apart (L2),
// endpoints included, in bisection order.
#include <memory>

#include "bolt/space/cspace.hpp"
#include "bolt/space/grid_map.hpp"

namespace bolt
{
class MapSpace : public CSpace
{
public:
    /// Throws std::invalid_argument when dimension is not 2 or 3, clearance <= 0 or
    /// motionResolution outside (0, 0.5].
    MapSpace(std::shared_ptr<const GridMap> map, int dimension, double clearance, double motionResolution = 0.25);

    bool isValid(const double *q) const override;
    bool checkMotion(const double *a, const double *b) const override;

    /// Validity of the planar part (x, y) only; the obstacles do not depend on z.
    bool isValidXY(double x, double y) const;

    const GridMap &map() const { return *map_; }
    double clearance() const { return clearance_; }
    double motionResolution() const { return resolution_; }

private:
    static std::vector<double> upperBounds(const GridMap &m, int dimension);
    std::shared_ptr<const GridMap> map_;
    double clearance_;
    double resolution_;
    /// safe_[cell]: every point of the unit square of that cell is valid (no obstacle square
    /// within `clearance` of it), so isValidXY needs no search there. Exact, not approximate.
    std::vector<char> safe_;
};
}  // namespace bolt
