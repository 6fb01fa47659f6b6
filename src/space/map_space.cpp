#include "bolt/space/map_space.hpp"

#include <cmath>
#include <stdexcept>

namespace bolt
{
std::vector<double> MapSpace::upperBounds(const GridMap &m, int dimension)
{
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument("MapSpace: dimension must be 2 or 3");
    if (m.width < 2 || m.height < 2)
        throw std::invalid_argument("MapSpace: map must be at least 2x2 pixels");
    std::vector<double> up{static_cast<double>(m.width - 1), static_cast<double>(m.height - 1)};
    if (dimension == 3)
        up.push_back(static_cast<double>(m.width - 1));
    return up;
}

MapSpace::MapSpace(std::shared_ptr<const GridMap> map, int dimension, double clearance, double motionResolution)
    : CSpace(std::vector<double>(static_cast<std::size_t>(dimension == 3 ? 3 : 2), 0.0), upperBounds(*map, dimension)),
      map_(std::move(map)),
      clearance_(clearance),
      resolution_(motionResolution)
{
    if (!(clearance_ > 0.0))
        throw std::invalid_argument("MapSpace: clearance must be positive");
    if (!(resolution_ > 0.0 && resolution_ <= 0.5))
        throw std::invalid_argument("MapSpace: motion resolution must be in (0, 0.5]");
    const GridMap &m = *map_;
    safe_.assign(static_cast<std::size_t>(m.width) * m.height, 1);
    const int reach = static_cast<int>(std::ceil(clearance_)) + 1;
    const double c2 = clearance_ * clearance_;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            for (int oy = y - reach; oy <= y + reach && safe_[static_cast<std::size_t>(y) * m.width + x]; ++oy)
                for (int ox = x - reach; ox <= x + reach; ++ox)
                {
                    if (!m.isObstacle(ox, oy))
                        continue;
                    // distance between the two unit squares
                    const double dx = std::max(0, std::abs(ox - x) - 1), dy = std::max(0, std::abs(oy - y) - 1);
                    if (dx * dx + dy * dy < c2)
                    {
                        safe_[static_cast<std::size_t>(y) * m.width + x] = 0;
                        break;
                    }
                }
}

bool MapSpace::isValidXY(double x, double y) const
{
    const long cx0 = std::lround(x), cy0 = std::lround(y);
    if (cx0 >= 0 && cy0 >= 0 && cx0 < map_->width && cy0 < map_->height &&
        safe_[static_cast<std::size_t>(cy0) * map_->width + cx0])
        return true;
    const double reach = clearance_ + 0.5;
    const int x0 = static_cast<int>(std::floor(x - reach)), x1 = static_cast<int>(std::ceil(x + reach));
    const int y0 = static_cast<int>(std::floor(y - reach)), y1 = static_cast<int>(std::ceil(y + reach));
    const double c2 = clearance_ * clearance_;
    for (int cy = y0; cy <= y1; ++cy)
    {
        const double dy = std::max(0.0, std::fabs(y - cy) - 0.5);
        if (dy * dy >= c2)
            continue;
        for (int cx = x0; cx <= x1; ++cx)
        {
            if (!map_->isObstacle(cx, cy))
                continue;
            const double dx = std::max(0.0, std::fabs(x - cx) - 0.5);
            if (dx * dx + dy * dy < c2)
                return false;
        }
    }
    return true;
}

bool MapSpace::isValid(const double *q) const
{
    return inBounds(q) && isValidXY(q[0], q[1]);
}

bool MapSpace::checkMotion(const double *a, const double *b) const
{
    if (!isValid(a) || !isValid(b))
        return false;
    // Only the planar part matters for collisions.
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len = std::sqrt(dx * dx + dy * dy);
    const auto n = static_cast<long>(std::ceil(len / resolution_));
    if (n <= 1)
        return true;
    // Bisection order: the interior points i / n, coarse to fine: odd multiples of the largest
    // power-of-two stride first, then of half that stride, ... (each i exactly once).
    long stride = 1;
    while (stride * 2 < n)
        stride *= 2;
    for (; stride >= 1; stride /= 2)
    {
        for (long i = stride; i < n; i += 2 * stride)
        {
            const double s = static_cast<double>(i) / static_cast<double>(n);
            if (!isValidXY(a[0] + s * dx, a[1] + s * dy))
                return false;
        }
        if (stride == 1)
            break;
    }
    return true;
}
}  // namespace bolt
