// Fuzz target: the HDF5 time-series reader (read_series_hdf5) on every layout HDF5 can
// express. The input is not the file's bytes (fuzz_series_hdf5_raw.cpp does that, and finds
// defects of HDF5 1.10 itself within minutes): it describes a file, which is written through
// the HDF5 API and then read. The description chooses the file format version and whether
// attribute creation order is tracked; root members (datasets of any numeric, string,
// compound or array type, of rank 0, 1 or 2, a null dataspace, 0 to 40 rows, contiguous,
// chunked with or without deflate, or compact, written or left to their fill value; groups;
// soft, dangling and external links; a second name for a dataset); root attributes (variable
// and fixed-length strings with every padding, numbers, arrays, compounds, empty ones) and a
// `columns` attribute naming some of them.
//
// A series the reader accepts must have distinct column names, each a 1-D numeric dataset
// written here with the series' row count, all values finite, and every float64 column bit for
// bit what was written. A file that is a valid series by the format's rules (docs/analysis.md:
// the columns named by `columns`, or else every root dataset, 1-D, numeric, of one non-zero
// length, finite; every other root attribute a scalar string or number) must be accepted; any
// other file may be refused with a SeriesError. Either way, every HDF5 object the reader
// opened must be closed again (HDF5 keeps open objects reachable, so LeakSanitizer would not
// see a handle the reader forgot).
#include <sandpile/series.hpp>

#include "fuzz_input.hpp"

#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <vector>

using sandpile::fuzz::contract_broken;

namespace {

// What was written under one root name.
struct Written {
  bool numeric_1d = false;  // a 1-D dataset of an integer or float type
  bool float64 = false;     // ... of a 64-bit float type, with `values` as written
  bool finite_known = true; // every value is known to be finite
  std::size_t rows = 0;
  std::vector<double> values;
};

class FileBuilder {
public:
  FileBuilder(FuzzedDataProvider &in, const std::string &path) : in_(in)
  {
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    if (in_.ConsumeBool())
      H5Pset_attr_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    if (in_.ConsumeBool())
      H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (in_.ConsumeBool()) H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    if (file_ < 0) contract_broken("H5Fcreate failed on " + path);
  }
  ~FileBuilder()
  {
    if (H5Fclose(file_) < 0) contract_broken("H5Fclose failed");
  }

  void build()
  {
    if (in_.ConsumeBool()) engine_like();
    const int members = in_.ConsumeIntegralInRange(0, 7);
    for (int k = 0; k < members; ++k) add_member();
    const int attributes = in_.ConsumeIntegralInRange(0, 10);
    for (int k = 0; k < attributes; ++k) add_attribute(name());
    if (in_.ConsumeBool()) add_columns_attribute();
    // A soft link names whatever is at its target when it is followed (maybe made after it,
    // maybe another soft link).
    for (int pass = 0; pass < 8; ++pass)
      for (const auto &[link, target] : soft_links_)
        if (!written_.count(link) && written_.count(target)) written_[link] = written_[target];
  }

  const std::map<std::string, Written> &written() const { return written_; }

  // True if the file is a valid series (see the top of this file).
  bool valid_series() const
  {
    std::vector<std::string> names;
    if (attributes_.count("columns")) {
      if (!columns_written_) return false; // a `columns` attribute of the builder's choice
      std::istringstream words(columns_);
      for (std::string w; words >> w;) names.push_back(w);
    } else {
      for (const auto &[name, w] : written_)
        if (name.find('/') == std::string::npos) names.push_back(name); // root members
    }
    if (names.empty() || std::set<std::string>(names.begin(), names.end()).size() != names.size())
      return false;
    std::size_t rows = 0;
    for (const auto &name : names) {
      const auto it = written_.find(name);
      if (it == written_.end() || !it->second.numeric_1d || !it->second.finite_known) return false;
      if (it->second.rows == 0 || (rows != 0 && it->second.rows != rows)) return false;
      rows = it->second.rows;
    }
    for (const auto &[name, readable] : attributes_)
      if (name != "columns" && !readable) return false;
    return true;
  }

private:
  std::string name()
  {
    static const char *const words[] = {"time", "x_top", "y_top",   "n_pile", "top_id", "n_removed",
                                        "K_l",  "K_r",   "columns", "T",      "a b",    "",
                                        "x/y",  ".",     "time ",   "\t",     "é"};
    if (in_.ConsumeBool()) return in_.PickValueInArray(words);
    std::string text = in_.ConsumeRandomLengthString(12);
    text = text.substr(0, text.find('\0')); // the name HDF5 sees (a C string)
    for (char &c : text)
      if (c == '/' || c == '.') c = '_'; // paths only from the words above
    return text;
  }

