// Likelihood-ratio tests of a power-law tail against exponential and log-normal tails.
#include "fit/tail_likelihood_ratio.hpp"

#include <sandpile/number.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {

constexpr double continued_fraction_from = 5.0; // z >= this: Mills ratio by continued fraction
constexpr int continued_fraction_terms = 100;   // converged to rounding for z >= 5

// w = 2/(z + 3/(z + 4/(z + ...))), the continued fraction of the Mills ratio below its first
// level: M(z) = 1/(z + t), t = 1/(z + w).
double mills_tail_fraction(double z)
{
  double w = 0;
  for (int k = continued_fraction_terms; k >= 2; --k) w = k / (z + w);
  return w;
}

// The truncated normal of u >= 0 with standardised truncation point xi: delta = E[u] / sigma
// and g = Var[u] / E[u]^2 (see the header).
void truncated_normal_moments(double xi, double &delta, double &g)
{
  if (xi >= continued_fraction_from) {
    const double w = mills_tail_fraction(xi);
    const double t = 1.0 / (xi + w);
    delta = t;
    g = w * (xi + w) - 1.0;
  } else {
    const double h = std::exp(-log_mills_ratio(xi)); // phi / Q
    delta = h - xi;
    g = (1.0 - h * delta) / (delta * delta);
  }
}

void check_tail(const std::vector<double> &tail, double x_min, const char *what)
{
  if (!(x_min > 0) || !std::isfinite(x_min))
    throw std::invalid_argument(std::string(what) + ": x_min must be > 0, got " +
                                format_number(x_min));
  if (tail.size() < 2)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(tail.size()) +
                                " value(s) in the tail, at least 2 are needed");
  for (const double x : tail)
    if (!(x >= x_min) || !std::isfinite(x))
      throw std::invalid_argument(std::string(what) + ": value " + format_number(x) +
                                  " is not in the tail x >= " + format_number(x_min));
}

} // namespace

double log_mills_ratio(double z)
{
  if (z >= continued_fraction_from) return -std::log(z + 1.0 / (z + mills_tail_fraction(z)));
  // ln Q - ln phi; no cancellation worth the name for z < 5 (z^2/2 < 12.5).
  return std::log(0.5 * std::erfc(z / std::sqrt(2.0))) + 0.5 * z * z +
         0.5 * std::log(2.0 * std::acos(-1.0));
}

ExponentialTail fit_exponential_tail(const std::vector<double> &tail, double x_min)
{
  check_tail(tail, x_min, "exponential tail");
  double sum = 0;
  for (const double x : tail) sum += x - x_min;
  if (!(sum > 0)) throw std::invalid_argument("exponential tail: every value equals x_min");
  return ExponentialTail{static_cast<double>(tail.size()) / sum};
}

LogNormalTail fit_lognormal_tail(const std::vector<double> &tail, double x_min)
{
  check_tail(tail, x_min, "log-normal tail");
  const double n = static_cast<double>(tail.size());
  const double log_x_min = std::log(x_min);
  double mean = 0;
  for (const double x : tail) mean += std::log(x) - log_x_min;
  mean /= n;
  double var = 0;
  for (const double x : tail) var += std::pow(std::log(x) - log_x_min - mean, 2);
  var /= n;
  if (!(mean > 0) || !(var > 0))
    throw std::invalid_argument("log-normal tail: fewer than 2 distinct values");
  LogNormalTail l;
  const double r = var / (mean * mean);
  if (r >= 1.0) {
    l.mu = l.sigma = std::numeric_limits<double>::quiet_NaN();
    l.power_law_limit = true;
    return l;
  }
  // Bracket g(xi) = r: g rises from 0 to 1, g(0) = pi/2 - 1.
  double delta = 0, g = 0, lo = -1.0, hi = 1.0;
  for (truncated_normal_moments(lo, delta, g); g > r; truncated_normal_moments(lo, delta, g)) {
    lo *= 2;
    if (lo < -1e150) throw std::invalid_argument("log-normal tail: no bracket (var(ln x) ~ 0)");
  }
  for (truncated_normal_moments(hi, delta, g); g < r; truncated_normal_moments(hi, delta, g)) {
    hi *= 2;
    if (hi > 1e12) {
      // 1 - r below ~1e-24: numerically the power-law limit.
      l.mu = l.sigma = std::numeric_limits<double>::quiet_NaN();
      l.power_law_limit = true;
      return l;
    }
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    truncated_normal_moments(mid, delta, g);
    (g < r ? lo : hi) = mid;
  }
  const double xi = 0.5 * (lo + hi);
  truncated_normal_moments(xi, delta, g);
  l.sigma = mean / delta;
  l.mu = log_x_min - xi * l.sigma;
  return l;
}

