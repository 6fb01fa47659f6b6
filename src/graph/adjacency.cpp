#include "internal/adjacency.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace bolt::detail
{
Adjacency::Adjacency()
{
    std::fill(std::begin(freeHead_), std::end(freeHead_), kNone);
}

std::uint32_t Adjacency::allocate(std::uint32_t sizeClass)
{
    const std::uint32_t cap = capacityOf(sizeClass);
    if (std::uint32_t off = freeHead_[sizeClass]; off != kNone)
    {
        freeHead_[sizeClass] = *at(off);
        return off;
    }
    // Bump allocation at the end of the last chunk; what is left of a chunk too small for this
    // slot goes to the free lists, in power-of-two pieces.
    if (chunks_.empty() || chunks_.back().size() + cap > kChunkSize)
    {
        if (!chunks_.empty())
        {
            auto used = static_cast<std::uint32_t>(chunks_.back().size());
            const auto base = static_cast<std::uint32_t>((chunks_.size() - 1) << kChunkBits);
            chunks_.back().resize(kChunkSize);
            for (std::uint32_t c = kClasses - 1; c >= 1; --c)
                while (kChunkSize - used >= capacityOf(c))
                {
                    release(base + used, c);
                    used += capacityOf(c);
                }
        }
        if (chunks_.size() >= (std::size_t(1) << (32 - kChunkBits)) - 1)
            throw std::length_error("Roadmap: more than 2^32 adjacency entries");
        chunks_.emplace_back();
    }
    auto &last = chunks_.back();
    const auto off = static_cast<std::uint32_t>(((chunks_.size() - 1) << kChunkBits) + last.size());
    if (last.capacity() < last.size() + cap)
        last.reserve(std::min<std::size_t>(kChunkSize, std::max<std::size_t>(2 * last.capacity(), last.size() + cap)));
    last.resize(last.size() + cap);
    return off;
}

void Adjacency::release(std::uint32_t offset, std::uint32_t sizeClass)
{
    *at(offset) = freeHead_[sizeClass];
    freeHead_[sizeClass] = offset;
}

void Adjacency::move(std::uint32_t v, std::uint32_t sizeClass)
{
    if (sizeClass >= kClasses)
        throw std::length_error("Roadmap: a vertex with more than 2^20 neighbours");
    const std::uint32_t off = allocate(sizeClass);  // may move chunks_.back(): offsets only below
    Head &h = heads_[v];
    if (h.count())
        std::memcpy(at(off), at(h.offset), h.count() * sizeof(std::uint32_t));
    if (h.sizeClass())
        release(h.offset, h.sizeClass());
    h.offset = off;
    h.set(h.count(), sizeClass);
}

void Adjacency::append(std::uint32_t v, std::uint32_t w)
{
    Head &h = heads_[v];
    if (h.count() == capacityOf(h.sizeClass()))
        move(v, h.sizeClass() ? h.sizeClass() + 1 : 2);  // first slot: room for 2
    Head &g = heads_[v];
    at(g.offset)[g.count()] = w;
    g.set(g.count() + 1, g.sizeClass());
}

bool Adjacency::erase(std::uint32_t v, std::uint32_t w)
{
    Head &h = heads_[v];
    const std::uint32_t n = h.count();
    if (n == 0)
        return false;
    std::uint32_t *p = at(h.offset);
    std::uint32_t *hit = std::find(p, p + n, w);
    if (hit == p + n)
        return false;
    std::memmove(hit, hit + 1, static_cast<std::size_t>(p + n - hit - 1) * sizeof(std::uint32_t));
    h.set(n - 1, h.sizeClass());
    return true;
}

void Adjacency::reserve(std::uint32_t v, std::uint32_t capacity)
{
    if (capacity <= capacityOf(heads_[v].sizeClass()))
        return;
    std::uint32_t c = 1;
    while (capacityOf(c) < capacity)
        ++c;
    move(v, c);
}

void Adjacency::popVertex()
{
    const Head h = heads_.back();
    if (h.sizeClass())
        release(h.offset, h.sizeClass());
    heads_.pop_back();
}
}  // namespace bolt::detail
