// Writes a synthetic paper-length run in the engines' time-series format, for the analysis
// benchmark: <prefix>.top.txt (time x_top y_top n_pile, every 1 t.u.) and <prefix>.energy.txt
// (time K_l K_r, every 0.1 t.u.).
//
// Model: a binary mode s(t) = +-1 switching after Pareto-distributed waiting times
// (p(tau) ~ tau^-2 for tau >= 20); in mode -1 avalanches run on the left (K_l > K_r), in mode +1
// on the right; K_l, K_r are exponential noise with a mode-dependent mean. x_top relaxes
// towards the side opposite the avalanches plus a small random walk component.
//
// Usage: make_synthetic_run PREFIX [top_samples=100000] [energy_samples=1000000] [seed=1]
#include <sandpile/series.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

int main(int argc, char **argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PREFIX [top_samples] [energy_samples] [seed]\n", argv[0]);
    return 2;
  }
  const std::string prefix = argv[1];
  const std::size_t n_top = argc > 2 ? std::stoul(argv[2]) : 100000;
  const std::size_t n_energy = argc > 3 ? std::stoul(argv[3]) : 1000000;
  const unsigned long seed = argc > 4 ? std::stoul(argv[4]) : 1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::exponential_distribution<double> expo(1.0);
  std::normal_distribution<double> normal(0.0, 1.0);

  const double dt_e = 0.1;
  const std::size_t per_top = 10; // energy samples per top sample
  const std::size_t n = std::max(n_energy, n_top * per_top);
  std::vector<int> mode(n);
  int s = 1;
  double next_switch = 20.0 / (1.0 - uniform(rng));
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt_e;
    while (t >= next_switch) {
      s = -s;
      next_switch += 20.0 / (1.0 - uniform(rng)); // Pareto: p(tau) ~ tau^-2 (D = -2), tau >= 20
    }
    mode[i] = s;
  }
  sandpile::Series energy;
  energy.names = {"time", "K_l", "K_r"};
  energy.columns.assign(3, {});
  for (auto &c : energy.columns) c.reserve(n_energy);
  for (std::size_t i = 0; i < n_energy; ++i) {
    const double active = 1.0, quiet = 0.05;
    energy.columns[0].push_back(static_cast<double>(i) * dt_e);
    energy.columns[1].push_back((mode[i] < 0 ? active : quiet) * expo(rng));
    energy.columns[2].push_back((mode[i] > 0 ? active : quiet) * expo(rng));
  }
  sandpile::Series top;
  top.names = {"time", "x_top", "y_top", "n_pile"};
  top.columns.assign(4, {});
  double x = 0, walk = 0;
  for (std::size_t k = 0; k < n_top; ++k) {
    const int m = mode[k * per_top];
    x += 0.05 * (-2.0 * m - x) + 0.3 * normal(rng); // drifts opposite to the avalanche side
    walk = 0.999 * walk + 0.05 * normal(rng);
    top.columns[0].push_back(static_cast<double>(k));
    top.columns[1].push_back(x + walk);
    top.columns[2].push_back(30.0 + 0.2 * normal(rng));
    top.columns[3].push_back(1500.0 + std::round(10.0 * normal(rng)));
  }
  const std::vector<std::pair<std::string, std::string>> params = {{"engine", "synthetic"},
                                                                   {"T", "2"},
                                                                   {"H", "20"},
                                                                   {"seed", std::to_string(seed)},
                                                                   {"dt", "0.001"},
                                                                   {"contact_law", "none"},
                                                                   {"version", "bench"}};
  top.parameters = params;
  energy.parameters = params;
  sandpile::write_series_text(prefix + ".top.txt", top);
  sandpile::write_series_text(prefix + ".energy.txt", energy);
  std::printf("wrote %s.top.txt (%zu rows) and %s.energy.txt (%zu rows)\n", prefix.c_str(), n_top,
              prefix.c_str(), n_energy);
  return 0;
}
