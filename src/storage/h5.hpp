#pragma once
// Private to the storage module: thin RAII and read/write helpers over the HDF5 C API, and the
// crash-safe file write shared by roadmap and checkpoint files.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <hdf5.h>

#include "bolt/util/status.hpp"

namespace bolt::h5
{
/// HDF5 prints its error stack by default; we report our own one-line errors instead. Its
/// settings are per thread (writes may run on a worker thread), so every thread sets them.
/// Before the library starts we also turn off its atexit clean-up: after a failed write (a full
/// disk) the file cannot be closed, and HDF5 1.10's clean-up at exit then crashes trying again;
/// every file we write successfully is closed explicitly, so nothing is lost by skipping it.
struct QuietHdf5
{
    QuietHdf5()
    {
        static const bool noAtexit = (H5dont_atexit(), true);
        (void)noAtexit;
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
};
inline void quiet()
{
    thread_local QuietHdf5 q;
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
    /// Gives up ownership (to close it by hand and check the result).
    hid_t release()
    {
        const hid_t id = id_;
        id_ = -1;
        return id;
    }
    bool ok() const { return id_ >= 0; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

/// An open file that closes itself; movable, so a Result can carry it.
class FileHandle
{
public:
    explicit FileHandle(hid_t id) : id_(id) {}
    FileHandle(FileHandle &&o) noexcept : id_(o.id_) { o.id_ = -1; }
    FileHandle &operator=(FileHandle &&o) noexcept
    {
        std::swap(id_, o.id_);
        return *this;
    }
    FileHandle(const FileHandle &) = delete;
    FileHandle &operator=(const FileHandle &) = delete;
    ~FileHandle()
    {
        if (id_ >= 0)
            H5Fclose(id_);
    }
    hid_t get() const { return id_; }

private:
    hid_t id_ = -1;
};

/// A dataset created with its final shape and written in blocks of whole rows, in order: a big
/// array need not be in memory at once. Datasets are chunked, one chunk being at least 1 MiB (or
/// the whole dataset when it is smaller), and never compressed: big arrays read and write at disk
/// speed, and a later format can make them extendible.
class RowWriter
{
public:
    RowWriter(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims)
        : rank_(rank), dims_(dims, dims + rank)
    {
        Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
        if (!space.ok())
            return;
        for (int i = 1; i < rank; ++i)
            rowElems_ *= dims[i];
        Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        if (dims[0] > 0 && rowElems_ > 0)
        {
            const std::size_t rowBytes = rowElems_ * H5Tget_size(type);
            const std::size_t wantRows = ((std::size_t(1) << 20) + rowBytes - 1) / rowBytes;
            std::vector<hsize_t> chunk(dims_);
            chunk[0] = std::min<hsize_t>(dims[0], wantRows);
            if (H5Pset_chunk(dcpl.get(), rank, chunk.data()) < 0)
                return;
        }
        ds_ = H5Dcreate2(loc, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT);
        ok_ = ds_ >= 0;
    }
    ~RowWriter()
    {
        if (ds_ >= 0)
            H5Dclose(ds_);
    }
    RowWriter(const RowWriter &) = delete;
    RowWriter &operator=(const RowWriter &) = delete;
    /// Writes `rows` rows of `memType` from data at the next row; false on any failure (then and
    /// after), or when it would pass the last row.
    bool write(hid_t memType, hsize_t rows, const void *data)
    {
        if (!ok_ || next_ + rows > dims_[0])
            return ok_ = false;
        if (rows == 0 || rowElems_ == 0)
        {
            next_ += rows;
            return true;
        }
        Handle file(H5Dget_space(ds_), H5Sclose);
        std::vector<hsize_t> start(static_cast<std::size_t>(rank_), 0), count(dims_);
        start[0] = next_;
        count[0] = rows;
        Handle mem(H5Screate_simple(rank_, count.data(), nullptr), H5Sclose);
        ok_ = file.ok() && mem.ok() &&
              H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) >= 0 &&
              H5Dwrite(ds_, memType, mem.get(), file.get(), H5P_DEFAULT, data) >= 0;
        next_ += rows;
        return ok_;
    }
    /// Every row written and no failure.
    bool done() const { return ok_ && next_ == dims_[0]; }

private:
    int rank_;
    std::vector<hsize_t> dims_;
    std::size_t rowElems_ = 1;
    hid_t ds_ = -1;
    hsize_t next_ = 0;
    bool ok_ = false;
};

/// Writes a dataset in one call (a RowWriter given every row at once).
inline bool writeDataset(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims, const void *data)
{
    RowWriter w(loc, name, type, rank, dims);
    return w.write(type, dims[0], data) && w.done();
}

inline bool writeAttr(hid_t loc, const char *name, hid_t type, const void *value)
{
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a.get(), type, value) >= 0;
}
inline bool writeAttr(hid_t loc, const char *name, double v)
{
    return writeAttr(loc, name, H5T_NATIVE_DOUBLE, &v);
}
inline bool writeAttrU64(hid_t loc, const char *name, std::uint64_t v)
{
    return writeAttr(loc, name, H5T_NATIVE_UINT64, &v);
}
inline bool writeAttrI(hid_t loc, const char *name, int v)
{
    return writeAttr(loc, name, H5T_NATIVE_INT, &v);
}
inline bool writeAttr(hid_t loc, const char *name, const std::string &s)
{
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), s.size() + 1);  // room for the terminating NUL
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a.get(), type.get(), s.c_str()) >= 0;
}

