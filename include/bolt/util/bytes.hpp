#pragma once
// Plain byte encoding of values for messages between ranks (bolt/util/peers.hpp): fixed-width
// integers and doubles copied as they are in memory. The ranks of one build run the same binary
// on machines of one architecture (the cluster module refuses others), so no byte swapping.
// ByteReader checks every read against the end: a short or garbled message throws
// std::runtime_error naming what was being read, never reads past the buffer.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bolt/util/peers.hpp"

namespace bolt
{
/// The encoding, over any sink of bytes: Out has putBytes(const void *, std::size_t).
template <class Out>
class BytePutter
{
public:
    template <class T>
    void put(const T &v)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        out().putBytes(&v, sizeof(T));
    }
    template <class T>
    void putArray(const T *v, std::size_t n)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        out().putBytes(v, n * sizeof(T));
    }
    /// A count, then the elements.
    template <class T>
    void putVector(const std::vector<T> &v)
    {
        put<std::uint64_t>(v.size());
        putArray(v.data(), v.size());
    }
    void putString(const std::string &s)
    {
        put<std::uint64_t>(s.size());
        putArray(s.data(), s.size());
    }

private:
    Out &out() { return static_cast<Out &>(*this); }
};

/// Encodes into memory.
class ByteWriter : public BytePutter<ByteWriter>
{
public:
    void putBytes(const void *data, std::size_t n)
    {
        const auto *p = static_cast<const std::uint8_t *>(data);
        out_.insert(out_.end(), p, p + n);
    }
    std::size_t size() const { return out_.size(); }
    Bytes take() { return std::move(out_); }

private:
    Bytes out_;
};

class ByteReader
{
public:
    ByteReader(const std::uint8_t *data, std::size_t size) : p_(data), end_(data + size) {}
    explicit ByteReader(const Bytes &b) : ByteReader(b.data(), b.size()) {}
    template <class T>
    T get(const char *what)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, p_, sizeof(T));
        p_ += sizeof(T);
        return v;
    }
    template <class T>
    void getArray(T *v, std::size_t n, const char *what)
    {
        if (n > remaining() / sizeof(T))
            fail(what);
        if (n == 0)
            return;  // (v may be null: an empty vector's data)
        std::memcpy(v, p_, n * sizeof(T));
        p_ += n * sizeof(T);
    }
    template <class T>
    std::vector<T> getVector(const char *what)
    {
        const auto n = get<std::uint64_t>(what);
        if (n > remaining() / sizeof(T))
            fail(what);
        std::vector<T> v(static_cast<std::size_t>(n));
        getArray(v.data(), v.size(), what);
        return v;
    }
    std::string getString(const char *what)
    {
        const auto n = get<std::uint64_t>(what);
        if (n > remaining())
            fail(what);
        std::string s(reinterpret_cast<const char *>(p_), static_cast<std::size_t>(n));
        p_ += n;
        return s;
    }
    std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
    bool atEnd() const { return p_ == end_; }
    /// Throws unless every byte was read.
    void expectEnd(const char *what) const
    {
        if (!atEnd())
            throw std::runtime_error(std::string("message: ") + std::to_string(remaining()) +
                                     " bytes left over after " + what);
    }

private:
    void need(std::size_t n, const char *what) const
    {
        if (n > remaining())
            fail(what);
    }
    [[noreturn]] static void fail(const char *what)
    {
        throw std::runtime_error(std::string("message: cut short while reading ") + what);
    }
    const std::uint8_t *p_, *end_;
};
}  // namespace bolt
