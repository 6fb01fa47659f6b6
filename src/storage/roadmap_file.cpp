#include "bolt/storage/roadmap_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include <hdf5.h>

#include "bolt/util/hash.hpp"

namespace bolt
{
namespace
{
/// HDF5 prints its error stack by default; we report our own one-line errors instead.
struct QuietHdf5
{
    QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void quiet()
{
    static QuietHdf5 q;
    (void)q;
}

/// Closes an HDF5 handle on scope exit.
class Handle
{
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Handle()
    {
        if (id_ >= 0)
            close_(id_);
    }
    Handle(const Handle &) = delete;
    Handle &operator=(const Handle &) = delete;
    hid_t get() const { return id_; }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

bool writeDataset(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims, const void *data)
{
    Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    if (!space.ok())
        return false;
    Handle ds(H5Dcreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!ds.ok())
        return false;
    std::size_t n = 1;
    for (int i = 0; i < rank; ++i)
        n *= dims[i];
    return n == 0 || H5Dwrite(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
}

bool writeAttr(hid_t loc, const char *name, hid_t type, const void *value)
{
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a.get(), type, value) >= 0;
}
bool writeAttr(hid_t loc, const char *name, double v) { return writeAttr(loc, name, H5T_NATIVE_DOUBLE, &v); }
bool writeAttrU64(hid_t loc, const char *name, std::uint64_t v) { return writeAttr(loc, name, H5T_NATIVE_UINT64, &v); }
bool writeAttrI(hid_t loc, const char *name, int v) { return writeAttr(loc, name, H5T_NATIVE_INT, &v); }
bool writeAttr(hid_t loc, const char *name, const std::string &s)
{
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), s.size() + 1);  // room for the terminating NUL
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a.get(), type.get(), s.c_str()) >= 0;
}

bool readAttr(hid_t loc, const char *name, hid_t type, void *out)
{
    if (H5Aexists(loc, name) <= 0)
        return false;
    Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Aread(a.get(), type, out) >= 0;
}
bool readAttr(hid_t loc, const char *name, std::string &out)
{
    if (H5Aexists(loc, name) <= 0)
        return false;
    Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok())
        return false;
    Handle ftype(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(ftype.get()) != H5T_STRING)
        return false;
    if (H5Tis_variable_str(ftype.get()) > 0)
    {
        Handle mtype(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mtype.get(), H5T_VARIABLE);
        H5Tset_cset(mtype.get(), H5Tget_cset(ftype.get()));  // HDF5 converts no ASCII <-> UTF-8
        char *p = nullptr;
        if (H5Aread(a.get(), mtype.get(), &p) < 0)
            return false;
        out = p ? p : "";
        Handle space(H5Aget_space(a.get()), H5Sclose);
        H5Dvlen_reclaim(mtype.get(), space.get(), H5P_DEFAULT, &p);
        return true;
    }
    const std::size_t size = H5Tget_size(ftype.get());
    std::vector<char> buf(size + 1, '\0');
    Handle mtype(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mtype.get(), size);
    H5Tset_cset(mtype.get(), H5Tget_cset(ftype.get()));
    if (H5Aread(a.get(), mtype.get(), buf.data()) < 0)
        return false;
    out.assign(buf.data());
    return true;
}

