// The builder's deltas for incremental checkpoints (SpannerBuilder::beginDelta / takeDelta /
// applyDelta): the changes since a mark, recorded as they happen, and replayed on a builder
// restored to the mark.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "bolt/spanner/builder.hpp"
#include "internal/pair_key.hpp"

namespace bolt
{
using detail::keyFirst;
using detail::keySecond;
using detail::pairKey;

namespace
{
constexpr VertexId kNoVertex = ~VertexId{0};

[[noreturn]] void misfit(const std::string &what)
{
    throw std::invalid_argument("SpannerBuilder::applyDelta: " + what);
}
}  // namespace

void SpannerBuilder::beginDelta()
{
    tracking_ = std::make_unique<DeltaTracking>();
    tracking_->firstVertex = g_.numVertices();
}

void SpannerBuilder::endDelta()
{
    tracking_.reset();
}

void SpannerBuilder::markInterfaceChanged(VertexId v)
{
    std::vector<bool> &flag = tracking_->interfaceChanged;
    if (v >= flag.size())
        flag.resize(std::max<std::size_t>(g_.numVertices(), std::size_t{v} + 1), false);
    if (!flag[v])
    {
        flag[v] = true;
        tracking_->interfaceVertices.push_back(v);
    }
}

std::vector<SpannerDelta::EdgeChange> SpannerBuilder::derivedEdges(VertexId skipA, VertexId skipB) const
{
    std::vector<SpannerDelta::EdgeChange> out;
    const auto first = static_cast<VertexId>(tracking_->firstVertex);
    for (VertexId v = first; v < g_.numVertices(); ++v)
        for (VertexId w : g_.neighbors(v))
            if (w < v && !((w == skipA && v == skipB) || (w == skipB && v == skipA)))
                out.push_back({w, v, true});
    return out;
}

void SpannerBuilder::recordEdgeChange(VertexId a, VertexId b, bool added)
{
    DeltaTracking &t = *tracking_;
    const VertexId hi = std::max(a, b);
    if (t.compact)
    {
        if (hi >= t.firstVertex && (!added || hi >= t.compactHi))
        {
            if (added)
                t.compactHi = hi;
            return;
        }
        // The changes so far from the neighbour lists as they are, this one left out (it is
        // already in them, but comes last), then this one.
        t.edges = added ? derivedEdges(a, b) : derivedEdges(kNoVertex, kNoVertex);
        t.compact = false;
    }
    t.edges.push_back({a, b, added});
}

SpannerDelta SpannerBuilder::takeDelta()
{
    if (!tracking_)
        throw std::logic_error("SpannerBuilder::takeDelta: no delta is being recorded (beginDelta)");
    DeltaTracking &t = *tracking_;
    SpannerDelta out;
    out.now = scalarState();
    const std::size_t d = space_.dimension(), n = g_.numVertices();
    out.firstVertex = t.firstVertex;
    for (VertexId v = static_cast<VertexId>(t.firstVertex); v < n; ++v)
    {
        const double *q = g_.state(v);
        out.coords.insert(out.coords.end(), q, q + d);
        out.types.push_back(g_.type(v));
    }
    out.edges = t.compact ? derivedEdges(kNoVertex, kNoVertex) : std::move(t.edges);
    std::sort(t.interfaceVertices.begin(), t.interfaceVertices.end());
    for (VertexId v : t.interfaceVertices)
    {
        t.interfaceChanged[v] = false;
        iface_.append(v, out.interfaces);
    }
    out.interfaceVertices = std::move(t.interfaceVertices);
    out.bridged = std::move(t.bridged);
    out.latticeIdsCleared = t.latticeIdsCleared;
    out.latticeIdsAdded = std::move(t.latticeIdsAdded);
    out.verticesAfter = n;
    out.edgesAfter = g_.numEdges();
    std::vector<bool> flags = std::move(t.interfaceChanged);  // all false again: kept, not reallocated
    t = DeltaTracking{};
    t.firstVertex = n;
    t.interfaceChanged = std::move(flags);
    return out;
}

void SpannerBuilder::applyDelta(SpannerDelta delta)
{
    const std::size_t d = space_.dimension();
    if (delta.firstVertex != g_.numVertices())
        misfit("it starts at vertex " + std::to_string(delta.firstVertex) + ", the roadmap has " +
               std::to_string(g_.numVertices()));
    if (delta.coords.size() != d * delta.types.size())
        misfit("the new vertices' coordinates and types differ in count");
    const std::size_t n = delta.firstVertex + delta.types.size();
    if (n != delta.verticesAfter)
        misfit("the vertex count after it is not the one it states");
    if (n > 0xffffffffu)
        misfit("more vertices than 32-bit ids number");
    for (VertexType type : delta.types)
        if (static_cast<int>(type) >= kNumStoredVertexTypes)
            misfit("a new vertex has an unknown type");
    for (const SpannerDelta::EdgeChange &e : delta.edges)
        if (e.a >= n || e.b >= n || e.a == e.b)
            misfit("an edge change is not a pair of distinct vertices");
    for (std::size_t i = 0; i < delta.interfaceVertices.size(); ++i)
        if (delta.interfaceVertices[i] >= n || (i > 0 && delta.interfaceVertices[i] <= delta.interfaceVertices[i - 1]))
            misfit("the changed interface vertices are not sorted vertex ids");
    if (const std::string why = interfacesMisfit(delta.interfaces, n); !why.empty())
        misfit(why);
    for (const InterfaceRecord &rec : delta.interfaces.records)
        if (!std::binary_search(delta.interfaceVertices.begin(), delta.interfaceVertices.end(), rec.v))
            misfit("an interface record's vertex is not among the changed ones");
    sortInterfaces(delta.interfaces, "SpannerBuilder::applyDelta");
    for (const SpannerDelta::BridgedChange &b : delta.bridged)
        if (keyFirst(b.key) >= keySecond(b.key) || keySecond(b.key) >= n)
            misfit("a bridged pair does not fit the roadmap");
    for (const auto &[lin, v] : delta.latticeIdsAdded)
        if (v >= n)
            misfit("a lattice id does not fit the roadmap");
    if (delta.now.spooledTiles != 0 && (delta.now.spooledTiles != delta.now.stats.tilesDone || n != 0))
        misfit("its spooled tiles do not fit");

    // Replayed as it happened, without recording (the caller marks the state afterwards).
    std::unique_ptr<DeltaTracking> recording = std::move(tracking_);
    for (std::size_t i = 0; i < delta.types.size(); ++i)
    {
        const VertexId v = g_.addVertex(delta.coords.data() + i * d, delta.types[i]);
        nn_.add(g_, v);
        iface_.addVertex();
    }
    for (const SpannerDelta::EdgeChange &e : delta.edges)
    {
        const bool done = e.added ? g_.addEdge(e.a, e.b) : g_.removeEdgeKeepingComponents(e.a, e.b);
        if (!done)
            misfit(std::string(e.added ? "adds an edge the roadmap has: " : "removes an edge the roadmap lacks: ") +
                   std::to_string(e.a) + "-" + std::to_string(e.b));
    }
    if (g_.numEdges() != delta.edgesAfter)
        misfit("the edge count after it is not the one it states");
    for (VertexId v : delta.interfaceVertices)
        iface_.clear(v);
    assignInterfaces(delta.interfaces);
    for (const SpannerDelta::BridgedChange &b : delta.bridged)
    {
        if (b.added)
            bridged_.insert(b.key);
        else
            bridged_.erase(b.key);
    }
    if (delta.latticeIdsCleared)
        latticeIds_ = {};
    for (const auto &[lin, v] : delta.latticeIdsAdded)
        latticeIds_.emplace(lin, v);
    setScalarState(delta.now);
    tracking_ = std::move(recording);
    if (tracking_)
        beginDelta();
}
}  // namespace bolt
