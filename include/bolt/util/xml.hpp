#pragma once
// Text for XML files we write (GraphML exports, generated SRDF).
#include <string>

namespace bolt
{
/// `s` with & < > " replaced by their entities: safe in element text and attribute values.
std::string xmlEscape(const std::string &s);
}  // namespace bolt
