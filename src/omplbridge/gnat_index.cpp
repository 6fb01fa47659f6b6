#include "bolt/omplbridge/gnat_index.hpp"

#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "bolt/util/l1.hpp"

namespace bolt
{
namespace
{
constexpr std::uint32_t kQueryId = std::numeric_limits<std::uint32_t>::max();
}

struct GnatIndex::Impl
{
    std::size_t dim;
    std::vector<double> points;
    mutable std::vector<double> query;  // the point behind kQueryId
    ompl::NearestNeighborsGNAT<std::uint32_t> gnat;

    const double *at(std::uint32_t id) const { return id == kQueryId ? query.data() : points.data() + id * dim; }
    double distance(std::uint32_t a, std::uint32_t b) const { return l1Distance(at(a), at(b), dim); }
    std::vector<Neighbor> sorted(const std::vector<std::uint32_t> &ids) const
    {
        std::vector<Neighbor> out;
        out.reserve(ids.size());
        for (std::uint32_t id : ids)
            out.push_back({distance(id, kQueryId), id});
        std::sort(out.begin(), out.end());
        return out;
    }
};

GnatIndex::GnatIndex(std::size_t dimension) : impl_(std::make_unique<Impl>())
{
    impl_->dim = dimension;
    impl_->query.resize(dimension);
    Impl *self = impl_.get();
    impl_->gnat.setDistanceFunction([self](const std::uint32_t &a, const std::uint32_t &b)
                                    { return self->distance(a, b); });
}

GnatIndex::~GnatIndex() = default;

void GnatIndex::add(const double *q)
{
    const auto id = static_cast<std::uint32_t>(size());
    impl_->points.insert(impl_->points.end(), q, q + impl_->dim);
    impl_->gnat.add(id);
}

std::size_t GnatIndex::size() const
{
    return impl_->points.size() / impl_->dim;
}

std::vector<Neighbor> GnatIndex::withinRadius(const double *q, double radius) const
{
    std::copy(q, q + impl_->dim, impl_->query.begin());
    // GNAT prunes with the triangle inequality on rounded distances and can miss a point lying
    // exactly on the radius: ask for a little more, keep what the exact sum puts within it.
    std::vector<std::uint32_t> ids;
    impl_->gnat.nearestR(kQueryId, radius * (1.0 + 1e-9) + 1e-9, ids);
    std::vector<Neighbor> out = impl_->sorted(ids);
    out.erase(std::find_if(out.begin(), out.end(), [radius](const Neighbor &n) { return !(n.distance <= radius); }),
              out.end());
    return out;
}

std::vector<Neighbor> GnatIndex::nearestK(const double *q, std::size_t k) const
{
    std::copy(q, q + impl_->dim, impl_->query.begin());
    std::vector<std::uint32_t> ids;
    impl_->gnat.nearestK(kQueryId, k, ids);
    return impl_->sorted(ids);
}
}  // namespace bolt