double power_law_log_density(double x, double exponent, double x_min)
{
  return std::log(exponent - 1.0) - std::log(x_min) - exponent * std::log(x / x_min);
}

double exponential_log_density(double x, const ExponentialTail &e, double x_min)
{
  return std::log(e.rate) - e.rate * (x - x_min);
}

double lognormal_log_density(double x, const LogNormalTail &l, double x_min)
{
  if (l.power_law_limit)
    throw std::invalid_argument("log-normal tail in the power-law limit has no finite density");
  // ln p = -ln x - ln(sigma sqrt(2 pi)) - (ln x - mu)^2 / (2 sigma^2) - ln Q(xi). With
  // u = ln(x/x_min), ln x - mu = u + xi sigma and ln Q = ln M - xi^2/2 - ln sqrt(2 pi): the
  // xi^2/2 terms and the sqrt(2 pi) cancel analytically, which keeps large xi accurate.
  const double xi = (std::log(x_min) - l.mu) / l.sigma;
  const double u = std::log(x / x_min);
  return -std::log(x) - std::log(l.sigma) - 0.5 * (u / l.sigma) * (u / l.sigma) - xi * u / l.sigma -
         log_mills_ratio(xi);
}

VuongTest vuong_test(const std::vector<double> &log_ratios)
{
  if (log_ratios.size() < 2) throw std::invalid_argument("Vuong test: fewer than 2 values");
  const double n = static_cast<double>(log_ratios.size());
  double sum = 0;
  for (const double l : log_ratios) sum += l;
  const double mean = sum / n;
  double var = 0;
  for (const double l : log_ratios) var += (l - mean) * (l - mean);
  var /= n;
  VuongTest t;
  t.log_likelihood_ratio = sum;
  if (var > 0) {
    t.R = sum / std::sqrt(n * var);
    t.p_value = std::erfc(std::abs(t.R) / std::sqrt(2.0));
  } else if (sum != 0) { // every value favours the same model equally
    t.R = std::copysign(std::numeric_limits<double>::infinity(), sum);
    t.p_value = 0;
  } // else identical models: R = 0, p = 1
  return t;
}

TailLikelihoodRatios power_law_likelihood_ratios(const std::vector<double> &values,
                                                 const PowerLawMle &fit)
{
  std::vector<double> tail;
  for (const double v : values)
    if (v >= fit.x_min) tail.push_back(v);
  if (tail.size() != fit.n_tail)
    throw std::invalid_argument("likelihood ratio: " + std::to_string(tail.size()) +
                                " values >= x_min, the fit has " + std::to_string(fit.n_tail));
  TailLikelihoodRatios out;
  out.n_tail = tail.size();
  out.exponential = fit_exponential_tail(tail, fit.x_min);
  out.lognormal = fit_lognormal_tail(tail, fit.x_min);
  std::vector<double> vs_exp(tail.size()), vs_ln(tail.size());
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const double pl = power_law_log_density(tail[i], fit.exponent, fit.x_min);
    vs_exp[i] = pl - exponential_log_density(tail[i], out.exponential, fit.x_min);
    vs_ln[i] = out.lognormal.power_law_limit
                   ? 0.0
                   : pl - lognormal_log_density(tail[i], out.lognormal, fit.x_min);
  }
  out.vs_exponential = vuong_test(vs_exp);
  out.vs_lognormal = vuong_test(vs_ln);
  return out;
}

} // namespace sandpile
