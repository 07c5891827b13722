// The PNG figures of one run and of a sweep (gnuplot):
//   spectrum_x_top.png    S(f) of x_top with the fitted f^alpha line over the fit range
//   spectrum_energy.png   S(f) of K_l and K_r with their Lorentzian fits
//   spectrum_K.png        S(f) of K(t) and of the median-filtered K(t), with fitted lines
//   timeseries.png        x_top(t) and the filtered K(t) against time
//   waiting_times.png     p(tau') on log bins with the least-squares and MLE power laws
//   conditional.png       P(K = -1 | x_top) with binomial error bars
//   alpha_vs_<T|H>.png    alpha against T or H with the spread over runs (sweep)
// Long spectra are shown averaged on 100 logarithmic bins per decade (the fits use all points).
#pragma once

#include "run/run_analysis.hpp"

#include <string>
#include <vector>

namespace sandpile {

void plot_spectrum(const SpectrumResult &x, const std::string &title, const std::string &path);
std::string run_title(const RunResults &r);

// Returns the files written.
std::vector<std::string> plot_run(const RunInput &in, const RunResults &r, const std::string &dir);

struct SweepRow;
std::string plot_sweep(const std::vector<SweepRow> &rows, const std::string &by,
                       const std::string &dir);

} // namespace sandpile