  // One of the types a dataset or attribute can have; `numeric` / `float64` say what it is.
  hid_t make_type(bool &numeric, bool &float64)
  {
    numeric = float64 = false;
    switch (in_.ConsumeIntegralInRange(0, 13)) {
    case 0:
      float64 = numeric = true;
      return H5Tcopy(H5T_IEEE_F64LE);
    case 1:
      float64 = numeric = true;
      return H5Tcopy(H5T_IEEE_F64BE);
    case 2:
      numeric = true;
      return H5Tcopy(H5T_IEEE_F32LE);
    case 3:
      numeric = true;
      return H5Tcopy(H5T_STD_I8LE);
    case 4:
      numeric = true;
      return H5Tcopy(H5T_STD_I32BE);
    case 5:
      numeric = true;
      return H5Tcopy(H5T_STD_I64LE);
    case 6:
      numeric = true;
      return H5Tcopy(H5T_STD_U64LE);
    case 7:
      numeric = true;
      return H5Tcopy(H5T_STD_U8LE);
    case 8: {
      const hid_t t = H5Tcopy(H5T_C_S1);
      H5Tset_size(t, H5T_VARIABLE);
      if (in_.ConsumeBool()) H5Tset_cset(t, H5T_CSET_UTF8);
      return t;
    }
    case 9: {
      const hid_t t = H5Tcopy(H5T_C_S1);
      H5Tset_size(t, in_.ConsumeIntegralInRange<std::size_t>(1, 16));
      H5Tset_strpad(t, in_.PickValueInArray({H5T_STR_NULLTERM, H5T_STR_NULLPAD, H5T_STR_SPACEPAD}));
      return t;
    }
    case 10: {
      const hid_t t = H5Tcreate(H5T_COMPOUND, 16);
      H5Tinsert(t, "a", 0, H5T_NATIVE_DOUBLE);
      H5Tinsert(t, "b", 8, H5T_NATIVE_DOUBLE);
      return t;
    }
    case 11: {
      const hsize_t dims[1] = {2};
      return H5Tarray_create2(H5T_NATIVE_DOUBLE, 1, dims);
    }
    case 12: {
      const hid_t t = H5Tenum_create(H5T_NATIVE_INT);
      int v = 0;
      H5Tenum_insert(t, "zero", &v);
      v = 1;
      H5Tenum_insert(t, "one", &v);
      return t;
    }
    default:
      numeric = true; // an integer type
      return H5Tcopy(H5T_NATIVE_HBOOL);
    }
  }

  std::vector<double> doubles(std::size_t n)
  {
    std::vector<double> v(n);
    for (auto &x : v) {
      if (in_.ConsumeBool()) { // any bit pattern: NaN, infinities, denormals
        const auto bits = in_.ConsumeIntegral<std::uint64_t>();
        std::memcpy(&x, &bits, sizeof x);
      } else {
        x = static_cast<double>(in_.ConsumeIntegralInRange(-3, 100));
      }
    }
    return v;
  }

  // What write_series_hdf5 writes: float64 columns of one length, string parameters in
  // UTF-8, `columns` naming the columns in order (the members and attributes added after it
  // may spoil it).
  void engine_like()
  {
    static const char *const columns[] = {"time", "x_top", "y_top", "n_pile", "top_id"};
    const std::size_t rows = in_.ConsumeIntegralInRange<std::size_t>(1, 40);
    const int count = in_.ConsumeIntegralInRange(1, 5);
    std::string order;
    for (int c = 0; c < count; ++c) {
      const hsize_t dims[1] = {rows};
      const hid_t space = H5Screate_simple(1, dims, nullptr);
      const hid_t dset = H5Dcreate2(file_, columns[c], H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                    H5P_DEFAULT, H5P_DEFAULT);
      Written w;
      w.numeric_1d = w.float64 = true;
      w.rows = rows;
      w.values = doubles(rows);
      for (double v : w.values) w.finite_known = w.finite_known && std::isfinite(v);
      if (H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, w.values.data()) < 0)
        contract_broken("H5Dwrite of a float64 column failed");
      H5Dclose(dset);
      H5Sclose(space);
      written_[columns[c]] = w;
      order += (c ? " " : "") + std::string(columns[c]);
    }
    for (const char *key : {"engine", "T", "H"})
      write_string_attribute(key, in_.ConsumeRandomLengthString(16));
    write_string_attribute("columns", order);
    columns_written_ = true;
    columns_ = order;
  }

  void write_string_attribute(const std::string &attribute, const std::string &value)
  {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file_, attribute.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char *text = value.c_str();
    if (attr < 0 || H5Awrite(attr, type, &text) < 0)
      contract_broken("cannot write the string attribute " + attribute);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    attributes_[attribute] = true;
  }

