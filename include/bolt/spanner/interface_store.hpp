#pragma once
// The builder's interface data (SPARS2's "pair points"), kept small: a build in its quality phase
// holds tens of millions of records (issue 13: 9.3 M at 100 minutes on the UR5 cell, 13 per
// sample). A record of vertex v for its pair (r, r') is a slot {key, side A, side B, d}; a side
// is a (point, sigma) pair stored once in a pool and shared by every record that holds the same
// one: one sample's pair points update the records of every r' next to (v, r) with the same
// point and sigma. Sides never change once stored (a record that takes a new point takes a new
// side), so sharing one is exact: the records read back just as separate copies would.
#include <cstdint>
#include <vector>

#include "bolt/graph/roadmap.hpp"
#include "bolt/spanner/state.hpp"

namespace bolt
{
class InterfaceStore
{
public:
    static constexpr std::uint32_t kNoSide = kNoInterfaceSide;
    /// A side set without points (kBareInterfaceSide): held by no pool entry.
    static constexpr std::uint32_t kBare = kBareInterfaceSide;

    /// One record: key = pairKey(r, r') (r < r'), a and b its sides (kNoSide: not set).
    struct Slot
    {
        std::uint64_t key = 0;
        std::uint32_t a = kNoSide, b = kNoSide;
        double d = 0;  ///< |sigmaA - sigmaB| when both are set
        bool hasA() const { return a != kNoSide; }
        bool hasB() const { return b != kNoSide; }
        bool pointsA() const { return hasA() && a != kBare; }
        bool pointsB() const { return hasB() && b != kBare; }
        bool keepsPoints() const { return pointsA() || pointsB(); }
    };

    explicit InterfaceStore(std::size_t dimension = 0) : dim_(dimension) {}

    std::size_t dimension() const { return dim_; }
    /// Vertices (a new one has no records).
    std::size_t size() const { return tables_.size(); }
    void addVertex() { tables_.emplace_back(); }
    /// Drops every record and side; n vertices, none with records.
    void reset(std::size_t n);

    /// v's records, sorted by key.
    const std::vector<Slot> &slots(VertexId v) const { return tables_[v]; }
    bool empty(VertexId v) const { return tables_[v].empty(); }
    /// v's record for key, or null.
    const Slot *find(VertexId v, std::uint64_t key) const;
    /// v's record for key, made (no sides) if it has none. Valid until v's table changes.
    Slot &slot(VertexId v, std::uint64_t key);
    /// Drops v's records (and the sides only they held).
    void clear(VertexId v);

    /// A new side (point, sigma: dimension() values each), held by nobody: set it at once.
    std::uint32_t addSide(const double *point, const double *sigma);
    /// Sets slot x's side A (first) or B to `side` (or kBare), releasing the one it held.
    void setSide(Slot &x, bool first, std::uint32_t side);
    /// Makes slot x's side A (first) or B bare, releasing the one it held; d becomes infinite.
    void bareSide(Slot &x, bool first);
    /// Makes every side of v's records that `settled(key)` names bare (bareSide).
    template <typename Settled>
    void bareWhere(VertexId v, Settled settled)
    {
        for (Slot &x : tables_[v])
            if (x.keepsPoints() && settled(x.key))
            {
                if (x.hasA())
                    bareSide(x, true);
                if (x.hasB())
                    bareSide(x, false);
            }
    }
    const double *point(std::uint32_t side) const { return sides_.data() + 2 * dim_ * side; }
    const double *sigma(std::uint32_t side) const { return point(side) + dim_; }

    /// A record with both sides' values copied out (a bare side reads as not set).
    InterfaceData data(const Slot &x) const;
    /// Appends v's records, sorted by (r, r'), and their sides (each once) to out (dimension set).
    void append(VertexId v, InterfaceRecords &out) const;
    /// Replaces v's records with from.records[first, last) (all v's, sorted by (r, r'); their
    /// sides in from); equal sides share one.
    void assign(VertexId v, const InterfaceRecords &from, std::size_t first, std::size_t last);

    /// Records and sides held now (for tests and measurements).
    std::size_t records() const;
    std::size_t liveSides() const { return refs_.size() - free_.size(); }

private:
    void release(std::uint32_t side);
    std::size_t dim_;
    std::vector<std::vector<Slot>> tables_;  ///< per vertex, sorted by key
    std::vector<double> sides_;              ///< 2 x dim per side: point, sigma
    std::vector<std::uint32_t> refs_;        ///< per side: the slots holding it (0: free)
    std::vector<std::uint32_t> free_;        ///< sides to reuse
    /// append's map from a side here to its index in out (kNoSide outside a call). A side is held
    /// by one vertex's records only (assign shares within a vertex; so does the builder).
    mutable std::vector<std::uint32_t> remap_;
};
}  // namespace bolt
