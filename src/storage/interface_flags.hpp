#pragma once
// The flags byte of an interface record, as a checkpoint (/checkpoint/interface_flags, from format
// 4) and a checkpoint log record (from version 2) store it: bit 0 side A set, bit 1 side B set,
// bit 2 side A bare, bit 3 side B bare (set without points: kBareInterfaceSide). Older layouts use
// bits 0 and 1 only, and give every record with a side set its points.
#include <cstdint>

#include "bolt/spanner/state.hpp"

namespace bolt::detail
{
inline std::uint8_t interfaceFlagsOf(const InterfaceRecord &r, bool bareSides = true)
{
    const bool bareA = bareSides && r.hasA() && !r.pointsA(), bareB = bareSides && r.hasB() && !r.pointsB();
    return static_cast<std::uint8_t>((r.hasA() ? 1 : 0) | (r.hasB() ? 2 : 0) | (bareA ? 4 : 0) | (bareB ? 8 : 0));
}

/// Whether `flags` is a set of sides: at most bits 0-3 (0-1 without bare sides), a bare side set.
inline bool interfaceFlagsValid(std::uint8_t flags, bool bareSides)
{
    return bareSides ? flags <= 15 && ((flags >> 2) & ~flags & 3) == 0 : flags <= 3;
}

/// Whether a record with these (valid) flags has its points stored: a side set and not bare.
inline bool interfaceFlagsKeepPoints(std::uint8_t flags)
{
    return ((flags & 1) != 0 && (flags & 4) == 0) || ((flags & 2) != 0 && (flags & 8) == 0);
}
}  // namespace bolt::detail
