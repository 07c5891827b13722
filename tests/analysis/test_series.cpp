// sandpile::series: real text and HDF5 files written, read back and compared bit for bit;
// every bad input must raise SeriesError naming the file, the line and the problem.
#include <sandpile/number.hpp>
#include <sandpile/series.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <thread>

using sandpile::read_series;
using sandpile::Series;
using sandpile::SeriesError;
using sandpile::test::fresh_dir;
using sandpile::test::write_text;

namespace {

// Values whose shortest decimal form needs all 17 digits, or that are extreme.
Series awkward_series()
{
  Series s;
  s.names = {"time", "x_top", "y_top", "n_pile"};
  s.columns.resize(4);
  const double values[] = {0.1,
                           1.0 / 3.0,
                           -2.0 / 7.0,
                           3.141592653589793,
                           1e-300,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           -0.0,
                           123456789.123456789,
                           0.30000000000000004};
  for (int i = 0; i < 10; ++i) {
    s.columns[0].push_back(0.1 * i);
    s.columns[1].push_back(values[i]);
    s.columns[2].push_back(std::nextafter(values[i], 1.0));
    s.columns[3].push_back(static_cast<double>(100 + i));
  }
  s.parameters = {{"engine", "reference-dem"}, {"T", "2"},        {"H", "20"},
                  {"seed", "12345"},           {"dt", "0.001"},   {"contact_law", "paper"},
                  {"version", "0.1.0"},        {"note", "a b: c"}};
  return s;
}

void expect_identical(const Series &a, const Series &b)
{
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.columns.size(), b.columns.size());
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    ASSERT_EQ(a.columns[c].size(), b.columns[c].size());
    for (std::size_t r = 0; r < a.columns[c].size(); ++r) {
      // Bit-identical, so -0.0 and denormals count too.
      EXPECT_EQ(0, std::memcmp(&a.columns[c][r], &b.columns[c][r], sizeof(double)))
          << a.names[c] << " row " << r << ": " << a.columns[c][r] << " vs " << b.columns[c][r];
    }
  }
  EXPECT_EQ(a.parameters, b.parameters);
}

// Runs fn, expects a SeriesError whose message contains every fragment.
void expect_series_error(const std::function<void()> &fn, const std::vector<std::string> &fragments)
{
  try {
    fn();
    ADD_FAILURE() << "no SeriesError thrown";
  } catch (const SeriesError &e) {
    const std::string what = e.what();
    for (const auto &f : fragments)
      EXPECT_NE(what.find(f), std::string::npos) << "message '" << what << "' lacks '" << f << "'";
  }
}

} // namespace

TEST(SeriesText, RoundTripIsBitExact)
{
  const std::string dir = fresh_dir();
  const Series s = awkward_series();
  write_series_text(dir + "/run.top.txt", s);
  const Series back = read_series(dir + "/run.top.txt");
  expect_identical(s, back);
  EXPECT_EQ(back.source, dir + "/run.top.txt");
  EXPECT_EQ(*back.parameter("note"), "a b: c");
  EXPECT_FALSE(back.parameter("missing").has_value());
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0) << "temporary file left behind";
}

TEST(SeriesHdf5, RoundTripIsBitExact)
{
  const std::string dir = fresh_dir();
  const Series s = awkward_series();
  write_series_hdf5(dir + "/run.top.h5", s);
  expect_identical(s, read_series(dir + "/run.top.h5"));
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0);
}

TEST(SeriesHdf5, LayoutIsOneDatasetPerColumnWithStringAttributes)
{
  // Read the file with the raw HDF5 C API, independently of the library's reader.
  const std::string dir = fresh_dir();
  const Series s = awkward_series();
  const std::string path = dir + "/run.energy.h5";
  write_series_hdf5(path, s);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "x_top", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t type = H5Dget_type(d);
  EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
  EXPECT_EQ(H5Tget_size(type), 8u);
  H5Tclose(type);
  std::vector<double> x(s.rows());
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()), 0);
  EXPECT_EQ(x[1], 1.0 / 3.0);
  H5Dclose(d);
  for (const char *key : {"columns", "engine", "T", "H", "seed", "dt", "contact_law", "version"}) {
    const hid_t a = H5Aopen(f, key, H5P_DEFAULT);
    ASSERT_GE(a, 0) << key;
    const hid_t at = H5Aget_type(a);
    EXPECT_EQ(H5Tget_class(at), H5T_STRING) << key;
    H5Tclose(at);
    H5Aclose(a);
  }
  H5Fclose(f);
}

