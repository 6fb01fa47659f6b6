#include "bolt/lattice/tile.hpp"

#include <bitset>
#include <stdexcept>

#include "bolt/space/cspace.hpp"

namespace bolt
{
std::uint64_t TileResult::numEdges() const
{
    std::uint64_t n = 0;
    for (std::uint32_t m : lowerEdges)
        n += std::bitset<32>(m).count();
    return n;
}

TileResult computeTile(const CSpace &space, const TileGrid &grid, std::uint64_t tile, bool withEdges, bool bodyCentred)
{
    const Lattice &lat = grid.lattice();
    const std::size_t d = lat.dimension();
    if (d > 32)
        throw std::invalid_argument("computeTile: at most 32 joints");
    if (space.dimension() != d)
        throw std::invalid_argument("computeTile: lattice and space dimensions differ");
    if (bodyCentred && withEdges)
        throw std::invalid_argument("computeTile: the body-centred lattice has no lattice edges");
    TileResult r;
    r.tile = tile;
    std::vector<std::uint64_t> idx(d);
    std::vector<double> q(d), lowerQ(d);
    for (std::uint64_t lin : grid.points(tile))
    {
        lat.index(lin, idx.data());
        if (bodyCentred && !bodyCentredPoint(idx.data(), d))
            continue;
        ++r.pointsChecked;
        lat.point(idx.data(), q.data());
        if (!space.isValid(q.data()))
            continue;
        std::uint32_t mask = 0;
        if (withEdges)
            for (std::size_t a = 0; a < d; ++a)
            {
                if (idx[a] == 0)
                    continue;
                lowerQ = q;
                lowerQ[a] = lat.origin()[a] + static_cast<double>(idx[a] - 1) * lat.spacing()[a];
                ++r.motionsChecked;
                if (space.checkMotion(lowerQ.data(), q.data()))
                    mask |= std::uint32_t(1) << a;
            }
        r.points.push_back(lin);
        r.lowerEdges.push_back(mask);
    }
    return r;
}
}  // namespace bolt
