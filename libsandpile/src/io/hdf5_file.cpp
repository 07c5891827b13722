// Checked wrappers of the HDF5 C API: every failure names the file and the object.
#include <sandpile/io/hdf5_file.hpp>

#include <sandpile/number.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace sandpile::hdf5 {

namespace {

// HDF5 reports an error by pushing records on its error stack (the API call outermost, the
// cause innermost) and, by default, printing the stack to stderr. While a QuietErrors lives,
// nothing is printed and the stack starts empty, so that check() can put HDF5's reason into
// the exception instead; the printer the process had is restored at the end of the scope.
class QuietErrors {
public:
  QuietErrors()
  {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    H5Eclear2(H5E_DEFAULT);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors &) = delete;
  QuietErrors &operator=(const QuietErrors &) = delete;

private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
};

herr_t innermost_record(unsigned depth, const H5E_error2_t *record, void *out)
{
  // walked from the innermost record outwards: the first one is the cause
  if (depth == 0) *static_cast<H5E_error2_t *>(out) = *record;
  return 0;
}

// HDF5's reason for the failure just reported, from its error stack (then cleared): the
// innermost record's description and HDF5's message for its minor code, e.g.
// "HDF5: unable to open file: name = 'x.h5', ... (file signature not found)"; empty when
// HDF5 recorded nothing (a check of ours, not a failed HDF5 call).
std::string hdf5_reason()
{
  const hid_t stack = H5Eget_current_stack();
  if (stack < 0) return "";
  std::string reason;
  if (H5Eget_num(stack) > 0) {
    H5E_error2_t record{};
    if (H5Ewalk2(stack, H5E_WALK_UPWARD, innermost_record, &record) >= 0) {
      reason = std::string("HDF5: ") + (record.desc ? record.desc : "");
      char minor[160] = "";
      H5E_type_t type;
      if (H5Eget_msg(record.min_num, &type, minor, sizeof minor) > 0 &&
          reason.find(minor) == std::string::npos)
        reason += std::string(" (") + minor + ")";
    }
  }
  H5Eclose_stack(stack);
  return reason;
}

std::string with_reason(const std::string &what)
{
  const std::string reason = hdf5_reason();
  return reason.empty() ? what : what + " [" + reason + "]";
}

hid_t check(hid_t id, const std::string &what)
{
  if (id < 0) throw Hdf5Error(with_reason(what));
  return id;
}

void check_status(herr_t status, const std::string &what)
{
  if (status < 0) throw Hdf5Error(with_reason(what));
}

Handle utf8_string_type()
{
  Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy failed"));
  check_status(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size failed");
  check_status(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset failed");
  return type;
}

// A creation property list of `cls` whose objects carry no times: HDF5 would otherwise stamp
// every dataset and group with its creation and modification times, and two identical runs
// would write files that differ in those bytes.
Handle untimed(hid_t cls, const std::string &where)
{
  Handle plist(check(H5Pcreate(cls), where + ": H5Pcreate failed"));
  check_status(H5Pset_obj_track_times(plist.id(), false),
               where + ": H5Pset_obj_track_times failed");
  return plist;
}

template <class T>
void write_1d(const Location &loc, const std::string &name, const std::vector<T> &values,
              hid_t mem_type, hid_t file_type, const std::string &where)
{
  const hsize_t dims[1] = {static_cast<hsize_t>(values.size())};
  Handle space(check(H5Screate_simple(1, dims, nullptr), where + ": H5Screate_simple failed"));
  Handle dcpl = untimed(H5P_DATASET_CREATE, where);
  Handle dset(check(H5Dcreate2(loc.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT,
                               dcpl.id(), H5P_DEFAULT),
                    where + ": cannot create dataset"));
  if (!values.empty())
    check_status(H5Dwrite(dset.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 where + ": cannot write dataset");
}

} // namespace

void Handle::close() noexcept
{
  if (id_ < 0) return;
  const QuietErrors quiet; // a destructor has no one to report to
  H5Idec_ref(id_);
  id_ = -1;
}

herr_t Handle::release()
{
  if (id_ < 0) return 0;
  const herr_t status = H5Idec_ref(id_);
  id_ = -1;
  return status < 0 ? status : 0;
}

std::string Location::where(const std::string &name) const
{
  return file_ + ":" + (path_ == "/" ? "/" : path_ + "/") + name;
}

Location Location::create_group(const std::string &name) const
{
  const QuietErrors quiet;
  Handle gcpl = untimed(H5P_GROUP_CREATE, where(name));
  Handle g(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT),
                 where(name) + ": cannot create group"));
  return Location(std::move(g), file_, (path_ == "/" ? "/" : path_ + "/") + name);
}

Location Location::open_group(const std::string &name) const
{
  const QuietErrors quiet;
  Handle g(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), where(name) + ": no such group"));
  return Location(std::move(g), file_, (path_ == "/" ? "/" : path_ + "/") + name);
}

