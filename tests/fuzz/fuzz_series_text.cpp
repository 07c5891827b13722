// Fuzz target: the text time-series reader (read_series_text). An input is either rejected
// with a SeriesError, or read into a series that keeps the reader's promises (one column per
// distinct name, all of the same non-zero length, every value finite), and that series'
// columns written back by write_series_text read back to the same names and values. (Its
// parameters are not written back: the reader takes any '# key: value' line, the writer
// refuses a value with a carriage return in it, with a SeriesError naming the key.)
#include <sandpile/series.hpp>

#include "fuzz_input.hpp"
#include "series_promises.hpp"

using sandpile::fuzz::contract_broken;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string path = sandpile::fuzz::write_input("series.txt", data, size);
  sandpile::Series s;
  try {
    s = sandpile::read_series_text(path);
  } catch (const sandpile::SeriesError &) {
    return 0; // rejected with a message: fine
  }
  sandpile::fuzz::check_series_promises(s);
  const std::string copy = sandpile::fuzz::input_dir() + "/copy.txt";
  sandpile::Series columns_only = s;
  columns_only.parameters.clear();
  // A SeriesError here escapes: the writer refused columns the reader produced.
  sandpile::write_series_text(copy, columns_only);
  const sandpile::Series back = sandpile::read_series_text(copy);
  if (back.names != s.names || back.columns != s.columns)
    contract_broken("the series written back reads back differently");
  return 0;
}
