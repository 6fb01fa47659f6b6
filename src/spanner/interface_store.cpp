#include "bolt/spanner/interface_store.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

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
        release(x.a);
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
    if (side != kBare)
        ++refs_[side];
    release(held);
    held = side;
}

void InterfaceStore::bareSide(Slot &x, bool first)
{
    setSide(x, first, kBare);
    x.d = std::numeric_limits<double>::infinity();
}

void InterfaceStore::release(std::uint32_t side)
{
    if (side != kNoSide && side != kBare && --refs_[side] == 0)
        free_.push_back(side);
}

InterfaceData InterfaceStore::data(const Slot &x) const
{
    return InterfaceData::of(x.d, x.pointsA() ? point(x.a) : nullptr, x.pointsB() ? point(x.b) : nullptr, dim_);
}

void InterfaceStore::append(VertexId v, InterfaceRecords &out) const
{
    out.dim = dim_;
    if (remap_.size() < refs_.size())
        remap_.resize(refs_.size(), kNoSide);
    auto outSide = [&](std::uint32_t side)
    {
        if (side == kBare)
            return side;
        if (remap_[side] == kNoSide)
            remap_[side] = out.addSide(point(side), sigma(side));
        return remap_[side];
    };
    for (const Slot &x : tables_[v])
    {
        InterfaceRecord rec{v, detail::keyFirst(x.key), detail::keySecond(x.key), kNoSide, kNoSide, x.d};
        if (x.hasA())
            rec.a = outSide(x.a);
        if (x.hasB())
            rec.b = outSide(x.b);
        out.records.push_back(rec);
    }
    for (const Slot &x : tables_[v])
        for (std::uint32_t side : {x.a, x.b})
            if (side != kNoSide && side != kBare)
                remap_[side] = kNoSide;
}

void InterfaceStore::assign(VertexId v, const InterfaceRecords &from, std::size_t first, std::size_t last)
{
    const InterfaceRecord *recs = from.records.data();
    for (std::size_t i = first + 1; i < last; ++i)
        if (detail::pairKey(recs[i - 1].r, recs[i - 1].rp) >= detail::pairKey(recs[i].r, recs[i].rp))
            throw std::invalid_argument("InterfaceStore::assign: the records are not sorted by (r, r')");
    if (last > first && from.dim != dim_)
        throw std::invalid_argument("InterfaceStore::assign: the records' sides have another dimension");
    clear(v);
    std::vector<Slot> &t = tables_[v];
    t.reserve(last - first);
    InterfaceSideSharer<InterfaceStore> share(*this, dim_);  // equal sides (to the bit) share one
    for (std::size_t i = first; i < last; ++i)
    {
        Slot x;
        x.key = detail::pairKey(recs[i].r, recs[i].rp);
        x.d = recs[i].d;
        t.push_back(x);
        Slot &y = t.back();
        if (recs[i].hasA())
            setSide(y, true, recs[i].pointsA() ? share.side(v, from.point(recs[i].a)) : kBare);
        if (recs[i].hasB())
            setSide(y, false, recs[i].pointsB() ? share.side(v, from.point(recs[i].b)) : kBare);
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
