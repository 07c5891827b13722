// The synthetic runs and checks the command-line tests share.
#include "cli_runs.hpp"

#include <cstdio>
#include <random>

namespace sandpile::test::cli {

// A small run: switching modes with Pareto waiting times (D = -2, tau >= 30), K_l / K_r
// exponential noise whose mean depends on the mode, x_top drifting opposite to the active side.
void write_run(const std::string &prefix, double T, std::uint64_t seed, std::size_t n_top)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::exponential_distribution<double> e(1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n_energy = 10 * n_top;
  std::vector<int> mode(n_energy);
  int s = 1;
  double next = 30.0 / (1.0 - u(rng));
  for (std::size_t i = 0; i < n_energy; ++i) {
    while (0.1 * static_cast<double>(i) >= next) {
      s = -s;
      next += 30.0 / (1.0 - u(rng));
    }
    mode[i] = s;
  }
  Series energy, top;
  energy.names = {"time", "K_l", "K_r"};
  energy.columns.assign(3, {});
  for (std::size_t i = 0; i < n_energy; ++i) {
    energy.columns[0].push_back(0.1 * static_cast<double>(i));
    energy.columns[1].push_back((mode[i] < 0 ? 1.0 : 0.05) * e(rng));
    energy.columns[2].push_back((mode[i] > 0 ? 1.0 : 0.05) * e(rng));
  }
  top.names = {"time", "x_top", "y_top", "n_pile"};
  top.columns.assign(4, {});
  double x = 0;
  for (std::size_t k = 0; k < n_top; ++k) {
    x += 0.05 * (-2.0 * mode[10 * k] - x) + 0.3 * g(rng);
    top.columns[0].push_back(static_cast<double>(k));
    top.columns[1].push_back(x);
    top.columns[2].push_back(30.0);
    top.columns[3].push_back(1000.0);
  }
  char t[32];
  std::snprintf(t, sizeof t, "%g", T);
  top.parameters = {{"engine", "test"}, {"T", t}, {"H", "20"}, {"seed", std::to_string(seed)}};
  energy.parameters = top.parameters;
  write_series_text(prefix + ".top.txt", top);
  write_series_text(prefix + ".energy.txt", energy);
}

bool is_png(const std::string &path)
{
  const std::string head = slurp_file(path).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

void expect_contains(const std::string &text, const std::vector<std::string> &fragments)
{
  for (const auto &f : fragments)
    EXPECT_NE(text.find(f), std::string::npos) << "'" << text << "' lacks '" << f << "'";
}

// Nothing that looks like finished output: no summary, no series, no hidden temporaries.
void expect_no_output(const std::string &out_dir)
{
  if (!fs::exists(out_dir)) return;
  for (const auto &e : fs::directory_iterator(out_dir))
    ADD_FAILURE() << "left behind: " << e.path();
}

// The series with its first `rows` rows removed (same values, same times).
Series without_first_rows(Series s, std::size_t rows)
{
  for (auto &c : s.columns) c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(rows));
  return s;
}

// A run recorded with its transient: `transient` time units in which x_top climbs steeply and
// K_l dominates (K = -1 throughout), then the steady run of write_run. Times continue
// uniformly (top every 1, energy every 0.1 time units from 0).
void write_run_with_transient(const std::string &prefix, double transient, std::uint64_t seed,
                              std::size_t n_top)
{
  write_run(prefix + ".steady", 2.0, seed, n_top);
  const Series top = sandpile::read_series(prefix + ".steady.top.txt");
  const Series energy = sandpile::read_series(prefix + ".steady.energy.txt");
  const auto n_top_transient = static_cast<std::size_t>(transient);
  const std::size_t n_energy_transient = 10 * n_top_transient;
  Series t = top, e = energy;
  for (auto &c : t.columns) c.clear();
  for (auto &c : e.columns) c.clear();
  for (std::size_t i = 0; i < n_top_transient + top.rows(); ++i) {
    const bool steady = i >= n_top_transient;
    t.columns[0].push_back(static_cast<double>(i));
    for (std::size_t c = 1; c < t.columns.size(); ++c)
      t.columns[c].push_back(steady ? top.columns[c][i - n_top_transient]
                                    : (c == 1 ? 100.0 + 0.5 * static_cast<double>(i) : 10.0));
  }
  for (std::size_t i = 0; i < n_energy_transient + energy.rows(); ++i) {
    const bool steady = i >= n_energy_transient;
    e.columns[0].push_back(0.1 * static_cast<double>(i));
    e.columns[1].push_back(steady ? energy.columns[1][i - n_energy_transient] : 5.0);
    e.columns[2].push_back(steady ? energy.columns[2][i - n_energy_transient] : 0.01);
  }
  write_series_text(prefix + ".top.txt", t);
  write_series_text(prefix + ".energy.txt", e);
}

} // namespace sandpile::test::cli
