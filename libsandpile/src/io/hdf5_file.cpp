#include <sandpile/io/hdf5_file.hpp>

#include <charconv>
#include <fstream>

namespace sandpile::hdf5 {

namespace {

// Called before every file operation: HDF5 would otherwise print its error stack to stderr.
void silence_error_printer()
{
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

hid_t check(hid_t id, const std::string &what)
{
  if (id < 0) throw Hdf5Error(what);
  return id;
}

void check_status(herr_t status, const std::string &what)
{
  if (status < 0) throw Hdf5Error(what);
}

Handle utf8_string_type()
{
  Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy failed"));
  check_status(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size failed");
  check_status(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset failed");
  return type;
}

std::string double_to_string(double v)
{
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

template <class T>
void write_1d(const Location &loc, const std::string &name, const std::vector<T> &values,
              hid_t mem_type, hid_t file_type, const std::string &where)
{
  const hsize_t dims[1] = {static_cast<hsize_t>(values.size())};
  Handle space(check(H5Screate_simple(1, dims, nullptr), where + ": H5Screate_simple failed"));
  Handle dset(check(H5Dcreate2(loc.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
                    where + ": cannot create dataset"));
  if (!values.empty())
    check_status(H5Dwrite(dset.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 where + ": cannot write dataset");
}

} // namespace

void Handle::close() noexcept
{
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
  case H5I_FILE:
    H5Fclose(id_);
    break;
  case H5I_GROUP:
    H5Gclose(id_);
    break;
  case H5I_DATASET:
    H5Dclose(id_);
    break;
  case H5I_DATASPACE:
    H5Sclose(id_);
    break;
  case H5I_DATATYPE:
    H5Tclose(id_);
    break;
  case H5I_ATTR:
    H5Aclose(id_);
    break;
  default:
    break;
  }
  id_ = -1;
}

std::string Location::where(const std::string &name) const
{
  return file_ + ":" + (path_ == "/" ? "/" : path_ + "/") + name;
}

Location Location::create_group(const std::string &name) const
{
  Handle g(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 where(name) + ": cannot create group"));
  return Location(std::move(g), file_, (path_ == "/" ? "/" : path_ + "/") + name);
}

Location Location::open_group(const std::string &name) const
{
  Handle g(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), where(name) + ": no such group"));
  return Location(std::move(g), file_, (path_ == "/" ? "/" : path_ + "/") + name);
}

void Location::write(const std::string &name, const std::vector<double> &values) const
{
  write_1d(*this, name, values, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, where(name));
}

void Location::write(const std::string &name, const std::vector<long> &values) const
{
  write_1d(*this, name, values, H5T_NATIVE_LONG, H5T_STD_I64LE, where(name));
}

void Location::write(const std::string &name, const std::vector<std::int8_t> &values) const
{
  write_1d(*this, name, values, H5T_NATIVE_INT8, H5T_STD_I8LE, where(name));
}

void Location::write_attribute(const std::string &name, const std::string &value) const
{
  Handle type = utf8_string_type();
  Handle space(check(H5Screate(H5S_SCALAR), where(name) + ": H5Screate failed"));
  Handle attr(check(H5Acreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    where(name) + ": cannot create attribute"));
  const char *ptr = value.c_str();
  check_status(H5Awrite(attr.id(), type.id(), &ptr), where(name) + ": cannot write attribute");
}

void Location::write_attribute(const std::string &name, double value) const
{
  Handle space(check(H5Screate(H5S_SCALAR), where(name) + ": H5Screate failed"));
  Handle attr(
      check(H5Acreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
            where(name) + ": cannot create attribute"));
  check_status(H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, &value),
               where(name) + ": cannot write attribute");
}

std::vector<double> Location::read_doubles(const std::string &name) const
{
  Handle dset(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), where(name) + ": no such dataset"));
  Handle space(check(H5Dget_space(dset.id()), where(name) + ": cannot get dataspace"));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank != 1) throw Hdf5Error(where(name) + ": dataset is not one-dimensional");
  Handle type(check(H5Dget_type(dset.id()), where(name) + ": cannot get type"));
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw Hdf5Error(where(name) + ": dataset is not numeric");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.id(), &n, nullptr);
  std::vector<double> values(static_cast<std::size_t>(n));
  if (n > 0)
    check_status(
        H5Dread(dset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        where(name) + ": cannot read dataset");
  return values;
}

bool Location::has_attribute(const std::string &name) const
{
  return H5Aexists(id(), name.c_str()) > 0;
}

std::string Location::read_attribute(const std::string &name) const
{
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
    return double_to_string(v);
  }
  throw Hdf5Error(where(name) + ": attribute is neither a string nor a number");
}

std::vector<std::string> Location::attribute_names() const
{
  H5O_info_t info;
#if H5_VERSION_GE(1, 12, 0)
  check_status(H5Oget_info3(id(), &info, H5O_INFO_NUM_ATTRS), where("") + ": H5Oget_info failed");
#else
  check_status(H5Oget_info2(id(), &info, H5O_INFO_NUM_ATTRS), where("") + ": H5Oget_info failed");
#endif
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    const ssize_t len =
        H5Aget_name_by_idx(id(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    ssize_t got = len;
    H5_index_t index = H5_INDEX_CRT_ORDER;
    if (len < 0) { // creation order not tracked: fall back to name order
      index = H5_INDEX_NAME;
      got = H5Aget_name_by_idx(id(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    }
    if (got < 0) throw Hdf5Error(where("") + ": cannot list attributes");
    std::string name(static_cast<std::size_t>(got) + 1, '\0');
    H5Aget_name_by_idx(id(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(got));
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> Location::dataset_names() const
{
  H5G_info_t info;
  check_status(H5Gget_info(id(), &info), where("") + ": H5Gget_info failed");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) throw Hdf5Error(where("") + ": cannot list members");
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    H5O_info_t oinfo;
#if H5_VERSION_GE(1, 12, 0)
    if (H5Oget_info_by_name3(id(), name.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT) < 0) continue;
#else
    if (H5Oget_info_by_name2(id(), name.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT) < 0) continue;
#endif
    if (oinfo.type == H5O_TYPE_DATASET) names.push_back(name);
  }
  return names;
}

Location create_file(const std::string &path)
{
  silence_error_printer();
  Handle fcpl(check(H5Pcreate(H5P_FILE_CREATE), path + ": H5Pcreate failed"));
  H5Pset_attr_creation_order(fcpl.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  Handle f(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), H5P_DEFAULT),
                 path + ": cannot create HDF5 file"));
  return Location(std::move(f), path, "/");
}

Location open_file(const std::string &path)
{
  silence_error_printer();
  if (!std::ifstream(path).good())
    throw Hdf5Error(path + ": file does not exist or cannot be read");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Hdf5Error(path + ": not an HDF5 file");
  Handle f(
      check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path + ": cannot open HDF5 file"));
  return Location(std::move(f), path, "/");
}

} // namespace sandpile::hdf5
