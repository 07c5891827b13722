// Writes a LAMMPS `dump custom` text file of a synthetic pile for the dump-parser benchmark:
// the 80 floor discs (type 1) and `mobile` discs (types 2..11) heaped on them, `snapshots`
// snapshots, columns "id type x y z vx vy vz omegaz radius mass" formatted like LAMMPS
// (%g-style numbers with 6-8 significant digits).
//
// Usage: make_synthetic_dump FILE [snapshots=200] [mobile=2000] [seed=1]
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

int main(int argc, char **argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [snapshots] [mobile] [seed]\n", argv[0]);
    return 2;
  }
  const int snapshots = argc > 2 ? std::stoi(argv[2]) : 200;
  const int mobile = argc > 3 ? std::stoi(argv[3]) : 2000;
  std::mt19937_64 rng(argc > 4 ? std::stoul(argv[4]) : 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> cls(0, 9);
  std::FILE *f = std::fopen(argv[1], "w");
  if (!f) {
    std::perror(argv[1]);
    return 1;
  }
  const int n = 80 + mobile;
  for (int s = 0; s < snapshots; ++s) {
    std::fprintf(f, "ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n", s * 100, n);
    std::fprintf(f, "ITEM: BOX BOUNDS pp fm pp\n-60 60\n-5 120\n-0.5 0.5\n");
    std::fprintf(f, "ITEM: ATOMS id type x y z vx vy vz omegaz radius mass\n");
    for (int i = 0; i < 80; ++i) std::fprintf(f, "%d 1 %g 0 0 0 0 0 0 0.5 1\n", i + 1, -39.5 + i);
    // A triangular heap: rows of touching discs, slightly jittered.
    int placed = 0;
    for (int row = 0; placed < mobile; ++row) {
      const int width = std::max(1, 70 - 2 * row);
      for (int k = 0; k < width && placed < mobile; ++k, ++placed) {
        const int c = cls(rng);
        const double d = 0.81 + 0.02 * c;
        std::fprintf(f, "%d %d %.8g %.8g 0 %.6g %.6g 0 %.6g %.6g %.6g\n", 81 + placed, 2 + c,
                     -0.5 * (width - 1) * 0.9 + 0.9 * k + 0.01 * u(rng), 0.85 + 0.8 * row,
                     0.01 * u(rng), 0.01 * u(rng), 0.1 * u(rng), 0.5 * d, d * d);
      }
    }
  }
  std::fclose(f);
  return 0;
}
