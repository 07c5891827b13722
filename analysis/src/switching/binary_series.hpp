// The binarized series of the paper, K(t) = +1 if K_l(t) < K_r(t), else -1 (eq. K), and the
// median filter that coarse-grains it.
//
// Median filter of a +-1 series over a window of w samples (w = round(width / dt)):
//  - odd w: the window is centred, samples i - (w-1)/2 ... i + (w-1)/2;
//  - even w: samples i - w/2 ... i + w/2 - 1 (one more sample before i than after);
//  - edges: the window is cut to the samples that exist (no padding), so near the ends the
//    median is taken over fewer samples;
//  - ties (as many +1 as -1, possible for an even or a cut window): the output keeps the
//    previous output value (no switching on a tie); a tie at i = 0 takes the input K_0.
// For a +-1 series the median is the sign of the window sum, so the filter is O(n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandpile {

std::vector<std::int8_t> binarize(const std::vector<double> &K_l, const std::vector<double> &K_r);

// The median filter's width in samples for a width in time units at sampling interval dt: the
// nearest whole number of samples, at least 1 (the one rule, for the analysis and the movie).
std::size_t median_width_samples(double width, double dt);

// width_samples >= 1; 1 returns the input unchanged.
std::vector<std::int8_t> median_filter_binary(const std::vector<std::int8_t> &k,
                                              std::size_t width_samples);

// Waiting times between successive switchings (sign changes) of a +-1 series sampled every dt:
// a switching happens between samples i-1 and i; the incomplete intervals before the first and
// after the last switching are dropped. Values are multiples of dt.
std::vector<double> waiting_times(const std::vector<std::int8_t> &k, double dt);

std::vector<double> to_double(const std::vector<std::int8_t> &k);

} // namespace sandpile