/// Reads a dataset of the expected rank; dims receives its shape.
bool readDataset(hid_t loc, const char *name, hid_t memType, int rank, std::vector<hsize_t> &dims,
                 std::vector<unsigned char> &bytes, std::size_t elemSize, std::string &why)
{
    if (H5Lexists(loc, name, H5P_DEFAULT) <= 0)
    {
        why = "missing";
        return false;
    }
    Handle ds(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
    if (!ds.ok())
    {
        why = "cannot open";
        return false;
    }
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    const int r = H5Sget_simple_extent_ndims(space.get());
    if (r != rank)
    {
        why = "expected rank " + std::to_string(rank) + ", found " + std::to_string(r);
        return false;
    }
    dims.assign(static_cast<std::size_t>(rank), 0);
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    std::size_t n = 1;
    for (auto d : dims)
        n *= d;
    bytes.assign(n * elemSize, 0);
    if (n > 0 && H5Dread(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
    {
        why = "unreadable (corrupt or wrong type)";
        return false;
    }
    return true;
}

/// /roadmap/lower and /roadmap/upper (optional, docs/FORMAT.md). Returns the failed field, or
/// an empty string.
std::string writeBounds(hid_t grp, const RoadmapMetadata &meta, std::size_t dim, std::string &why)
{
    if (meta.lower.empty() && meta.upper.empty())
        return "";
    const std::pair<const char *, const std::vector<double> *> sets[2] = {{"lower", &meta.lower},
                                                                          {"upper", &meta.upper}};
    for (const auto &[name, values] : sets)
    {
        const std::string field = std::string("/roadmap/") + name;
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
Status readBounds(hid_t grp, const std::string &path, std::size_t dim, RoadmapMetadata &m)
{
    const bool hasLower = H5Lexists(grp, "lower", H5P_DEFAULT) > 0, hasUpper = H5Lexists(grp, "upper", H5P_DEFAULT) > 0;
    if (!hasLower && !hasUpper)
        return Status::ok();
    std::vector<double> *outs[2] = {&m.lower, &m.upper};
    const char *names[2] = {"lower", "upper"};
    for (int k = 0; k < 2; ++k)
    {
        const std::string field = std::string("/roadmap/") + names[k];
        std::vector<hsize_t> dims;
        std::vector<unsigned char> bytes;
        std::string why;
        if (!readDataset(grp, names[k], H5T_NATIVE_DOUBLE, 1, dims, bytes, sizeof(double), why))
            return Status::error(path, field, why + (why == "missing" ? " (the other bound is present)" : ""));
        if (dims[0] != dim)
            return Status::error(path, field, "has " + std::to_string(dims[0]) + " values, dimension is " +
                                                  std::to_string(dim));
        outs[k]->resize(dim);
        std::copy(bytes.begin(), bytes.end(), reinterpret_cast<unsigned char *>(outs[k]->data()));
    }
    for (std::size_t i = 0; i < dim; ++i)
        if (!std::isfinite(m.lower[i]) || !std::isfinite(m.upper[i]) || m.lower[i] > m.upper[i])
            return Status::error(path, "/roadmap/lower", "column " + std::to_string(i) +
                                                             ": bounds not finite or lower > upper");
    return Status::ok();
}

bool fsyncPath(const std::string &path, bool directory)
{
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0)
        return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}
}  // namespace

std::string roadmapContentHash(const Roadmap &g)
{
    Fnv1a h;
    h.updateValue<std::uint64_t>(g.dimension());
    h.updateValue<std::uint64_t>(g.numVertices());
    h.update(g.states().data(), g.states().size() * sizeof(double));
    for (VertexId v = 0; v < g.numVertices(); ++v)
        h.updateValue<std::uint8_t>(static_cast<std::uint8_t>(g.type(v)));
    const auto edges = g.edges();
    h.updateValue<std::uint64_t>(edges.size());
    for (const auto &e : edges)
    {
        h.updateValue<std::uint64_t>(e.u);
        h.updateValue<std::uint64_t>(e.v);
        h.updateValue<double>(e.weight);
    }
    return h.hex();
}

Status writeRoadmapFile(const std::string &path, const Roadmap &g, const RoadmapMetadata &meta)
{
    quiet();
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string tmp = (dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();
    auto fail = [&](const std::string &field, const std::string &msg) {
        std::remove(tmp.c_str());
        return Status::error(path, field, msg);
    };
    {
        Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!file.ok())
            return fail("file", "cannot create (folder missing or not writable?)");
        Handle grp(H5Gcreate2(file.get(), "roadmap", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!grp.ok())
            return fail("/roadmap", "cannot create group");
        const hsize_t n = g.numVertices(), d = g.dimension();
        hsize_t vdims[2] = {n, d};
        if (!writeDataset(grp.get(), "vertices", H5T_IEEE_F64LE, 2, vdims, g.states().data()))
            return fail("/roadmap/vertices", "write failed");
        std::vector<std::uint8_t> types(n);
        for (VertexId v = 0; v < n; ++v)
            types[v] = static_cast<std::uint8_t>(g.type(v));
        hsize_t tdims[1] = {n};
        if (!writeDataset(grp.get(), "vertex_types", H5T_STD_U8LE, 1, tdims, types.data()))
            return fail("/roadmap/vertex_types", "write failed");
        const auto edges = g.edges();
        std::vector<std::uint64_t> ev(edges.size() * 2);
        std::vector<double> ew(edges.size());
        for (std::size_t i = 0; i < edges.size(); ++i)
        {
            ev[2 * i] = edges[i].u;
            ev[2 * i + 1] = edges[i].v;
            ew[i] = edges[i].weight;
        }
        hsize_t edims[2] = {edges.size(), 2}, wdims[1] = {edges.size()};
        if (!writeDataset(grp.get(), "edges", H5T_STD_U64LE, 2, edims, ev.data()))
            return fail("/roadmap/edges", "write failed");
        if (!writeDataset(grp.get(), "edge_weights", H5T_IEEE_F64LE, 1, wdims, ew.data()))
            return fail("/roadmap/edge_weights", "write failed");
        std::string typeNames;
        for (int t = 0; t < kNumStoredVertexTypes; ++t)
            typeNames += std::string(t ? "," : "") + vertexTypeName(static_cast<VertexType>(t));
        const hid_t r = grp.get();
        bool ok = writeAttrI(r, "format_version", kRoadmapFormatVersion) &&
                  writeAttrU64(r, "dimension", g.dimension()) && writeAttr(r, "delta", meta.delta) &&
                  writeAttr(r, "dense_delta", meta.denseDelta) && writeAttr(r, "stretch", meta.stretch) &&
                  writeAttr(r, "lattice_step", meta.latticeStep) && writeAttrU64(r, "seed", meta.seed) &&
                  writeAttr(r, "algorithm", meta.algorithm) && writeAttr(r, "space", meta.spaceKind) &&
                  writeAttr(r, "job_hash", meta.jobHash) && writeAttr(r, "map_hash", meta.mapHash) &&
                  writeAttr(r, "build_status", meta.buildStatus) && writeAttrU64(r, "samples", meta.samples) &&
                  writeAttr(r, "build_seconds", meta.buildSeconds) &&
                  writeAttr(r, "vertex_type_names", typeNames) &&
                  writeAttr(r, "content_hash", roadmapContentHash(g));
        if (!ok)
            return fail("/roadmap", "cannot write attributes");
        if (!meta.robotModel.empty() &&
            !(writeAttr(r, "robot_model", meta.robotModel) && writeAttr(r, "robot_model_hash", meta.robotModelHash)))
            return fail("/roadmap@robot_model", "cannot write attributes");
        if (!meta.jointNames.empty())
        {
            if (meta.jointNames.size() != g.dimension())
                return fail("/roadmap/joint_names", "has " + std::to_string(meta.jointNames.size()) +
                                                        " names for dimension " + std::to_string(g.dimension()));
            std::size_t width = 1;
            for (const auto &nm : meta.jointNames)
                width = std::max(width, nm.size() + 1);
            std::vector<char> buf(width * meta.jointNames.size(), '\0');
            for (std::size_t i = 0; i < meta.jointNames.size(); ++i)
                std::copy(meta.jointNames[i].begin(), meta.jointNames[i].end(), buf.begin() + static_cast<long>(i * width));
            Handle st(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(st.get(), width);
            H5Tset_strpad(st.get(), H5T_STR_NULLTERM);
            H5Tset_cset(st.get(), H5T_CSET_UTF8);
            hsize_t jdims[1] = {meta.jointNames.size()};
            if (!writeDataset(grp.get(), "joint_names", st.get(), 1, jdims, buf.data()))
                return fail("/roadmap/joint_names", "write failed");
        }
        std::string boundsWhy;
        const std::string boundsField = writeBounds(grp.get(), meta, g.dimension(), boundsWhy);
        if (!boundsField.empty())
            return fail(boundsField, boundsWhy);
        Handle md(H5Gcreate2(file.get(), "metadata", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!md.ok() || !writeAttr(md.get(), "job_yaml", meta.jobText))
            return fail("/metadata", "cannot write");
        for (const auto &[k, v] : meta.extra)
            if (!writeAttr(md.get(), k.c_str(), v))
                return fail("/metadata/" + k, "cannot write");
        if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0)
            return fail("file", "flush failed (disk full?)");
    }
    if (!fsyncPath(tmp, false))
        return fail("file", "fsync failed");
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
        return fail("file", "rename failed: " + ec.message());
    fsyncPath(dir.string(), true);
    return Status::ok();
}

Result<RoadmapFile> readRoadmapFile(const std::string &path)
{
    quiet();
    if (!std::filesystem::exists(path))
        return Status::error(path, "file", "does not exist");
    if (H5Fis_hdf5(path.c_str()) <= 0)
        return Status::error(path, "file", "not an HDF5 file (or truncated)");
    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.ok())
        return Status::error(path, "file", "cannot open as HDF5");
    if (H5Lexists(file.get(), "roadmap", H5P_DEFAULT) <= 0)
        return Status::error(path, "/roadmap", "missing group");
    Handle grp(H5Gopen2(file.get(), "roadmap", H5P_DEFAULT), H5Gclose);
    if (!grp.ok())
        return Status::error(path, "/roadmap", "cannot open group");
    const hid_t r = grp.get();
    RoadmapFile out;
    if (!readAttr(r, "format_version", H5T_NATIVE_INT, &out.formatVersion))
        return Status::error(path, "/roadmap@format_version", "missing attribute");
    if (out.formatVersion != kRoadmapFormatVersion)
        return Status::error(path, "/roadmap@format_version",
                             "unsupported version " + std::to_string(out.formatVersion) + " (this build reads " +
                                 std::to_string(kRoadmapFormatVersion) + ")");
    std::uint64_t dim = 0;
    if (!readAttr(r, "dimension", H5T_NATIVE_UINT64, &dim) || dim == 0 || dim > 64)
        return Status::error(path, "/roadmap@dimension", "missing or out of range");
    std::vector<hsize_t> dims;
    std::vector<unsigned char> bytes;
    std::string why;
    if (!readDataset(r, "vertices", H5T_NATIVE_DOUBLE, 2, dims, bytes, sizeof(double), why))
        return Status::error(path, "/roadmap/vertices", why);
    if (dims[1] != dim)
        return Status::error(path, "/roadmap/vertices", "has " + std::to_string(dims[1]) + " columns, dimension is " +
                                                            std::to_string(dim));
    const std::size_t n = dims[0];
    std::vector<double> states(n * dim);
    std::copy(bytes.begin(), bytes.end(), reinterpret_cast<unsigned char *>(states.data()));
    for (double x : states)
        if (!std::isfinite(x))
            return Status::error(path, "/roadmap/vertices", "contains a non-finite value");
    if (!readDataset(r, "vertex_types", H5T_NATIVE_UINT8, 1, dims, bytes, 1, why))
        return Status::error(path, "/roadmap/vertex_types", why);
    if (dims[0] != n)
        return Status::error(path, "/roadmap/vertex_types", "length differs from the vertex count");
    std::vector<std::uint8_t> types(bytes.begin(), bytes.end());
    for (auto t : types)
        if (t >= kNumStoredVertexTypes)
            return Status::error(path, "/roadmap/vertex_types", "unknown type " + std::to_string(t));
    if (!readDataset(r, "edges", H5T_NATIVE_UINT64, 2, dims, bytes, sizeof(std::uint64_t), why))
        return Status::error(path, "/roadmap/edges", why);
    if (dims[1] != 2)
        return Status::error(path, "/roadmap/edges", "must have 2 columns");
    const std::size_t e = dims[0];
    std::vector<std::uint64_t> ev(e * 2);
    std::copy(bytes.begin(), bytes.end(), reinterpret_cast<unsigned char *>(ev.data()));
    if (!readDataset(r, "edge_weights", H5T_NATIVE_DOUBLE, 1, dims, bytes, sizeof(double), why))
        return Status::error(path, "/roadmap/edge_weights", why);
    if (dims[0] != e)
        return Status::error(path, "/roadmap/edge_weights", "length differs from the edge count");
    out.roadmap = Roadmap(dim);
    for (std::size_t i = 0; i < n; ++i)
        out.roadmap.addVertex(states.data() + i * dim, static_cast<VertexType>(types[i]));
    for (std::size_t i = 0; i < e; ++i)
    {
        const auto u = ev[2 * i], v = ev[2 * i + 1];
        if (u >= n || v >= n || u >= v)
            return Status::error(path, "/roadmap/edges", "row " + std::to_string(i) + " is not a pair u < v < N");
        if (!out.roadmap.addEdge(static_cast<VertexId>(u), static_cast<VertexId>(v)))
            return Status::error(path, "/roadmap/edges", "row " + std::to_string(i) + " repeats an edge");
    }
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
        Handle ds(H5Dopen2(r, "joint_names", H5P_DEFAULT), H5Dclose);
        Handle ft(ds.ok() ? H5Dget_type(ds.get()) : -1, H5Tclose);
        Handle sp(ds.ok() ? H5Dget_space(ds.get()) : -1, H5Sclose);
        hsize_t jd[1] = {0};
        if (!ft.ok() || !sp.ok() || H5Tget_class(ft.get()) != H5T_STRING || H5Tis_variable_str(ft.get()) > 0 ||
            H5Sget_simple_extent_ndims(sp.get()) != 1)
            return Status::error(path, "/roadmap/joint_names", "must be a 1-D dataset of fixed-length strings");
        H5Sget_simple_extent_dims(sp.get(), jd, nullptr);
        if (jd[0] != dim)
            return Status::error(path, "/roadmap/joint_names", "has " + std::to_string(jd[0]) + " names, dimension is " +
                                                                    std::to_string(dim));
        const std::size_t width = H5Tget_size(ft.get());
        Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mt.get(), width);
        H5Tset_strpad(mt.get(), H5T_STR_NULLTERM);
        H5Tset_cset(mt.get(), H5Tget_cset(ft.get()));
        std::vector<char> buf(width * dim + 1, '\0');
        if (H5Dread(ds.get(), mt.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
            return Status::error(path, "/roadmap/joint_names", "cannot read");
        for (std::size_t i = 0; i < dim; ++i)
        {
            const char *b = buf.data() + i * width;
            m.jointNames.emplace_back(b, strnlen(b, width));
        }
    }
    const Status bounds = readBounds(r, path, dim, m);
    if (!bounds)
        return bounds;
    if (!(m.delta > 0))
        return Status::error(path, "/roadmap@delta", "missing or not positive");
    if (!readAttr(r, "content_hash", out.contentHash))
        return Status::error(path, "/roadmap@content_hash", "missing attribute");
    if (out.contentHash != roadmapContentHash(out.roadmap))
        return Status::error(path, "/roadmap@content_hash", "does not match the data (file corrupt or edited)");
    if (H5Lexists(file.get(), "metadata", H5P_DEFAULT) > 0)
    {
        Handle md(H5Gopen2(file.get(), "metadata", H5P_DEFAULT), H5Gclose);
        if (md.ok())
            readAttr(md.get(), "job_yaml", m.jobText);
    }
    return out;
}
}  // namespace bolt
