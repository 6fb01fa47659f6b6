#pragma once
// One tile's work: which of its lattice points are valid, and which lattice edges are.
//
// Edge ownership: the edge between lattice points p - e_a and p (e_a: one step along joint a)
// belongs to the tile that holds p, its upper end. So every lattice edge, also one that
// crosses a tile boundary, is checked and reported by exactly one tile, and when tiles are
// merged in enumeration order the lower end of every edge is already in the roadmap (the
// tile holding p - e_a never comes later than the one holding p).
//
// An edge is valid when space.checkMotion(state(p - e_a), state(p)) holds (checkMotion includes
// both ends, so the lower end's validity needs no separate check).
//
// TileResult is a plain value (integers only) that can be serialized as is: later issues ship
// tiles to other processes and checkpoint them.
#include <cstdint>
#include <vector>

#include "bolt/lattice/lattice.hpp"

namespace bolt
{
class CSpace;

struct TileResult
{
    std::uint64_t tile = 0;
    std::uint64_t pointsChecked = 0;  ///< lattice points examined (valid or not)
    std::uint64_t motionsChecked = 0;
    /// Linear lattice indices of the valid points, in the tile's enumeration order.
    std::vector<std::uint64_t> points;
    /// Per valid point: bit a is set when the edge to the point one step lower along joint a
    /// is valid (d <= 32).
    std::vector<std::uint32_t> lowerEdges;

    std::uint64_t numEdges() const;
    bool operator==(const TileResult &o) const
    {
        return tile == o.tile && points == o.points && lowerEdges == o.lowerEdges;
    }
};

/// Checks tile t. `withEdges` false skips the motion checks (lowerEdges all zero).
/// `bodyCentred`: only the tile's body-centred points (bodyCentredPoint) are examined; needs
/// `withEdges` false (they have no axis neighbours).
/// Thread safety: as safe as the space's const members (CSpace: safe from many threads).
TileResult computeTile(const CSpace &space, const TileGrid &grid, std::uint64_t tile, bool withEdges,
                       bool bodyCentred = false);
}  // namespace bolt
