#pragma once
// Small text helpers shared by the run layer's commands.
#include <string>
#include <vector>

namespace bolt::detail
{
/// "[a, b, c]"
inline std::string joinNames(const std::vector<std::string> &names)
{
    std::string s = "[";
    for (std::size_t i = 0; i < names.size(); ++i)
        s += (i ? ", " : "") + names[i];
    return s + "]";
}
}  // namespace bolt::detail