void Location::write(const std::string &name, const std::vector<double> &values) const
{
  const QuietErrors quiet;
  write_1d(*this, name, values, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, where(name));
}

void Location::write(const std::string &name, const std::vector<long> &values) const
{
  const QuietErrors quiet;
  write_1d(*this, name, values, H5T_NATIVE_LONG, H5T_STD_I64LE, where(name));
}

void Location::write(const std::string &name, const std::vector<std::int8_t> &values) const
{
  const QuietErrors quiet;
  write_1d(*this, name, values, H5T_NATIVE_INT8, H5T_STD_I8LE, where(name));
}

void Location::write(const std::string &name, const std::vector<std::vector<double>> &rows) const
{
  const QuietErrors quiet;
  const std::string at = where(name);
  const std::size_t columns = rows.empty() ? 0 : rows.front().size();
  std::vector<double> values;
  values.reserve(rows.size() * columns);
  for (const auto &row : rows) {
    if (row.size() != columns) throw Hdf5Error(at + ": the rows of a 2-D dataset differ in length");
    values.insert(values.end(), row.begin(), row.end());
  }
  const hsize_t dims[2] = {static_cast<hsize_t>(rows.size()), static_cast<hsize_t>(columns)};
  Handle space(check(H5Screate_simple(2, dims, nullptr), at + ": H5Screate_simple failed"));
  Handle dcpl = untimed(H5P_DATASET_CREATE, at);
  Handle dset(check(H5Dcreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT,
                               dcpl.id(), H5P_DEFAULT),
                    at + ": cannot create dataset"));
  if (!values.empty())
    check_status(
        H5Dwrite(dset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        at + ": cannot write dataset");
}

void Location::write_compressed(const std::string &name, const std::vector<double> &values,
                                StoredType type) const
{
  const QuietErrors quiet;
  const std::string at = where(name);
  if (values.empty()) throw Hdf5Error(at + ": a compressed dataset needs at least one value");
  for (const H5Z_filter_t filter : {H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE})
    if (H5Zfilter_avail(filter) <= 0)
      throw Hdf5Error(at + ": this HDF5 library has no " +
                      (filter == H5Z_FILTER_SHUFFLE ? "shuffle" : "deflate") + " filter");
  const hid_t file_type = type == StoredType::float64   ? H5T_IEEE_F64LE
                          : type == StoredType::float32 ? H5T_IEEE_F32LE
                          : type == StoredType::int32   ? H5T_STD_I32LE
                                                        : H5T_STD_I8LE;
  // 64 Ki values a chunk: large enough for deflate to find the repeats, small enough that a
  // reader of a slice decompresses little
  const hsize_t dims[1] = {static_cast<hsize_t>(values.size())};
  const hsize_t chunk[1] = {std::min<hsize_t>(dims[0], 65536)};
  Handle space(check(H5Screate_simple(1, dims, nullptr), at + ": H5Screate_simple failed"));
  Handle dcpl = untimed(H5P_DATASET_CREATE, at);
  check_status(H5Pset_chunk(dcpl.id(), 1, chunk), at + ": H5Pset_chunk failed");
  check_status(H5Pset_shuffle(dcpl.id()), at + ": H5Pset_shuffle failed");
  check_status(H5Pset_deflate(dcpl.id(), 9), at + ": H5Pset_deflate failed");
  Handle dset(check(
      H5Dcreate2(id(), name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT),
      at + ": cannot create dataset"));
  check_status(H5Dwrite(dset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
               at + ": cannot write dataset");
}

void Location::write_attribute(const std::string &name, const std::string &value) const
{
  const QuietErrors quiet;
  Handle type = utf8_string_type();
  Handle space(check(H5Screate(H5S_SCALAR), where(name) + ": H5Screate failed"));
  Handle attr(check(H5Acreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    where(name) + ": cannot create attribute"));
  const char *ptr = value.c_str();
  check_status(H5Awrite(attr.id(), type.id(), &ptr), where(name) + ": cannot write attribute");
}

void Location::write_attribute(const std::string &name, double value) const
{
  const QuietErrors quiet;
  Handle space(check(H5Screate(H5S_SCALAR), where(name) + ": H5Screate failed"));
  Handle attr(
      check(H5Acreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
            where(name) + ": cannot create attribute"));
  check_status(H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value),
               where(name) + ": cannot write attribute");
}

