// The owner of one FFTW real-to-complex plan and its aligned buffers.
#include "spectrum/fftw_plan.hpp"

#include <climits>
#include <string>
#include <utility>

namespace sandpile {

RealFftPlan::RealFftPlan(std::size_t n) : n_(n)
{
  if (n < 2) throw FftwError("FFT length must be at least 2, got " + std::to_string(n));
  if (n > static_cast<std::size_t>(INT_MAX))
    throw FftwError("FFT length " + std::to_string(n) + " exceeds what FFTW's int API takes");
  in_ = static_cast<double *>(fftw_malloc(sizeof(double) * n));
  out_ = static_cast<fftw_complex *>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)));
  if (!in_ || !out_) {
    release();
    throw FftwError("fftw_malloc failed for an FFT of length " + std::to_string(n));
  }
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), in_, out_, FFTW_ESTIMATE);
  if (!plan_) {
    release();
    throw FftwError("fftw_plan_dft_r2c_1d failed for length " + std::to_string(n));
  }
}

RealFftPlan::~RealFftPlan()
{
  release();
}

RealFftPlan::RealFftPlan(RealFftPlan &&other) noexcept
    : n_(std::exchange(other.n_, 0)), in_(std::exchange(other.in_, nullptr)),
      out_(std::exchange(other.out_, nullptr)), plan_(std::exchange(other.plan_, nullptr))
{}

RealFftPlan &RealFftPlan::operator=(RealFftPlan &&other) noexcept
{
  if (this != &other) {
    release();
    n_ = std::exchange(other.n_, 0);
    in_ = std::exchange(other.in_, nullptr);
    out_ = std::exchange(other.out_, nullptr);
    plan_ = std::exchange(other.plan_, nullptr);
  }
  return *this;
}

void RealFftPlan::execute()
{
  if (!plan_) throw FftwError("execute() on an empty (moved-from) FFT plan");
  fftw_execute(plan_);
}

void RealFftPlan::release() noexcept
{
  if (plan_) fftw_destroy_plan(plan_);
  if (in_) fftw_free(in_);
  if (out_) fftw_free(out_);
  plan_ = nullptr;
  in_ = nullptr;
  out_ = nullptr;
}

} // namespace sandpile
