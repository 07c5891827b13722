// series-rows FILE: reads a series file (text or HDF5) with an installed libsandpile and
// prints its rows, the last row's n_pile and the pile size that measure_pile finds for two
// discs resting on one floor disc (2).
#include <sandpile/pile.hpp>
#include <sandpile/series.hpp>

#include <cstdio>
#include <exception>
#include <vector>

int main(int argc, char **argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "usage: series-rows FILE\n");
    return 2;
  }
  try {
    const sandpile::Series s = sandpile::read_series(argv[1]);
    const std::vector<double> &n_pile = s.column("n_pile");
    sandpile::DiscState discs;
    discs.x = {0.0, -0.5, 0.5};
    discs.y = {0.0, 0.8, 0.8};
    discs.vx = discs.vy = discs.omega = {0.0, 0.0, 0.0};
    discs.radius = {0.5, 0.5, 0.5};
    discs.mass = {1.0, 1.0, 1.0};
    discs.fixed = {1, 0, 0};
    const sandpile::PileObservables pile = sandpile::measure_pile(discs);
    std::printf("rows %zu\nlast_n_pile %.0f\ntwo_disc_pile %ld\n", s.rows(), n_pile.back(),
                pile.n_pile);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "series-rows: %s\n", e.what());
    return 1;
  }
  return 0;
}