std::vector<double> Location::read_doubles(const std::string &name) const
{
  const QuietErrors quiet;
  Handle dset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), where(name) + ": no such dataset"));
  Handle space(check(H5Dget_space(dset.id()), where(name) + ": cannot get dataspace"));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw Hdf5Error(with_reason(where(name) + ": cannot get the dataset's rank"));
  if (rank != 1) throw Hdf5Error(where(name) + ": dataset is not one-dimensional");
  Handle type(check(H5Dget_type(dset.id()), where(name) + ": cannot get type"));
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw Hdf5Error(where(name) + ": dataset is not numeric");
  hsize_t n = 0;
  if (H5Sget_simple_extent_dims(space.id(), &n, nullptr) != 1)
    throw Hdf5Error(with_reason(where(name) + ": cannot get the dataset's length"));
  std::vector<double> values(static_cast<std::size_t>(n));
  if (n > 0)
    check_status(
        H5Dread(dset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        where(name) + ": cannot read dataset");
  return values;
}

bool Location::has_attribute(const std::string &name) const
{
  const QuietErrors quiet;
  const htri_t exists = H5Aexists(id(), name.c_str());
  if (exists < 0) throw Hdf5Error(with_reason(where(name) + ": cannot look up the attribute"));
  return exists > 0;
}

std::string Location::read_attribute(const std::string &name) const
{
  const QuietErrors quiet;
  Handle attr(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), where(name) + ": no such attribute"));
  Handle type(check(H5Aget_type(attr.id()), where(name) + ": cannot get attribute type"));
  Handle space(check(H5Aget_space(attr.id()), where(name) + ": cannot get attribute space"));
  if (H5Sget_simple_extent_npoints(space.id()) != 1)
    throw Hdf5Error(where(name) + ": attribute is not a scalar");
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls == H5T_STRING) {
    if (H5Tis_variable_str(type.id()) > 0) {
      // Read in the file's character set: HDF5 does not convert between ASCII and UTF-8, and
      // both are common (this project writes UTF-8; H5T_C_S1 and many tools write ASCII).
      Handle mem = utf8_string_type();
      const H5T_cset_t cset = H5Tget_cset(type.id());
      if (cset < 0) throw Hdf5Error(where(name) + ": cannot get the attribute's character set");
      check_status(H5Tset_cset(mem.id(), cset), where(name) + ": H5Tset_cset failed");
      char *ptr = nullptr;
      check_status(H5Aread(attr.id(), mem.id(), &ptr), where(name) + ": cannot read attribute");
      std::string value = ptr ? ptr : "";
      H5free_memory(ptr);
      return value;
    }
    const std::size_t size = H5Tget_size(type.id());
    if (size == 0) throw Hdf5Error(with_reason(where(name) + ": cannot get the string's size"));
    std::string buf(size, '\0');
    check_status(H5Aread(attr.id(), type.id(), buf.data()),
                 where(name) + ": cannot read attribute");
    const auto end = buf.find('\0');
    if (end != std::string::npos) buf.resize(end);
    return buf;
  }
  if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
    double v = 0;
    check_status(H5Aread(attr.id(), H5T_NATIVE_DOUBLE, &v),
                 where(name) + ": cannot read attribute");
    return format_number(v);
  }
  throw Hdf5Error(where(name) + ": attribute is neither a string nor a number");
}

namespace {

// A name HDF5 gives by index: `get(buffer, size)` returns the name's length, and fills the
// buffer when there is one.
template <class GetName> std::string name_by_index(GetName get, const std::string &what)
{
  const ssize_t len = get(nullptr, 0);
  if (len < 0) throw Hdf5Error(with_reason(what));
  std::string name(static_cast<std::size_t>(len) + 1, '\0');
  if (get(name.data(), name.size()) != len) throw Hdf5Error(with_reason(what));
  name.resize(static_cast<std::size_t>(len));
  return name;
}

} // namespace

