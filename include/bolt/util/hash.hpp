#pragma once
// FNV-1a 64-bit content hashes: the roadmap content hash and job hashes. Not cryptographic;
// it detects change and corruption, and is stable across platforms (bytes are hashed
// little-endian as stored).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace bolt
{
/// A value's bytes and a string (as uint64 length + bytes) fed to any hasher with
/// update(data, bytes): the one encoding of every hash of the project (CRTP).
template <class Hasher>
class HashUpdates
{
public:
    template <typename T>
    void updateValue(const T &v)
    {
        self().update(&v, sizeof(T));
    }
    void updateString(const std::string &s)
    {
        updateValue<std::uint64_t>(s.size());
        self().update(s.data(), s.size());
    }

private:
    Hasher &self() { return static_cast<Hasher &>(*this); }
};

class Fnv1a : public HashUpdates<Fnv1a>
{
public:
    void update(const void *data, std::size_t bytes);
    std::uint64_t digest() const { return h_; }
    /// 16 lower-case hex digits.
    std::string hex() const;

private:
    std::uint64_t h_ = 0xcbf29ce484222325ULL;
};
std::string toHex64(std::uint64_t v);

/// A hash of doubles to the bit for in-memory tables (a multiply and xor-shift per value, about
/// 8x FNV-1a's speed): never stored, so free to change; stored hashes are Fnv1a (and the
/// storage module's XXH3). `h` continues an earlier call's result.
inline std::uint64_t hashBits(const double *x, std::size_t n, std::uint64_t h = 0x9e3779b97f4a7c15ull)
{
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint64_t bits;
        std::memcpy(&bits, x + i, sizeof bits);
        h = (h ^ bits) * 0xff51afd7ed558ccdull;
        h ^= h >> 32;
    }
    return h;
}
/// Hash of a file's bytes; empty string when it cannot be read.
std::string hashFile(const std::string &path);
}  // namespace bolt