inline bool readAttr(hid_t loc, const char *name, hid_t type, void *out)
{
    if (H5Aexists(loc, name) <= 0)
        return false;
    Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Aread(a.get(), type, out) >= 0;
}
inline bool readAttr(hid_t loc, const char *name, std::string &out)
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
/// Opens a dataset of the given rank and checks that its stored data fills its shape (no
/// compression, no fill values: a shape damaged into a huge one is refused before anything is
/// allocated or read). dims receives the shape; `why` says what is wrong.
inline bool checkDataset(hid_t loc, const char *name, int rank, std::vector<hsize_t> &dims, std::string &why,
                         hid_t *openOut = nullptr)
{
    if (H5Lexists(loc, name, H5P_DEFAULT) <= 0)
    {
        why = "missing";
        return false;
    }
    const hid_t id = H5Dopen2(loc, name, H5P_DEFAULT);
    if (id < 0)
    {
        why = "cannot open";
        return false;
    }
    Handle ds(id, H5Dclose);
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
    Handle ftype(H5Dget_type(ds.get()), H5Tclose);
    if (!ftype.ok() || H5Dget_storage_size(ds.get()) < n * H5Tget_size(ftype.get()))
    {
        why = "shape does not match the stored data (file corrupt or truncated)";
        return false;
    }
    if (openOut)
        *openOut = ds.release();
    return true;
}

/// Reads a dataset of the given rank straight into `out` (resized to its element count).
template <typename T>
bool readDataset(hid_t loc, const char *name, hid_t memType, int rank, std::vector<hsize_t> &dims, std::vector<T> &out,
                 std::string &why)
{
    hid_t id = -1;
    if (!checkDataset(loc, name, rank, dims, why, &id))
        return false;
    Handle ds(id, H5Dclose);
    std::size_t n = 1;
    for (auto d : dims)
        n *= d;
    out.resize(n);
    if (n > 0 && H5Dread(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    {
        why = "unreadable (corrupt or wrong type)";
        return false;
    }
    return true;
}

/// The temp file being written now ("" when none), for removePendingTempFile().
void setTempFile(const std::string &tmp);

/// Writes `path` crash-safely: `fill` writes the content into a temp file `.NAME.tmp.PID` in the
/// same folder, which is then flushed, fsynced and renamed over `path`, and the folder fsynced.
/// On any failure the temp file is removed and `path` is untouched. `fill` returns an error
/// Status (field and message; the file is set to `path`) or ok.
Status atomicWrite(const std::string &path, const std::function<Status(hid_t file)> &fill);

/// Opens an existing file read-only; errors name the file.
Result<FileHandle> openForRead(const std::string &path);
}  // namespace bolt::h5
