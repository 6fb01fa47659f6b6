#include "bolt/lattice/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bolt
{
namespace
{
constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 62;
}

Lattice::Lattice(const std::vector<double> &lower, const std::vector<double> &upper, std::vector<double> spacing,
                 const std::vector<double> &offset, const std::vector<std::uint8_t> &wraps)
    : spacing_(std::move(spacing))
{
    const std::size_t d = lower.size();
    if (upper.size() != d || spacing_.size() != d || (!offset.empty() && offset.size() != d) ||
        (!wraps.empty() && wraps.size() != d))
        throw std::invalid_argument("Lattice: bounds, spacing, offset and wrap flag sizes differ");
    for (std::size_t i = 0; i < d; ++i)
    {
        const double range = upper[i] - lower[i];
        if (!(spacing_[i] > 0.0) || !std::isfinite(spacing_[i]))
            throw std::invalid_argument("Lattice: spacing of joint " + std::to_string(i) + " must be positive");
        if (!(range >= 0.0))
            throw std::invalid_argument("Lattice: empty range on joint " + std::to_string(i));
        if (!offset.empty() && (!(offset[i] >= 0.0) || offset[i] > range))
            throw std::invalid_argument("Lattice: offset of joint " + std::to_string(i) + " outside the joint range");
        std::uint64_t n;
        double o;
        if (!wraps.empty() && wraps[i])
        {
            n = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(range / spacing_[i] - 1e-9)));
            spacing_[i] = range / static_cast<double>(n);
            o = lower[i] + (offset.empty() ? 0.5 * spacing_[i] : std::fmod(offset[i], spacing_[i]));
        }
        else if (offset.empty())
        {
            // Same arithmetic as the original pre-sampling: centred in the range.
            n = static_cast<std::uint64_t>(std::floor(range / spacing_[i] + 1e-9)) + 1;
            o = lower[i] + 0.5 * (range - static_cast<double>(n - 1) * spacing_[i]);
        }
        else
        {
            n = static_cast<std::uint64_t>(std::floor((range - offset[i]) / spacing_[i] + 1e-9)) + 1;
            o = lower[i] + offset[i];
        }
        if (size_ > kMaxPoints / n)
            throw std::invalid_argument("Lattice: more than 2^62 points");
        strides_.push_back(size_);
        size_ *= n;
        counts_.push_back(n);
        origin_.push_back(o);
    }
}

std::uint64_t Lattice::linearIndex(const std::uint64_t *index) const
{
    std::uint64_t lin = 0;
    for (std::size_t i = 0; i < counts_.size(); ++i)
        lin += index[i] * strides_[i];
    return lin;
}

void Lattice::index(std::uint64_t linear, std::uint64_t *out) const
{
    for (std::size_t i = 0; i < counts_.size(); ++i)
    {
        out[i] = linear % counts_[i];
        linear /= counts_[i];
    }
}

void Lattice::point(const std::uint64_t *index, double *out) const
{
    for (std::size_t i = 0; i < counts_.size(); ++i)
        out[i] = origin_[i] + static_cast<double>(index[i]) * spacing_[i];
}

void Lattice::pointAt(std::uint64_t linear, double *out) const
{
    for (std::size_t i = 0; i < counts_.size(); ++i)
    {
        out[i] = origin_[i] + static_cast<double>(linear % counts_[i]) * spacing_[i];
        linear /= counts_[i];
    }
}

TileGrid::TileGrid(const Lattice &lattice, const std::vector<std::uint64_t> &tileSize) : lattice_(lattice)
{
    const std::size_t d = lattice.dimension();
    if (tileSize.size() != 1 && tileSize.size() != d)
        throw std::invalid_argument("TileGrid: tile size needs one entry or one per joint");
    for (std::size_t i = 0; i < d; ++i)
    {
        const std::uint64_t s = tileSize.size() == 1 ? tileSize[0] : tileSize[i];
        if (s == 0)
            throw std::invalid_argument("TileGrid: tile size must be at least 1");
        const std::uint64_t n = lattice.counts()[i];
        tileSize_.push_back(s);
        tilesPerAxis_.push_back((n + s - 1) / s);
        numTiles_ *= tilesPerAxis_.back();
    }
}

void TileGrid::bounds(std::uint64_t tile, std::uint64_t *begin, std::uint64_t *end) const
{
    for (std::size_t i = 0; i < tileSize_.size(); ++i)
    {
        const std::uint64_t k = tile % tilesPerAxis_[i];
        tile /= tilesPerAxis_[i];
        begin[i] = k * tileSize_[i];
        end[i] = std::min(begin[i] + tileSize_[i], lattice_.counts()[i]);
    }
}

std::uint64_t TileGrid::pointsIn(std::uint64_t tile) const
{
    const std::size_t d = tileSize_.size();
    std::vector<std::uint64_t> b(d), e(d);
    bounds(tile, b.data(), e.data());
    std::uint64_t n = 1;
    for (std::size_t i = 0; i < d; ++i)
        n *= e[i] - b[i];
    return n;
}

std::vector<std::uint64_t> TileGrid::points(std::uint64_t tile) const
{
    const std::size_t d = tileSize_.size();
    std::vector<std::uint64_t> b(d), e(d), idx(d);
    bounds(tile, b.data(), e.data());
    std::vector<std::uint64_t> out;
    out.reserve(pointsIn(tile));
    idx = b;
    if (d == 0)
        return {0};
    while (true)
    {
        out.push_back(lattice_.linearIndex(idx.data()));
        std::size_t i = 0;
        for (; i < d; ++i)  // odometer, joint 0 fastest
        {
            if (++idx[i] < e[i])
                break;
            idx[i] = b[i];
        }
        if (i == d)
            break;
    }
    return out;
}

std::uint64_t bodyCentredCount(const std::vector<std::uint64_t> &counts)
{
    std::uint64_t even = 1, odd = 1;
    for (std::uint64_t n : counts)
    {
        even *= (n + 1) / 2;
        odd *= n / 2;
    }
    return even + odd;
}
}  // namespace bolt
