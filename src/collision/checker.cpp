#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "bolt/collision/world.hpp"
#include "bolt/robot/kinematics.hpp"
#include "bolt/util/rng.hpp"
#include "internal/fcl_geometry.hpp"

namespace bolt
{
namespace
{
struct GeomEntry
{
    int link = -1;                                             ///< -1 for obstacles
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in link frame (world pose for obstacles)
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();    ///< in link frame (world for obstacles)
    double radius = 0.0;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    std::shared_ptr<fcl::CollisionGeometryd> hull;  ///< meshes in exact mode with the prefilter on
    /// Oriented bounding box in the link frame (world frame for obstacles).
    Eigen::Vector3d obbCenter = Eigen::Vector3d::Zero();
    Eigen::Matrix3d obbAxes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d obbHalf = Eigen::Vector3d::Zero();
};

struct PairEntry
{
    int a = 0, b = 0;
    double radiusSum2 = 0.0;  ///< (r_a + r_b)^2
    /// Mesh-mesh pairs: triangle pairs (ids in a's and b's meshes) seen intersecting in the
    /// ordering samples. One that intersects again proves a collision without a BVH traversal.
    std::vector<std::pair<int, int>> witnesses;
};

constexpr std::size_t kMaxWitnesses = 8;

const fcl::BVHModel<fcl::OBBRSSd> *asMesh(const fcl::CollisionGeometryd *g)
{
    return g->getNodeType() == fcl::BV_OBBRSS ? static_cast<const fcl::BVHModel<fcl::OBBRSSd> *>(g) : nullptr;
}
}  // namespace

struct CollisionWorld::Impl
{
    std::shared_ptr<const RobotModel> model;
    WorldOptions options;
    std::vector<GeomEntry> geoms;  ///< robot geometries, then obstacles
    std::size_t numRobotGeoms = 0;
    std::vector<PairEntry> pairs;       ///< checked pairs, likely collisions first
    std::vector<PairEntry> naivePairs;  ///< the same pairs in model order
    std::vector<std::vector<int>> linkGeoms;
    std::vector<int> geometryLinks;
    std::vector<char> allowed;  ///< links x links
    std::size_t numAllowed = 0, triangles = 0;

    bool isAllowed(int a, int b) const
    {
        const std::size_t n = linkGeoms.size();
        return allowed[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] != 0;
    }
};

struct CollisionContext::Impl
{
    explicit Impl(const CollisionWorld::Impl &w) : world(w), kin(*w.model)
    {
        objects.reserve(w.geoms.size());
        for (const GeomEntry &g : w.geoms)
        {
            objects.push_back(std::make_unique<fcl::CollisionObjectd>(g.geometry));
            // Primitives stand in for themselves in the hull test.
            hulls.push_back(g.hull ? std::make_unique<fcl::CollisionObjectd>(g.hull) : nullptr);
            if (g.link < 0)
            {
                objects.back()->setTransform(g.origin);
                if (hulls.back())
                    hulls.back()->setTransform(g.origin);
            }
        }
        centers.resize(w.geoms.size());
        obbCenters.resize(w.geoms.size());
        obbAxes.resize(w.geoms.size());
        for (std::size_t i = w.numRobotGeoms; i < w.geoms.size(); ++i)
        {
            centers[i] = w.geoms[i].sphereCenter;
            obbCenters[i] = w.geoms[i].obbCenter;
            obbAxes[i] = w.geoms[i].obbAxes;
        }
        stamp.assign(w.geoms.size(), 0);
    }
    const CollisionWorld::Impl &world;
    KinematicsData kin;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects, hulls;
    std::vector<Eigen::Vector3d> centers, obbCenters;  ///< world frame
    std::vector<Eigen::Matrix3d> obbAxes;              ///< world frame
    std::vector<std::uint32_t> stamp;                  ///< == current when the object's transform is up to date
    std::uint32_t current = 1;