std::vector<std::string> Location::attribute_names() const
{
  const QuietErrors quiet;
  H5O_info_t info;
#if H5_VERSION_GE(1, 12, 0)
  check_status(H5Oget_info3(id(), &info, H5O_INFO_NUM_ATTRS), where("") + ": H5Oget_info failed");
#else
  check_status(H5Oget_info2(id(), &info, H5O_INFO_NUM_ATTRS), where("") + ": H5Oget_info failed");
#endif
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    H5_index_t index = H5_INDEX_CRT_ORDER;
    auto get = [&](char *buffer, std::size_t size) {
      return H5Aget_name_by_idx(id(), ".", index, H5_ITER_INC, i, buffer, size, H5P_DEFAULT);
    };
    if (get(nullptr, 0) < 0) { // creation order not tracked: name order
      H5Eclear2(H5E_DEFAULT);
      index = H5_INDEX_NAME;
    }
    names.push_back(
        name_by_index(get, where("") + ": cannot read the name of attribute " + std::to_string(i)));
  }
  return names;
}

std::vector<std::string> Location::dataset_names() const
{
  const QuietErrors quiet;
  H5G_info_t info;
  check_status(H5Gget_info(id(), &info), where("") + ": H5Gget_info failed");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const std::string name = name_by_index(
        [&](char *buffer, std::size_t size) {
          return H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, buffer, size,
                                    H5P_DEFAULT);
        },
        where("") + ": cannot read the name of member " + std::to_string(i));
    H5O_info_t oinfo;
#if H5_VERSION_GE(1, 12, 0)
    const herr_t found =
        H5Oget_info_by_name3(id(), name.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT);
#else
    const herr_t found =
        H5Oget_info_by_name2(id(), name.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT);
#endif
    if (found < 0) { // a dangling or external link: not a dataset of this file
      H5Eclear2(H5E_DEFAULT);
      continue;
    }
    if (oinfo.type == H5O_TYPE_DATASET) names.push_back(name);
  }
  return names;
}

void Location::close()
{
  if (!handle_.valid()) return;
  const QuietErrors quiet;
  if (H5Iget_type(id()) != H5I_FILE) {
    check_status(handle_.release(), where("") + ": cannot close");
    return;
  }
  // The file was built in memory (create_file): its image is written here by one checked
  // write, so a full disk is a failed write of ours, not a failure inside HDF5.
  check_status(H5Fflush(id(), H5F_SCOPE_GLOBAL), file_ + ": cannot flush the HDF5 file");
  const ssize_t size = H5Fget_file_image(id(), nullptr, 0);
  if (size < 0) throw Hdf5Error(with_reason(file_ + ": cannot get the HDF5 file's image"));
  std::vector<char> image(static_cast<std::size_t>(size));
  if (size > 0 && H5Fget_file_image(id(), image.data(), image.size()) != size)
    throw Hdf5Error(with_reason(file_ + ": cannot get the HDF5 file's image"));
  check_status(handle_.release(), file_ + ": cannot close the HDF5 file");
  std::FILE *f = std::fopen(file_.c_str(), "wb");
  if (!f) throw Hdf5Error(file_ + ": cannot create (" + std::strerror(errno) + ")");
  bool ok = std::fwrite(image.data(), 1, image.size(), f) == image.size();
  int err = ok ? 0 : errno;
  if (std::fflush(f) != 0 && ok) ok = false, err = errno;
  if (std::fclose(f) != 0 && ok) ok = false, err = errno;
  if (!ok) {
    std::remove(file_.c_str());
    throw Hdf5Error(file_ + ": cannot write the HDF5 file (" + std::to_string(image.size()) +
                    " bytes): " + std::strerror(err));
  }
}

Location create_file(const std::string &path)
{
  const QuietErrors quiet;
  Handle fcpl = untimed(H5P_FILE_CREATE, path); // the root group too
  check_status(H5Pset_attr_creation_order(fcpl.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
               path + ": H5Pset_attr_creation_order failed");
  // In memory (the core driver without a backing store): nothing reaches the disk before
  // close() writes the whole image, checked. HDF5 itself never meets a full disk, which it
  // does not survive: a dataset whose close failed stays in its tables, and HDF5's cleanup at
  // exit then crashes on it.
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), path + ": H5Pcreate failed"));
  check_status(H5Pset_fapl_core(fapl.id(), 1 << 20, false), path + ": H5Pset_fapl_core failed");
  Handle f(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id()),
                 path + ": cannot create HDF5 file"));
  return Location(std::move(f), path, "/");
}

Location open_file(const std::string &path)
{
  const QuietErrors quiet;
  if (!std::ifstream(path).good())
    throw Hdf5Error(path + ": file does not exist or cannot be read");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Hdf5Error(path + ": not an HDF5 file");
  Handle f(
      check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path + ": cannot open HDF5 file"));
  return Location(std::move(f), path, "/");
}

} // namespace sandpile::hdf5
