#include "io/ParticleFile.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <set>

#include "core/Error.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer close) : id_(id), close_(close) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid(Hid&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Hid& operator=(Hid&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  ~Hid() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Closes now and reports the result (a failed close of a file means it was not written whole).
  herr_t close() {
    const herr_t r = id_ >= 0 && close_ ? close_(id_) : 0;
    id_ = H5I_INVALID_HID;
    return r;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Silences HDF5's own error printing while in scope: failures become FatalErrors instead.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The innermost message on HDF5's error stack (what went wrong), or "".
std::string hdf5Reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
        if (n == 0 && err->desc) *static_cast<std::string*>(data) = err->desc;
        return 0;
      },
      &reason);
  return reason.empty() ? "" : " (" + reason + ")";
}

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw FatalError("Particle file '" + file.string() + "': " + what);
}
[[noreturn]] void failHdf5(const fs::path& file, const std::string& what) {
  const std::string reason = hdf5Reason();
  H5Eclear2(H5E_DEFAULT);
  fail(file, what + reason);
}

hid_t nativeReal() { return sizeof(real) == 8 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_FLOAT; }
hid_t fileReal() { return sizeof(real) == 8 ? H5T_IEEE_F64LE : H5T_IEEE_F32LE; }

const std::set<std::string>& standardDatasets() {
  static const std::set<std::string> names{"position", "velocity", "density", "pressure",
                                           "mass",     "id",       "type",    "group"};
  return names;
}

// ---------------------------------------------------------------- writing

void writeDataset(hid_t file, const fs::path& path, const std::string& name, hid_t fileType, hid_t memType,
                  const void* data, std::size_t n, std::size_t cols) {
  const std::array<hsize_t, 2> dims{static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  Hid space(H5Screate_simple(cols > 1 ? 2 : 1, dims.data(), nullptr), H5Sclose);
  if (!space.valid()) failHdf5(path, "cannot create the dataspace of dataset '" + name + "'");
  Hid dset(H5Dcreate2(file, name.c_str(), fileType, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!dset.valid()) failHdf5(path, "cannot create dataset '" + name + "'");
  if (n > 0 && H5Dwrite(dset, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    failHdf5(path, "cannot write dataset '" + name + "'");
}

template <class T>
void writeVector3(hid_t file, const fs::path& path, const std::string& name, hid_t fileType, hid_t memType,
                  const std::vector<T>& a, const std::vector<T>& b, const std::vector<T>& c) {
  const std::size_t n = a.size();
  std::vector<T> buf(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    buf[3 * i] = a[i];
    buf[3 * i + 1] = b[i];
    buf[3 * i + 2] = c[i];
  }
  writeDataset(file, path, name, fileType, memType, buf.data(), n, 3);
}

void writeScalarAttribute(hid_t file, const fs::path& path, const std::string& name, hid_t fileType,
                          hid_t memType, const void* value) {
  Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  Hid attr(H5Acreate2(file, name.c_str(), fileType, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr, memType, value) < 0)
    failHdf5(path, "cannot write attribute '" + name + "'");
}

void writeStringsAttribute(hid_t file, const fs::path& path, const std::string& name,
                           const std::vector<std::string>& values) {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t n = values.size();
  Hid space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Hid attr(H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) failHdf5(path, "cannot create attribute '" + name + "'");
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  if (n > 0 && H5Awrite(attr, type, ptrs.data()) < 0) failHdf5(path, "cannot write attribute '" + name + "'");
}

// ---------------------------------------------------------------- reading

Hid openFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "no such file");
  if (!fs::is_regular_file(path, ec)) fail(path, "not a regular file");
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) failHdf5(path, "cannot open as an HDF5 file");
  return file;
}

struct DatasetShape {
  std::vector<hsize_t> dims;
  H5T_class_t cls = H5T_NO_CLASS;
  std::size_t size = 0;
  H5T_sign_t sign = H5T_SGN_ERROR;
};

DatasetShape shapeOf(hid_t dset) {
  DatasetShape s;
  Hid space(H5Dget_space(dset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank > 0) {
    s.dims.resize(rank);
    H5Sget_simple_extent_dims(space, s.dims.data(), nullptr);
  }
  Hid type(H5Dget_type(dset), H5Tclose);
  s.cls = H5Tget_class(type);
  s.size = H5Tget_size(type);
  if (s.cls == H5T_INTEGER) s.sign = H5Tget_sign(type);
  return s;
}

std::string dimsText(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return "a scalar";
  std::string t;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i) t += 'x';
    t += std::to_string(dims[i]);
  }
  return t;
}

