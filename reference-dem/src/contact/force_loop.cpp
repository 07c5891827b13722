// The contact forces of all listed pairs: geometry, the law, accumulation into the discs.
#include "contact/force_loop.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "timing/phase_clock.hpp"

namespace sandpile::dem {

// Two passes per evaluation (measured faster here than one fused scalar pass):
//  1. per pair, independent of all other pairs: geometry, the law, the history update, the
//     pair's force and torques into the loop's scratch arrays. No stores to disc arrays, no
//     branches (selects only): GCC vectorises it. The differences of the disc states come from
//     pair_differences() (the random reads of the discs, done ahead), the spins by gathers.
//  2. accumulation of the pair forces into the discs, in pair order (i, then j), so the sums
//     come out the same whatever the vector width.
// A pair whose discs do not touch gets zero force and its history reset (u_t = 0).
//
// The pass 1 loop is written twice, paper_pairs<Rule> and lammps_pairs<HistoryUpdate>, because
// the two laws' evaluate() differ (the paper's law returns u_t and its rate, and the loop does
// the AB2 of u_t; LAMMPS's updates u_t in place and returns the torques). One loop for both,
// through a common evaluator (geometry, m_r, radii and history in; f_n, f_t, torques and
// history out), was measured: identical results, but more instructions executed (callgrind,
// 2000 steps from the bench pile of bench/reference-dem/bench.sh, -march=x86-64-v3): paper mode
// 149.5e6 instead of 138.4e6 in the loop (+8.0%, +1.6% of the whole run), LAMMPS-equivalent
// mode 141.4e6 instead of 139.3e6 (+1.5%, +0.3%). So the two loops stay.

namespace {

struct PairGeometry {
  double nx, ny, delta, v_n, slip;
  bool touch;
};

// What the pair loop reads: the per-pair differences (pair_differences.hpp) and the spins.
struct PairInputs {
  const double *dx, *dy, *dvx, *dvy, *omega;
  PairInputs(const Discs &d, const PairDifferences &diff)
      : dx(diff.dx.data()), dy(diff.dy.data()), dvx(diff.dvx.data()), dvy(diff.dvy.data()),
        omega(d.omega.data())
  {}
};

inline PairGeometry geometry(const PairInputs &in, std::size_t p, int i, int j, double r_i,
                             double r_j)
{
  const double dx = in.dx[p], dy = in.dy[p];
  const double rsq = dx * dx + dy * dy;
  const double rsum = r_i + r_j;
  const double r = std::sqrt(rsq > 1e-300 ? rsq : 1e-300); // coincident centres: n = 0
  const double inv_r = 1.0 / r;
  const double nx = dx * inv_r, ny = dy * inv_r;
  const double dvx = in.dvx[p], dvy = in.dvy[p];
  PairGeometry g;
  g.nx = nx;
  g.ny = ny;
  g.delta = rsum - r;
  g.v_n = dvx * nx + dvy * ny;
  // t = (n_y, -n_x): slip of i's contact point relative to j's
  g.slip = dvx * ny - dvy * nx + r_i * in.omega[i] + r_j * in.omega[j];
  g.touch = rsq < rsum * rsum;
  return g;
}

// range(p0, p1) for every run of consecutive live blocks, pairs [p0, p1) of np.
template <class Range>
void for_live_ranges(const std::vector<unsigned char> &block_live, std::size_t np,
                     const Range &range)
{
  constexpr std::size_t bs = pair_block_size;
  const std::size_t nb = (np + bs - 1) / bs;
  const unsigned char *live = block_live.data();
  for (std::size_t b = 0; b < nb; ++b) {
    if (!live[b]) continue;
    const std::size_t b0 = b;
    while (b + 1 < nb && live[b + 1]) ++b;
    range(b0 * bs, std::min(np, (b + 1) * bs));
  }
}

// body(p) for every pair of the live blocks, each run of them as one vectorised loop (`body`
// has no branches).
template <class Body>
void for_live_pairs(const std::vector<unsigned char> &block_live, std::size_t np, const Body &body)
{
  for_live_ranges(block_live, np, [&body](std::size_t p0, std::size_t p1) {
#pragma omp simd
    for (std::size_t p = p0; p < p1; ++p) body(p);
  });
}

} // namespace

// The pair differences (pair_differences.hpp), the scratch sized with the list, and which blocks
// of the list to evaluate (block_live_): those with a pair touching now, and those with a pair
// that touched at the last evaluation (their pairs' history and force must be zeroed once).
void ForceLoop::prepare(const Discs &d, VerletList &list)
{
  const PhaseTimer timer(Phase::differences);
  const std::size_t np = list.pairs();
  pair_fx_.resize(np);
  pair_fy_.resize(np);
  pair_torque_i_.resize(np);
  pair_torque_j_.resize(np);
  pair_differences(d, list, differences_);
  const std::vector<unsigned char> &now = differences_.block_touching_now;
  const std::size_t nb = now.size();
  if (list.generation() != list_generation_) {
    // a new pair order: every block is evaluated once
    block_touching_.assign(nb, 1);
    list_generation_ = list.generation();
  }
  block_touching_.resize(nb, 1);
  block_live_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    block_live_[b] = now[b] | block_touching_[b];
    block_touching_[b] = now[b];
  }
}