    void update(const double *q)
    {
        forwardKinematics(*world.model, q, kin);
        for (std::size_t i = 0; i < world.numRobotGeoms; ++i)
        {
            const GeomEntry &g = world.geoms[i];
            const Eigen::Isometry3d &pose = kin.linkPose[static_cast<std::size_t>(g.link)];
            centers[i] = pose * g.sphereCenter;
            obbCenters[i] = pose * g.obbCenter;
            obbAxes[i].noalias() = pose.linear() * g.obbAxes;
        }
        if (++current == 0)  // wrapped: invalidate everything
        {
            std::fill(stamp.begin(), stamp.end(), 0);
            current = 1;
        }
    }
    fcl::CollisionObjectd *object(int i)
    {
        const std::size_t k = static_cast<std::size_t>(i);
        if (k < world.numRobotGeoms && stamp[k] != current)
        {
            const GeomEntry &g = world.geoms[k];
            const Eigen::Isometry3d pose = kin.linkPose[static_cast<std::size_t>(g.link)] * g.origin;
            objects[k]->setTransform(pose);
            if (hulls[k])
                hulls[k]->setTransform(pose);
            stamp[k] = current;
        }
        return objects[k].get();
    }
    bool narrowphase(int a, int b, std::pair<int, int> *witness = nullptr)
    {
        const auto *ma = asMesh(world.geoms[static_cast<std::size_t>(a)].geometry.get());
        const auto *mb = asMesh(world.geoms[static_cast<std::size_t>(b)].geometry.get());
        if (ma && mb)
            return meshesCollide(*ma, object(a)->getTransform(), *mb, object(b)->getTransform(), witness);
        fcl::CollisionRequestd request;  // one contact, no contact details
        fcl::CollisionResultd result;
        fcl::collide(object(a), object(b), request, result);
        if (witness && result.isCollision())
            *witness = {static_cast<int>(result.getContact(0).b1), static_cast<int>(result.getContact(0).b2)};
        return result.isCollision();
    }
    /// fcl::collide itself, whatever the geometry kinds (the baseline).
    bool fclCollide(int a, int b)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(object(a), object(b), request, result);
        return result.isCollision();
    }
    /// Mesh-mesh test over FCL's OBBRSS trees with FCL's own tests: fcl::overlap on a node pair
    /// in the relative frame (also before a leaf pair, as FCL does) and FCL's triangle test. The
    /// search is complete (every node pair whose boxes overlap is expanded until an intersecting
    /// triangle pair is found), so it answers as fcl::collide does; it differs in the order: of
    /// the two child pairs, the one whose box centres are closer (relative to the boxes' sizes)
    /// is expanded first. On ur5 that cuts the box tests on colliding pairs from FCL's 232 to 90
    /// (113 with plain centre distance; 5,000 configurations).
    struct MeshPairSearch
    {
        const fcl::BVHModel<fcl::OBBRSSd> &m1, &m2;
        fcl::Matrix3d R;
        fcl::Vector3d T;
        std::pair<int, int> hit{-1, -1};
        bool overlap(int b1, int b2) const { return fcl::overlap(R, T, m1.getBV(b1).bv, m2.getBV(b2).bv); }
        /// (distance of the box centres / sum of the half-diagonals)^2: small for deep overlaps.
        double closeness(int b1, int b2) const
        {
            const fcl::OBBd &o1 = m1.getBV(b1).bv.obb, &o2 = m2.getBV(b2).bv.obb;
            const double reach = o1.extent.norm() + o2.extent.norm();
            return (R * o2.To + T - o1.To).squaredNorm() / (reach * reach);
        }
        /// Precondition: the boxes of b1 and b2 overlap.
        bool expand(int b1, int b2)
        {
            const fcl::BVNode<fcl::OBBRSSd> &n1 = m1.getBV(b1), &n2 = m2.getBV(b2);
            const bool l1 = n1.isLeaf(), l2 = n2.isLeaf();
            if (l1 && l2)
            {
                const fcl::Triangle &t1 = m1.tri_indices[n1.primitiveId()], &t2 = m2.tri_indices[n2.primitiveId()];
                if (!fcl::detail::Intersect<double>::intersect_Triangle(m1.vertices[t1[0]], m1.vertices[t1[1]],
                                                                        m1.vertices[t1[2]], m2.vertices[t2[0]],
                                                                        m2.vertices[t2[1]], m2.vertices[t2[2]], R, T))
                    return false;
                hit = {n1.primitiveId(), n2.primitiveId()};
                return true;
            }
            // Split the larger non-leaf node (FCL's rule).
            int c[2][2];
            if (l2 || (!l1 && n1.bv.size() > n2.bv.size()))
                c[0][0] = n1.leftChild(), c[0][1] = b2, c[1][0] = n1.rightChild(), c[1][1] = b2;
            else
                c[0][0] = b1, c[0][1] = n2.leftChild(), c[1][0] = b1, c[1][1] = n2.rightChild();
            const bool o0 = overlap(c[0][0], c[0][1]), o1 = overlap(c[1][0], c[1][1]);
            if (o0 && o1)
            {
                const int first = closeness(c[1][0], c[1][1]) < closeness(c[0][0], c[0][1]) ? 1 : 0;
                return expand(c[first][0], c[first][1]) || expand(c[1 - first][0], c[1 - first][1]);
            }
            if (o0)
                return expand(c[0][0], c[0][1]);
            if (o1)
                return expand(c[1][0], c[1][1]);
            return false;
        }
    };
    static bool meshesCollide(const fcl::BVHModel<fcl::OBBRSSd> &m1, const fcl::Transform3d &tf1,
                              const fcl::BVHModel<fcl::OBBRSSd> &m2, const fcl::Transform3d &tf2,
                              std::pair<int, int> *witness)
    {
        if (!m1.isOccupied() || !m2.isOccupied() || m1.getNumBVs() == 0 || m2.getNumBVs() == 0)
            return false;
        MeshPairSearch search{m1, m2, {}, {}};
        fcl::relativeTransform(tf1.linear(), tf1.translation(), tf2.linear(), tf2.translation(), search.R, search.T);
        if (!search.overlap(0, 0) || !search.expand(0, 0))
            return false;
        if (witness)
            *witness = search.hit;
        return true;
    }
    /// Does one of the pair's witness triangle pairs intersect? Uses FCL's own triangle test
    /// in the same relative frame as FCL's mesh traversal, so a witness never disagrees with it.
    bool witnessHit(const PairEntry &p)
    {
        if (p.witnesses.empty())
            return false;
        const auto *ma = asMesh(world.geoms[static_cast<std::size_t>(p.a)].geometry.get());
        const auto *mb = asMesh(world.geoms[static_cast<std::size_t>(p.b)].geometry.get());
        const fcl::Transform3d &ta = object(p.a)->getTransform(), &tb = object(p.b)->getTransform();
        fcl::Matrix3d R;
        fcl::Vector3d T;
        fcl::relativeTransform(ta.linear(), ta.translation(), tb.linear(), tb.translation(), R, T);
        for (const auto &w : p.witnesses)
        {
            const fcl::Triangle &t1 = ma->tri_indices[w.first], &t2 = mb->tri_indices[w.second];
            if (fcl::detail::Intersect<double>::intersect_Triangle(ma->vertices[t1[0]], ma->vertices[t1[1]],
                                                                   ma->vertices[t1[2]], mb->vertices[t2[0]],
                                                                   mb->vertices[t2[1]], mb->vertices[t2[2]], R, T))
                return true;
        }
        return false;
    }
    /// False when the convex hulls (or primitives) of a and b are separate: then the exact
    /// geometries are too. True when neither is a mesh with a hull (nothing to gain).
    bool hullsTouch(int a, int b)
    {
        fcl::CollisionObjectd *oa = object(a), *ob = object(b);
        fcl::CollisionObjectd *ha = hulls[static_cast<std::size_t>(a)].get(),
                              *hb = hulls[static_cast<std::size_t>(b)].get();
        if (!ha && !hb)
            return true;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(ha ? ha : oa, hb ? hb : ob, request, result);
        return result.isCollision();
    }
    /// False when the oriented bounding boxes of a and b are separate (then so are they).
    bool boxesOverlap(int a, int b) const
    {
        const std::size_t i = static_cast<std::size_t>(a), k = static_cast<std::size_t>(b);
        const Eigen::Matrix3d B = obbAxes[i].transpose() * obbAxes[k];
        const Eigen::Vector3d T = obbAxes[i].transpose() * (obbCenters[k] - obbCenters[i]);
        return !fcl::obbDisjoint(B, T, world.geoms[i].obbHalf, world.geoms[k].obbHalf);
    }
    bool spheresOverlap(const PairEntry &p) const
    {
        return (centers[static_cast<std::size_t>(p.a)] - centers[static_cast<std::size_t>(p.b)]).squaredNorm() <=
               p.radiusSum2;
    }
};

