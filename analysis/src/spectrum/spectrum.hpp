// The paper's power spectrum (eqs. Sm and S, SPEC section 4):
//   S_m(f_j) = (1/N) |sum_{n=1..N} x_n^(m) exp(-2 pi i n j / N)|^2,  f_j = j / T_s,
//   S(f_j)   = (1/M) sum_m S_m(f_j),
// over M consecutive segments of N samples (T_s = N dt), j = 0 .. N/2. No window and no
// detrending by default. Options: mean removal per segment; a Hann window
// w_n = sin^2(pi n / N) with S_m divided by mean(w^2) so a white noise keeps its level.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sandpile {

struct SpectrumOptions {
  std::size_t segments = 10;           // M
  std::size_t samples_per_segment = 0; // N; 0 = floor(samples / M)
  bool hann_window = false;
  bool remove_mean = false;
};

struct Spectrum {
  std::vector<double> frequency;                  // f_j, j = 0 .. N/2
  std::vector<double> power;                      // S(f_j)
  std::vector<std::vector<double>> segment_power; // S_m(f_j), m = 0 .. M-1
  std::size_t segments = 0;                       // M
  std::size_t samples_per_segment = 0;            // N
  double sample_interval = 0;                     // dt
  double segment_length = 0;                      // T_s = N dt
  std::size_t samples_used = 0;                   // M N (the first M N samples)
};

// Throws std::invalid_argument if the series has fewer than M N samples (message says how many
// are needed) or N < 2. `what` names the series in messages.
Spectrum power_spectrum(const std::vector<double> &x, double sample_interval,
                        const SpectrumOptions &options, const std::string &what = "series");

} // namespace sandpile
