#pragma once
// CollisionWorld: the immutable, shared collision model of a robot and its static environment,
// and CollisionContext, the per-thread scratch state (Drake's "one context per thread").
//
// A check runs forward kinematics into the context, then walks the pairs that are not allowed
// (self pairs from the SRDF allowed-collision list, robot-vs-obstacle pairs), ordered so that
// pairs likely to collide come first. Each pair is first rejected cheaply with bounding spheres,
// then oriented boxes, then (meshes) with their convex hulls; then triangle pairs that
// intersected in sampled configurations are tried; only then does the exact narrowphase run:
// FCL's for pairs with a primitive, and for two meshes a search over FCL's bounding-volume trees
// with FCL's own box and triangle tests that expands the deeper-overlapping child pair first (same answer
// as fcl::collide, fewer box tests). The first collision stops the check.
//
// Units: metres, radians. Ownership: share the world as std::shared_ptr<const CollisionWorld>;
// a context references its world and must not outlive it.
// Thread safety: all const members of CollisionWorld may run on many threads at once, each
// thread with its own CollisionContext. CollisionWorld::create warms FCL up (its lazily built
// dispatch tables have raced when first used from several threads at once, FCL issues 224/253).
// FCL and assimp stay behind this header (pimpl).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bolt/robot/model.hpp"
#include "bolt/robot/srdf.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
/// A static obstacle: geometry with its pose in the world (the robot's root link frame).
struct Obstacle
{
    std::string name;
    Geometry geometry;  ///< geometry.origin is the world pose
};

struct Scene
{
    std::vector<Obstacle> obstacles;
};

/// Loads a scene file (XML, see docs/FORMAT.md "Scene"): <scene> with <box size="x y z">,
/// <sphere radius>, <cylinder radius length>, <mesh filename scale> children, each with an
/// optional name attribute and <origin xyz rpy>. Mesh paths are relative to the scene file.
Result<Scene> loadScene(const std::string &path);

struct WorldOptions
{
    /// Check robot links against each other (default true).
    bool selfCollision = true;
    /// Replace every mesh by its convex hull (default false). Faster, but conservative:
    /// may report collisions that the exact meshes do not have (false positives), never misses one.
    bool convexHulls = false;
    /// Random configurations used once, at creation, to order the pairs by how often they
    /// collide, and to record for mesh pairs a few intersecting triangle pairs ("witnesses")
    /// that later prove a collision without a full BVH traversal (default 1000; 0 keeps the
    /// model order and records none). Deterministic for a given seed; answers do not depend on it.
    int orderingSamples = 1000;
    /// Exact mode only (default true): before the exact mesh test, test the meshes' convex hulls
    /// (solids containing the meshes); hulls that do not touch prove that the meshes do not.
    /// Answers are unchanged; only speed differs.
    bool hullPrefilter = true;
    std::uint64_t seed = 1;  ///< seed of the ordering samples (stream 0)
    /// Links (indices into the model's links) left out of every check, as if they had no
    /// geometry: no self pair and no obstacle pair involves them. For one arm of a robot with
    /// several (a composite roadmap's part): the links the other arms move. Default none.
    std::vector<int> ignoredLinks;
    /// Throws std::invalid_argument when orderingSamples < 0.
    void validate() const;
};

class CollisionContext;

/// Counters a caller may ask for (no cost when not asked).
struct CheckStats
{
    std::uint64_t pairsTested = 0;       ///< pairs looked at
    std::uint64_t narrowphaseCalls = 0;  ///< pairs that passed the bounding-sphere test
    std::uint64_t meshCalls = 0;         ///< pairs that also passed the hull test (exact test run)
};

class CollisionWorld
{
public:
    /// Builds the world. `allowed` are link pairs never checked (SRDF disable_collisions; names
    /// must exist in the model). Fails with a Status naming the mesh file that cannot be loaded.
    /// Throws std::invalid_argument when model is null or options.validate() throws.
    static Result<std::shared_ptr<const CollisionWorld>> create(std::shared_ptr<const RobotModel> model,
                                                                const std::vector<DisabledPair> &allowed,
                                                                const Scene &scene = {},
                                                                const WorldOptions &options = {});
    ~CollisionWorld();
    CollisionWorld(const CollisionWorld &) = delete;
    CollisionWorld &operator=(const CollisionWorld &) = delete;

    const RobotModel &model() const;
    const std::shared_ptr<const RobotModel> &modelPtr() const;
    const WorldOptions &options() const;

    /// One context per thread.
    std::unique_ptr<CollisionContext> makeContext() const;

    /// True when configuration q (model().numVariables() values) collides.
    bool inCollision(const double *q, CollisionContext &ctx, CheckStats *stats = nullptr) const;
    /// Baseline for benchmarks and tests: FK, then fcl::collide on every pair in the fixed
    /// model order, no bounding-volume test; stops at the first collision unless
    /// stopAtFirst is false (then every pair is tested).
    bool inCollisionNaive(const double *q, CollisionContext &ctx, bool stopAtFirst = true) const;

    /// Two-step use (ACM generation, diagnostics): setConfiguration, then query link pairs.
    void setConfiguration(const double *q, CollisionContext &ctx) const;
    /// Do links a and b (link indices) collide in the context's configuration? Ignores the
    /// allowed list. False when either link has no geometry.
    bool linksCollide(int a, int b, CollisionContext &ctx) const;
    /// Is link `a` in collision with any obstacle in the context's configuration?
    bool linkHitsScene(int a, CollisionContext &ctx) const;
    /// Every colliding (link a < link b) pair that is not allowed; obstacles reported as b = -1.
    std::vector<std::pair<int, int>> collidingPairs(const double *q, CollisionContext &ctx) const;

    std::size_t numGeometries() const;  ///< robot collision geometries
    std::size_t numObstacles() const;
    std::size_t numCheckedPairs() const;      ///< geometry pairs tested per configuration at most
    std::size_t numAllowedLinkPairs() const;  ///< distinct allowed link pairs
    std::size_t numMeshTriangles() const;     ///< triangles in all robot meshes (hulls when convexHulls)
    bool isAllowed(int linkA, int linkB) const;
    /// Links that carry collision geometry.
    const std::vector<int> &geometryLinks() const;

    struct Impl;

private:
    explicit CollisionWorld(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Per-thread state: kinematics buffers and FCL objects. Create with CollisionWorld::makeContext.
class CollisionContext
{
public:
    ~CollisionContext();
    struct Impl;
    Impl &impl() { return *impl_; }

private:
    friend class CollisionWorld;
    explicit CollisionContext(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};
}  // namespace bolt
