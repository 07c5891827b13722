// Each phase of a step of sandpile-dem alone, on a saved pile, and the floor this CPU puts under
// each: Google Benchmark times the phases (CPU time, the pair list and the discs as a short run
// from the pile leaves them); before that, main() measures the CPU's own limits in thread CPU
// time (load and store bandwidth from L1 and L2, square-root/division throughput, the clock) and
// prints, per pass, the bytes it moves and the flops it does per pair (per disc for the
// integrator) against them, and how much of the list a run evaluates (print_evaluated_share).
//
//   sandpile-dem-passes PILE.ckpt [--benchmark_repetitions=5 ...]
//
// The bytes and flops are counted from the loops (contact/force_loop.cpp,
// contact/pair_differences.cpp, integrate/adams_bashforth.hpp): per-pair arrays are streams
// (through L2: the pair arrays of a 1100-disc pile are about 400 KB), per-disc arrays are read at
// random (gathers and scatters, from L1 or L2 as the pile's size allows).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <time.h>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "contact/force_loop.hpp"
#include "contact/pair_differences.hpp"
#include "engine/simulation.hpp"
#include "integrate/adams_bashforth.hpp"
#include "integrate/velocity_verlet.hpp"

using namespace sandpile::dem;

namespace {

// ---------------------------------------------------------------------------------------------
// The pile: a short run from the saved pile (no feed), then copies of its discs and list.

struct BenchPile {
  Parameters params;
  Discs discs;
  VerletList list;
  std::size_t pairs = 0, discs_n = 0;
};

BenchPile load_pile(const std::string &path, Mode mode)
{
  BenchPile b;
  b.params.mode = mode;
  b.params.initial = path;
  b.params.feed_interval = 0.0;
  b.params.duration = 0.2; // 200 steps: the list built, the history as in a run
  b.params.progress = 0;
  Simulation sim(b.params);
  sim.run();
  b.discs = sim.discs();
  b.list = sim.pairs();
  b.pairs = b.list.pairs();
  b.discs_n = b.discs.size();
  // subnormal numbers cost a microcode assist per vector operation that meets one
  const auto subnormals = [](const auto &v) {
    return std::count_if(v.begin(), v.end(),
                         [](double x) { return std::fpclassify(x) == FP_SUBNORMAL; });
  };
  const Discs &d = b.discs;
  std::printf("%s mode pile: subnormal values in fx %ld, fy %ld, torque %ld, vx %ld, vy %ld, "
              "omega %ld, ax_prev %ld, ay_prev %ld, alpha_prev %ld; pair history u_t %ld\n",
              mode == Mode::paper ? "paper" : "lammps", subnormals(d.fx), subnormals(d.fy),
              subnormals(d.torque), subnormals(d.vx), subnormals(d.vy), subnormals(d.omega),
              subnormals(d.ax_prev), subnormals(d.ay_prev), subnormals(d.alpha_prev),
              subnormals(b.list.h0()));
  // where the arrays lie modulo 4 KiB (model/staggered_array.hpp): the list's per-pair arrays
  // on lanes of their own (copies keep them); the discs' arrays are this benchmark's copies,
  // placed by malloc, not staggered as Discs::reserve staggers a run's: one reason a pass
  // alone can take another time than in a run
  const auto at = [](const void *q) { return reinterpret_cast<std::uintptr_t>(q) % 4096; };
  const VerletList &l = b.list;
  std::printf("%s mode pile: offsets modulo 4096 of the pair arrays first %zu, second %zu, "
              "reduced_mass %zu, radius_i %zu, radius_j %zu, h0 %zu, h1 %zu, touching %zu; of the "
              "copied disc arrays x %zu, y %zu, vx %zu, vy %zu, fx %zu, fy %zu, torque %zu\n",
              mode == Mode::paper ? "paper" : "lammps", at(l.first().data()), at(l.second().data()),
              at(l.reduced_mass().data()), at(l.radius_i().data()), at(l.radius_j().data()),
              at(l.h0().data()), at(l.h1().data()), at(l.touching().data()), at(d.x.data()),
              at(d.y.data()), at(d.vx.data()), at(d.vy.data()), at(d.fx.data()), at(d.fy.data()),
              at(d.torque.data()));
  return b;
}

// How much of the list the law and the accumulation run over in a run (feeding at T = 2, H = 20,
// 20,000 steps from the pile, sampled every 50 steps): the share of the listed pairs that touch,
// and the share of the blocks of pair_block_size pairs that are evaluated (a pair of the block
// touches now or touched at the last evaluation; the list puts the pairs touching at its build
// first, so the blocks of the others are mostly skipped).
void print_evaluated_share(const std::string &path, Mode mode)
{
  Parameters p;
  p.mode = mode;
  p.initial = path;
  p.feed_interval = 2.0;
  p.drop_height = 20.0;
  p.duration = 20.0;
  p.progress = 0;
  Simulation sim(p);
  double pairs = 0.0, touching = 0.0, blocks = 0.0, live = 0.0;
  long samples = 0;
  for (long s = 0; s < 20000; ++s) {
    sim.step();
    if (s % 50 != 49) continue;
    for (unsigned char b : sim.forces().block_live()) live += b;
    blocks += static_cast<double>(sim.forces().block_live().size());
    for (std::uint64_t t : sim.pairs().touching()) touching += static_cast<double>(t);
    pairs += static_cast<double>(sim.pairs().pairs());
    ++samples;
  }
  std::printf("%s mode, 20,000 steps feeding at T = 2: listed pairs %.0f, touching %.1f %%, blocks "
              "of %zu evaluated %.1f %% (mean of %ld samples; %ld list builds)\n",
              mode == Mode::paper ? "paper" : "lammps", pairs / samples, 100.0 * touching / pairs,
              pair_block_size, 100.0 * live / blocks, samples, sim.pairs().builds());
}

std::string pile_path;
BenchPile &pile(Mode mode)
{
  static BenchPile paper = load_pile(pile_path, Mode::paper);
  static BenchPile lammps = load_pile(pile_path, Mode::lammps);
  return mode == Mode::paper ? paper : lammps;
}

void per_pair(benchmark::State &state, const BenchPile &b)
{
  state.counters["pairs"] = static_cast<double>(b.pairs);
  state.counters["per_pair"] = benchmark::Counter(static_cast<double>(b.pairs),
                                                  benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

// ---------------------------------------------------------------------------------------------
// The phases.

void BM_differences(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  PairDifferences out;
  for (auto _ : state) {
    pair_differences(b.discs, b.list, out);
    benchmark::DoNotOptimize(out.dx.data());
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_prepare(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  VerletList list = b.list;
  ForceLoop f;
  for (auto _ : state) {
    f.prepare(b.discs, list);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_paper_contact_law(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  VerletList list = b.list;
  ForceLoop f;
  const PaperContactLaw law = PaperContactLaw::from(b.params);
  f.prepare(d, list);
  for (auto _ : state) {
    f.paper_pass(d, list, law, b.params.dt);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_lammps_contact_law(benchmark::State &state)
{
  BenchPile &b = pile(Mode::lammps);
  Discs d = b.discs;
  VerletList list = b.list;
  ForceLoop f;
  const LammpsContactLaw law = LammpsContactLaw::from(b.params);
  f.prepare(d, list);
  for (auto _ : state) {
    f.lammps_pass(d, list, law, b.params.dt, LammpsEvaluation::step);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_accumulate(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  VerletList list = b.list;
  ForceLoop f;
  f.paper_forces(d, list, PaperContactLaw::from(b.params), b.params.dt);
  for (auto _ : state) {
    f.accumulate(d, list);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

// what accumulate() zeroes each step: fx, fy, torque of every disc (memset)
void BM_zero_forces(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  for (auto _ : state) {
    std::fill(d.fx.begin(), d.fx.end(), 0.0);
    std::fill(d.fy.begin(), d.fy.end(), 0.0);
    std::fill(d.torque.begin(), d.torque.end(), 0.0);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_paper_forces(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  VerletList list = b.list;
  ForceLoop f;
  const PaperContactLaw law = PaperContactLaw::from(b.params);
  for (auto _ : state) {
    f.paper_forces(d, list, law, b.params.dt);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_lammps_forces(benchmark::State &state)
{
  BenchPile &b = pile(Mode::lammps);
  Discs d = b.discs;
  VerletList list = b.list;
  ForceLoop f;
  const LammpsContactLaw law = LammpsContactLaw::from(b.params);
  for (auto _ : state) {
    f.lammps_forces(d, list, law, b.params.dt, LammpsEvaluation::step);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void per_disc(benchmark::State &state, const BenchPile &b)
{
  state.counters["discs"] = static_cast<double>(b.discs_n);
  state.counters["per_disc"] = benchmark::Counter(static_cast<double>(b.discs_n),
                                                  benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

// The integrators move the copies' discs on every iteration (the forces stay): the timing does
// not depend on the positions.
void BM_ab2_step(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  for (auto _ : state) {
    ab2_step(d, b.params.dt, 0.0, -1.0);
    benchmark::ClobberMemory();
  }
  per_disc(state, b);
}

// The same on discs laid out as a run has them: every array with room for 4096 discs (Simulation
// reserves that much), so that the 15 arrays start at the same offset modulo 4 KiB.
void BM_ab2_step_run_layout(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  d.reserve(4096);
  for (auto _ : state) {
    ab2_step(d, b.params.dt, 0.0, -1.0);
    benchmark::ClobberMemory();
  }
  per_disc(state, b);
}

// The force evaluation followed by the AB2 step, as in a step (less BM_paper_forces: the AB2
// step on forces just scattered)
void BM_paper_forces_then_ab2(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Discs d = b.discs;
  if (state.range(0) != 0) d.reserve(4096); // the layout of a run (see BM_ab2_step_run_layout)
  VerletList list = b.list;
  ForceLoop f;
  const PaperContactLaw law = PaperContactLaw::from(b.params);
  for (auto _ : state) {
    f.paper_forces(d, list, law, b.params.dt);
    ab2_step(d, b.params.dt, 0.0, -1.0);
    benchmark::ClobberMemory();
  }
  per_pair(state, b);
}

void BM_verlet(benchmark::State &state)
{
  BenchPile &b = pile(Mode::lammps);
  Discs d = b.discs;
  for (auto _ : state) {
    verlet_initial(d, b.params.dt, 0.0, -1.0);
    verlet_final(d, b.params.dt, 0.0, -1.0);
    benchmark::ClobberMemory();
  }
  per_disc(state, b);
}

void BM_list_check(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  for (auto _ : state) benchmark::DoNotOptimize(b.list.needs_rebuild(b.discs));
  per_disc(state, b);
}

void BM_list_build(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  VerletList list = b.list;
  for (auto _ : state) {
    list.build(b.discs);
    benchmark::ClobberMemory();
  }
  per_disc(state, b);
}

void BM_observe(benchmark::State &state)
{
  BenchPile &b = pile(Mode::paper);
  Parameters p = b.params;
  p.duration = 0.0;
  Simulation sim(p); // the pile as saved; observe() on its list once it is current
  sim.step();
  for (auto _ : state) benchmark::DoNotOptimize(sim.observe());
  per_disc(state, b);
}

BENCHMARK(BM_differences);
BENCHMARK(BM_prepare);
BENCHMARK(BM_paper_contact_law);
BENCHMARK(BM_lammps_contact_law);
BENCHMARK(BM_accumulate);
BENCHMARK(BM_zero_forces);
BENCHMARK(BM_paper_forces);
BENCHMARK(BM_lammps_forces);
BENCHMARK(BM_ab2_step);
BENCHMARK(BM_ab2_step_run_layout);
BENCHMARK(BM_paper_forces_then_ab2)->Arg(0)->Arg(1);
BENCHMARK(BM_verlet);
BENCHMARK(BM_list_check);
BENCHMARK(BM_list_build);
BENCHMARK(BM_observe);

// ---------------------------------------------------------------------------------------------
// The CPU's limits, each the median of 15 timings of this thread's CPU time (on a shared
// machine the wall clock counts the time other processes had the core).

volatile double sink = 0.0;

double thread_cpu_seconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F> double median_seconds(F &&pass, int inner)
{
  std::vector<double> t;
  for (int r = 0; r < 15; ++r) {
    const double t0 = thread_cpu_seconds();
    for (int k = 0; k < inner; ++k) pass();
    t.push_back((thread_cpu_seconds() - t0) / inner);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// bytes per ns read from an array of `bytes` (a vectorised OR of the bits: one cycle of latency,
// so the loads, not the reduction, set the pace)
double read_bandwidth(std::size_t bytes)
{
  std::vector<std::uint64_t> a(bytes / sizeof(std::uint64_t), 1);
  const double s = median_seconds(
      [&] {
        std::uint64_t acc = 0;
        const std::uint64_t *x = a.data();
        const std::size_t n = a.size();
#pragma omp simd reduction(| : acc)
        for (std::size_t k = 0; k < n; ++k) acc |= x[k];
        sink = sink + static_cast<double>(acc);
      },
      static_cast<int>(std::max<std::size_t>(20, (1u << 26) / bytes)));
  return static_cast<double>(bytes) / (s * 1e9);
}

// bytes per ns written to an array of `bytes`
double write_bandwidth(std::size_t bytes)
{
  std::vector<double> a(bytes / sizeof(double), 1.0);
  double v = 1.0;
  const double s = median_seconds(
      [&] {
        double *x = a.data();
        const std::size_t n = a.size();
        v += 1.0;
#pragma omp simd
        for (std::size_t k = 0; k < n; ++k) x[k] = v;
        sink = sink + x[n / 2];
      },
      static_cast<int>(std::max<std::size_t>(20, (1u << 26) / bytes)));
  return static_cast<double>(bytes) / (s * 1e9);
}

// one square root and one division per element, vectorised (the geometry's 1/|x_i - x_j|), in
// ns per element
double sqrt_div_ns()
{
  constexpr std::size_t n = 4096;
  std::vector<double> a(n, 2.0), o(n);
  const double s = median_seconds(
      [&] {
        const double *x = a.data();
        double *y = o.data();
#pragma omp simd
        for (std::size_t k = 0; k < n; ++k) y[k] = 1.0 / std::sqrt(x[k]);
        sink = sink + y[n / 2];
      },
      200);
  return s * 1e9 / n;
}

// the clock: a chain of dependent integer additions (1 cycle each), in GHz
double clock_ghz()
{
#if defined(__x86_64__)
  constexpr long adds = 1L << 24;
  const double s = median_seconds(
      [] {
        std::uint64_t x = 0;
        for (long k = 0; k < adds / 8; ++k)
          asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                       "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
                       : "+r"(x));
        sink = sink + static_cast<double>(x);
      },
      3);
  return static_cast<double>(adds) / (s * 1e9);
#else
  return 0.0;
#endif
}

struct PassCost {
  const char *name;
  double read, write, gathered; // bytes per pair (or disc): streamed, and read at random
  double flops, sqrt_div;       // flops and square-root/division pairs per pair (or disc)
  const char *per;
};

void print_floors()
{
  const BenchPile &b = pile(Mode::paper);
  const double ghz = clock_ghz();
  const double l1_read = read_bandwidth(16 << 10), l1_write = write_bandwidth(16 << 10);
  const double l2_read = read_bandwidth(256 << 10), l2_write = write_bandwidth(256 << 10);
  // Multiplications and additions (no FMA contraction in the DEM): AMD's Zen 4 issues one 512-bit
  // multiplication and one 512-bit addition per cycle (two 256-bit pipes each), 16 flops per
  // cycle. A timed loop of them gave no stable figure on the loaded machine of the first
  // measurement, so this one is the documented width times the measured clock.
  const double flops = 16.0 * ghz, sd = sqrt_div_ns();
  std::printf("CPU limits (thread CPU time, medians of 15):\n");
  std::printf("  clock %.2f GHz (dependent integer adds)\n", ghz);
  std::printf("  L1 (16 KiB) read %.1f B/ns, write %.1f B/ns; L2 (256 KiB) read %.1f B/ns, write "
              "%.1f B/ns\n",
              l1_read, l1_write, l2_read, l2_write);
  std::printf("  mul + add %.1f flop/ns (16 per cycle); sqrt + division %.3f ns per element\n",
              flops, sd);
  // Per pass, from the loops: streamed per-pair arrays (8 B each), per-disc reads at random.
  //  differences: first, second (4 + 4), radius_i, radius_j read; dx dy dvx dvy written; two
  //    32-byte disc states gathered; rsq, rsum^2, compare: 6 flops
  //  paper law: dx dy dvx dvy, first second, radii, m_r, u_t, rate_prev, touching read; u_t,
  //    rate_prev, touching, 4 pair forces written; 2 spins gathered; 42 flops, 1 sqrt + 1 div
  //  lammps law: the same without rate_prev (read or written); 40 flops, 1 sqrt + 1 div
  //  accumulate: first second, 4 pair forces read; 3 read-modify-writes of the partner (j),
  //    3 of i per run; 6 additions
  //  ab2 (per disc): 15 arrays read, 10 written; 22 flops
  const PassCost passes[] = {
      {"differences", 24, 32, 64, 6, 0, "pair"}, {"paper law", 88, 56, 16, 42, 1, "pair"},
      {"lammps law", 80, 48, 16, 40, 1, "pair"}, {"accumulate", 40, 0, 48, 6, 0, "pair"},
      {"ab2 step", 120, 80, 0, 22, 0, "disc"},
  };
  std::printf("floors of the passes on this pile (%zu discs, %zu listed pairs; streams from L2, "
              "per-disc data from L1):\n",
              b.discs_n, b.pairs);
  std::printf("  %-12s %8s %8s %8s %8s | %9s %9s %9s  %s\n", "pass", "read B", "write B",
              "gather B", "flops", "bytes ns", "flops ns", "floor ns", "per");
  for (const PassCost &p : passes) {
    const double bytes_ns = std::max(p.read / l2_read + p.gathered / l1_read, p.write / l2_write);
    const double flops_ns = p.flops / flops + p.sqrt_div * sd;
    std::printf("  %-12s %8.0f %8.0f %8.0f %8.0f | %9.3f %9.3f %9.3f  %s\n", p.name, p.read,
                p.write, p.gathered, p.flops, bytes_ns, flops_ns, std::max(bytes_ns, flops_ns),
                p.per);
  }
  std::fflush(stdout);
}

} // namespace

int main(int argc, char **argv)
{
  benchmark::Initialize(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: sandpile-dem-passes PILE.ckpt [--benchmark_... options]\n");
    return 2;
  }
  pile_path = argv[1];
  print_floors();
  print_evaluated_share(pile_path, Mode::paper);
  print_evaluated_share(pile_path, Mode::lammps);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return sink > 0.0 ? 0 : 1;
}