CollisionContext::CollisionContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CollisionContext::~CollisionContext() = default;

void WorldOptions::validate() const
{
    if (orderingSamples < 0)
        throw std::invalid_argument("WorldOptions::orderingSamples must not be negative");
}

CollisionWorld::CollisionWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CollisionWorld::~CollisionWorld() = default;

Result<std::shared_ptr<const CollisionWorld>> CollisionWorld::create(std::shared_ptr<const RobotModel> model,
                                                                     const std::vector<DisabledPair> &allowed,
                                                                     const Scene &scene, const WorldOptions &options)
{
    if (!model)
        throw std::invalid_argument("CollisionWorld::create: null model");
    options.validate();
    auto impl = std::make_unique<Impl>();
    impl->model = model;
    impl->options = options;
    const RobotModel &m = *model;
    const std::size_t nl = m.links().size();
    detail::GeometryFactory factory(options.convexHulls, options.hullPrefilter && !options.convexHulls);
    impl->linkGeoms.assign(nl, {});
    for (std::size_t l = 0; l < nl; ++l)
    {
        const Link &lk = m.links()[l];
        for (const Geometry &g : lk.collision)
        {
            Result<detail::FclGeometry> fg = factory.make(g, m.sourceFile(), "link '" + lk.name + "'");
            if (!fg)
                return fg.status();
            GeomEntry e;
            e.link = static_cast<int>(l);
            e.origin = g.origin;
            e.sphereCenter = g.origin * fg->sphereCenter;
            e.radius = fg->sphereRadius;
            e.geometry = fg->geometry;
            e.hull = fg->hull;
            e.obbCenter = g.origin * fg->obbCenter;
            e.obbAxes = g.origin.linear() * fg->obbAxes;
            e.obbHalf = fg->obbHalf;
            impl->triangles += fg->triangles;
            impl->linkGeoms[l].push_back(static_cast<int>(impl->geoms.size()));
            impl->geoms.push_back(std::move(e));
        }
        if (!lk.collision.empty())
            impl->geometryLinks.push_back(static_cast<int>(l));
    }
    impl->numRobotGeoms = impl->geoms.size();
    for (const Obstacle &o : scene.obstacles)
    {
        Result<detail::FclGeometry> fg = factory.make(o.geometry, o.geometry.meshPath, "obstacle '" + o.name + "'");
        if (!fg)
            return fg.status();
        GeomEntry e;
        e.origin = o.geometry.origin;
        e.sphereCenter = o.geometry.origin * fg->sphereCenter;
        e.radius = fg->sphereRadius;
        e.geometry = fg->geometry;
        e.hull = fg->hull;
        e.obbCenter = o.geometry.origin * fg->obbCenter;
        e.obbAxes = o.geometry.origin.linear() * fg->obbAxes;
        e.obbHalf = fg->obbHalf;
        impl->geoms.push_back(std::move(e));
    }

    impl->allowed.assign(nl * nl, 0);
    for (const DisabledPair &p : allowed)
    {
        int a = m.findLink(p.link1), b = m.findLink(p.link2);
        if (a < 0 || b < 0)
            return Status::error(m.sourceFile(), "disable_collisions '" + p.link1 + "' '" + p.link2 + "'",
                                 "unknown link");
        if (a == b)
            continue;
        char &ab = impl->allowed[static_cast<std::size_t>(a) * nl + static_cast<std::size_t>(b)];
        if (!ab)
            ++impl->numAllowed;
        ab = 1;
        impl->allowed[static_cast<std::size_t>(b) * nl + static_cast<std::size_t>(a)] = 1;
    }

    auto makePair = [&](int a, int b)
    {
        const double r =
            impl->geoms[static_cast<std::size_t>(a)].radius + impl->geoms[static_cast<std::size_t>(b)].radius;
        return PairEntry{a, b, r * r, {}};
    };
    std::vector<char> ignored(nl, 0);
    for (int l : options.ignoredLinks)
    {
        if (l < 0 || static_cast<std::size_t>(l) >= nl)
            throw std::invalid_argument("WorldOptions::ignoredLinks: link index out of range");
        ignored[static_cast<std::size_t>(l)] = 1;
    }
    auto linkOf = [&](int geom) { return impl->geoms[static_cast<std::size_t>(geom)].link; };
    const int nr = static_cast<int>(impl->numRobotGeoms), ng = static_cast<int>(impl->geoms.size());
    if (options.selfCollision)
        for (int a = 0; a < nr; ++a)
            for (int b = a + 1; b < nr; ++b)
            {
                const int la = linkOf(a), lb = linkOf(b);
                if (la != lb && !impl->isAllowed(la, lb) && !ignored[static_cast<std::size_t>(la)] &&
                    !ignored[static_cast<std::size_t>(lb)])
                    impl->naivePairs.push_back(makePair(a, b));
            }
    for (int a = 0; a < nr; ++a)
        if (!ignored[static_cast<std::size_t>(linkOf(a))])
            for (int b = nr; b < ng; ++b)
                impl->naivePairs.push_back(makePair(a, b));

    std::shared_ptr<CollisionWorld> world(new CollisionWorld(std::move(impl)));
    Impl &w = *world->impl_;

    // Warm FCL up on this thread: one narrowphase call per pair of geometry kinds builds
    // FCL's lazily initialised dispatch tables before any other thread can race on them.
    {
        CollisionContext::Impl ctx(w);
        std::vector<double> q0 = m.defaultConfiguration();
        ctx.update(q0.data());
        std::vector<std::pair<int, int>> kinds;
        for (const PairEntry &p : w.naivePairs)
        {
            auto k = std::make_pair(static_cast<int>(w.geoms[static_cast<std::size_t>(p.a)].geometry->getNodeType()),
                                    static_cast<int>(w.geoms[static_cast<std::size_t>(p.b)].geometry->getNodeType()));
            if (std::find(kinds.begin(), kinds.end(), k) == kinds.end())
            {
                kinds.push_back(k);
                ctx.narrowphase(p.a, p.b);
            }
            ctx.hullsTouch(p.a, p.b);  // Convex kinds (cheap; every pair, to cover all combinations)
        }
    }

    // Order pairs: most often colliding first, then most often overlapping bounding spheres,
    // then model order. Counted on seeded random configurations (deterministic).
    const std::size_t np = w.naivePairs.size();
    std::vector<std::uint32_t> hits(np, 0), overlaps(np, 0);
    if (options.orderingSamples > 0 && m.numVariables() > 0)
    {
        CollisionContext::Impl ctx(w);
        Rng rng(options.seed, 0);
        const std::vector<double> lo = m.lowerBounds(), hi = m.upperBounds();
        std::vector<double> q(lo.size());
        for (int s = 0; s < options.orderingSamples; ++s)
        {
            for (std::size_t i = 0; i < q.size(); ++i)
                q[i] = rng.uniform(lo[i], hi[i]);
            ctx.update(q.data());
            for (std::size_t k = 0; k < np; ++k)
            {
                PairEntry &p = w.naivePairs[k];
                if (!ctx.spheresOverlap(p))
                    continue;
                ++overlaps[k];
                std::pair<int, int> witness;
                if (ctx.hullsTouch(p.a, p.b) && ctx.narrowphase(p.a, p.b, &witness))
                {
                    ++hits[k];
                    const bool meshes = asMesh(w.geoms[static_cast<std::size_t>(p.a)].geometry.get()) &&
                                        asMesh(w.geoms[static_cast<std::size_t>(p.b)].geometry.get());
                    if (meshes && p.witnesses.size() < kMaxWitnesses &&
                        std::find(p.witnesses.begin(), p.witnesses.end(), witness) == p.witnesses.end())
                        p.witnesses.push_back(witness);
                }
            }
        }
    }
    std::vector<std::size_t> order(np);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y)
                     {
                         if (hits[x] != hits[y])
                             return hits[x] > hits[y];
                         return overlaps[x] > overlaps[y];
                     });
    for (std::size_t k : order)
        w.pairs.push_back(w.naivePairs[k]);
    return std::shared_ptr<const CollisionWorld>(std::move(world));
}

