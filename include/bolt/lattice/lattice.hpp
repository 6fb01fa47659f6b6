#pragma once
// The joint-space lattice of Bolt's pre-sampling step (Coleman & Correll, "Sparser Sparse
// Roadmaps", eq. 3: a d-cubic honeycomb of spacing beta = 2 Delta / d - Psi) and its
// partition into tiles, the unit of parallel (and later distributed) work.
//
// Lattice: along joint i there are counts[i] points origin[i] + k * spacing[i], k = 0..counts[i]-1.
// Spacing defaults to beta on every joint; a job may override it per joint (a uniform lattice
// in 12-D is far too large: see README "Sizing a lattice"). By default the points are centred
// in the joint range; an offset per joint places the first point at lower[i] + offset[i].
// A point has a linear index with joint 0 varying fastest (fits 64 bits: the constructor
// refuses lattices of more than 2^62 points).
//
// Tiles: blocks of tileSize[i] consecutive indices along each joint (the last block along a
// joint may be shorter), enumerated with joint 0 fastest. Tile t holds the points whose index
// along each joint falls in its block; points of a tile are enumerated joint 0 fastest.
//
// Lattice and TileGrid are immutable values, safe to share between threads.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bolt
{
class Lattice
{
public:
    /// spacing[i] > 0 for every joint; offset empty (centred) or offset[i] in [0, upper-lower].
    /// Throws std::invalid_argument on mismatched sizes, non-positive spacing, an offset outside
    /// the range, or more than 2^62 points.
    ///
    /// `wraps` (empty, or one flag per joint): a flagged joint is a circle (a continuous joint,
    /// bounds [-pi, pi]). Its n = ceil(2 pi / spacing) points are spread evenly round the circle,
    /// spacing 2 pi / n (at most the one asked for), the gap across pi the same as the others: no
    /// point on both -pi and pi, none closer than the spacing across the seam. Centred, they sit
    /// half a spacing from -pi; with an offset, at -pi + (offset mod spacing). (Lattice edges,
    /// lattice_edges, join index neighbours: none crosses the seam; the sampling phase joins
    /// across it.)
    Lattice(const std::vector<double> &lower, const std::vector<double> &upper, std::vector<double> spacing,
            const std::vector<double> &offset = {}, const std::vector<std::uint8_t> &wraps = {});

    std::size_t dimension() const { return counts_.size(); }
    const std::vector<std::uint64_t> &counts() const { return counts_; }
    const std::vector<double> &origin() const { return origin_; }
    const std::vector<double> &spacing() const { return spacing_; }
    /// Number of lattice points (product of counts).
    std::uint64_t size() const { return size_; }
    /// strides[i] = product of counts[0..i-1].
    const std::vector<std::uint64_t> &strides() const { return strides_; }

    std::uint64_t linearIndex(const std::uint64_t *index) const;
    void index(std::uint64_t linear, std::uint64_t *out) const;
    /// The configuration of the point with this per-joint index.
    void point(const std::uint64_t *index, double *out) const;
    void pointAt(std::uint64_t linear, double *out) const;

private:
    std::vector<std::uint64_t> counts_, strides_;
    std::vector<double> origin_, spacing_;
    std::uint64_t size_ = 1;
};

/// The body-centred lattice's points among a lattice's (SpannerParams::latticePattern): those
/// whose indices along the d joints are all even or all odd. Along each joint they are 2 x
/// spacing apart, and the odd ones sit at the centres of the even ones' cells: any point of the
/// lattice's box is within L1 sum(spacing) / 2 of one, as of the full lattice, with 2^(d-1)
/// times fewer points (docs/STRETCH.md; not across the seam of a continuous joint with an odd
/// count, where both neighbours have the same parity).
inline bool bodyCentredPoint(const std::uint64_t *index, std::size_t d)
{
    for (std::size_t i = 1; i < d; ++i)
        if ((index[i] ^ index[0]) & 1u)
            return false;
    return true;
}
/// How many of a lattice's points are body-centred ones: prod ceil(n_i / 2) + prod floor(n_i / 2).
std::uint64_t bodyCentredCount(const std::vector<std::uint64_t> &counts);

class TileGrid
{
public:
    /// tileSize: one entry per joint (>= 1), or a single entry used for every joint.
    /// Throws std::invalid_argument on a zero size or a size list of the wrong length.
    TileGrid(const Lattice &lattice, const std::vector<std::uint64_t> &tileSize);

    const Lattice &lattice() const { return lattice_; }
    std::uint64_t numTiles() const { return numTiles_; }
    const std::vector<std::uint64_t> &tilesPerAxis() const { return tilesPerAxis_; }
    const std::vector<std::uint64_t> &tileSize() const { return tileSize_; }
    /// The first index (inclusive) and the end index (exclusive) of tile t along each joint.
    void bounds(std::uint64_t tile, std::uint64_t *begin, std::uint64_t *end) const;
    /// Number of lattice points in tile t.
    std::uint64_t pointsIn(std::uint64_t tile) const;
    /// Linear lattice indices of tile t's points, in enumeration order.
    std::vector<std::uint64_t> points(std::uint64_t tile) const;

private:
    Lattice lattice_;
    std::vector<std::uint64_t> tileSize_, tilesPerAxis_;
    std::uint64_t numTiles_ = 1;
};
}  // namespace bolt