  void add_member()
  {
    const std::string member = name();
    switch (in_.ConsumeIntegralInRange(0, 9)) {
    case 0: { // group
      const hid_t g = H5Gcreate2(file_, member.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (g >= 0) H5Gclose(g);
      return;
    }
    case 1: { // soft link, to a member that may or may not exist
      const std::string target = name();
      if (H5Lcreate_soft(target.c_str(), file_, member.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0)
        soft_links_.emplace_back(member, target);
      return;
    }
    case 2: // external link to a file that does not exist
      H5Lcreate_external("no-such-file.h5", "/time", file_, member.c_str(), H5P_DEFAULT,
                         H5P_DEFAULT);
      return;
    case 3: { // a second name for a dataset written before
      if (written_.empty()) return;
      auto it = written_.begin();
      std::advance(it, in_.ConsumeIntegralInRange<std::size_t>(0, written_.size() - 1));
      const Written copy = it->second;
      if (H5Lcreate_hard(file_, it->first.c_str(), file_, member.c_str(), H5P_DEFAULT,
                         H5P_DEFAULT) >= 0)
        written_[member] = copy;
      return;
    }
    default:
      add_dataset(member);
    }
  }

  void add_dataset(const std::string &member)
  {
    bool numeric = false, float64 = false;
    const hid_t type = make_type(numeric, float64);
    const int shape = in_.ConsumeIntegralInRange(0, 5); // 0 scalar, 1 null, 2 2-D, else 1-D
    const hsize_t rows = in_.ConsumeIntegralInRange<hsize_t>(0, 40);
    hid_t space;
    if (shape == 0) {
      space = H5Screate(H5S_SCALAR);
    } else if (shape == 1) {
      space = H5Screate(H5S_NULL);
    } else if (shape == 2) {
      const hsize_t dims[2] = {rows, 2};
      space = H5Screate_simple(2, dims, nullptr);
    } else {
      const hsize_t dims[1] = {rows};
      const hsize_t unlimited[1] = {H5S_UNLIMITED};
      space = H5Screate_simple(1, dims, in_.ConsumeBool() ? unlimited : nullptr);
    }
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    const int layout = in_.ConsumeIntegralInRange(0, 3);
    if (layout >= 1 && shape >= 2) {
      const hsize_t chunk[2] = {in_.ConsumeIntegralInRange<hsize_t>(1, 8), 2};
      H5Pset_chunk(dcpl, shape == 2 ? 2 : 1, chunk);
      if (layout == 2) H5Pset_deflate(dcpl, 1);
      if (layout == 3) H5Pset_shuffle(dcpl);
    } else if (layout == 1 && rows <= 8) {
      H5Pset_layout(dcpl, H5D_COMPACT);
    }
    const hid_t dset =
        H5Dcreate2(file_, member.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    Written w;
    if (dset >= 0) {
      const std::size_t count = shape == 0 ? 1 : shape == 1 ? 0 : shape == 2 ? 2 * rows : rows;
      w.rows = rows;
      w.numeric_1d = numeric && shape >= 3;
      w.float64 = float64 && shape >= 3;
      w.values.assign(count, 0.0); // the fill value, if nothing is written
      if (numeric && count > 0 && in_.ConsumeBool()) {
        w.values = doubles(count);
        // through the double memory type: HDF5 converts (and clips) to the file's type
        if (H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, w.values.data()) < 0)
          w.float64 = w.finite_known = false; // nothing known about the values
        else if (float64)
          for (double v : w.values) w.finite_known = w.finite_known && std::isfinite(v);
        else if (H5Tget_class(type) == H5T_FLOAT)
          w.finite_known = false; // float32: a large double may have become infinite
      }
      if (w.numeric_1d && !float64) w.values.clear(); // converted: compared by count only
      H5Dclose(dset);
      written_[member] = w;
    }
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Tclose(type);
  }

  void add_attribute(const std::string &attribute)
  {
    bool numeric = false, float64 = false;
    const hid_t type = make_type(numeric, float64);
    const int shape = in_.ConsumeIntegralInRange(0, 3); // 0, 1 scalar; 2 null; 3 three values
    const hsize_t three[1] = {3};
    const hid_t space = shape < 2    ? H5Screate(H5S_SCALAR)
                        : shape == 2 ? H5Screate(H5S_NULL)
                                     : H5Screate_simple(1, three, nullptr);
    const hid_t attr = H5Acreate2(file_, attribute.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (attr >= 0) {
      const std::size_t count = shape < 2 ? 1 : shape == 2 ? 0 : 3;
      if (count > 0 && in_.ConsumeBool()) write_attribute_value(attr, type, numeric, count);
      H5Aclose(attr);
      // A parameter: a scalar string or number (integer classes include HDF5's bool).
      const H5T_class_t cls = H5Tget_class(type);
      attributes_[attribute] =
          shape < 2 && (cls == H5T_STRING || cls == H5T_INTEGER || cls == H5T_FLOAT);
    }
    H5Sclose(space);
    H5Tclose(type);
  }

  void write_attribute_value(hid_t attr, hid_t type, bool numeric, std::size_t count)
  {
    if (numeric) {
      const std::vector<double> v = doubles(count);
      H5Awrite(attr, H5T_NATIVE_DOUBLE, v.data());
    } else if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) {
      std::vector<std::string> text(count);
      std::vector<const char *> pointers(count);
      for (std::size_t k = 0; k < count; ++k) {
        text[k] = in_.ConsumeRandomLengthString(24);
        pointers[k] = text[k].c_str();
      }
      H5Awrite(attr, type, pointers.data());
    } else {
      std::string bytes = in_.ConsumeBytesAsString(count * H5Tget_size(type));
      bytes.resize(count * H5Tget_size(type), '\0');
      H5Awrite(attr, type, bytes.data());
    }
  }

  void add_columns_attribute()
  {
    std::string order;
    const int names = in_.ConsumeIntegralInRange(0, 6);
    for (int k = 0; k < names; ++k) {
      std::string column;
      if (!written_.empty() && in_.ConsumeBool()) {
        auto it = written_.begin();
        std::advance(it, in_.ConsumeIntegralInRange<std::size_t>(0, written_.size() - 1));
        column = it->first;
      } else {
        column = name();
      }
      order += (k ? in_.PickValueInArray({" ", "  ", "\t", "\n"}) : "") + column;
    }
    if (H5Aexists(file_, "columns") > 0 && H5Adelete(file_, "columns") < 0)
      contract_broken("cannot delete the attribute columns");
    write_string_attribute("columns", order);
    columns_written_ = true;
    columns_ = order;
  }

  FuzzedDataProvider &in_;
  hid_t file_ = -1;
  std::map<std::string, Written> written_;
  std::vector<std::pair<std::string, std::string>> soft_links_; // (link, target)
  std::map<std::string, bool> attributes_;                      // root attributes: readable?
  bool columns_written_ = false;                                // `columns` holds columns_
  std::string columns_;
};

void check_accepted(const sandpile::Series &s, const std::map<std::string, Written> &written)
{
  if (s.names.empty() || s.columns.size() != s.names.size())
    contract_broken("names and columns differ, or there are none");
  if (std::set<std::string>(s.names.begin(), s.names.end()).size() != s.names.size())
    contract_broken("duplicate column names were accepted");
  if (s.rows() == 0) contract_broken("a series without rows was accepted");
  for (std::size_t c = 0; c < s.names.size(); ++c) {
    const auto it = written.find(s.names[c]);
    if (it == written.end() || !it->second.numeric_1d)
      contract_broken("column '" + s.names[c] + "' is not a 1-D numeric dataset written here");
    const std::vector<double> &column = s.columns[c];
    if (column.size() != it->second.rows)
      contract_broken("column '" + s.names[c] + "' has " + std::to_string(column.size()) +
                      " rows, " + std::to_string(it->second.rows) + " were written");
    for (double v : column)
      if (!std::isfinite(v)) contract_broken("a non-finite value was accepted");
    if (it->second.float64 &&
        (column.size() != it->second.values.size() ||
         (!column.empty() &&
          std::memcmp(column.data(), it->second.values.data(), column.size() * sizeof(double)))))
      contract_broken("float64 column '" + s.names[c] + "' reads back other values");
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // the builder's failed calls are expected
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  const std::string path = sandpile::fuzz::input_dir() + "/series.h5";
  std::map<std::string, Written> written;
  bool valid = false;
  {
    FileBuilder builder(in, path);
    builder.build();
    written = builder.written();
    valid = builder.valid_series();
  }
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0)
    contract_broken("the file builder left HDF5 objects open");
  sandpile::Series s;
  bool accepted = true;
  try {
    s = sandpile::read_series_hdf5(path);
  } catch (const sandpile::SeriesError &e) {
    accepted = false;
    if (valid) contract_broken(std::string("a valid series file was refused: ") + e.what());
  }
  const ssize_t open_objects = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
  if (open_objects != 0)
    contract_broken(std::to_string(open_objects) + " HDF5 objects left open by the reader");
  if (accepted) check_accepted(s, written);
  return 0;
}
