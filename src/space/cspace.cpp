#include "bolt/space/cspace.hpp"

#include <cmath>
#include <stdexcept>

#include "bolt/util/l1.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
CSpace::CSpace(std::vector<double> lower, std::vector<double> upper, std::vector<std::uint8_t> wraps)
    : lower_(std::move(lower)), upper_(std::move(upper))
{
    if (lower_.empty() || lower_.size() != upper_.size())
        throw std::invalid_argument("CSpace: bounds must be non-empty and of equal size");
    if (!wraps.empty() && wraps.size() != lower_.size())
        throw std::invalid_argument("CSpace: wrap flags must be empty or one per dimension");
    for (std::size_t i = 0; i < lower_.size(); ++i)
    {
        if (!(lower_[i] < upper_[i]))
            throw std::invalid_argument("CSpace: lower bound must be below upper bound");
        if (!wraps.empty() && wraps[i] && !(lower_[i] == -kPi && upper_[i] == kPi))
            throw std::invalid_argument("CSpace: a continuous (wrapping) dimension must have bounds [-pi, pi]");
    }
    metric_ = L1Metric(lower_.size(), std::move(wraps));
}

double CSpace::maximumExtent() const
{
    double s = 0.0;
    for (std::size_t i = 0; i < dimension(); ++i)
        s += (upper_[i] - lower_[i]) * (upper_[i] - lower_[i]);
    return std::sqrt(s);
}

bool CSpace::inBounds(const double *q) const
{
    for (std::size_t i = 0; i < dimension(); ++i)
        if (!(q[i] >= lower_[i] && q[i] <= upper_[i]))
            return false;
    return true;
}

void CSpace::sampleUniform(Rng &rng, double *out) const
{
    for (std::size_t i = 0; i < dimension(); ++i)
        out[i] = rng.uniform(lower_[i], upper_[i]);
}

bool CSpace::sampleL1Ball(Rng &rng, const double *center, double radius, double *out, int maxTries) const
{
    for (int attempt = 0; attempt < maxTries; ++attempt)
    {
        sampleInL1Ball(rng, center, radius, dimension(), out);
        metric_.normalize(out);
        if (inBounds(out))
            return true;
    }
    return false;
}

void sampleInL1Ball(Rng &rng, const double *center, double radius, std::size_t d, double *out)
{
    // Direction uniform on the L1 sphere: normalised exponentials with random signs; radius
    // r * U^(1/d) makes the point uniform in the ball.
    double sum = 0.0;
    for (std::size_t i = 0; i < d; ++i)
    {
        out[i] = rng.exponential();
        sum += out[i];
    }
    const double r = radius * std::pow(rng.uniform01(), 1.0 / static_cast<double>(d));
    for (std::size_t i = 0; i < d; ++i)
    {
        const double sign = (rng.next() >> 63) ? 1.0 : -1.0;
        out[i] = center[i] + sign * r * out[i] / sum;
    }
}
}  // namespace bolt
