#include "io/h5_file.hpp"

#include <hdf5.h>

#include <numeric>

namespace slipscale::io {

namespace {

/// Closes an HDF5 handle at the end of a scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
};

hid_t file_id(std::int64_t f) {
  return static_cast<hid_t>(f);
}

/// A collective transfer property list.
hid_t collective() {
  hid_t p = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(p, H5FD_MPIO_COLLECTIVE);
  return p;
}

}  // namespace

H5File::H5File(const std::string& path, Mode mode, MPI_Comm comm) : path_(path), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by the checks below
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  hid_t f = -1;
  if (mode == Mode::create)
    f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  else
    f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  if (f < 0)
    throw H5Error("cannot " + std::string(mode == Mode::create ? "create" : "open") + " '" + path +
                  "' as HDF5" + (mode == Mode::create ? "" : " (missing, truncated or not HDF5)"));
  file_ = f;
}

H5File::~H5File() {
  try {
    close();
  } catch (...) {
  }
}

void H5File::close() {
  if (file_ < 0) return;
  const herr_t e = H5Fclose(file_id(file_));
  file_ = -1;
  if (e < 0) throw H5Error("cannot close '" + path_ + "'");
}

void H5File::flush() {
  if (H5Fflush(file_id(file_), H5F_SCOPE_GLOBAL) < 0) throw H5Error("cannot flush '" + path_ + "'");
}

void H5File::create_group(const std::string& group) {
  Handle g(H5Gcreate2(file_id(file_), group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           H5Gclose);
  if (g < 0) throw H5Error("'" + path_ + "': cannot create group '" + group + "'");
}

namespace {

void write_attribute(hid_t file, const std::string& path, const std::string& object,
                     const std::string& name, hid_t type, const void* data) {
  Handle obj(H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a < 0 || H5Awrite(a, type, data) < 0)
    throw H5Error("'" + path + "': cannot write attribute '" + name + "' of '" + object + "'");
}

hid_t open_attribute(hid_t file, const std::string& path, const std::string& object,
                     const std::string& name) {
  hid_t obj = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  hid_t a = obj >= 0 ? H5Aopen(obj, name.c_str(), H5P_DEFAULT) : -1;
  if (obj >= 0) H5Oclose(obj);
  if (a < 0) throw H5Error("'" + path + "': no attribute '" + name + "' on '" + object + "'");
  return a;
}

}  // namespace

void H5File::set_attribute(const std::string& object, const std::string& name,
                           const std::string& v) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, v.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  write_attribute(file_id(file_), path_, object, name, type, v.c_str());
}

void H5File::set_attribute(const std::string& object, const std::string& name, double v) {
  write_attribute(file_id(file_), path_, object, name, H5T_NATIVE_DOUBLE, &v);
}

void H5File::set_attribute(const std::string& object, const std::string& name, long long v) {
  write_attribute(file_id(file_), path_, object, name, H5T_NATIVE_LLONG, &v);
}

std::string H5File::string_attribute(const std::string& object, const std::string& name) const {
  Handle a(open_attribute(file_id(file_), path_, object, name), H5Aclose);
  Handle type(H5Aget_type(a), H5Tclose);
  std::string s(H5Tget_size(type), '\0');
  if (H5Tget_class(type) != H5T_STRING || H5Aread(a, type, s.data()) < 0)
    throw H5Error("'" + path_ + "': attribute '" + name + "' is not a readable string");
  return s.substr(0, s.find('\0'));
}

double H5File::real_attribute(const std::string& object, const std::string& name) const {
  Handle a(open_attribute(file_id(file_), path_, object, name), H5Aclose);
  double v = 0.0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
    throw H5Error("'" + path_ + "': attribute '" + name + "' unreadable");
  return v;
}

long long H5File::integer_attribute(const std::string& object, const std::string& name) const {
  Handle a(open_attribute(file_id(file_), path_, object, name), H5Aclose);
  long long v = 0;
  if (H5Aread(a, H5T_NATIVE_LLONG, &v) < 0)
    throw H5Error("'" + path_ + "': attribute '" + name + "' unreadable");
  return v;
}

