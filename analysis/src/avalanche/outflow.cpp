// Avalanches of the outflow (n_removed), their sizes, the merge-gap scan and the feed phase.
#include "avalanche/outflow.hpp"

#include <sandpile/number.hpp>

#include <cmath>
#include <stdexcept>

namespace sandpile {

namespace {

AvalancheOptions outflow_rule(double merge_gap, const OutflowOptions &options)
{
  AvalancheOptions o;
  o.threshold = 0.5;    // at least one disc left in the sample
  o.end_fraction = 1.0; // ends at the first sample with none
  o.merge_gap = merge_gap;
  o.blocks = options.blocks;
  o.mle = options.mle;
  return o;
}

std::vector<double> sizes_of(const AvalancheStatistics &a, const std::vector<double> &time,
                             const std::vector<double> &q)
{
  std::vector<double> sizes(a.events.size(), 0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size() && k < a.events.size(); ++i) {
    while (k < a.events.size() && time[i] >= a.events[k].end) ++k;
    if (k == a.events.size()) break;
    if (time[i] >= a.events[k].start) sizes[k] += q[i];
  }
  return sizes;
}

} // namespace

OutflowAvalancheStatistics detect_outflow_avalanches(const std::vector<double> &time,
                                                     const std::vector<double> &n_removed,
                                                     std::optional<double> feed_interval,
                                                     const OutflowOptions &options,
                                                     const std::string &what)
{
  if (time.size() != n_removed.size())
    throw std::invalid_argument(what + ": " + std::to_string(time.size()) + " times but " +
                                std::to_string(n_removed.size()) + " n_removed values");
  if (time.size() < 3)
    throw std::invalid_argument(what + ": " + std::to_string(time.size()) +
                                " samples, too few for outflow avalanches (at least 3)");
  if (feed_interval && !(*feed_interval > 0))
    throw std::invalid_argument(what + ": feed interval must be > 0, got " +
                                format_number(*feed_interval));
  for (double g : options.gap_scan)
    if (!(g >= 0) || !std::isfinite(g))
      throw std::invalid_argument(what + ": outflow merge gaps must be >= 0, got " +
                                  format_number(g));
  // q_i for i >= 1, at the times t_i (the departures of (t_{i-1}, t_i])
  std::vector<double> t(time.begin() + 1, time.end()), q(time.size() - 1);
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double a = n_removed[i - 1], b = n_removed[i];
    if (!std::isfinite(b) || b != std::floor(b) || b < 0)
      throw std::invalid_argument(what + ": row " + std::to_string(i) + " (time " +
                                  format_number(time[i]) + "): n_removed " + format_number(b) +
                                  " is not a count");
    if (b < a)
      throw std::invalid_argument(what + ": row " + std::to_string(i) + " (time " +
                                  format_number(time[i]) + "): n_removed falls from " +
                                  format_number(a) + " to " + format_number(b) +
                                  " (it counts the discs removed so far)");
    q[i - 1] = b - a;
  }

  OutflowAvalancheStatistics r;
  r.sample_interval = t.size() > 1 ? t[1] - t[0] : time[1] - time[0];
  r.feed_interval = feed_interval;
  r.departures = n_removed.back() - n_removed.front();
  const std::string on = what + " (outflow q = diff n_removed)";
  r.avalanches = detect_avalanches(t, q, outflow_rule(options.merge_gap, options), on);
  r.sizes = sizes_of(r.avalanches, t, q);
  r.size = duration_statistics(r.sizes, options.mle);
  const double observed = time.back() - time.front();
  if (feed_interval) {
    const double feeds = observed / *feed_interval;
    r.departures_per_feed = r.departures / feeds;
    r.avalanches_per_feed = static_cast<double>(r.avalanches.events.size()) / feeds;
    std::vector<double> starts;
    for (const auto &e : r.avalanches.events) starts.push_back(e.start);
    r.start_phase = feed_phase(starts, *feed_interval, 0.5 * r.sample_interval);
  } else {
    r.departures_per_feed = r.avalanches_per_feed = std::nan("");
  }
  for (double g : options.gap_scan) {
    const AvalancheStatistics a = detect_avalanches(t, q, outflow_rule(g, options), on);
    const auto sizes = sizes_of(a, t, q);
    double total = 0;
    for (double s : sizes) total += s;
    r.scan.push_back({g, a.events.size(), a.T_a.mean, a.T_c.mean, a.ratio, a.ratio_block_stderr,
                      sizes.empty() ? std::nan("") : total / static_cast<double>(sizes.size())});
  }
  return r;
}

} // namespace sandpile
