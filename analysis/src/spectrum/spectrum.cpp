// The paper's power spectrum S(f), averaged over M segments.
#include "spectrum/spectrum.hpp"

#include "spectrum/fftw_plan.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sandpile {

Spectrum power_spectrum(const std::vector<double> &x, double sample_interval,
                        const SpectrumOptions &options, const std::string &what)
{
  if (options.segments == 0)
    throw std::invalid_argument(what + ": number of segments must be >= 1");
  if (!(sample_interval > 0)) throw std::invalid_argument(what + ": sample interval must be > 0");
  const std::size_t M = options.segments;
  const std::size_t N =
      options.samples_per_segment > 0 ? options.samples_per_segment : x.size() / M;
  // compared by division: M * N may be beyond what a size_t holds (--segments 1e19)
  if (N < 2 || N > x.size() / M) {
    const std::size_t n = N < 2 ? 2 : N;
    const long double need = static_cast<long double>(M) * static_cast<long double>(n);
    char text[64];
    std::snprintf(text, sizeof text, need < 1e15L ? "%.0Lf" : "%.3Lg", need);
    throw std::invalid_argument(what + ": " + std::to_string(x.size()) + " samples, but " +
                                std::to_string(M) + " segments of " + std::to_string(n) +
                                " samples need " + text);
  }

  Spectrum s;
  s.segments = M;
  s.samples_per_segment = N;
  s.sample_interval = sample_interval;
  s.segment_length = static_cast<double>(N) * sample_interval;
  s.samples_used = M * N;
  const std::size_t nf = N / 2 + 1;
  s.frequency.resize(nf);
  for (std::size_t j = 0; j < nf; ++j) s.frequency[j] = static_cast<double>(j) / s.segment_length;
  s.power.assign(nf, 0.0);
  s.segment_power.assign(M, std::vector<double>(nf));

  std::vector<double> window;
  double window_norm = 1.0;
  if (options.hann_window) {
    window.resize(N);
    double sum_sq = 0;
    const double pi = std::acos(-1.0);
    for (std::size_t n = 0; n < N; ++n) {
      const double v = std::sin(pi * static_cast<double>(n) / static_cast<double>(N));
      window[n] = v * v;
      sum_sq += window[n] * window[n];
    }
    window_norm = sum_sq / static_cast<double>(N);
  }

  // One plan for all segments. The phase exp(-2 pi i j / N) between the paper's n = 1..N and
  // FFTW's n = 0..N-1 does not change |.|^2.
  RealFftPlan plan(N);
  const double scale = 1.0 / (static_cast<double>(N) * window_norm);
  for (std::size_t m = 0; m < M; ++m) {
    const double *segment = x.data() + m * N;
    double mean = 0;
    if (options.remove_mean) {
      for (std::size_t n = 0; n < N; ++n) mean += segment[n];
      mean /= static_cast<double>(N);
    }
    double *in = plan.input();
    for (std::size_t n = 0; n < N; ++n)
      in[n] = options.hann_window ? (segment[n] - mean) * window[n] : segment[n] - mean;
    plan.execute();
    const fftw_complex *out = plan.output();
    auto &sm = s.segment_power[m];
    for (std::size_t j = 0; j < nf; ++j) {
      sm[j] = (out[j][0] * out[j][0] + out[j][1] * out[j][1]) * scale;
      s.power[j] += sm[j];
    }
  }
  for (auto &p : s.power) p /= static_cast<double>(M);
  return s;
}

} // namespace sandpile