const RobotModel &CollisionWorld::model() const
{
    return *impl_->model;
}
const std::shared_ptr<const RobotModel> &CollisionWorld::modelPtr() const
{
    return impl_->model;
}
const WorldOptions &CollisionWorld::options() const
{
    return impl_->options;
}

std::unique_ptr<CollisionContext> CollisionWorld::makeContext() const
{
    return std::unique_ptr<CollisionContext>(new CollisionContext(std::make_unique<CollisionContext::Impl>(*impl_)));
}

bool CollisionWorld::inCollision(const double *q, CollisionContext &context, CheckStats *stats) const
{
    CollisionContext::Impl &ctx = context.impl();
    ctx.update(q);
    std::uint64_t tested = 0, narrow = 0, mesh = 0;
    bool hit = false;
    for (const PairEntry &p : impl_->pairs)
    {
        ++tested;
        if (!ctx.spheresOverlap(p))
            continue;
        ++narrow;
        if (!ctx.boxesOverlap(p.a, p.b) || !ctx.hullsTouch(p.a, p.b))
            continue;
        if (ctx.witnessHit(p))
        {
            hit = true;
            break;
        }
        ++mesh;
        if (ctx.narrowphase(p.a, p.b))
        {
            hit = true;
            break;
        }
    }
    if (stats)
    {
        stats->pairsTested += tested;
        stats->narrowphaseCalls += narrow;
        stats->meshCalls += mesh;
    }
    return hit;
}

