#include "bolt/eval/separation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "bolt/util/rng.hpp"

namespace bolt
{
namespace
{
/// The bin of value v in [lo, hi] cut into n bins; n when v is out of range.
std::size_t binOf(double v, double lo, double hi, std::size_t n)
{
    const double x = (v - lo) / (hi - lo) * static_cast<double>(n);
    if (!(x >= 0) || x > static_cast<double>(n))
        return n;
    return std::min(static_cast<std::size_t>(x), n - 1);
}

/// Occupancy of every cell of the projection onto `joints`, `bins` per joint.
std::vector<char> occupancy(const CSpace &space, const std::vector<std::size_t> &joints, std::size_t bins,
                            std::size_t samples, std::uint64_t seed, std::size_t &checks)
{
    const std::size_t k = joints.size();
    std::size_t cells = 1;
    for (std::size_t i = 0; i < k; ++i)
        cells *= bins;
    std::vector<char> occupied(cells, 0);
    std::vector<double> q(space.dimension()), cellLo(k), cellHi(k);
    for (std::size_t c = 0; c < cells; ++c)
    {
        // The cell's range in each projected joint (the last bin ends at the upper bound).
        std::size_t rest = c;
        for (std::size_t i = k; i-- > 0;)
        {
            const std::size_t j = joints[i], b = rest % bins;
            rest /= bins;
            const double lo = space.lower()[j], w = (space.upper()[j] - lo) / static_cast<double>(bins);
            cellLo[i] = lo + w * static_cast<double>(b);
            cellHi[i] = b + 1 == bins ? space.upper()[j] : lo + w * static_cast<double>(b + 1);
        }
        Rng rng(seed, c);
        for (std::size_t s = 0; s < samples && !occupied[c]; ++s)
        {
            space.sampleUniform(rng, q.data());
            for (std::size_t i = k; i-- > 0;)
                q[joints[i]] = rng.uniform(cellLo[i], cellHi[i]);
            ++checks;
            occupied[c] = space.isValid(q.data()) ? 1 : 0;
        }
    }
    return occupied;
}

/// Labels the connected sets of occupied cells (side or corner neighbours; a wrapping joint's
/// ends are neighbours) in order of their first cell; returns their number.
std::size_t labelPieces(const CSpace &space, Projection &p, const std::vector<char> &occupied)
{
    const std::size_t k = p.joints.size(), n = p.bins;
    p.label.assign(occupied.size(), -1);
    int next = 0;
    std::deque<std::size_t> queue;
    std::vector<std::size_t> coord(k);
    std::size_t offsets = 1;  // every offset in {-1, 0, 1}^k (the zero one is skipped below)
    for (std::size_t i = 0; i < k; ++i)
        offsets *= 3;
    for (std::size_t start = 0; start < occupied.size(); ++start)
    {
        if (!occupied[start] || p.label[start] >= 0)
            continue;
        p.label[start] = next;
        queue.push_back(start);
        while (!queue.empty())
        {
            const std::size_t c = queue.front();
            queue.pop_front();
            std::size_t rest = c;
            for (std::size_t i = k; i-- > 0;)
            {
                coord[i] = rest % n;
                rest /= n;
            }
            for (std::size_t o = 0; o < offsets; ++o)
            {
                std::size_t code = o, cell = 0;
                bool inside = true, moved = false;
                for (std::size_t i = 0; i < k; ++i)
                {
                    const long step = static_cast<long>(code % 3) - 1;
                    code /= 3;
                    moved = moved || step != 0;
                    long x = static_cast<long>(coord[i]) + step;
                    if (x < 0 || x >= static_cast<long>(n))
                    {
                        if (!space.metric().wraps(p.joints[i]))
                        {
                            inside = false;
                            break;
                        }
                        x = (x + static_cast<long>(n)) % static_cast<long>(n);
                    }
                    cell = cell * n + static_cast<std::size_t>(x);
                }
                if (!inside || !moved || !occupied[cell] || p.label[cell] >= 0)
                    continue;
                p.label[cell] = next;
                queue.push_back(cell);
            }
        }
        ++next;
    }
    return static_cast<std::size_t>(next);
}
}  // namespace

JointPieces JointPieces::estimate(const CSpace &space, const SeparationOptions &o)
{
    JointPieces jp;
    if (o.bins < 2 || o.samplesPerBin == 0)
        return jp;
    jp.options_ = o;
    jp.lower_ = space.lower();
    jp.upper_ = space.upper();
    const std::size_t d = space.dimension();
    std::vector<std::vector<std::size_t>> sets;
    for (std::size_t j = 0; j < d; ++j)
        sets.push_back({j});
    if (o.pairBins >= 2 && o.pairSamples > 0)
        for (std::size_t i = 0; i < d; ++i)
            for (std::size_t j = i + 1; j < d; ++j)
                sets.push_back({i, j});
    if (o.tripleBins >= 2 && o.tripleSamples > 0)
        for (std::size_t i = 0; i < d; ++i)
            for (std::size_t j = i + 1; j < d; ++j)
                for (std::size_t k = j + 1; k < d; ++k)
                    sets.push_back({i, j, k});
    const std::size_t automatic = sets.size();
    if (!o.sets.empty() && (o.setBins < 2 || o.setSamples == 0))
        throw std::invalid_argument("JointPieces: sets need setBins >= 2 and setSamples > 0");
    for (std::vector<std::size_t> set : o.sets)
    {
        std::sort(set.begin(), set.end());
        if (set.empty() || set.size() > 3 || std::adjacent_find(set.begin(), set.end()) != set.end() || set.back() >= d)
            throw std::invalid_argument("JointPieces: a set names 1 to 3 different joints of the space");
        sets.push_back(std::move(set));
    }
    for (std::size_t s = 0; s < sets.size(); ++s)
    {
        Projection p;
        p.joints = sets[s];
        const std::size_t k = p.joints.size();
        const bool single = k == 1, listed = s >= automatic;
        p.bins = listed ? o.setBins : single ? o.bins : k == 2 ? o.pairBins : o.tripleBins;
        const std::size_t samples = listed   ? o.setSamples
                                    : single ? o.samplesPerBin
                                    : k == 2 ? o.pairSamples
                                             : o.tripleSamples;
        const std::vector<char> occupied = occupancy(space, p.joints, p.bins, samples, mixSeed(o.seed, s), jp.checks_);
        p.pieces = labelPieces(space, p, occupied);
        if (single && !listed && p.pieces > 1)
        {
            // The empty runs between pieces (either way round on a circle).
            const std::size_t j = p.joints[0], n = p.bins;
            const double lo = space.lower()[j], w = (space.upper()[j] - lo) / static_cast<double>(n);
            for (std::size_t b = 0; b < n;)
            {
                if (occupied[b])
                {
                    ++b;
                    continue;
                }
                std::size_t e = b;
                while (e < n && !occupied[e])
                    ++e;
                if ((b > 0 && e < n) || space.metric().wraps(j))
                    jp.bands_.push_back({j, lo + w * static_cast<double>(b),
                                         e == n ? space.upper()[j] : lo + w * static_cast<double>(e)});
                b = e;
            }
        }
        jp.projections_.push_back(std::move(p));
    }
    return jp;
}

int JointPieces::piece(std::size_t p, const double *q) const
{
    if (p >= projections_.size())
        return -1;
    const Projection &pr = projections_[p];
    std::size_t cell = 0;
    for (const std::size_t j : pr.joints)
    {
        const std::size_t b = binOf(q[j], lower_[j], upper_[j], pr.bins);
        if (b == pr.bins)
            return -1;
        cell = cell * pr.bins + b;
    }
    return pr.label[cell];
}

std::size_t JointPieces::separatingProjection(const double *a, const double *b) const
{
    for (std::size_t p = 0; p < projections_.size(); ++p)
    {
        if (projections_[p].pieces < 2)
            continue;
        const int pa = piece(p, a), pb = piece(p, b);
        if (pa >= 0 && pb >= 0 && pa != pb)
            return p;
    }
    return kNone;
}
}  // namespace bolt
