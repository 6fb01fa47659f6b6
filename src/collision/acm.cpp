#include "bolt/collision/acm.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "bolt/collision/world.hpp"
#include "bolt/util/rng.hpp"

namespace bolt
{
void AcmOptions::validate() const
{
    if (samples < 0)
        throw std::invalid_argument("AcmOptions::samples must not be negative");
}

Result<AcmResult> generateAcm(std::shared_ptr<const RobotModel> modelPtr, const AcmOptions &options)
{
    if (!modelPtr)
        throw std::invalid_argument("generateAcm: null model");
    options.validate();
    const RobotModel &model = *modelPtr;
    WorldOptions wo;
    wo.orderingSamples = 0;
    auto world = CollisionWorld::create(modelPtr, {}, {}, wo);
    if (!world)
        return world.status();
    const CollisionWorld &w = **world;
    const std::size_t nl = model.links().size();
    auto hasGeom = [&](std::size_t l) { return !model.links()[l].collision.empty(); };

    // Connection graph over links; a link without geometry joins all its neighbours.
    std::vector<std::set<std::size_t>> adj(nl);
    for (std::size_t l = 1; l < nl; ++l)
    {
        std::size_t p = static_cast<std::size_t>(model.links()[l].parentLink);
        adj[l].insert(p);
        adj[p].insert(l);
    }
    for (std::size_t l = 0; l < nl; ++l)
    {
        if (hasGeom(l))
            continue;
        std::vector<std::size_t> nb(adj[l].begin(), adj[l].end());
        for (std::size_t i = 0; i < nb.size(); ++i)
            for (std::size_t k = i + 1; k < nb.size(); ++k)
            {
                adj[nb[i]].insert(nb[k]);
                adj[nb[k]].insert(nb[i]);
            }
    }

    AcmResult out;
    out.samples = options.samples;
    struct Pair
    {
        int a, b;
        int hits = 0, misses = 0;
    };
    std::vector<Pair> open;
    const std::vector<int> &gl = w.geometryLinks();
    for (std::size_t i = 0; i < gl.size(); ++i)
        for (std::size_t k = i + 1; k < gl.size(); ++k)
        {
            ++out.linkPairs;
            const int a = gl[i], b = gl[k];
            if (adj[static_cast<std::size_t>(a)].count(static_cast<std::size_t>(b)))
            {
                out.pairs.push_back({model.links()[static_cast<std::size_t>(a)].name,
                                     model.links()[static_cast<std::size_t>(b)].name, "Adjacent"});
                ++out.adjacent;
            }
            else
                open.push_back({a, b});
        }
    auto ctx = w.makeContext();
    std::vector<double> q = model.defaultConfiguration();
    w.setConfiguration(q.data(), *ctx);
    std::vector<Pair> rest;
    for (const Pair &p : open)
    {
        if (w.linksCollide(p.a, p.b, *ctx))
        {
            out.pairs.push_back({model.links()[static_cast<std::size_t>(p.a)].name,
                                 model.links()[static_cast<std::size_t>(p.b)].name, "Default"});
            ++out.defaultPose;
        }
        else
            rest.push_back(p);
    }
    // A pair that has both collided and not collided is decided ("sometimes") and dropped.
    Rng rng(options.seed, 1);
    const std::vector<double> lo = model.lowerBounds(), hi = model.upperBounds();
    for (int s = 0; s < options.samples && !rest.empty(); ++s)
    {
        for (std::size_t i = 0; i < q.size(); ++i)
            q[i] = rng.uniform(lo[i], hi[i]);
        w.setConfiguration(q.data(), *ctx);
        std::size_t keep = 0;
        for (std::size_t i = 0; i < rest.size(); ++i)
        {
            Pair p = rest[i];
            if (w.linksCollide(p.a, p.b, *ctx))
                ++p.hits;
            else
                ++p.misses;
            if (p.hits == 0 || p.misses == 0)
                rest[keep++] = p;
        }
        rest.resize(keep);
    }
    if (options.samples > 0)
        for (const Pair &p : rest)
        {
            const bool always = p.misses == 0;
            out.pairs.push_back({model.links()[static_cast<std::size_t>(p.a)].name,
                                 model.links()[static_cast<std::size_t>(p.b)].name, always ? "Always" : "Never"});
            ++(always ? out.always : out.never);
        }
    return out;
}
}  // namespace bolt