TEST(SeriesText, ColumnsAreReadByNameNotPosition)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/a.txt", "# engine: lammps\n# T: 2\n# some free comment\n"
                             "# n_pile time x_top\n10 0 1.5\n11 1 -2.25\n\n12 2 3e-1\n");
  const Series s = read_series(dir + "/a.txt");
  ASSERT_EQ(s.rows(), 3u);
  EXPECT_EQ(s.column("time"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(s.column("x_top"), (std::vector<double>{1.5, -2.25, 0.3}));
  EXPECT_EQ(s.column("n_pile"), (std::vector<double>{10, 11, 12}));
  EXPECT_EQ(*s.parameter("T"), "2");
  EXPECT_EQ(*s.parameter("engine"), "lammps");
  EXPECT_EQ(s.parameters.size(), 2u) << "the free comment and the header are not parameters";
}

TEST(SeriesText, BadInputsNameFileLineAndProblem)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/bad.txt";
  expect_series_error([&] { read_series(dir + "/does-not-exist.txt"); },
                      {"does-not-exist.txt", "cannot open"});
  write_text(p, "");
  expect_series_error([&] { read_series(p); }, {p, "empty file"});
  write_text(p, "# time x_top\n0 1\n1 2 3\n");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "expected 2 fields", "found 3"});
  write_text(p, "# time x_top\n0 1\n1\n");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "found 1"});
  write_text(p, "# time x_top\n0 1\n1 abc\n");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "'abc'", "x_top", "not a number"});
  write_text(p, "# time x_top\n0 1.5.2\n");
  expect_series_error([&] { read_series(p); }, {p + ":2:", "not a number"});
  // a field of bytes that are not text: escaped and cut short in the message
  write_text(p, "# time x_top\n0 1\n1 \x01\x7f" + std::string(200, '\xe9') + "\n");
  expect_series_error([&] { read_series(p); },
                      {p + ":3:", "'\\x01\\x7f\\xe9", "...' in column 'x_top' is not a number"});
  write_text(p, "# time x_top\n0 1\n1 nan\n");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "not finite"});
  write_text(p, "# time x_top\n0 -inf\n");
  expect_series_error([&] { read_series(p); }, {p + ":2:", "not finite"});
  write_text(p, "# time x_top\n0 1e999\n");
  expect_series_error([&] { read_series(p); }, {p + ":2:", "out of the range"});
  write_text(p, "0 1\n1 2\n");
  expect_series_error([&] { read_series(p); }, {p + ":1:", "header"});
  write_text(p, "# time x_top time\n0 1 2\n");
  expect_series_error([&] { read_series(p); }, {p, "'time' appears twice"});
  write_text(p, "# T: 2\n# time x_top\n");
  expect_series_error([&] { read_series(p); }, {p, "no data rows"});
  write_text(p, "# time x_top\n0 1\n");
  expect_series_error([&] { read_series(p).column("K_l"); }, {p, "missing column 'K_l'"});
  expect_series_error([&] { read_series(dir); }, {"directory"});
}

// A row cut mid-number still reads as a number ("0.76076" of "0.7607694291"): the missing
// newline is what shows that the file was cut short (a full disk under LAMMPS's fix print).
// A parameter given twice leaves which value holds unknown.
TEST(SeriesText, ACutLastLineOrAParameterGivenTwiceIsRefused)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/run.energy.txt";
  write_text(p, "# time K_l K_r\n0 1 2\n0.1 0.76076");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "no newline", "cut short"});
  write_text(p, "# time K_l K_r\n0 1 2\n0.1 3 4");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "no newline"});
  write_text(p, "# T: 2\n# time K_l");
  expect_series_error([&] { read_series(p); }, {p + ":2:", "no newline"});
  write_text(p, "# time K_l K_r\n0 1 2\n0.1 3 4\n\n");
  EXPECT_EQ(read_series(p).rows(), 2u); // blank lines after the last row are no cut
  write_text(p, "# T: 2\n# H: 20\n# T: 5\n# time K_l K_r\n0 1 2\n");
  expect_series_error([&] { read_series(p); }, {p + ":3:", "'T' given twice", "'2'", "'5'"});
}