std::string typeText(const DatasetShape& s) {
  const std::string bits = std::to_string(8 * s.size);
  if (s.cls == H5T_FLOAT) return "float" + bits;
  if (s.cls == H5T_INTEGER) return (s.sign == H5T_SGN_NONE ? "uint" : "int") + bits;
  return "a non-numeric type";
}

enum class Kind { floating, unsignedInt };

Hid openDataset(hid_t file, const fs::path& path, const std::string& name) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) fail(path, "missing dataset '" + name + "'");
  Hid dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dset.valid()) failHdf5(path, "'" + name + "' is not a dataset");
  return dset;
}

// Checks the dataset's shape (n rows of cols values, cols == 1 meaning 1-D) and type.
void checkDataset(const fs::path& path, const std::string& name, const DatasetShape& s, std::size_t n,
                  std::size_t cols, Kind kind, std::size_t size, const std::string& expected) {
  const bool shapeOk = cols == 1 ? (s.dims.size() == 1 && s.dims[0] == n)
                                 : (s.dims.size() == 2 && s.dims[0] == n && s.dims[1] == cols);
  if (!shapeOk)
    fail(path, "dataset '" + name + "' has shape " + dimsText(s.dims) + "; expected " +
                   (cols == 1 ? std::to_string(n) : std::to_string(n) + "x" + std::to_string(cols)));
  const bool typeOk = kind == Kind::floating
                          ? s.cls == H5T_FLOAT && (size == 0 || s.size == size)
                          : s.cls == H5T_INTEGER && s.sign == H5T_SGN_NONE && s.size == size;
  if (!typeOk) fail(path, "dataset '" + name + "' has type " + typeText(s) + "; expected " + expected);
}

void readInto(hid_t dset, const fs::path& path, const std::string& name, hid_t memType, void* buf,
              std::size_t n) {
  if (n > 0 && H5Dread(dset, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)
    failHdf5(path, "cannot read dataset '" + name + "'");
}

template <class T>
void readColumn(hid_t file, const fs::path& path, const std::string& name, std::size_t n, Kind kind,
                std::size_t fileSize, const std::string& expected, hid_t memType, std::vector<T>& out) {
  Hid dset = openDataset(file, path, name);
  checkDataset(path, name, shapeOf(dset), n, 1, kind, fileSize, expected);
  out.resize(n);
  readInto(dset, path, name, memType, out.data(), n);
}

template <class T>
void readVector3(hid_t file, const fs::path& path, const std::string& name, std::size_t n,
                 std::size_t fileSize, const std::string& expected, hid_t memType, std::vector<T>& a,
                 std::vector<T>& b, std::vector<T>& c) {
  Hid dset = openDataset(file, path, name);
  checkDataset(path, name, shapeOf(dset), n, 3, Kind::floating, fileSize, expected);
  std::vector<T> buf(3 * n);
  readInto(dset, path, name, memType, buf.data(), n);
  a.resize(n);
  b.resize(n);
  c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = buf[3 * i];
    b[i] = buf[3 * i + 1];
    c[i] = buf[3 * i + 2];
  }
}

Hid openAttribute(hid_t file, const fs::path& path, const std::string& name) {
  if (H5Aexists(file, name.c_str()) <= 0) fail(path, "missing root attribute '" + name + "'");
  Hid attr(H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) failHdf5(path, "cannot open attribute '" + name + "'");
  return attr;
}

template <class T>
T readScalarAttribute(hid_t file, const fs::path& path, const std::string& name, hid_t memType,
                      H5T_class_t cls) {
  Hid attr = openAttribute(file, path, name);
  Hid space(H5Aget_space(attr), H5Sclose);
  Hid type(H5Aget_type(attr), H5Tclose);
  if (H5Sget_simple_extent_npoints(space) != 1 || H5Tget_class(type) != cls)
    fail(path, "attribute '" + name + "' is not a single " + (cls == H5T_FLOAT ? "float" : "integer"));
  T value{};
  if (H5Aread(attr, memType, &value) < 0) failHdf5(path, "cannot read attribute '" + name + "'");
  return value;
}