bool CollisionWorld::inCollisionNaive(const double *q, CollisionContext &context, bool stopAtFirst) const
{
    CollisionContext::Impl &ctx = context.impl();
    ctx.update(q);
    bool hit = false;
    for (const PairEntry &p : impl_->naivePairs)
        if (ctx.fclCollide(p.a, p.b))
        {
            hit = true;
            if (stopAtFirst)
                break;
        }
    return hit;
}

void CollisionWorld::setConfiguration(const double *q, CollisionContext &ctx) const
{
    ctx.impl().update(q);
}

bool CollisionWorld::linksCollide(int a, int b, CollisionContext &context) const
{
    CollisionContext::Impl &ctx = context.impl();
    for (int ga : impl_->linkGeoms[static_cast<std::size_t>(a)])
        for (int gb : impl_->linkGeoms[static_cast<std::size_t>(b)])
        {
            const double r =
                impl_->geoms[static_cast<std::size_t>(ga)].radius + impl_->geoms[static_cast<std::size_t>(gb)].radius;
            if (ctx.spheresOverlap(PairEntry{ga, gb, r * r, {}}) && ctx.narrowphase(ga, gb))
                return true;
        }
    return false;
}

bool CollisionWorld::linkHitsScene(int a, CollisionContext &context) const
{
    CollisionContext::Impl &ctx = context.impl();
    for (int ga : impl_->linkGeoms[static_cast<std::size_t>(a)])
        for (std::size_t gb = impl_->numRobotGeoms; gb < impl_->geoms.size(); ++gb)
        {
            const double r = impl_->geoms[static_cast<std::size_t>(ga)].radius + impl_->geoms[gb].radius;
            if (ctx.spheresOverlap(PairEntry{ga, static_cast<int>(gb), r * r, {}}) &&
                ctx.narrowphase(ga, static_cast<int>(gb)))
                return true;
        }
    return false;
}