// A UTF-8 byte-order mark before the header (some editors write one) is no data.
TEST(SeriesText, AByteOrderMarkIsNotData)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/bom.top.txt";
  write_text(p, "\xEF\xBB\xBF# T: 2\n# time x_top\n0 1\n1 2\n");
  const Series s = read_series(p);
  EXPECT_EQ(s.rows(), 2u);
  EXPECT_EQ(*s.parameter("T"), "2");
}

TEST(SeriesHdf5, BadInputs)
{
  const std::string dir = fresh_dir();
  expect_series_error([&] { read_series(dir + "/missing.h5"); }, {"missing.h5", "does not exist"});
  write_text(dir + "/text.h5", "# time x\n0 1\n");
  expect_series_error([&] { read_series(dir + "/text.h5"); }, {"text.h5", "not an HDF5 file"});
  // A file whose `columns` attribute names a dataset that is not there.
  Series s = awkward_series();
  write_series_hdf5(dir + "/ok.h5", s);
  const hid_t f = H5Fopen((dir + "/ok.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, "y_top", H5P_DEFAULT), 0);
  H5Fclose(f);
  expect_series_error([&] { read_series(dir + "/ok.h5"); }, {"ok.h5", "y_top", "no such dataset"});
}

TEST(SeriesWrite, FailedWriteLeavesNoFileAndKeepsTheOldOne)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/run.top.txt";
  Series good = awkward_series();
  write_series_text(p, good);
  Series ragged = good;
  ragged.columns[2].pop_back();
  expect_series_error([&] { write_series_text(p, ragged); }, {p, "y_top", "rows"});
  expect_series_error([&] { write_series_hdf5(dir + "/x.h5", ragged); }, {"x.h5", "rows"});
  expect_identical(good, read_series(p));
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.h5"));
  expect_series_error([&] { write_series_text(dir + "/no/such/dir/a.txt", good); },
                      {"no/such/dir/a.txt", "cannot open"});
  expect_series_error([&] { write_series_hdf5(dir + "/no/such/dir/a.h5", good); },
                      {"no/such/dir/a.h5"});
  EXPECT_EQ(sandpile::test::count_hidden(dir), 0);
}

// HDF5 stamps each object with its times unless told not to: the same series written twice,
// a second apart (the stamps' resolution), must give the same bytes.
TEST(SeriesHdf5, TheSameSeriesWrittenTwiceGivesTheSameBytes)
{
  const std::string dir = fresh_dir();
  const Series s = awkward_series();
  write_series_hdf5(dir + "/a.h5", s);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_series_hdf5(dir + "/b.h5", s);
  const auto bytes = [](const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(bytes(dir + "/a.h5").empty());
  EXPECT_EQ(bytes(dir + "/a.h5"), bytes(dir + "/b.h5"));
}

TEST(SeriesHdf5, DuplicateParameterKeysAreAClearError)
{
  const std::string dir = fresh_dir();
  Series s = awkward_series();
  s.parameters.emplace_back("T", "3");
  expect_series_error([&] { write_series_hdf5(dir + "/d.h5", s); }, {"d.h5", "'T' appears twice"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.h5"));
  // Text refuses it too: a text series with a parameter twice is refused when read.
  expect_series_error([&] { write_series_text(dir + "/d.txt", s); },
                      {"d.txt", "'T' appears twice"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/d.txt"));
}

namespace {
// Replaces (or adds) a root string attribute of an HDF5 file: variable length, in `cset`.
void set_string_attribute(const std::string &path, const char *name, const char *value,
                          H5T_cset_t cset)
{
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << path;
  if (H5Aexists(f, name) > 0) {
    ASSERT_GE(H5Adelete(f, name), 0);
  }
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, cset);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0);
  EXPECT_GE(H5Awrite(attr, type, &value), 0);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}
} // namespace

// Found by fuzzing (tests/fuzz/fuzz_series_hdf5.cpp): a `columns` attribute naming a dataset
// twice gave a series with two columns of one name (the text reader refuses a header like
// that), of which Series::column returns only the first.
TEST(SeriesHdf5, ADatasetNamedTwiceInColumnsIsRefused)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/twice.h5";
  write_series_hdf5(p, awkward_series());
  set_string_attribute(p, "columns", "time x_top time", H5T_CSET_UTF8);
  expect_series_error([&] { read_series(p); }, {p, "column 'time' appears twice", "columns"});
}

// Found while writing that test: variable-length string attributes in ASCII (what H5T_C_S1
// gives, and what many tools write) were read through a UTF-8 memory type, which HDF5 does
// not convert to, so such a file was refused ("cannot read attribute").
TEST(SeriesHdf5, AsciiStringAttributesAreRead)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/ascii.h5";
  const Series s = awkward_series();
  write_series_hdf5(p, s);
  set_string_attribute(p, "columns", "time x_top y_top n_pile", H5T_CSET_ASCII);
  set_string_attribute(p, "comment", "written by a C program", H5T_CSET_ASCII);
  const Series back = read_series(p);
  EXPECT_EQ(back.names, s.names);
  EXPECT_EQ(back.columns, s.columns);
  EXPECT_EQ(back.parameter("comment").value_or("(none)"), "written by a C program");
}

namespace {
int printed_stacks = 0;
herr_t count_printed_stack(hid_t, void *)
{
  ++printed_stacks;
  return 0;
}
} // namespace

// A damaged file's error names HDF5's own reason (the cause at the bottom of its error stack),
// HDF5 prints nothing itself, and the process's error printer is the one it had before.
TEST(SeriesHdf5, ErrorsCarryHdf5sReasonAndHdf5PrintsNothing)
{
  const std::string dir = fresh_dir();
  const std::string whole = dir + "/whole.h5", cut = dir + "/cut.h5";
  sandpile::write_series_hdf5(whole, awkward_series());
  const auto size = std::filesystem::file_size(whole);
  std::filesystem::copy_file(whole, cut);
  std::filesystem::resize_file(cut, size / 2);

  H5E_auto2_t before_func = nullptr;
  void *before_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before_func, &before_data);
  int marker = 0;
  H5Eset_auto2(H5E_DEFAULT, count_printed_stack, &marker);
  printed_stacks = 0;
  testing::internal::CaptureStderr();
  try {
    read_series(cut);
    ADD_FAILURE() << "a file cut in half was read";
  } catch (const SeriesError &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cut.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("[HDF5: "), std::string::npos) << m;
    EXPECT_NE(m.find("truncated file"), std::string::npos) << m;
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(printed_stacks, 0) << "HDF5's printer was called inside the reader";
  H5E_auto2_t after_func = nullptr;
  void *after_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after_func, &after_data);
  EXPECT_EQ(after_func, &count_printed_stack) << "the reader did not restore the printer";
  EXPECT_EQ(after_data, &marker);
  // the printer is live again outside the reader: a failing call of the test's own prints
  EXPECT_LT(H5Fopen(cut.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), 0);
  EXPECT_EQ(printed_stacks, 1);
  H5Eset_auto2(H5E_DEFAULT, before_func, before_data);
  // the whole file still reads
  EXPECT_EQ(read_series(whole).rows(), awkward_series().rows());
}