// Pairs come in runs of equal i: a run's sums are kept in registers (no store-to-load chain
// through fx[i]) and added to i when the next run begins, the partners j are scattered to pair by
// pair. The additions into each disc are in pair order. The pairs of a skipped block have no
// force. One loop over the pairs, not a loop per run: the same additions in the same order, 4-8 %
// faster on AMD EPYC Zen 5, where GCC spills the nested form's registers. (A branch-free form,
// storing fx[i] + the run's sum so far at every pair, adds the same in the same order but was
// measured 30% slower on AMD EPYC Zen 4: the runs' pattern repeats every step between list
// builds, and the branch predictor learns it; docs/performance-log.md.)
void ForceLoop::accumulate(Discs &d, const VerletList &list)
{
  const PhaseTimer timer(Phase::accumulate);
#if defined(__AVX2__)
  // Each disc's sums as one record (fx, fy, torque, unused) of disc_forces_, so that a pair adds
  // into its partner with one 256-bit read-modify-write, (fx, fy, torque)_j + (-f_x, -f_y,
  // torque_j), and into its run's sums with one 256-bit addition of (f_x, f_y, torque_i). Lane by
  // lane these are the scalar form's operations (a - b is a + (-b) in IEEE arithmetic, and the
  // sign flip is exact), in the same order: the same bits. 20 % faster than three scalar
  // read-modify-writes per pair on AMD EPYC Zen 5 (docs/performance-log.md).
  const std::size_t n = d.size();
  disc_forces_.assign(4 * n, 0.0);
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  const double *pfx = pair_fx_.data(), *pfy = pair_fy_.data();
  const double *pti = pair_torque_i_.data(), *ptj = pair_torque_j_.data();
  double *f = disc_forces_.data();
  // (f_x, f_y, torque_i, torque_j) -> (-f_x, -f_y, torque_j, torque_j)
  const __m256d negate_xy = _mm256_set_pd(0.0, 0.0, -0.0, -0.0);
  const auto add_to = [f](std::uint32_t k, __m256d v) {
    double *record = f + 4 * std::size_t{k};
    _mm256_storeu_pd(record, _mm256_add_pd(_mm256_loadu_pd(record), v));
  };
  for_live_ranges(block_live_, list.pairs(), [=](std::size_t p, std::size_t end) {
    std::uint32_t i = first[p];
    __m256d sums = _mm256_setzero_pd();
    for (; p < end; ++p) {
      const std::uint32_t ip = first[p];
      if (ip != i) { // the run of i ends: its sums go to i before the next pair's scatter
        add_to(i, sums);
        sums = _mm256_setzero_pd();
        i = ip;
      }
      const __m256d pair = _mm256_set_pd(ptj[p], pti[p], pfy[p], pfx[p]);
      sums = _mm256_add_pd(sums, pair);
      add_to(second[p], _mm256_xor_pd(_mm256_permute4x64_pd(pair, 0xF4), negate_xy));
    }
    add_to(i, sums);
  });
  double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  for (std::size_t k = 0; k < n; ++k) {
    fx[k] = f[4 * k];
    fy[k] = f[4 * k + 1];
    tq[k] = f[4 * k + 2];
  }
#else
  accumulate_scalar(d, list);
#endif
}

void ForceLoop::accumulate_scalar(Discs &d, const VerletList &list) const
{
  std::fill(d.fx.begin(), d.fx.end(), 0.0);
  std::fill(d.fy.begin(), d.fy.end(), 0.0);
  std::fill(d.torque.begin(), d.torque.end(), 0.0);
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  const double *pfx = pair_fx_.data(), *pfy = pair_fy_.data();
  const double *pti = pair_torque_i_.data(), *ptj = pair_torque_j_.data();
  double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  for_live_ranges(block_live_, list.pairs(), [=](std::size_t p, std::size_t end) {
    std::uint32_t i = first[p];
    double sx = 0.0, sy = 0.0, st = 0.0;
    for (; p < end; ++p) {
      const std::uint32_t ip = first[p];
      if (ip != i) { // the run of i ends: its sums go to i before the next pair's scatter
        fx[i] += sx;
        fy[i] += sy;
        tq[i] += st;
        sx = sy = st = 0.0;
        i = ip;
      }
      const std::uint32_t j = second[p];
      sx += pfx[p];
      sy += pfy[p];
      st += pti[p];
      fx[j] -= pfx[p];
      fy[j] -= pfy[p];
      tq[j] += ptj[p];
    }
    fx[i] += sx;
    fy[i] += sy;
    tq[i] += st;
  });
}

