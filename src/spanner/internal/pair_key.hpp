#pragma once
// The key of an unordered vertex pair in the builder's tables: (min << 32) | max.
#include <cstdint>
#include <utility>

#include "bolt/graph/roadmap.hpp"

namespace bolt::detail
{
inline std::uint64_t pairKey(VertexId a, VertexId b)
{
    if (a > b)
        std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
}
inline VertexId keyFirst(std::uint64_t k)
{
    return static_cast<VertexId>(k >> 32);
}
inline VertexId keySecond(std::uint64_t k)
{
    return static_cast<VertexId>(k & 0xffffffffu);
}
}  // namespace bolt::detail
