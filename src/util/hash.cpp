#include "bolt/util/hash.hpp"

#include <cstdio>
#include <fstream>
#include <vector>

namespace bolt
{
void Fnv1a::update(const void *data, std::size_t bytes)
{
    const auto *p = static_cast<const unsigned char *>(data);
    for (std::size_t i = 0; i < bytes; ++i)
    {
        h_ ^= p[i];
        h_ *= 0x100000001b3ULL;
    }
}

std::string toHex64(std::uint64_t v)
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

std::string Fnv1a::hex() const
{
    return toHex64(h_);
}

std::string hashFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return {};
    Fnv1a h;
    std::vector<char> buf(1 << 16);
    while (in)
    {
        in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
        h.update(buf.data(), static_cast<std::size_t>(in.gcount()));
    }
    return h.hex();
}
}  // namespace bolt
