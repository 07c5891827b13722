// Avalanches of K_l + K_r: the hysteresis rule that finds them, T_a, T_c and their statistics.
#include "avalanche/avalanches.hpp"

#include <sandpile/number.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sandpile {

DurationStatistics duration_statistics(const std::vector<double> &values,
                                       const PowerLawMleOptions &mle)
{
  DurationStatistics s;
  s.count = values.size();
  if (values.empty()) {
    s.mean = s.mean_stderr = s.sd = s.median = s.max = s.mean_block_stderr = std::nan("");
    return s;
  }
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = s.count > 1 ? std::sqrt(ss / static_cast<double>(s.count - 1)) : std::nan("");
  s.mean_stderr = s.count > 1 ? s.sd / std::sqrt(static_cast<double>(s.count)) : std::nan("");
  s.mean_block_stderr = std::nan("");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t h = s.count / 2;
  s.median = s.count % 2 ? sorted[h] : 0.5 * (sorted[h - 1] + sorted[h]);
  s.max = sorted.back();
  try {
    s.tail = fit_power_law_mle(values, mle);
  } catch (const std::invalid_argument &) {
    // too few (or all equal) values for a tail: reported as absent
  }
  return s;
}

double jackknife_stderr(const std::vector<double> &leave_one_out)
{
  const std::size_t b = leave_one_out.size();
  if (b < 2) return std::nan("");
  double mean = 0;
  for (double t : leave_one_out) mean += t;
  mean /= static_cast<double>(b);
  double ss = 0;
  for (double t : leave_one_out) ss += (t - mean) * (t - mean);
  // NaN propagates: a leave-one-out estimate without values makes the error NaN
  return std::sqrt(static_cast<double>(b - 1) / static_cast<double>(b) * ss);
}

namespace {

// The block errors of mean T_a, mean T_c and their ratio (avalanches.hpp): event k's T_a and the
// T_c after it belong to the block of its start.
void block_errors(AvalancheStatistics &r, double t0, std::size_t blocks)
{
  r.blocks = blocks >= 2 ? blocks : 0;
  r.T_a.mean_block_stderr = r.T_c.mean_block_stderr = r.ratio_block_stderr = std::nan("");
  if (r.blocks == 0 || !(r.observed_time > 0)) return;
  std::vector<double> a_sum(blocks, 0), a_n(blocks, 0), c_sum(blocks, 0), c_n(blocks, 0);
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    const double u = (r.events[k].start - t0) / r.observed_time * static_cast<double>(blocks);
    const auto b = std::min(blocks - 1, static_cast<std::size_t>(std::max(0.0, u)));
    a_sum[b] += r.lifetimes[k];
    a_n[b] += 1;
    if (k < r.causing.size()) {
      c_sum[b] += r.causing[k];
      c_n[b] += 1;
    }
  }
  double A = 0, NA = 0, C = 0, NC = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    A += a_sum[b];
    NA += a_n[b];
    C += c_sum[b];
    NC += c_n[b];
  }
  const double nan = std::nan("");
  std::vector<double> ta(blocks), tc(blocks), ratio(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const double na = NA - a_n[b], nc = NC - c_n[b];
    ta[b] = na > 0 ? (A - a_sum[b]) / na : nan;
    tc[b] = nc > 0 ? (C - c_sum[b]) / nc : nan;
    ratio[b] = ta[b] > 0 ? tc[b] / ta[b] : nan;
  }
  r.T_a.mean_block_stderr = jackknife_stderr(ta);
  r.T_c.mean_block_stderr = jackknife_stderr(tc);
  if (std::isfinite(r.ratio)) r.ratio_block_stderr = jackknife_stderr(ratio);
}

} // namespace

