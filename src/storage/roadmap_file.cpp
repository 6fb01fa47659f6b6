#include "bolt/storage/roadmap_file.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "bolt/storage/file_guard.hpp"
#include "bolt/util/atomic_file.hpp"
#include "bolt/util/hash.hpp"
#include "h5.hpp"
#include "roadmap_group.hpp"

namespace bolt
{
namespace h5
{
/// The circle columns enter the hash after the edges, and only when there are any: roadmaps
/// without continuous joints keep the hashes they had before the flags existed.
void hashWraps(Fnv1a &h, const L1Metric &metric)
{
    if (metric.anyWraps())
        h.update(metric.wrapFlags().data(), metric.wrapFlags().size());
}

std::string contentHash(const Roadmap &g)
{
    Fnv1a h;
    h.updateValue<std::uint64_t>(g.dimension());
    h.updateValue<std::uint64_t>(g.numVertices());
    h.update(g.states().data(), g.states().size() * sizeof(double));
    for (VertexId v = 0; v < g.numVertices(); ++v)
        h.updateValue<std::uint8_t>(static_cast<std::uint8_t>(g.type(v)));
    h.updateValue<std::uint64_t>(g.numEdges());
    std::vector<Edge> edges;  // one vertex's at a time, in edges() order
    for (VertexId u = 0; u < g.numVertices(); ++u)
    {
        edges.clear();
        g.appendSortedEdgesOf(u, edges);
        for (const auto &e : edges)
        {
            h.updateValue<std::uint64_t>(e.u);
            h.updateValue<std::uint64_t>(e.v);
            h.updateValue<double>(e.weight);
        }
    }
    hashWraps(h, g.metric());
    return h.hex();
}
}  // namespace h5

std::string roadmapContentHash(const Roadmap &g)
{
    return h5::contentHash(g);
}

namespace
{
/// The temp file being written, for removePendingTempFile (read from a signal handler).
char g_tempFile[4096] = {0};
}  // namespace

void removePendingTempFile() noexcept
{
    if (g_tempFile[0])
        ::unlink(g_tempFile);
}

namespace h5
{
namespace
{
/// A 1-D dataset of fixed-length UTF-8 strings (NUL-terminated in a common width).
bool writeStrings(hid_t grp, const char *name, const std::vector<std::string> &values)
{
    std::size_t width = 1;
    for (const auto &nm : values)
        width = std::max(width, nm.size() + 1);
    std::vector<char> buf(width * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        std::copy(values[i].begin(), values[i].end(), buf.begin() + static_cast<long>(i * width));
    Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(st.get(), width);
    H5Tset_strpad(st.get(), H5T_STR_NULLTERM);
    H5Tset_cset(st.get(), H5T_CSET_UTF8);
    hsize_t dims[1] = {values.size()};
    return writeDataset(grp, name, st.get(), 1, dims, buf.data());
}

/// Reads what writeStrings wrote, expecting `count` strings. Returns why not, or "".
std::string readStrings(hid_t grp, const char *name, std::size_t count, std::vector<std::string> &out)
{
    Handle ds(H5Dopen2(grp, name, H5P_DEFAULT), H5Dclose);
    Handle ft(ds.ok() ? H5Dget_type(ds.get()) : -1, H5Tclose);
    Handle sp(ds.ok() ? H5Dget_space(ds.get()) : -1, H5Sclose);
    hsize_t jd[1] = {0};
    if (!ft.ok() || !sp.ok() || H5Tget_class(ft.get()) != H5T_STRING || H5Tis_variable_str(ft.get()) > 0 ||
        H5Sget_simple_extent_ndims(sp.get()) != 1)
        return "must be a 1-D dataset of fixed-length strings";
    H5Sget_simple_extent_dims(sp.get(), jd, nullptr);
    if (jd[0] != count)
        return "has " + std::to_string(jd[0]) + " names, dimension is " + std::to_string(count);
    const std::size_t width = H5Tget_size(ft.get());
    if (width == 0 || width > 4096)
        return "string width out of range";
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.get(), width);
    H5Tset_strpad(mt.get(), H5T_STR_NULLTERM);
    H5Tset_cset(mt.get(), H5Tget_cset(ft.get()));
    std::vector<char> buf(width * count + 1, '\0');
    if (H5Dread(ds.get(), mt.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        return "cannot read";
    out.clear();
    for (std::size_t i = 0; i < count; ++i)
    {
        const char *b = buf.data() + i * width;
        out.emplace_back(b, strnlen(b, width));
    }
    return "";
}

/// /roadmap/lower and /roadmap/upper (optional, docs/FORMAT.md). Returns the failed field, or
/// an empty string.
std::string writeBounds(hid_t grp, const RoadmapMetadata &meta, std::size_t dim, std::string &why,
                        const std::string &root)
{
    if (meta.lower.empty() && meta.upper.empty())
        return "";
    const std::pair<const char *, const std::vector<double> *> sets[2] = {{"lower", &meta.lower},
                                                                          {"upper", &meta.upper}};
    for (const auto &[name, values] : sets)
    {
        const std::string field = root + "/roadmap/" + name;
        if (values->size() != dim)
        {
            why = "has " + std::to_string(values->size()) + " values for dimension " + std::to_string(dim);
            return field;
        }
        const hsize_t dims[1] = {dim};
        if (!writeDataset(grp, name, H5T_IEEE_F64LE, 1, dims, values->data()))
        {
            why = "write failed";
            return field;
        }
    }
    return "";
}

/// Reads the optional bounds; a file without them gives empty vectors.
Status readBounds(hid_t grp, const std::string &path, std::size_t dim, RoadmapMetadata &m, const std::string &root)
{
    const bool hasLower = H5Lexists(grp, "lower", H5P_DEFAULT) > 0, hasUpper = H5Lexists(grp, "upper", H5P_DEFAULT) > 0;
    if (!hasLower && !hasUpper)
        return Status::ok();
    std::vector<double> *outs[2] = {&m.lower, &m.upper};
    const char *names[2] = {"lower", "upper"};
    for (int k = 0; k < 2; ++k)
    {
        const std::string field = root + "/roadmap/" + names[k];
        std::vector<hsize_t> dims;
        std::string why;
        if (!readDataset(grp, names[k], H5T_NATIVE_DOUBLE, 1, dims, *outs[k], why))
            return Status::error(path, field, why + (why == "missing" ? " (the other bound is present)" : ""));
        if (dims[0] != dim)
            return Status::error(path, field,
                                 "has " + std::to_string(dims[0]) + " values, dimension is " + std::to_string(dim));
    }
    for (std::size_t i = 0; i < dim; ++i)
        if (!std::isfinite(m.lower[i]) || !std::isfinite(m.upper[i]) || m.lower[i] > m.upper[i])
            return Status::error(path, root + "/roadmap/lower",
                                 "column " + std::to_string(i) + ": bounds not finite or lower > upper");
    return Status::ok();
}

}  // namespace

void setTempFile(const std::string &tmp)
{
    g_tempFile[0] = '\0';  // never a half-copied name for the handler
    if (tmp.size() + 1 > sizeof g_tempFile)
        return;
    std::memcpy(g_tempFile + 1, tmp.c_str() + 1, tmp.size());
    g_tempFile[0] = tmp.empty() ? '\0' : tmp[0];
}

Status writeRoadmapGroup(hid_t file, const Roadmap &g, const RoadmapMetadata &meta, const std::string &root)
{
    auto fail = [&](const std::string &field, const std::string &msg) { return Status::error("", field, msg); };
    Handle grp(H5Gcreate2(file, "roadmap", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return fail(root + "/roadmap", "cannot create group");
    const hsize_t n = g.numVertices(), d = g.dimension();
    hsize_t vdims[2] = {n, d};
    if (!writeDataset(grp.get(), "vertices", H5T_IEEE_F64LE, 2, vdims, g.states().data()))
        return fail(root + "/roadmap/vertices", "write failed");
    std::vector<std::uint8_t> types(n);
    for (VertexId v = 0; v < n; ++v)
        types[v] = static_cast<std::uint8_t>(g.type(v));
    hsize_t tdims[1] = {n};
    if (!writeDataset(grp.get(), "vertex_types", H5T_STD_U8LE, 1, tdims, types.data()))
        return fail(root + "/roadmap/vertex_types", "write failed");
    // The edges in edges() order, streamed a block of vertices at a time (a sorted copy of a big
    // roadmap's edges would be 40 bytes per edge more at the peak).
    const hsize_t numEdges = g.numEdges();
    hsize_t edims[2] = {numEdges, 2}, wdims[1] = {numEdges};
    RowWriter edgeRows(grp.get(), "edges", H5T_STD_U64LE, 2, edims);
    RowWriter weightRows(grp.get(), "edge_weights", H5T_IEEE_F64LE, 1, wdims);
    {
        constexpr std::size_t kBlock = std::size_t(1) << 16;  // edges per write
        std::vector<Edge> block;
        std::vector<std::uint64_t> ev;
        std::vector<double> ew;
        auto flush = [&]
        {
            ev.resize(2 * block.size());
            ew.resize(block.size());
            for (std::size_t i = 0; i < block.size(); ++i)
            {
                ev[2 * i] = block[i].u;
                ev[2 * i + 1] = block[i].v;
                ew[i] = block[i].weight;
            }
            edgeRows.write(H5T_NATIVE_UINT64, block.size(), ev.data());
            weightRows.write(H5T_NATIVE_DOUBLE, block.size(), ew.data());
            block.clear();
        };
        for (VertexId u = 0; u < n; ++u)
        {
            g.appendSortedEdgesOf(u, block);
            if (block.size() >= kBlock)
                flush();
        }
        flush();
    }
    if (!edgeRows.done())
        return fail(root + "/roadmap/edges", "write failed");
    if (!weightRows.done())
        return fail(root + "/roadmap/edge_weights", "write failed");
    std::string typeNames;
    for (int t = 0; t < kNumStoredVertexTypes; ++t)
        typeNames += std::string(t ? "," : "") + vertexTypeName(static_cast<VertexType>(t));
    const hid_t r = grp.get();
    bool ok = writeAttrI(r, "format_version", kRoadmapFormatVersion) && writeAttrU64(r, "dimension", g.dimension()) &&
              writeAttr(r, "delta", meta.delta) && writeAttr(r, "dense_delta", meta.denseDelta) &&
              writeAttr(r, "stretch", meta.stretch) && writeAttr(r, "lattice_step", meta.latticeStep) &&
              writeAttrU64(r, "seed", meta.seed) && writeAttr(r, "algorithm", meta.algorithm) &&
              writeAttr(r, "space", meta.spaceKind) && writeAttr(r, "job_hash", meta.jobHash) &&
              writeAttr(r, "map_hash", meta.mapHash) && writeAttr(r, "build_status", meta.buildStatus) &&
              writeAttrU64(r, "samples", meta.samples) && writeAttr(r, "build_seconds", meta.buildSeconds) &&
              writeAttr(r, "vertex_type_names", typeNames) && writeAttr(r, "content_hash", contentHash(g));
    if (!ok)
        return fail(root + "/roadmap", "cannot write attributes");
    if (!meta.robotModel.empty() &&
        !(writeAttr(r, "robot_model", meta.robotModel) && writeAttr(r, "robot_model_hash", meta.robotModelHash)))
        return fail(root + "/roadmap@robot_model", "cannot write attributes");
    if (!meta.jointNames.empty())
    {
        if (meta.jointNames.size() != g.dimension())
            return fail(root + "/roadmap/joint_names", "has " + std::to_string(meta.jointNames.size()) +
                                                           " names for dimension " + std::to_string(g.dimension()));
        if (!writeStrings(grp.get(), "joint_names", meta.jointNames))
            return fail(root + "/roadmap/joint_names", "write failed");
    }
    std::string boundsWhy;
    const std::string boundsField = writeBounds(grp.get(), meta, g.dimension(), boundsWhy, root);
    if (!boundsField.empty())
        return fail(boundsField, boundsWhy);
    if (g.metric().anyWraps())
    {
        const hsize_t dims[1] = {g.dimension()};
        if (!writeDataset(grp.get(), "continuous", H5T_STD_U8LE, 1, dims, g.metric().wrapFlags().data()))
            return fail(root + "/roadmap/continuous", "write failed");
    }
    Handle md(H5Gcreate2(file, "metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!md.ok() || !writeAttr(md.get(), "job_yaml", meta.jobText))
        return fail(root + "/metadata", "cannot write");
    for (const auto &[k, v] : meta.extra)
        if (!writeAttr(md.get(), k.c_str(), v))
            return fail(root + "/metadata/" + k, "cannot write");
    return Status::ok();
}

Status atomicWrite(const std::string &path, const std::function<Status(hid_t file)> &fill)
{
    quiet();
    const std::string tmp = tempFileFor(path);
    setTempFile(tmp);
    auto fail = [&](const std::string &field, const std::string &msg)
    {
        std::remove(tmp.c_str());
        setTempFile("");
        return Status::error(path, field, msg);
    };
    {
        // The user block holds the file guard (file_guard.hpp), written once HDF5 has closed the file.
        Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
        if (!fcpl.ok() || H5Pset_userblock(fcpl.get(), kFileGuardBlock) < 0)
            return fail("file", "cannot set the user block");
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose);
        if (!file.ok())
            return fail("file", "cannot create " + tmp + " (folder missing or not writable?)");
        const Status st = fill(file.get());
        if (!st)
            return fail(st.field(), st.message());
        if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
            return fail("file", "flush failed (disk full?)");
        if (H5Fclose(file.release()) < 0)
            return fail("file", "close failed (disk full?)");
    }
    const Status sealed = sealFile(tmp);
    if (!sealed)
        return fail(sealed.field(), sealed.message());
    const Status committed = commitTempFile(tmp, path);
    setTempFile("");
    return committed;
}

Result<RawRoadmap> readRoadmapGroup(hid_t file, const std::string &path, const std::string &root)
{
    if (H5Lexists(file, "roadmap", H5P_DEFAULT) <= 0)
        return Status::error(path, root + "/roadmap", "missing group");
    Handle grp(H5Gopen2(file, "roadmap", H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return Status::error(path, root + "/roadmap", "cannot open group");
    const hid_t r = grp.get();
    RawRoadmap out;
    if (!readAttr(r, "format_version", H5T_NATIVE_INT, &out.formatVersion))
        return Status::error(path, root + "/roadmap@format_version", "missing attribute");
    if (out.formatVersion != kRoadmapFormatVersion)
        return Status::error(path, root + "/roadmap@format_version",
                             "unsupported version " + std::to_string(out.formatVersion) + " (this build reads " +
                                 std::to_string(kRoadmapFormatVersion) + ")");
    std::uint64_t dim = 0;
    if (!readAttr(r, "dimension", H5T_NATIVE_UINT64, &dim) || dim == 0 || dim > 64)
        return Status::error(path, root + "/roadmap@dimension", "missing or out of range");
    std::vector<hsize_t> dims;
    std::vector<double> states;
    std::string why;
    if (!readDataset(r, "vertices", H5T_NATIVE_DOUBLE, 2, dims, states, why))
        return Status::error(path, root + "/roadmap/vertices", why);
    if (dims[1] != dim)
        return Status::error(path, root + "/roadmap/vertices",
                             "has " + std::to_string(dims[1]) + " columns, dimension is " + std::to_string(dim));
    const std::size_t n = dims[0];
    for (double x : states)
        if (!std::isfinite(x))
            return Status::error(path, root + "/roadmap/vertices", "contains a non-finite value");
    std::vector<std::uint8_t> types;
    if (!readDataset(r, "vertex_types", H5T_NATIVE_UINT8, 1, dims, types, why))
        return Status::error(path, root + "/roadmap/vertex_types", why);
    if (dims[0] != n)
        return Status::error(path, root + "/roadmap/vertex_types", "length differs from the vertex count");
    for (auto t : types)
        if (t >= kNumStoredVertexTypes)
            return Status::error(path, root + "/roadmap/vertex_types", "unknown type " + std::to_string(t));
    std::vector<std::uint64_t> ev;
    if (!readDataset(r, "edges", H5T_NATIVE_UINT64, 2, dims, ev, why))
        return Status::error(path, root + "/roadmap/edges", why);
    if (dims[1] != 2)
        return Status::error(path, root + "/roadmap/edges", "must have 2 columns");
    const std::size_t e = dims[0];
    std::vector<double> weights;
    if (!readDataset(r, "edge_weights", H5T_NATIVE_DOUBLE, 1, dims, weights, why))
        return Status::error(path, root + "/roadmap/edge_weights", why);
    if (dims[0] != e)
        return Status::error(path, root + "/roadmap/edge_weights", "length differs from the edge count");
    for (std::size_t i = 0; i < e; ++i)
    {
        const auto u = ev[2 * i], v = ev[2 * i + 1];
        if (u >= n || v >= n || u >= v)
            return Status::error(path, root + "/roadmap/edges",
                                 "row " + std::to_string(i) + " is not a pair u < v < N");
        if (i > 0 && (ev[2 * i - 2] > u || (ev[2 * i - 2] == u && ev[2 * i - 1] >= v)))
            return Status::error(path, root + "/roadmap/edges",
                                 "row " + std::to_string(i) + " repeats an edge or is out of order");
    }
    out.dimension = dim;
    out.weights = std::move(weights);
    out.states = std::move(states);
    out.types = std::move(types);
    out.edges = std::move(ev);
    auto &m = out.meta;
    readAttr(r, "delta", H5T_NATIVE_DOUBLE, &m.delta);
    readAttr(r, "dense_delta", H5T_NATIVE_DOUBLE, &m.denseDelta);
    readAttr(r, "stretch", H5T_NATIVE_DOUBLE, &m.stretch);
    readAttr(r, "lattice_step", H5T_NATIVE_DOUBLE, &m.latticeStep);
    readAttr(r, "seed", H5T_NATIVE_UINT64, &m.seed);
    readAttr(r, "samples", H5T_NATIVE_UINT64, &m.samples);
    readAttr(r, "build_seconds", H5T_NATIVE_DOUBLE, &m.buildSeconds);
    readAttr(r, "algorithm", m.algorithm);
    readAttr(r, "space", m.spaceKind);
    readAttr(r, "job_hash", m.jobHash);
    readAttr(r, "map_hash", m.mapHash);
    readAttr(r, "build_status", m.buildStatus);
    readAttr(r, "robot_model", m.robotModel);
    readAttr(r, "robot_model_hash", m.robotModelHash);
    if (H5Lexists(r, "joint_names", H5P_DEFAULT) > 0)
    {
        const std::string why = readStrings(r, "joint_names", dim, m.jointNames);
        if (!why.empty())
            return Status::error(path, root + "/roadmap/joint_names", why);
    }
    const Status bounds = readBounds(r, path, dim, m, root);
    if (!bounds)
        return bounds;
    if (H5Lexists(r, "continuous", H5P_DEFAULT) > 0)
    {
        const std::string field = root + "/roadmap/continuous";
        if (!readDataset(r, "continuous", H5T_NATIVE_UINT8, 1, dims, out.continuous, why))
            return Status::error(path, field, why);
        if (dims[0] != dim)
            return Status::error(path, field,
                                 "has " + std::to_string(dims[0]) + " flags, dimension is " + std::to_string(dim));
        for (std::size_t i = 0; i < dim; ++i)
        {
            if (out.continuous[i] > 1)
                return Status::error(path, field, "column " + std::to_string(i) + ": flag is not 0 or 1");
            if (!out.continuous[i])
                continue;
            if (!m.lower.empty() && !(m.lower[i] == -kPi && m.upper[i] == kPi))
                return Status::error(path, field,
                                     "column " + std::to_string(i) + " is continuous but its bounds are not [-pi, pi]");
            for (std::size_t v = 0; v < out.numVertices(); ++v)
                if (!(std::fabs(out.states[v * dim + i]) <= kPi))
                    return Status::error(
                        path, root + "/roadmap/vertices",
                        "row " + std::to_string(v) + ": continuous column " + std::to_string(i) + " outside [-pi, pi]");
        }
    }
    if (!(m.delta > 0))
        return Status::error(path, root + "/roadmap@delta", "missing or not positive");
    if (!(m.stretch >= 0) || !std::isfinite(m.stretch))  // 0 (or absent): no promise known
        return Status::error(path, root + "/roadmap@stretch", "not a finite number >= 0");
    if (!readAttr(r, "content_hash", out.contentHash))
        return Status::error(path, root + "/roadmap@content_hash", "missing attribute");
    if (H5Lexists(file, "metadata", H5P_DEFAULT) > 0)
    {
        Handle md(H5Gopen2(file, "metadata", H5P_DEFAULT), H5Gclose);
        if (md.ok())
            readAttr(md.get(), "job_yaml", m.jobText);
    }
    return out;
}

Result<Roadmap> makeRoadmap(const RawRoadmap &raw, const std::string &path, const std::vector<std::uint64_t> &rowOrder,
                            const std::string &root)
{
    Roadmap g(L1Metric(raw.dimension, raw.continuous));
    const std::size_t n = raw.numVertices(), e = raw.numEdges();
    g.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        g.addVertex(raw.states.data() + i * raw.dimension, static_cast<VertexType>(raw.types[i]));
    // The content hash straight from the stored rows (sorted and unique, checked on reading),
    // with the weights the roadmap computes: no second sort of the edges.
    Fnv1a h;
    h.updateValue<std::uint64_t>(g.dimension());
    h.updateValue<std::uint64_t>(n);
    h.update(g.states().data(), g.states().size() * sizeof(double));
    h.update(raw.types.data(), raw.types.size());
    h.updateValue<std::uint64_t>(e);
    std::size_t badWeight = e;
    for (std::size_t i = 0; i < e; ++i)
    {
        const std::uint64_t u = raw.edges[2 * i], v = raw.edges[2 * i + 1];
        h.updateValue<std::uint64_t>(u);
        h.updateValue<std::uint64_t>(v);
        const double w = g.distance(static_cast<VertexId>(u), static_cast<VertexId>(v));
        if (w != raw.weights[i] && badWeight == e)
            badWeight = i;
        h.updateValue<double>(w);
    }
    hashWraps(h, g.metric());
    if (raw.contentHash != h.hex())
        return Status::error(path, root + "/roadmap@content_hash", "does not match the data (file corrupt or edited)");
    if (badWeight != e)
        return Status::error(
            path, root + "/roadmap/edge_weights",
            "row " + std::to_string(badWeight) + " is not the L1 length of its edge (file corrupt or edited)");
    // Rows are unique and u < v < N (checked on reading): add them without look-ups.
    std::vector<std::uint32_t> degree(n, 0);
    for (std::size_t i = 0; i < 2 * e; ++i)
        ++degree[raw.edges[i]];
    g.reserveDegrees(degree);
    for (std::size_t k = 0; k < e; ++k)
    {
        const std::size_t i = rowOrder.empty() ? k : rowOrder[k];
        g.addNewEdge(static_cast<VertexId>(raw.edges[2 * i]), static_cast<VertexId>(raw.edges[2 * i + 1]));
    }
    return g;
}

Result<FileHandle> openForRead(const std::string &path)
{
    quiet();
    // HDF5 sees only bytes that match the guard Bolt wrote (HDF5 does not survive hostile files).
    const Status guard = checkFileGuard(path);
    if (!guard)
        return guard;
    if (H5Fis_hdf5(path.c_str()) <= 0)
        return Status::error(path, "file", "not an HDF5 file (or truncated)");
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0)
        return Status::error(path, "file", "cannot open as HDF5");
    return FileHandle(id);
}
Result<RoadmapFile> readRoadmapAt(hid_t loc, const std::string &path, const std::string &root)
{
    auto raw = readRoadmapGroup(loc, path, root);
    if (!raw)
        return raw.status();
    auto g = makeRoadmap(*raw, path, {}, root);
    if (!g)
        return g.status();
    RoadmapFile out;
    out.roadmap = std::move(*g);
    out.meta = std::move(raw->meta);
    out.contentHash = raw->contentHash;
    out.formatVersion = raw->formatVersion;
    return out;
}
}  // namespace h5

Status writeRoadmapFile(const std::string &path, const Roadmap &g, const RoadmapMetadata &meta)
{
    return h5::atomicWrite(path, [&](hid_t file) { return h5::writeRoadmapGroup(file, g, meta); });
}

Result<RoadmapFile> readRoadmapFile(const std::string &path)
{
    auto file = h5::openForRead(path);
    if (!file)
        return file.status();
    return h5::readRoadmapAt(file->get(), path, "");
}

// ---- Composite roadmap files ----

std::string compositeContentHash(const std::vector<std::string> &jointNames, const std::vector<std::string> &partHashes)
{
    Fnv1a h;
    h.updateValue<std::uint64_t>(jointNames.size());
    for (const std::string &n : jointNames)
        h.updateString(n);
    h.updateValue<std::uint64_t>(partHashes.size());
    for (const std::string &p : partHashes)
        h.updateString(p);
    return h.hex();
}

namespace
{
/// columns[k][i] from the names; an error message naming what is wrong, or "".
std::string compositeColumns(const std::vector<std::string> &names,
                             const std::vector<std::vector<std::string>> &partNames,
                             std::vector<std::vector<std::size_t>> &columns, std::size_t &badPart)
{
    std::vector<int> owner(names.size(), -1);
    columns.assign(partNames.size(), {});
    for (std::size_t k = 0; k < partNames.size(); ++k)
    {
        badPart = k;
        if (partNames[k].empty())
            return "has no joint names";
        for (const std::string &n : partNames[k])
        {
            const auto it = std::find(names.begin(), names.end(), n);
            if (it == names.end())
                return "joint '" + n + "' is not one of the composite's joints";
            const std::size_t c = static_cast<std::size_t>(it - names.begin());
            if (owner[c] >= 0)
                return "joint '" + n + "' is also in part " + std::to_string(owner[c]);
            owner[c] = static_cast<int>(k);
            columns[k].push_back(c);
        }
    }
    for (std::size_t c = 0; c < names.size(); ++c)
        if (owner[c] < 0)
        {
            badPart = partNames.size();
            return "joint '" + names[c] + "' is in no part";
        }
    return "";
}
}  // namespace

bool isCompositeRoadmapFile(const std::string &path)
{
    auto file = h5::openForRead(path);
    return file && H5Lexists(file->get(), "composite", H5P_DEFAULT) > 0;
}

Status writeCompositeRoadmapFile(const std::string &path, const std::vector<std::string> &jointNames,
                                 const std::vector<const RoadmapFile *> &parts, const RoadmapMetadata &meta)
{
    using h5::Handle;
    if (parts.size() < 2)
        return Status::error(path, "/composite", "needs at least two parts");
    std::vector<std::vector<std::string>> partNames;
    std::vector<std::string> hashes;
    for (const RoadmapFile *p : parts)
    {
        partNames.push_back(p->meta.jointNames);
        hashes.push_back(roadmapContentHash(p->roadmap));
    }
    std::vector<std::vector<std::size_t>> columns;
    std::size_t bad = 0;
    const std::string why = compositeColumns(jointNames, partNames, columns, bad);
    if (!why.empty())
        return Status::error(path,
                             bad < parts.size() ? "/composite/part_" + std::to_string(bad) + "/roadmap/joint_names"
                                                : "/composite/joint_names",
                             why);
    return h5::atomicWrite(
        path,
        [&](hid_t file)
        {
            auto fail = [&](const std::string &field, const std::string &msg) { return Status::error("", field, msg); };
            Handle grp(H5Gcreate2(file, "composite", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
            if (!grp.ok())
                return fail("/composite", "cannot create group");
            const hid_t c = grp.get();
            if (!(h5::writeAttrI(c, "format_version", kRoadmapFormatVersion) &&
                  h5::writeAttrU64(c, "dimension", jointNames.size()) && h5::writeAttrU64(c, "parts", parts.size()) &&
                  h5::writeAttr(c, "algorithm", std::string("composite")) &&
                  h5::writeAttr(c, "robot_model", meta.robotModel) &&
                  h5::writeAttr(c, "robot_model_hash", meta.robotModelHash) &&
                  h5::writeAttr(c, "content_hash", compositeContentHash(jointNames, hashes))))
                return fail("/composite", "cannot write attributes");
            if (!h5::writeStrings(c, "joint_names", jointNames))
                return fail("/composite/joint_names", "write failed");
            for (std::size_t k = 0; k < parts.size(); ++k)
            {
                const std::string name = "part_" + std::to_string(k);
                Handle pg(H5Gcreate2(c, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
                if (!pg.ok())
                    return fail("/composite/" + name, "cannot create group");
                const Status st =
                    h5::writeRoadmapGroup(pg.get(), parts[k]->roadmap, parts[k]->meta, "/composite/" + name);
                if (!st)
                    return st;
            }
            Handle md(H5Gcreate2(file, "metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
            if (!md.ok() || !h5::writeAttr(md.get(), "job_yaml", meta.jobText))
                return fail("/metadata", "cannot write");
            return Status::ok();
        });
}

Result<CompositeRoadmapFile> readCompositeRoadmapFile(const std::string &path)
{
    using h5::Handle;
    auto file = h5::openForRead(path);
    if (!file)
        return file.status();
    if (H5Lexists(file->get(), "composite", H5P_DEFAULT) <= 0)
        return Status::error(path, "/composite", "missing group (not a composite roadmap file)");
    Handle grp(H5Gopen2(file->get(), "composite", H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return Status::error(path, "/composite", "cannot open group");
    const hid_t c = grp.get();
    CompositeRoadmapFile out;
    if (!h5::readAttr(c, "format_version", H5T_NATIVE_INT, &out.formatVersion))
        return Status::error(path, "/composite@format_version", "missing attribute");
    if (out.formatVersion != kRoadmapFormatVersion)
        return Status::error(path, "/composite@format_version",
                             "unsupported version " + std::to_string(out.formatVersion) + " (this build reads " +
                                 std::to_string(kRoadmapFormatVersion) + ")");
    std::uint64_t dim = 0, count = 0;
    if (!h5::readAttr(c, "dimension", H5T_NATIVE_UINT64, &dim) || dim == 0 || dim > 64)
        return Status::error(path, "/composite@dimension", "missing or out of range");
    if (!h5::readAttr(c, "parts", H5T_NATIVE_UINT64, &count) || count < 2 || count > dim)
        return Status::error(path, "/composite@parts", "missing or out of range (2 ... dimension)");
    if (H5Lexists(c, "joint_names", H5P_DEFAULT) <= 0)
        return Status::error(path, "/composite/joint_names", "missing");
    const std::string namesWhy = h5::readStrings(c, "joint_names", dim, out.jointNames);
    if (!namesWhy.empty())
        return Status::error(path, "/composite/joint_names", namesWhy);
    std::vector<std::vector<std::string>> partNames;
    std::vector<std::string> hashes;
    for (std::uint64_t k = 0; k < count; ++k)
    {
        const std::string name = "part_" + std::to_string(k), root = "/composite/" + name;
        if (H5Lexists(c, name.c_str(), H5P_DEFAULT) <= 0)
            return Status::error(path, root, "missing group");
        Handle pg(H5Gopen2(c, name.c_str(), H5P_DEFAULT), H5Gclose);
        if (!pg.ok())
            return Status::error(path, root, "cannot open group");
        auto read = h5::readRoadmapAt(pg.get(), path, root);
        if (!read)
            return read.status();
        RoadmapFile &part = *read;
        if (part.meta.jointNames.empty())
            return Status::error(path, root + "/roadmap/joint_names", "missing (a part needs its joint names)");
        partNames.push_back(part.meta.jointNames);
        hashes.push_back(part.contentHash);
        out.parts.push_back(std::move(part));
    }
    std::size_t bad = 0;
    const std::string why = compositeColumns(out.jointNames, partNames, out.columns, bad);
    if (!why.empty())
        return Status::error(
            path,
            bad < count ? "/composite/part_" + std::to_string(bad) + "/roadmap/joint_names" : "/composite/joint_names",
            why);
    h5::readAttr(c, "robot_model", out.meta.robotModel);
    h5::readAttr(c, "robot_model_hash", out.meta.robotModelHash);
    out.meta.algorithm = "composite";
    out.meta.jointNames = out.jointNames;
    if (!h5::readAttr(c, "content_hash", out.contentHash))
        return Status::error(path, "/composite@content_hash", "missing attribute");
    if (out.contentHash != compositeContentHash(out.jointNames, hashes))
        return Status::error(path, "/composite@content_hash", "does not match the parts (file corrupt or edited)");
    if (H5Lexists(file->get(), "metadata", H5P_DEFAULT) > 0)
    {
        Handle md(H5Gopen2(file->get(), "metadata", H5P_DEFAULT), H5Gclose);
        if (md.ok())
            h5::readAttr(md.get(), "job_yaml", out.meta.jobText);
    }
    return out;
}
}  // namespace bolt