// The one number formatter (sandpile/number.hpp): the shortest text that reads back to the
// same double, for values of every kind; a value printed anywhere pastes back exactly.
TEST(NumberText, ShortestTextThatReadsBackExactly)
{
  EXPECT_EQ(sandpile::format_number(0.1), "0.1");
  EXPECT_EQ(sandpile::format_number(0.001), "0.001");
  EXPECT_EQ(sandpile::format_number(2.0), "2");
  EXPECT_EQ(sandpile::format_number(-0.5), "-0.5");
  EXPECT_EQ(sandpile::format_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(sandpile::format_number(1e-300), "1e-300");
  std::mt19937_64 bits(12345);
  for (int k = 0; k < 100000; ++k) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = sandpile::format_number(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    // shortest: with one significant digit fewer no text reads back to v (a whole number
    // below 2^64 or so is written in full when that is fewer characters than 1.2...e+19)
    if (text.find_first_of(".e") == std::string::npos) continue;
    std::string digits;
    for (char c : text.substr(0, text.find('e')))
      if (c >= '0' && c <= '9') digits += c;
    digits.erase(0, digits.find_first_not_of('0'));
    digits.erase(digits.find_last_not_of('0') + 1);
    if (digits.size() > 1) {
      char shorter[400];
      std::snprintf(shorter, sizeof shorter, "%.*g", static_cast<int>(digits.size()) - 1, v);
      EXPECT_NE(std::strtod(shorter, nullptr), v) << text << " vs " << shorter;
    }
  }
}
