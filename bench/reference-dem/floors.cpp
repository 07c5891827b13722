// What the hardware allows for the three hot loops of a step of sandpile-dem, on arrays of the
// sizes of a 1100-disc pile (n discs, np listed pairs sorted by their first disc, random
// partners): each loop does only the part of the real loop's work that cannot be avoided.
//   sqrt+div   one square root and one division per pair (the geometry's 1/|x_i - x_j|),
//              vectorised like the pair loop
//   stream     the pair loop's contiguous traffic: 10 per-pair doubles read, 7 written
//   scatter    the accumulation: 3 partner read-modify-writes per pair, run sums of the first
//              disc in registers (the real loop's structure, nothing else)
// Prints ns per pair (median of REPS timings of 200 passes) for comparison with the profile of
// the real loops (docs/reference-dem.md, "Performance").
//   sandpile-dem-floors [n] [np] [reps]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

template <class F> double ns_per_pair(F &&pass, std::size_t np, int reps)
{
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 200; ++k) pass();
    const auto t1 = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / (200.0 * np));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1180;
  const std::size_t np = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 3000;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 15;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  // pairs sorted by first, about np / n per first disc, partners anywhere
  std::vector<std::uint32_t> first(np), second(np);
  for (std::size_t p = 0; p < np; ++p) {
    first[p] = static_cast<std::uint32_t>(p * n / np);
    second[p] = static_cast<std::uint32_t>(rng() % n);
  }
  std::vector<std::vector<double>> in(10, std::vector<double>(np)), out(7, std::vector<double>(np));
  for (auto &v : in)
    for (double &x : v) x = u(rng);
  std::vector<double> fx(n), fy(n), tq(n);
  volatile double sink = 0.0;

  const double sqrt_div = ns_per_pair(
      [&] {
        const double *a = in[0].data(), *b = in[1].data();
        double *o = out[0].data();
#pragma omp simd
        for (std::size_t p = 0; p < np; ++p) {
          const double rsq = a[p] * a[p] + b[p] * b[p];
          o[p] = 1.0 / std::sqrt(rsq);
        }
        sink = sink + o[np / 2];
      },
      np, reps);
  const double stream = ns_per_pair(
      [&] {
        const double *i0 = in[0].data(), *i1 = in[1].data(), *i2 = in[2].data(), *i3 = in[3].data(),
                     *i4 = in[4].data(), *i5 = in[5].data(), *i6 = in[6].data(), *i7 = in[7].data(),
                     *i8 = in[8].data(), *i9 = in[9].data();
        double *o0 = out[0].data(), *o1 = out[1].data(), *o2 = out[2].data(), *o3 = out[3].data(),
               *o4 = out[4].data(), *o5 = out[5].data(), *o6 = out[6].data();
#pragma omp simd
        for (std::size_t p = 0; p < np; ++p) {
          const double s = i0[p] + i1[p] + i2[p] + i3[p] + i4[p] + i5[p] + i6[p] + i7[p] + i8[p];
          o0[p] = s;
          o1[p] = s * i9[p];
          o2[p] = s - i9[p];
          o3[p] = i9[p];
          o4[p] = s * 2.0;
          o5[p] = s * 3.0;
          o6[p] = s * 4.0;
        }
        sink = sink + o0[np / 2];
      },
      np, reps);
  const double scatter = ns_per_pair(
      [&] {
        const double *a = in[0].data(), *b = in[1].data(), *c = in[2].data(), *e = in[3].data();
        std::size_t p = 0;
        while (p < np) {
          const std::uint32_t i = first[p];
          double sx = 0.0, sy = 0.0, st = 0.0;
          for (; p < np && first[p] == i; ++p) {
            const std::uint32_t j = second[p];
            sx += a[p];
            sy += b[p];
            st += c[p];
            fx[j] -= a[p];
            fy[j] -= b[p];
            tq[j] += e[p];
          }
          fx[i] += sx;
          fy[i] += sy;
          tq[i] += st;
        }
        sink = sink + fx[n / 2];
      },
      np, reps);
  std::printf("hardware floors, %zu discs, %zu pairs (ns per pair, median of %d):\n", n, np, reps);
  std::printf("  sqrt+div  %.3f\n  stream    %.3f\n  scatter   %.3f\n", sqrt_div, stream, scatter);
  return sink > 0.0 ? 0 : 1;
}
