#include "bolt/util/status.hpp"

#include <cstdio>

namespace bolt
{
namespace
{
/// Control characters from the input (a YAML key with a newline, bytes of a binary file) are
/// written as escapes, so the error stays one line whatever the file held.
void appendOneLine(std::string &out, const std::string &part)
{
    for (const char ch : part)
    {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += ' ';
        else if (c < 0x20 || c == 0x7f)
        {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
        else
            out += ch;
    }
}
constexpr std::size_t kMaxLine = 2000;  ///< longer lines (a huge key quoted back) are cut
}  // namespace

std::string Status::toString() const
{
    if (ok_)
        return "ok";
    std::string s;
    if (!file_.empty())
    {
        appendOneLine(s, file_);
        s += ": ";
    }
    if (!field_.empty())
    {
        appendOneLine(s, field_);
        s += ": ";
    }
    appendOneLine(s, message_);
    if (s.size() > kMaxLine)
        s = s.substr(0, kMaxLine - 3) + "...";
    return s;
}
}  // namespace bolt