template <CoulombRule Rule>
void ForceLoop::paper_pairs(Discs &d, VerletList &list, const PaperContactLaw &law, double dt)
{
  const PhaseTimer timer(Phase::contact_law);
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  const double *m_r = list.reduced_mass().data();
  const VerletList::History history = list.history();
  double *u_t = history.h0, *rate_prev = history.h1;
  std::uint64_t *touching = history.touching;
  double *pfx = pair_fx_.data(), *pfy = pair_fy_.data();
  double *pti = pair_torque_i_.data(), *ptj = pair_torque_j_.data();
  const double *rad_i = list.radius_i().data(), *rad_j = list.radius_j().data();
  const PairInputs in(d, differences_);
  for_live_pairs(block_live_, list.pairs(), [=](std::size_t p) {
    // signed 32-bit indices: the vector gathers take them as they are
    const int i = static_cast<int>(first[p]), j = static_cast<int>(second[p]);
    const PairGeometry g = geometry(in, p, i, j, rad_i[p], rad_j[p]);
    const PaperContactForce c = law.evaluate_with<Rule>(g.delta, g.v_n, g.slip, m_r[p], u_t[p]);
    // AB2 for u_t; Euler on the contact's first step (no previous rate)
    const double increment =
        touching[p] ? dt * (1.5 * c.u_t_rate - 0.5 * rate_prev[p]) : dt * c.u_t_rate;
    u_t[p] = g.touch ? c.u_t + increment : 0.0;
    rate_prev[p] = g.touch ? c.u_t_rate : 0.0;
    touching[p] = g.touch ? 1 : 0;
    const double f_n = g.touch ? c.f_n : 0.0, f_t = g.touch ? c.f_t : 0.0;
    pfx[p] = f_n * g.nx + f_t * g.ny; // force on i: f_n n + f_t t
    pfy[p] = f_n * g.ny - f_t * g.nx;
    pti[p] = rad_i[p] * f_t;
    ptj[p] = rad_j[p] * f_t;
  });
}

template <bool HistoryUpdate>
void ForceLoop::lammps_pairs(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt)
{
  const PhaseTimer timer(Phase::contact_law);
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  const double *m_eff = list.reduced_mass().data();
  const VerletList::History history = list.history();
  double *u_t = history.h0;
  std::uint64_t *touching = history.touching;
  double *pfx = pair_fx_.data(), *pfy = pair_fy_.data();
  double *pti = pair_torque_i_.data(), *ptj = pair_torque_j_.data();
  const double *rad_i = list.radius_i().data(), *rad_j = list.radius_j().data();
  const PairInputs in(d, differences_);
  for_live_pairs(block_live_, list.pairs(), [=](std::size_t p) {
    // signed 32-bit indices: the vector gathers take them as they are
    const int i = static_cast<int>(first[p]), j = static_cast<int>(second[p]);
    const PairGeometry g = geometry(in, p, i, j, rad_i[p], rad_j[p]);
    double u = u_t[p];
    const LammpsContactForce c = law.evaluate_with<HistoryUpdate>(g.delta, g.v_n, g.slip, m_eff[p],
                                                                  rad_i[p], rad_j[p], dt, u);
    // untouchflag: LAMMPS zeroes the history of a listed pair that does not touch
    u_t[p] = g.touch ? u : 0.0;
    touching[p] = g.touch ? 1 : 0;
    const double f_n = g.touch ? c.f_n : 0.0, f_t = g.touch ? c.f_t : 0.0;
    pfx[p] = f_n * g.nx + f_t * g.ny;
    pfy[p] = f_n * g.ny - f_t * g.nx;
    pti[p] = g.touch ? c.torque_i : 0.0;
    ptj[p] = g.touch ? c.torque_j : 0.0;
  });
}

void ForceLoop::paper_pass(Discs &d, VerletList &list, const PaperContactLaw &law, double dt)
{
  switch (law.rule) {
  case CoulombRule::freeze:
    paper_pairs<CoulombRule::freeze>(d, list, law, dt);
    break;
  case CoulombRule::truncate:
    paper_pairs<CoulombRule::truncate>(d, list, law, dt);
    break;
  case CoulombRule::freeze_growth:
    paper_pairs<CoulombRule::freeze_growth>(d, list, law, dt);
    break;
  }
}

void ForceLoop::lammps_pass(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                            LammpsEvaluation evaluation)
{
  if (evaluation == LammpsEvaluation::step)
    lammps_pairs<true>(d, list, law, dt);
  else
    lammps_pairs<false>(d, list, law, dt);
}

void ForceLoop::paper_forces(Discs &d, VerletList &list, const PaperContactLaw &law, double dt)
{
  prepare(d, list);
  paper_pass(d, list, law, dt);
  accumulate(d, list);
}

void ForceLoop::lammps_forces(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                              LammpsEvaluation evaluation)
{
  prepare(d, list);
  lammps_pass(d, list, law, dt, evaluation);
  accumulate(d, list);
}

} // namespace sandpile::dem
