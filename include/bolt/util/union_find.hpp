#pragma once
// Union-find (disjoint sets) over ids 0..size()-1, the one of Bolt (the roadmap's components,
// the planner's repair). Deterministic: the smaller root becomes the root of a union, so every
// root is its set's smallest id whatever the order of the unions. find() halves paths as it
// walks; findReadOnly() does not write, for many readers at once while nobody writes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bolt
{
class UnionFind
{
public:
    using Id = std::uint32_t;

    explicit UnionFind(std::size_t n = 0) { grow(n); }
    std::size_t size() const { return parent_.size(); }
    void reserve(std::size_t n) { parent_.reserve(n); }
    /// Adds singletons up to n ids (nothing when size() >= n).
    void grow(std::size_t n)
    {
        while (parent_.size() < n)
            parent_.push_back(static_cast<Id>(parent_.size()));
    }
    /// Adds one singleton; returns its id.
    Id add()
    {
        parent_.push_back(static_cast<Id>(parent_.size()));
        return parent_.back();
    }
    /// Drops the last id; it must be a singleton nobody points at (a vertex that never joined).
    void pop() { parent_.pop_back(); }
    /// Every id its own set again.
    void reset()
    {
        for (std::size_t i = 0; i < parent_.size(); ++i)
            parent_[i] = static_cast<Id>(i);
    }

    Id find(Id a)
    {
        while (parent_[a] != a)
        {
            parent_[a] = parent_[parent_[a]];
            a = parent_[a];
        }
        return a;
    }
    Id findReadOnly(Id a) const
    {
        while (parent_[a] != a)
            a = parent_[a];
        return a;
    }
    /// Joins the sets of a and b; false when they were one already.
    bool unite(Id a, Id b)
    {
        a = find(a);
        b = find(b);
        if (a == b)
            return false;
        if (a < b)
            parent_[b] = a;
        else
            parent_[a] = b;
        return true;
    }
    /// Points every id at its root, so that findReadOnly takes one step.
    void compressAll()
    {
        for (std::size_t i = 0; i < parent_.size(); ++i)
            find(static_cast<Id>(i));
    }

private:
    std::vector<Id> parent_;
};
}  // namespace bolt