std::vector<std::string> readStringsAttribute(hid_t file, const fs::path& path, const std::string& name) {
  Hid attr = openAttribute(file, path, name);
  Hid space(H5Aget_space(attr), H5Sclose);
  Hid type(H5Aget_type(attr), H5Tclose);
  if (H5Tget_class(type) != H5T_STRING) fail(path, "attribute '" + name + "' is not an array of strings");
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<std::string> out;
  if (n <= 0) return out;
  if (H5Tis_variable_str(type) > 0) {
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5Tget_cset(type));
    std::vector<char*> ptrs(n, nullptr);
    if (H5Aread(attr, mem, ptrs.data()) < 0) failHdf5(path, "cannot read attribute '" + name + "'");
    for (char* s : ptrs) out.emplace_back(s ? s : "");
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(mem, space, H5P_DEFAULT, ptrs.data());
#else
    H5Dvlen_reclaim(mem, space, H5P_DEFAULT, ptrs.data());
#endif
  } else {
    const std::size_t len = H5Tget_size(type);
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, len);
    H5Tset_strpad(mem, H5T_STR_NULLPAD);
    std::vector<char> buf(n * len);
    if (H5Aread(attr, mem, buf.data()) < 0) failHdf5(path, "cannot read attribute '" + name + "'");
    for (hssize_t i = 0; i < n; ++i) {
      const char* s = buf.data() + i * len;
      out.emplace_back(s, strnlen(s, len));
    }
  }
  return out;
}

// Root datasets that are not standard ones, sorted by name (HDF5's name index is sorted).
std::vector<std::string> extraDatasets(hid_t file) {
  std::vector<std::string> names;
  H5G_info_t info;
  if (H5Gget_info(file, &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len <= 0) continue;
    std::string name(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), len + 1, H5P_DEFAULT);
    if (standardDatasets().count(name)) continue;
    Hid obj(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
    if (obj.valid() && H5Iget_type(obj) == H5I_DATASET) names.push_back(name);
  }
  H5Eclear2(H5E_DEFAULT);
  return names;
}

// Number of particles: the rows of 'position'.
std::size_t particleCount(hid_t file, const fs::path& path) {
  Hid dset = openDataset(file, path, "position");
  const DatasetShape s = shapeOf(dset);
  if (s.dims.size() != 2 || s.dims[1] != 3)
    fail(path, "dataset 'position' has shape " + dimsText(s.dims) + "; expected Nx3");
  return static_cast<std::size_t>(s.dims[0]);
}

void readAttributes(hid_t file, const fs::path& path, ParticleFileInfo& info) {
  info.formatVersion = readScalarAttribute<int>(file, path, "formatVersion", H5T_NATIVE_INT, H5T_INTEGER);
  if (info.formatVersion < 1 || info.formatVersion > particleFormatVersion)
    fail(path, "formatVersion " + std::to_string(info.formatVersion) +
                   " is not supported (this build reads 1 to " + std::to_string(particleFormatVersion) + ")");
  info.time = readScalarAttribute<double>(file, path, "time", H5T_NATIVE_DOUBLE, H5T_FLOAT);
  info.timeIndex = readScalarAttribute<std::int64_t>(file, path, "timeIndex", H5T_NATIVE_INT64, H5T_INTEGER);
  info.dimension = readScalarAttribute<int>(file, path, "dimension", H5T_NATIVE_INT, H5T_INTEGER);
}

}  // namespace

bool isStandardParticleDataset(const std::string& name) { return standardDatasets().count(name) != 0; }