AvalancheStatistics detect_avalanches(const std::vector<double> &time,
                                      const std::vector<double> &energy,
                                      const AvalancheOptions &options, const std::string &what)
{
  if (!(options.threshold > 0) || !std::isfinite(options.threshold))
    throw std::invalid_argument(what + ": the avalanche threshold must be > 0, got " +
                                format_number(options.threshold));
  if (!(options.end_fraction > 0 && options.end_fraction <= 1))
    throw std::invalid_argument(what + ": the avalanche end fraction must be in (0, 1], got " +
                                format_number(options.end_fraction));
  if (!(options.merge_gap >= 0) || !std::isfinite(options.merge_gap))
    throw std::invalid_argument(what + ": the avalanche merge gap must be >= 0, got " +
                                format_number(options.merge_gap));
  if (time.size() != energy.size())
    throw std::invalid_argument(what + ": " + std::to_string(time.size()) + " times but " +
                                std::to_string(energy.size()) + " energies");
  if (time.size() < 2)
    throw std::invalid_argument(what + ": " + std::to_string(time.size()) +
                                " samples, too few for avalanches (at least 2)");

  AvalancheStatistics r;
  r.threshold_on = options.threshold;
  r.threshold_off = options.end_fraction * options.threshold;
  r.merge_gap = options.merge_gap;
  r.observed_time = time.back() - time.front();

  enum class State { unknown, quiet, active } state = State::unknown;
  Avalanche current;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double e = energy[i];
    if (!std::isfinite(e) || e < 0)
      throw std::invalid_argument(what + ": sample " + std::to_string(i) + " (time " +
                                  format_number(time[i]) + "): kinetic energy " + format_number(e) +
                                  " is not a finite value >= 0");
    switch (state) {
    case State::unknown:
      if (e < r.threshold_off) state = State::quiet;
      break;
    case State::quiet:
      if (e > r.threshold_on) {
        // a quiet spell shorter than merge_gap continues the previous avalanche
        if (!r.events.empty() && time[i] - r.events.back().end < options.merge_gap) {
          current = r.events.back();
          r.events.pop_back();
        } else {
          current = Avalanche{time[i], time[i], 0, 0};
        }
        current.peak = std::max(current.peak, e);
        state = State::active;
      }
      break;
    case State::active:
      current.peak = std::max(current.peak, e);
      if (e < r.threshold_off) {
        current.end = time[i];
        r.events.push_back(current);
        state = State::quiet;
      }
      break;
    }
    // the work: E integrated over the samples inside the current avalanche (rectangle rule)
    if (state == State::active && i + 1 < time.size()) current.work += e * (time[i + 1] - time[i]);
  }

  double active = 0;
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    r.lifetimes.push_back(r.events[k].end - r.events[k].start);
    active += r.lifetimes.back();
    if (k + 1 < r.events.size()) r.causing.push_back(r.events[k + 1].start - r.events[k].end);
  }
  r.active_fraction = r.observed_time > 0 ? active / r.observed_time : 0;
  r.T_a = duration_statistics(r.lifetimes, options.mle);
  r.T_c = duration_statistics(r.causing, options.mle);
  if (r.T_a.count > 1 && r.T_c.count > 1 && r.T_a.mean > 0) {
    r.ratio = r.T_c.mean / r.T_a.mean;
    r.ratio_stderr =
        r.ratio * std::hypot(r.T_c.mean_stderr / r.T_c.mean, r.T_a.mean_stderr / r.T_a.mean);
  } else {
    r.ratio = r.ratio_stderr = std::nan("");
  }
  block_errors(r, time.front(), options.blocks);
  r.both_slopes = r.both_slopes_independent = std::nan("");
  return r;
}

void measure_both_slopes(AvalancheStatistics &a, const std::vector<double> &time,
                         const std::vector<double> &K_l, const std::vector<double> &K_r)
{
  a.both_slopes = a.both_slopes_independent = std::nan("");
  if (K_l.size() != time.size() || K_r.size() != time.size()) return;
  std::size_t inside = 0, left = 0, right = 0, both = 0, k = 0;
  for (std::size_t i = 0; i < time.size() && k < a.events.size(); ++i) {
    while (k < a.events.size() && time[i] >= a.events[k].end) ++k;
    if (k == a.events.size() || time[i] < a.events[k].start) continue;
    ++inside;
    const bool l = K_l[i] > a.threshold_off, r = K_r[i] > a.threshold_off;
    left += l;
    right += r;
    both += l && r;
  }
  if (inside == 0) return;
  const double n = static_cast<double>(inside);
  a.both_slopes = static_cast<double>(both) / n;
  a.both_slopes_independent = (static_cast<double>(left) / n) * (static_cast<double>(right) / n);
}

} // namespace sandpile
