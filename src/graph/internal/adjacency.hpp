#pragma once
// Private to the graph module: the roadmap's adjacency lists, compact. Each vertex owns one slot
// of a pool of 32-bit neighbour ids, with room for a power of two of them; a full slot moves to
// one twice its size and the old one goes to a free list of its size for the next vertex that
// grows into it. The pool is a list of chunks of 2^20 ids (4 MB), so growing never copies the
// whole pool, and a slot never straddles two chunks. Per vertex: 8 bytes (slot offset, count and
// size class); per edge: two 4-byte entries in slots at most twice their size (a vertex with
// degree k uses a slot of 2^ceil(log2 k) ids).
//
// Neighbours stay in insertion order; erasing one shifts the rest down (order kept). Not
// thread-safe for writing; const members may be called from many threads while no one writes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bolt::detail
{
class Adjacency
{
public:
    /// The most neighbours one vertex may have: one chunk.
    static constexpr std::uint32_t kChunkBits = 20;
    static constexpr std::uint32_t kChunkSize = std::uint32_t(1) << kChunkBits;

    Adjacency();

    std::size_t numVertices() const { return heads_.size(); }
    void addVertex() { heads_.push_back(Head{}); }
    void reserveVertices(std::size_t n) { heads_.reserve(n); }
    /// Removes the last vertex; its neighbours must have dropped it already (degree 0 left for
    /// it to hold is fine: its slot is freed).
    void popVertex();

    std::uint32_t degree(std::uint32_t v) const { return heads_[v].count(); }
    /// v's neighbours, degree(v) of them, in insertion order; valid until the next write.
    const std::uint32_t *neighbors(std::uint32_t v) const
    {
        const Head &h = heads_[v];
        return h.count() ? at(h.offset) : nullptr;
    }
    /// Appends w to v's list (no check for repeats).
    void append(std::uint32_t v, std::uint32_t w);
    /// Removes w from v's list keeping the order of the rest; false when absent.
    bool erase(std::uint32_t v, std::uint32_t w);
    /// Room for `capacity` neighbours of v without moving its slot again.
    void reserve(std::uint32_t v, std::uint32_t capacity);

private:
    /// 8 bytes: the slot's offset, then the count (low 22 bits, at most kChunkSize) and the size
    /// class (high 10 bits; capacity 2^(class - 1), class 0: no slot).
    struct Head
    {
        std::uint32_t offset = 0;
        std::uint32_t packed = 0;
        std::uint32_t count() const { return packed & kCountMask; }
        std::uint32_t sizeClass() const { return packed >> kCountBits; }
        void set(std::uint32_t count, std::uint32_t sizeClass) { packed = count | (sizeClass << kCountBits); }
    };
    static constexpr std::uint32_t kCountBits = 22;
    static constexpr std::uint32_t kCountMask = (std::uint32_t(1) << kCountBits) - 1;
    static std::uint32_t capacityOf(std::uint32_t sizeClass)
    {
        return sizeClass ? std::uint32_t(1) << (sizeClass - 1) : 0;
    }

    std::uint32_t *at(std::uint32_t offset)
    {
        return chunks_[offset >> kChunkBits].data() + (offset & (kChunkSize - 1));
    }
    const std::uint32_t *at(std::uint32_t offset) const
    {
        return chunks_[offset >> kChunkBits].data() + (offset & (kChunkSize - 1));
    }
    std::uint32_t allocate(std::uint32_t sizeClass);
    void release(std::uint32_t offset, std::uint32_t sizeClass);
    /// Moves v's slot to one of sizeClass (larger than its count).
    void move(std::uint32_t v, std::uint32_t sizeClass);

    static constexpr std::uint32_t kNone = 0xffffffffu;
    static constexpr std::uint32_t kClasses = kChunkBits + 2;  // classes 1 .. kChunkBits + 1

    std::vector<Head> heads_;
    std::vector<std::vector<std::uint32_t>> chunks_;  ///< all but the last hold kChunkSize ids
    std::uint32_t freeHead_[kClasses];                ///< free slots, linked through their first id
};
}  // namespace bolt::detail