void writeParticleFile(const fs::path& h5, const ParticleStore& ps) {
  const std::size_t n = ps.size();
  for (const auto& [name, v] : ps.fields()) {
    if (isStandardParticleDataset(name) || name.empty() || name.find('/') != std::string::npos ||
        name.front() == '.')
      fail(h5, "optional field name '" + name +
                   "' is not allowed (empty, contains '/', or is a standard dataset)");
    if (v.size() != n)
      fail(h5, "optional field '" + name + "' has " + std::to_string(v.size()) + " values for " +
                   std::to_string(n) + " particles");
  }
  const auto checkSize = [&](std::size_t m, const char* name) {
    if (m != n)
      fail(h5, std::string("field '") + name + "' has " + std::to_string(m) + " values for " +
                   std::to_string(n) + " particles");
  };
  checkSize(ps.y.size(), "y");
  checkSize(ps.z.size(), "z");
  checkSize(ps.vx.size(), "vx");
  checkSize(ps.vy.size(), "vy");
  checkSize(ps.vz.size(), "vz");
  checkSize(ps.rho.size(), "density");
  checkSize(ps.p.size(), "pressure");
  checkSize(ps.mass.size(), "mass");
  checkSize(ps.id.size(), "id");
  checkSize(ps.type.size(), "type");
  checkSize(ps.group.size(), "group");

  QuietHdf5 quiet;
  Hid file(H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) failHdf5(h5, "cannot create the file");

  writeVector3(file, h5, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, ps.x, ps.y, ps.z);
  writeVector3(file, h5, "velocity", fileReal(), nativeReal(), ps.vx, ps.vy, ps.vz);
  writeDataset(file, h5, "density", fileReal(), nativeReal(), ps.rho.data(), n, 1);
  writeDataset(file, h5, "pressure", fileReal(), nativeReal(), ps.p.data(), n, 1);
  writeDataset(file, h5, "mass", fileReal(), nativeReal(), ps.mass.data(), n, 1);
  writeDataset(file, h5, "id", H5T_STD_U64LE, H5T_NATIVE_UINT64, ps.id.data(), n, 1);
  writeDataset(file, h5, "type", H5T_STD_U8LE, H5T_NATIVE_UINT8, ps.type.data(), n, 1);
  writeDataset(file, h5, "group", H5T_STD_U16LE, H5T_NATIVE_UINT16, ps.group.data(), n, 1);
  for (const auto& [name, v] : ps.fields())
    writeDataset(file, h5, name, fileReal(), nativeReal(), v.data(), n, 1);

  const int version = particleFormatVersion;
  writeScalarAttribute(file, h5, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.time);
  writeScalarAttribute(file, h5, "timeIndex", H5T_STD_I64LE, H5T_NATIVE_INT64, &ps.timeIndex);
  writeScalarAttribute(file, h5, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &ps.dimension);
  writeScalarAttribute(file, h5, "dx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.dx);
  writeScalarAttribute(file, h5, "h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &ps.h);
  writeStringsAttribute(file, h5, "groupNames", ps.groupNames);
  writeScalarAttribute(file, h5, "formatVersion", H5T_STD_I32LE, H5T_NATIVE_INT, &version);

  if (H5Fflush(file, H5F_SCOPE_LOCAL) < 0) failHdf5(h5, "cannot flush the file");
  if (file.close() < 0) failHdf5(h5, "cannot close the file");
}

ParticleStore readParticleFile(const fs::path& h5) {
  QuietHdf5 quiet;
  Hid file = openFile(h5);
  ParticleFileInfo info;
  readAttributes(file, h5, info);
  const std::size_t n = particleCount(file, h5);

  ParticleStore ps;
  readVector3(file, h5, "position", n, 8, "float64", H5T_NATIVE_DOUBLE, ps.x, ps.y, ps.z);
  readVector3(file, h5, "velocity", n, 0, "float", nativeReal(), ps.vx, ps.vy, ps.vz);
  readColumn(file, h5, "density", n, Kind::floating, 0, "float", nativeReal(), ps.rho);
  readColumn(file, h5, "pressure", n, Kind::floating, 0, "float", nativeReal(), ps.p);
  readColumn(file, h5, "mass", n, Kind::floating, 0, "float", nativeReal(), ps.mass);
  readColumn(file, h5, "id", n, Kind::unsignedInt, 8, "uint64", H5T_NATIVE_UINT64, ps.id);
  readColumn(file, h5, "type", n, Kind::unsignedInt, 1, "uint8", H5T_NATIVE_UINT8, ps.type);
  readColumn(file, h5, "group", n, Kind::unsignedInt, 2, "uint16", H5T_NATIVE_UINT16, ps.group);

  for (const std::string& name : extraDatasets(file)) {
    Hid dset = openDataset(file, h5, name);
    const DatasetShape s = shapeOf(dset);
    if (s.cls != H5T_FLOAT || s.dims.size() != 1) continue;  // not an optional field of this format
    checkDataset(h5, name, s, n, 1, Kind::floating, 0, "float");
    std::vector<real>& v = ps.addField(name);
    readInto(dset, h5, name, nativeReal(), v.data(), n);
  }

  ps.time = info.time;
  ps.timeIndex = info.timeIndex;
  ps.dimension = info.dimension;
  ps.dx = readScalarAttribute<double>(file, h5, "dx", H5T_NATIVE_DOUBLE, H5T_FLOAT);
  ps.h = readScalarAttribute<double>(file, h5, "h", H5T_NATIVE_DOUBLE, H5T_FLOAT);
  ps.groupNames = readStringsAttribute(file, h5, "groupNames");
  return ps;
}

ParticleFileInfo readParticleFileInfo(const fs::path& h5) {
  QuietHdf5 quiet;
  Hid file = openFile(h5);
  ParticleFileInfo info;
  readAttributes(file, h5, info);
  info.size = particleCount(file, h5);
  {
    Hid dset = openDataset(file, h5, "velocity");
    info.realPrecision = static_cast<int>(shapeOf(dset).size);
  }
  for (const std::string& name : extraDatasets(file)) {
    Hid dset = openDataset(file, h5, name);
    const DatasetShape s = shapeOf(dset);
    if (s.cls == H5T_FLOAT && s.dims.size() == 1) info.fields.push_back(name);
  }
  return info;
}

}  // namespace sph
