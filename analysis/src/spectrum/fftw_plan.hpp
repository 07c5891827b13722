// Move-only RAII owner of one FFTW real-to-complex plan and its aligned buffers.
//
// The plan is made once for a segment length and reused for every segment (fftw_execute on
// the plan's own buffers). Planning uses FFTW_ESTIMATE: FFTW_MEASURE would overwrite the
// buffers and costs more than the transforms of one run. FFTW's planner is not thread-safe,
// so plans are created from one thread only.
#pragma once

#include <complex>
#include <cstddef>
#include <fftw3.h>
#include <stdexcept>

namespace sandpile {

class FftwError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

class RealFftPlan {
public:
  explicit RealFftPlan(std::size_t n); // throws FftwError
  ~RealFftPlan();
  RealFftPlan(RealFftPlan &&other) noexcept;
  RealFftPlan &operator=(RealFftPlan &&other) noexcept;
  RealFftPlan(const RealFftPlan &) = delete;
  RealFftPlan &operator=(const RealFftPlan &) = delete;

  std::size_t size() const { return n_; }
  std::size_t output_size() const { return n_ / 2 + 1; }
  double *input() { return in_; }                     // n_ real values: fill, then execute()
  const fftw_complex *output() const { return out_; } // n_/2 + 1 complex values
  void execute();

private:
  void release() noexcept;
  std::size_t n_ = 0;
  double *in_ = nullptr;
  fftw_complex *out_ = nullptr;
  fftw_plan plan_ = nullptr;
};

} // namespace sandpile
