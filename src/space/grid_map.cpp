#include "bolt/space/grid_map.hpp"

#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>

#include "bolt/util/hash.hpp"

namespace bolt
{
namespace
{
/// Netpbm header/ASCII token reader: skips whitespace and '#' comments.
class Tokens
{
public:
    explicit Tokens(const std::string &data) : d_(data) {}
    bool next(long &value)
    {
        skip();
        if (pos_ >= d_.size() || !std::isdigit(static_cast<unsigned char>(d_[pos_])))
            return false;
        value = 0;
        while (pos_ < d_.size() && std::isdigit(static_cast<unsigned char>(d_[pos_])))
        {
            value = value * 10 + (d_[pos_] - '0');
            if (value > 100000000)
                return false;
            ++pos_;
        }
        return true;
    }
    /// After the maxval: exactly one whitespace byte precedes the binary raster.
    bool binaryStart(std::size_t &start)
    {
        if (pos_ >= d_.size() || !std::isspace(static_cast<unsigned char>(d_[pos_])))
            return false;
        start = pos_ + 1;
        return true;
    }
    std::size_t pos() const { return pos_; }
    void setPos(std::size_t p) { pos_ = p; }

private:
    void skip()
    {
        while (pos_ < d_.size())
        {
            if (std::isspace(static_cast<unsigned char>(d_[pos_])))
                ++pos_;
            else if (d_[pos_] == '#')
                while (pos_ < d_.size() && d_[pos_] != '\n')
                    ++pos_;
            else
                break;
        }
    }
    const std::string &d_;
    std::size_t pos_ = 0;
};
}  // namespace

Result<GridMap> loadGridMap(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Status::error(path, "file", "cannot open map file");
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() < 2 || data[0] != 'P' || (data[1] != '2' && data[1] != '3' && data[1] != '5' && data[1] != '6'))
        return Status::error(path, "magic", "not a PGM/PPM image (expected P2, P3, P5 or P6)");
    const char kind = data[1];
    const int channels = (kind == '3' || kind == '6') ? 3 : 1;
    const bool binary = (kind == '5' || kind == '6');
    Tokens tok(data);
    tok.setPos(2);
    long w = 0, h = 0, maxval = 0;
    if (!tok.next(w) || w <= 0)
        return Status::error(path, "width", "missing or not a positive integer");
    if (!tok.next(h) || h <= 0)
        return Status::error(path, "height", "missing or not a positive integer");
    constexpr long kMaxSide = 1L << 20, kMaxPixels = 64L * 1024 * 1024;
    if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
        return Status::error(path, "width", "image too large (at most 64 Mi pixels, sides up to 2^20)");
    if (!tok.next(maxval) || maxval <= 0 || maxval > 65535)
        return Status::error(path, "maxval", "missing or outside 1..65535");
    const std::size_t n = static_cast<std::size_t>(w * h) * channels;
    // The header's size is checked against the bytes there before anything that size is made
    // (a short file must not cost gigabytes: tools/fuzz.sh).
    std::size_t start = 0;
    const std::size_t bytesPer = maxval > 255 ? 2 : 1;
    if (binary)
    {
        if (!tok.binaryStart(start))
            return Status::error(path, "maxval", "no whitespace before the pixel data");
        if (data.size() < start + n * bytesPer)
            return Status::error(path, "pixel data",
                                 "truncated: expected " + std::to_string(n * bytesPer) + " bytes, found " +
                                     std::to_string(data.size() - start));
    }
    else if (data.size() < tok.pos() + 2 * n - 1)  // n numbers need n digits and n - 1 separators
        return Status::error(path, "pixel data",
                             "truncated: " + std::to_string(n) + " samples cannot fit in the " +
                                 std::to_string(data.size() - tok.pos()) + " bytes left");
    GridMap map;
    map.width = static_cast<int>(w);
    map.height = static_cast<int>(h);
    map.path = path;
    map.obstacle.assign(static_cast<std::size_t>(w * h), 0);
    std::vector<long> samples(n);
    if (binary)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto *p = reinterpret_cast<const unsigned char *>(data.data() + start + i * bytesPer);
            samples[i] = bytesPer == 2 ? (p[0] << 8 | p[1]) : p[0];
        }
    }
    else
    {
        for (std::size_t i = 0; i < n; ++i)
            if (!tok.next(samples[i]))
                return Status::error(path, "pixel data",
                                     "expected " + std::to_string(n) + " samples, found " + std::to_string(i));
    }
    for (std::size_t i = 0; i < n; ++i)
        if (samples[i] > maxval)
            return Status::error(path, "pixel data", "sample above maxval at index " + std::to_string(i));
    for (std::size_t p = 0; p < static_cast<std::size_t>(w * h); ++p)
    {
        long sum = 0;
        for (int c = 0; c < channels; ++c)
            sum += samples[p * channels + c];
        // brightness < maxval / 2  <=>  2 * sum < maxval * channels
        map.obstacle[p] = (2 * sum < maxval * channels) ? 1 : 0;
    }
    Fnv1a hsh;
    hsh.update(data.data(), data.size());
    map.contentHash = hsh.hex();
    return map;
}
}  // namespace bolt
