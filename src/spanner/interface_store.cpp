#include "bolt/spanner/interface_store.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "internal/pair_key.hpp"

namespace bolt
{
namespace
{
bool keyLess(const InterfaceStore::Slot &x, std::uint64_t key)
{
    return x.key < key;
}
}  // namespace

void InterfaceStore::reset(std::size_t n)
{
    tables_.clear();
    tables_.resize(n);
    sides_.clear();
    refs_.clear();
    free_.clear();
}

const InterfaceStore::Slot *InterfaceStore::find(VertexId v, std::uint64_t key) const
{
    const std::vector<Slot> &t = tables_[v];
    auto it = std::lower_bound(t.begin(), t.end(), key, keyLess);
    return it != t.end() && it->key == key ? &*it : nullptr;
}

InterfaceStore::Slot &InterfaceStore::slot(VertexId v, std::uint64_t key)
{
    std::vector<Slot> &t = tables_[v];
    auto it = std::lower_bound(t.begin(), t.end(), key, keyLess);
    if (it == t.end() || it->key != key)
    {
        Slot x;
        x.key = key;
        it = t.insert(it, x);
    }
    return *it;
}

void InterfaceStore::clear(VertexId v)
{
    for (const Slot &x : tables_[v])
    {
        if (x.hasA())
            release(x.a);
        if (x.hasB())
            release(x.b);
    }
    std::vector<Slot>().swap(tables_[v]);  // give the memory back: most tables are not refilled
}

std::uint32_t InterfaceStore::addSide(const double *point, const double *sigma)
{
    std::uint32_t side;
    if (!free_.empty())
    {
        side = free_.back();
        free_.pop_back();
    }
    else
    {
        if (refs_.size() >= kNoSide)
            throw std::length_error("InterfaceStore: more interface sides than 32-bit indices number");
        side = static_cast<std::uint32_t>(refs_.size());
        refs_.push_back(0);
        sides_.resize(sides_.size() + 2 * dim_);
    }
    double *p = sides_.data() + 2 * dim_ * side;
    std::copy(point, point + dim_, p);
    std::copy(sigma, sigma + dim_, p + dim_);
    return side;
}

void InterfaceStore::setSide(Slot &x, bool first, std::uint32_t side)
{
    std::uint32_t &held = first ? x.a : x.b;
    ++refs_[side];
    if (held != kNoSide)
        release(held);
    held = side;
}

void InterfaceStore::release(std::uint32_t side)
{
    if (--refs_[side] == 0)
        free_.push_back(side);
}

InterfaceData InterfaceStore::data(const Slot &x) const
{
    InterfaceData out;
    out.d = x.d;
    if (x.hasA())
        out.set(true, point(x.a), sigma(x.a), dim_);
    if (x.hasB())
        out.set(false, point(x.b), sigma(x.b), dim_);
    return out;
}

void InterfaceStore::assign(VertexId v, const InterfaceRecord *first, const InterfaceRecord *last)
{
    for (const InterfaceRecord *rec = first; rec != last; ++rec)
        if (rec != first && detail::pairKey(rec[-1].r, rec[-1].rp) >= detail::pairKey(rec->r, rec->rp))
            throw std::invalid_argument("InterfaceStore::assign: the records are not sorted by (r, r')");
    clear(v);
    std::vector<Slot> &t = tables_[v];
    t.reserve(static_cast<std::size_t>(last - first));
    // Sides equal to the bit share one: by content hash, then compared.
    std::unordered_multimap<std::uint64_t, std::uint32_t> seen;
    const std::size_t bytes = 2 * dim_ * sizeof(double);
    auto sideOf = [&](const double *values) -> std::uint32_t
    {
        std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
        const auto *c = reinterpret_cast<const unsigned char *>(values);
        for (std::size_t i = 0; i < bytes; ++i)
            h = (h ^ c[i]) * 1099511628211ull;
        auto [lo, hi] = seen.equal_range(h);
        for (auto it = lo; it != hi; ++it)
            if (std::memcmp(point(it->second), values, bytes) == 0)
                return it->second;
        const std::uint32_t side = addSide(values, values + dim_);
        seen.emplace(h, side);
        return side;
    };
    for (const InterfaceRecord *rec = first; rec != last; ++rec)
    {
        Slot x;
        x.key = detail::pairKey(rec->r, rec->rp);
        x.d = rec->data.d;
        t.push_back(x);
        Slot &y = t.back();
        if (rec->data.hasA)
            setSide(y, true, sideOf(rec->data.pointA()));
        if (rec->data.hasB)
            setSide(y, false, sideOf(rec->data.pointB()));
    }
}

std::size_t InterfaceStore::records() const
{
    std::size_t n = 0;
    for (const auto &t : tables_)
        n += t.size();
    return n;
}
}  // namespace bolt
