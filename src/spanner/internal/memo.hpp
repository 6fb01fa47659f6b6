#pragma once
// The sampling phase's memo of check answers (SpannerBuilder, "Parallelism"): private to the
// spanner module, shared by the builder and its distributed parts (which ship memos between
// ranks: encodeMemo / decodeMemo).
#include <cmath>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "bolt/spanner/builder.hpp"
#include "bolt/util/bytes.hpp"
#include "bolt/util/hash.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
/// Answers of a pure check keyed by the exact bytes of its states: an open-addressing table over
/// keys stored flat, so that a sample's memo allocates nothing once grown (clear() keeps the
/// capacity; a map of string keys cost about 6 % of the sampling phase on the UR5).
class AnswerTable
{
public:
    /// The answer stored for the key a (and b, when not null; d doubles each), or else compute()'s,
    /// stored.
    template <class Compute>
    bool lookup(const double *a, const double *b, std::size_t d, Compute compute)
    {
        const std::size_t width = b ? 2 * d : d;
        std::uint64_t h = hashBits(a, d);
        if (b)
            h = hashBits(b, d, h);
        auto same = [&](std::size_t e)
        {
            const double *k = keys_.data() + e * width;
            return std::memcmp(k, a, d * sizeof(double)) == 0 && (!b || std::memcmp(k + d, b, d * sizeof(double)) == 0);
        };
        if (slots_.empty())
            slots_.assign(16, kEmpty);
        std::size_t i = h & (slots_.size() - 1);
        for (; slots_[i] != kEmpty; i = (i + 1) & (slots_.size() - 1))
            if (hashes_[slots_[i]] == h && same(slots_[i]))
                return answers_[slots_[i]] != 0;
        const bool answer = compute();
        slots_[i] = static_cast<std::uint32_t>(hashes_.size());
        hashes_.push_back(h);
        answers_.push_back(answer ? 1 : 0);
        keys_.insert(keys_.end(), a, a + d);
        if (b)
            keys_.insert(keys_.end(), b, b + d);
        if (2 * hashes_.size() > slots_.size())
            grow();
        return answer;
    }
    std::size_t size() const { return hashes_.size(); }
    /// Its entries as bytes (keys in insertion order, then the answers), for another rank.
    void encode(ByteWriter &w) const
    {
        w.putVector(keys_);
        w.putVector(answers_);
    }
    /// Replaces the entries with encoded ones (keys of `width` doubles: d, or 2 d for pairs).
    void decode(ByteReader &r, std::size_t d, bool pairs)
    {
        clear();
        const std::vector<double> keys = r.getVector<double>("memo keys");
        const std::vector<char> answers = r.getVector<char>("memo answers");
        const std::size_t width = pairs ? 2 * d : d;
        if (keys.size() != answers.size() * width)
            throw std::runtime_error("message: memo keys do not fit its answers");
        for (std::size_t e = 0; e < answers.size(); ++e)
        {
            const double *k = keys.data() + e * width;
            lookup(k, pairs ? k + d : nullptr, d, [&] { return answers[e] != 0; });
        }
    }
    void clear()
    {
        keys_.clear();
        hashes_.clear();
        answers_.clear();
        std::fill(slots_.begin(), slots_.end(), kEmpty);
    }

private:
    static constexpr std::uint32_t kEmpty = 0xffffffffu;
    void grow()
    {
        slots_.assign(2 * slots_.size(), kEmpty);
        for (std::uint32_t e = 0; e < hashes_.size(); ++e)
        {
            std::size_t i = hashes_[e] & (slots_.size() - 1);
            while (slots_[i] != kEmpty)
                i = (i + 1) & (slots_.size() - 1);
            slots_[i] = e;
        }
    }
    std::vector<double> keys_;  ///< entry e's key at [e * width, (e + 1) * width)
    std::vector<std::uint64_t> hashes_;
    std::vector<char> answers_;
    std::vector<std::uint32_t> slots_;  ///< entry indices, kEmpty for free slots
};
/// Answers of one sample's checks, keyed by the exact bytes of the states (checks are pure
/// functions of them), and its neighbour searches with the roadmap size they saw.
struct SpannerBuilder::Memo
{
    AnswerTable valid, motion;
    struct Near
    {
        std::vector<double> p;
        std::size_t graphSize = 0;
        std::vector<Neighbor> list;
    };
    std::vector<Near> near;
    void clear()
    {
        valid.clear();
        motion.clear();
        near.clear();
    }
    void encode(ByteWriter &w) const
    {
        valid.encode(w);
        motion.encode(w);
        w.put<std::uint64_t>(near.size());
        for (const Near &e : near)
        {
            w.putVector(e.p);
            w.put<std::uint64_t>(e.graphSize);
            w.putVector(e.list);
        }
    }
    /// `vertices`: the roadmap the memo is for (a neighbour list cannot have seen more).
    void decode(ByteReader &r, std::size_t d, std::size_t vertices)
    {
        valid.decode(r, d, false);
        motion.decode(r, d, true);
        near.clear();
        const auto n = r.get<std::uint64_t>("memo neighbour lists");
        if (n > r.remaining())
            throw std::runtime_error("message: cut short while reading memo neighbour lists");
        near.resize(static_cast<std::size_t>(n));
        for (Near &e : near)
        {
            e.p = r.getVector<double>("memo neighbour state");
            e.graphSize = static_cast<std::size_t>(r.get<std::uint64_t>("memo roadmap size"));
            e.list = r.getVector<Neighbor>("memo neighbours");
            if (e.p.size() != d || e.graphSize > vertices)
                throw std::runtime_error("message: a memo neighbour list does not fit the roadmap");
            for (const Neighbor &nb : e.list)
                if (nb.id >= e.graphSize)
                    throw std::runtime_error("message: a memo neighbour is not in the roadmap");
        }
    }
};

