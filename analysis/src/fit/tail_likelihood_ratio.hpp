// Is the tail x >= x_min better described by the fitted power law or by an alternative?
// Likelihood-ratio tests of Clauset, Shalizi and Newman, SIAM Rev. 51, 661 (2009), section 5,
// with Vuong's normalisation (Econometrica 57, 307 (1989)). Both alternatives are continuous
// distributions truncated at the same x_min and fitted by maximum likelihood to the same tail:
//
//   exponential  p(x) = lambda exp(-lambda (x - x_min)),  lambda = 1 / mean(x - x_min);
//   log-normal   p(x) = phi((ln x - mu) / sigma) / (x sigma Q((ln x_min - mu) / sigma)),
//                Q = 1 - Phi, the normal distribution of ln x truncated at ln x_min.
//
// Log-normal MLE. With u = ln(x / x_min) >= 0 the tail is a normal of u truncated at 0, an
// exponential family in (u, u^2) with natural parameters beta = xi / sigma, gamma = 1 / sigma^2
// (xi = (ln x_min - mu) / sigma the standardised truncation point): p(x) dx =
// exp(-beta u - gamma u^2 / 2) / Z du with ln Z = -ln(gamma) / 2 + ln M(xi), M = Q / phi the
// Mills ratio. Its log-likelihood is concave in (beta, gamma), so the maximum, if it exists, is
// the one solution of the moment equations E[u] = mean(u), Var[u] = var(u). Their ratio depends
// on xi alone, g(xi) = Var[u] / E[u]^2 = (1 - h delta) / delta^2 (h = 1/M, delta = h - xi),
// rising from 0 (xi -> -inf) to 1 (xi -> +inf); xi is found by bisection on
// g(xi) = var(u) / mean(u)^2, then sigma = mean(u) / delta, mu = ln x_min - xi sigma. For
// xi >= 5 the continued fraction M = 1/(xi + t), t = 1/(xi + w), w = 2/(xi + 3/(xi + ...))
// gives delta = t and g = w (xi + w) - 1 without cancellation. If var(u) >= mean(u)^2 there is
// no maximum at finite (mu, sigma): the likelihood grows towards gamma -> 0, the limit in which
// the truncated log-normal becomes the power law with 1 + 1 / mean(u) = a_hat. The supremum is
// then the power law's own likelihood: R = 0, p = 1 (the power law is a limit of the log-normal
// family, so it can never be significantly better than the log-normal; R <= 0 always).
//
// Vuong's test: l_i = ln p_PL(x_i) - ln p_alt(x_i), R = sum l_i / (sqrt(n) s) with
// s^2 = (1/n) sum (l_i - mean l)^2 (R > 0 favours the power law), two-sided
// p = erfc(|R| / sqrt(2)): the probability of a |R| this large if both fit equally well.
#pragma once

#include "fit/power_law_mle.hpp"

#include <cstddef>
#include <vector>

namespace sandpile {

struct ExponentialTail {
  double rate = 0; // lambda
};

struct LogNormalTail {
  double mu = 0, sigma = 0;     // of ln x (NaN in the power-law limit)
  bool power_law_limit = false; // no finite maximum: the supremum is the power law
};

struct VuongTest {
  double log_likelihood_ratio = 0; // sum_i l_i (power law minus alternative)
  double R = 0;                    // normalised: sum l_i / (sqrt(n) s)
  double p_value = 1;              // two-sided
};

struct TailLikelihoodRatios {
  std::size_t n_tail = 0;
  ExponentialTail exponential;
  LogNormalTail lognormal;
  VuongTest vs_exponential, vs_lognormal;
};

// Maximum-likelihood fits to `tail` (all values >= x_min > 0, at least 2 distinct); throw
// std::invalid_argument otherwise.
ExponentialTail fit_exponential_tail(const std::vector<double> &tail, double x_min);
LogNormalTail fit_lognormal_tail(const std::vector<double> &tail, double x_min);

// Log densities at x >= x_min.
double power_law_log_density(double x, double exponent, double x_min);
double exponential_log_density(double x, const ExponentialTail &e, double x_min);
double lognormal_log_density(double x, const LogNormalTail &l, double x_min);

// ln(Q(z) / phi(z)), accurate for every finite z (continued fraction for z >= 5).
double log_mills_ratio(double z);

// Vuong's statistic of per-value log-likelihood ratios; throws if fewer than 2 values.
VuongTest vuong_test(const std::vector<double> &log_ratios);

// Both tests on the tail x >= fit.x_min of `values` (the data of `fit`).
TailLikelihoodRatios power_law_likelihood_ratios(const std::vector<double> &values,
                                                 const PowerLawMle &fit);

} // namespace sandpile