std::vector<std::pair<int, int>> CollisionWorld::collidingPairs(const double *q, CollisionContext &context) const
{
    CollisionContext::Impl &ctx = context.impl();
    ctx.update(q);
    std::vector<std::pair<int, int>> out;
    for (const PairEntry &p : impl_->naivePairs)
    {
        int la = impl_->geoms[static_cast<std::size_t>(p.a)].link,
            lb = impl_->geoms[static_cast<std::size_t>(p.b)].link;
        std::pair<int, int> key = lb < 0 ? std::make_pair(la, -1) : std::make_pair(std::min(la, lb), std::max(la, lb));
        if (std::find(out.begin(), out.end(), key) != out.end())
            continue;
        if (ctx.spheresOverlap(p) && ctx.narrowphase(p.a, p.b))
            out.push_back(key);
    }
    return out;
}

std::size_t CollisionWorld::numGeometries() const
{
    return impl_->numRobotGeoms;
}
std::size_t CollisionWorld::numObstacles() const
{
    return impl_->geoms.size() - impl_->numRobotGeoms;
}
std::size_t CollisionWorld::numCheckedPairs() const
{
    return impl_->pairs.size();
}
std::size_t CollisionWorld::numAllowedLinkPairs() const
{
    return impl_->numAllowed;
}
std::size_t CollisionWorld::numMeshTriangles() const
{
    return impl_->triangles;
}
bool CollisionWorld::isAllowed(int a, int b) const
{
    return impl_->isAllowed(a, b);
}
const std::vector<int> &CollisionWorld::geometryLinks() const
{
    return impl_->geometryLinks;
}
}  // namespace bolt
