// The archive of a run's series: what results/ keeps of each point so that anyone can redo its
// analysis. It is the HDF5 series format of series.hpp (read_series reads it, and so does any
// HDF5 reader: every value comes back as a double), each column stored as compactly as the
// analysis allows, chunked, with HDF5's shuffle and deflate filters:
//
//   time                         float64                     exact
//   n_pile, top_id, n_removed    int32                       exact (each value checked)
//   x_top, y_top                 float32, nearest            relative error <= 2^-24 (6e-8)
//   K_l, K_r                     float32, B mantissa bits    |error| <= step / 2, the step
//                                and a floor step F          max(2^(E-B), F) of a value
//                                                            2^E..2^(E+1): relative error
//                                                            <= 2^-(B+1) above 2^B F, at most
//                                                            F / 2 below (B = 12, F = 2^-19:
//                                                            1.2e-4 above 0.0078, 9.5e-7 below)
//                                K(t) (+1 where K_l < K_r) stays exact: in a row where the
//                                rounding makes K_l and K_r equal that were not, the larger
//                                is raised by one step (then |error| <= 5/2 of its step).
//                                Without a floor (F = 0: relative error 2^-(B+1) down to
//                                float32's smallest normal value) such a row keeps 23 bits
//                                instead, and if even 23 cannot tell them apart both columns
//                                are kept as float64
//   K                            int8                        exact (each value checked
//                                                            to be +1 or -1)
//   any other column             float64                     exact
//
// A switching archive (ArchiveOptions::energy_columns = K) keeps of an energy series K(t)
// alone: the column K, +1 where K_l < K_r, else -1, in place of K_l and K_r: what the
// switching analysis (waiting times, D, alpha_K, P(K = -1 | x_top)) reads, at a twentieth of
// the size or less; the spectra of K_l and K_r and the avalanches cannot be computed from it.
//
// The root attribute `archive` states each column's storage and bound (it reads back as a
// parameter like the run's own). An archive made from an archive appends the earlier one's
// statement, whose bounds then add to these. docs/archive.md shows that the reductions change no
// number the report prints, and what they save.
#pragma once

#include <sandpile/series.hpp>

#include <string>
#include <vector>

namespace sandpile {

struct ArchiveOptions {
  int energy_mantissa_bits = 12; // B of K_l and K_r: 1 to 23 (23 = float32 nearest)
  // F = 2^energy_floor_exponent, -126 to 0: K_l and K_r are never rounded finer than F;
  // kNoEnergyFloor: no floor (relative error 2^-(B+1) for every value)
  int energy_floor_exponent = -19;
  static constexpr int kNoEnergyFloor = -1000;
  // what an energy series keeps: K_l and K_r, or K(t) alone (a switching archive)
  enum class EnergyColumns { energies, switching } energy_columns = EnergyColumns::energies;
};

// How one column is kept.
struct ColumnStorage {
  std::string column;
  enum class Type { float64, float32, int32, int8 } type = Type::float64;
  int mantissa_bits = 52;          // float64 52, float32 <= 23, int32 0 (exact)
  double max_relative_error = 0.0; // the bound the rounding guarantees (0: exact)
  double floor_step = 0.0;         // F (K_l, K_r with a floor; 0: none)
  std::size_t finer_rows = 0;      // rows kept at 23 bits to keep K_l < K_r (no floor)
  std::size_t raised_rows = 0;     // rows whose larger energy was raised a step (a floor)
  std::string describe() const;    // e.g. "K_l float32 12 bits (relative error <= 1.2e-04)"
  // The largest |stored - v| the rule allows for v: 0 for an exact column; with a floor, step/2
  // or, in a raised row, 5/2 steps; else max_relative_error |v|.
  double bound(double v, bool raised = false) const;
};

// The series an archive of s holds: s itself, or for a switching archive of an energy series
// (one with K_l and K_r) the same with K in their place.
Series kept_series(const Series &s, const ArchiveOptions &o = {});

// The storage of every column of s (a kept_series), in its order, by the table above. Throws
// SeriesError if o.energy_mantissa_bits is outside 1..23.
std::vector<ColumnStorage> archive_storage(const Series &s, const ArchiveOptions &o = {});

// v rounded to `bits` mantissa bits (round half away from zero on the binary significand),
// then held as a float32: |result - v| <= 2^-(bits+1) |v| for every v of float32's normal
// range. Throws SeriesError (naming `what`) for a v that float32 cannot hold that way: beyond
// its largest value or below its smallest normal one (0 itself is kept).
double round_to_float32(double v, int bits, const std::string &what);

// v rounded to the nearest multiple of its step max(2^(E-bits), 2^floor_exponent), E =
// floor(log2 |v|) (halves away from zero), held as a float32: |result - v| <= step / 2. Values
// below half the floor step become 0. The same as round_to_float32 where the floor does not
// bind. Throws SeriesError (naming `what`) for a v beyond float32's largest value.
double round_to_float32_floored(double v, int bits, int floor_exponent, const std::string &what);

// The step of the floored rounding at a stored value r (0 included): max(2^(E-bits), 2^floor).
double floored_step(double r, int bits, int floor_exponent);

// Writes kept_series(s, o) to path (under a temporary name, renamed when complete) as an
// archive, and returns the storage used. Throws SeriesError naming the file, the column and the
// row of a value its rule cannot store: a non-integer or out-of-range n_pile, a K_l beyond
// float32, a K other than +1 or -1.
std::vector<ColumnStorage> write_series_archive(const std::string &path, const Series &s,
                                                const ArchiveOptions &o = {});

} // namespace sandpile