namespace {

/// Create a rows × cols double dataset (collective) and write this rank's selection of
/// `count` elements at `coords` (pairs row, column) from `values`.
void write_selection(hid_t file, const std::string& path, const std::string& name, hsize_t rows,
                     hsize_t cols, const std::vector<hsize_t>& coords, const double* values,
                     size_t count) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
  if (set < 0) throw H5Error("'" + path + "': cannot create dataset '" + name + "'");
  if (rows == 0) return;  // an empty dataset (the same on every rank): nothing to write
  const hsize_t mdim = count > 0 ? count : 1;
  Handle mem(H5Screate_simple(1, &mdim, nullptr), H5Sclose);
  if (count > 0) {
    if (cols == 1) {
      std::vector<hsize_t> c1(count);
      for (size_t i = 0; i < count; ++i) c1[i] = coords[2 * i];
      H5Sselect_elements(space, H5S_SELECT_SET, count, c1.data());
    } else {
      H5Sselect_elements(space, H5S_SELECT_SET, count, coords.data());
    }
  } else {
    H5Sselect_none(space);
    H5Sselect_none(mem);
  }
  Handle dxpl(collective(), H5Pclose);
  if (H5Dwrite(set, H5T_NATIVE_DOUBLE, mem, space, dxpl, values) < 0)
    throw H5Error("'" + path + "': cannot write dataset '" + name + "'");
}

}  // namespace

void H5File::write_rows(const std::string& name, long long rows, int cols,
                        const std::vector<long long>& my_rows, const std::vector<double>& values) {
  const size_t count = my_rows.size() * static_cast<size_t>(cols);
  if (values.size() != count)
    throw H5Error("'" + path_ + "': dataset '" + name + "': values do not match the rows");
  std::vector<hsize_t> coords(2 * count);
  for (size_t r = 0; r < my_rows.size(); ++r)
    for (int c = 0; c < cols; ++c) {
      coords[2 * (r * cols + c)] = static_cast<hsize_t>(my_rows[r]);
      coords[2 * (r * cols + c) + 1] = static_cast<hsize_t>(c);
    }
  write_selection(file_id(file_), path_, name, static_cast<hsize_t>(rows),
                  static_cast<hsize_t>(cols), coords, values.data(), count);
}

void H5File::write_rank_blocks(const std::string& name, const std::vector<double>& block) {
  std::vector<long long> sizes(size_);
  long long mine = static_cast<long long>(block.size());
  MPI_Allgather(&mine, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, comm_);
  const long long offset = std::accumulate(sizes.begin(), sizes.begin() + rank_, 0LL);
  const long long total = std::accumulate(sizes.begin(), sizes.end(), 0LL);
  std::vector<long long> rows(block.size());
  std::iota(rows.begin(), rows.end(), offset);
  write_rows(name, total, 1, rows, block);
  std::vector<double> size_values;
  std::vector<long long> size_rows;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) {
      size_rows.push_back(r);
      size_values.push_back(static_cast<double>(sizes[r]));
    }
  write_rows(name + "_sizes", size_, 1, size_rows, size_values);
}

std::vector<double> H5File::read_all(const std::string& name) const {
  Handle set(H5Dopen2(file_id(file_), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (set < 0) throw H5Error("'" + path_ + "': no dataset '" + name + "'");
  Handle space(H5Dget_space(set), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> v(static_cast<size_t>(n));
  if (n > 0 && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw H5Error("'" + path_ + "': cannot read dataset '" + name + "' (truncated file?)");
  return v;
}

std::vector<double> H5File::read_rank_block(const std::string& name) const {
  const std::vector<double> sizes = read_all(name + "_sizes");
  if (static_cast<int>(sizes.size()) != size_)
    throw H5Error("'" + path_ + "': dataset '" + name + "' was written by " +
                  std::to_string(sizes.size()) + " ranks, not " + std::to_string(size_));
  hsize_t offset = 0;
  for (int r = 0; r < rank_; ++r) offset += static_cast<hsize_t>(sizes[r]);
  hsize_t count = static_cast<hsize_t>(sizes[rank_]);
  std::vector<double> v(count);
  Handle set(H5Dopen2(file_id(file_), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (set < 0) throw H5Error("'" + path_ + "': no dataset '" + name + "'");
  if (count == 0) return v;
  Handle space(H5Dget_space(set), H5Sclose);
  H5Sselect_hyperslab(space, H5S_SELECT_SET, &offset, nullptr, &count, nullptr);
  Handle mem(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (H5Dread(set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, v.data()) < 0)
    throw H5Error("'" + path_ + "': cannot read dataset '" + name + "' (truncated file?)");
  return v;
}

}  // namespace slipscale::io