/// The space's checks through a memo (when one is set). Every motion the builder checks joins
/// two valid states (roadmap vertices, and samples it checked first), so its motion checks are
/// the inner space's checkMotionBetweenValid (at 1 thread: 10 % less sampling time on the UR5
/// with self collision only, 4 % in its work cell; docs/BENCHMARKS.md).
class SpannerBuilder::MemoSpace final : public CSpace
{
public:
    explicit MemoSpace(const CSpace &inner) : CSpace(inner.lower(), inner.upper()), inner_(inner) {}
    void setMemo(Memo *m) { memo_ = m; }
    bool isValid(const double *q) const override
    {
        if (!memo_)
            return inner_.isValid(q);
        return memo_->valid.lookup(q, nullptr, dimension(),
                                   [&]
                                   {
                                       ++misses_;
                                       return inner_.isValid(q);
                                   });
    }
    bool checkMotion(const double *a, const double *b) const override
    {
        if (!memo_)
            return inner_.checkMotionBetweenValid(a, b);
        return memo_->motion.lookup(a, b, dimension(),
                                    [&]
                                    {
                                        ++misses_;
                                        return inner_.checkMotionBetweenValid(a, b);
                                    });
    }
    /// Checks made through a memo that did not hold their answer.
    std::uint64_t misses() const { return misses_; }

private:
    const CSpace &inner_;
    Memo *memo_ = nullptr;
    mutable std::uint64_t misses_ = 0;  // one MemoSpace per thread: the commit's, or one prefetch's
};

struct SpannerBuilder::Prefetched
{
    std::vector<double> q;
    bool valid = false;
    Rng rng{0, 0};  ///< the sample's stream after its draw
    Memo memo;
    void encode(ByteWriter &w) const
    {
        w.putVector(q);
        w.put<std::uint8_t>(valid ? 1 : 0);
        w.put(rng.state());
        memo.encode(w);
    }
    void decode(ByteReader &r, std::size_t d, std::size_t vertices)
    {
        q = r.getVector<double>("sample state");
        if (q.size() != d)
            throw std::runtime_error("message: a sample has the wrong dimension");
        valid = r.get<std::uint8_t>("sample validity") != 0;
        rng = Rng::fromState(r.get<std::array<std::uint64_t, 4>>("sample stream"));
        memo.decode(r, d, vertices);
    }
};

}  // namespace bolt
