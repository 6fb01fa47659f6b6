#include "bolt/util/status.hpp"

namespace bolt
{
std::string Status::toString() const
{
    if (ok_)
        return "ok";
    std::string s;
    if (!file_.empty())
        s += file_ + ": ";
    if (!field_.empty())
        s += field_ + ": ";
    s += message_;
    return s;
}
}  // namespace bolt
