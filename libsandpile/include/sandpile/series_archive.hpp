// The archive of a run's series: what results/ keeps of each point so that anyone can redo its
// analysis. It is the HDF5 series format of series.hpp (read_series reads it, and so does any
// HDF5 reader: every value comes back as a double), each column stored as compactly as the
// analysis allows, chunked, with HDF5's shuffle and deflate filters:
//
//   time                         float64                     exact
//   n_pile, top_id, n_removed    int32                       exact (each value checked)
//   x_top, y_top                 float32, nearest            relative error <= 2^-24 (6e-8)
//   K_l, K_r                     float32, B mantissa bits    relative error <= 2^-(B+1)
//                                (B = 12: 1.2e-4, the default); a row where B bits would
//                                make K_l and K_r equal that were not keeps 23 bits, so that
//                                K(t) (+1 where K_l < K_r) is exact; if even 23 cannot tell
//                                them apart, both columns are kept as float64
//   any other column             float64                     exact
//
// The root attribute `archive` states each column's storage and bound (it reads back as a
// parameter like the run's own). docs/archive.md shows that the reductions change no number
// the report prints, and what they save.
#pragma once

#include <sandpile/series.hpp>

#include <string>
#include <vector>

namespace sandpile {

struct ArchiveOptions {
  int energy_mantissa_bits = 12; // B of K_l and K_r: 1 to 23 (23 = float32 nearest)
};

// How one column is kept.
struct ColumnStorage {
  std::string column;
  enum class Type { float64, float32, int32 } type = Type::float64;
  int mantissa_bits = 52;          // float64 52, float32 <= 23, int32 0 (exact)
  double max_relative_error = 0.0; // the bound the rounding guarantees (0: exact)
  std::size_t finer_rows = 0;      // rows kept at 23 bits to keep K_l < K_r (K_l, K_r only)
  std::string describe() const;    // e.g. "K_l float32 12 bits (relative error <= 1.2e-04)"
};

// The storage of every column of s, in its order, by the table above. Throws SeriesError
// if o.energy_mantissa_bits is outside 1..23.
std::vector<ColumnStorage> archive_storage(const Series &s, const ArchiveOptions &o = {});

// v rounded to `bits` mantissa bits (round half away from zero on the binary significand),
// then held as a float32: |result - v| <= 2^-(bits+1) |v| for every v of float32's normal
// range. Throws SeriesError (naming `what`) for a v that float32 cannot hold that way: beyond
// its largest value or below its smallest normal one (0 itself is kept).
double round_to_float32(double v, int bits, const std::string &what);

// Writes s to path (under a temporary name, renamed when complete) as an archive, and returns
// the storage used. Throws SeriesError naming the file, the column and the row of a value its
// rule cannot store: a non-integer or out-of-range n_pile, a K_l beyond float32.
std::vector<ColumnStorage> write_series_archive(const std::string &path, const Series &s,
                                                const ArchiveOptions &o = {});

} // namespace sandpile
