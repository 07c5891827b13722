// Contact forces of all listed pairs: geometry per pair, the law's evaluator, accumulation
// into the discs' fx, fy, torque (contact forces only; gravity is the integrator's). The loop
// owns its scratch: the per-pair state differences and forces, and the per-block flags by
// which it skips the blocks of pairs none of which touches.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "contact/lammps_law.hpp"
#include "contact/pair_differences.hpp"
#include "contact/paper_law.hpp"
#include "model/discs.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

// LAMMPS's setup() evaluates the forces of the initial state without updating the history;
// every step after it does.
enum class LammpsEvaluation { setup, step };

class ForceLoop {
public:
  // Paper mode. Also advances each pair's u_t by one step of Adams-Bashforth 2 from its rate at
  // this instant (h0 = u_t, h1 = previous rate); a contact's first step (no previous rate) is an
  // Euler step; a pair not touching has u_t = 0.
  void paper_forces(Discs &d, VerletList &list, const PaperContactLaw &law, double dt);
  // LAMMPS-equivalent mode (h0 = tangential history u_t, see lammps_law.hpp).
  void lammps_forces(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                     LammpsEvaluation evaluation);

  // Per block of pair_block_size pairs: evaluated (1) or skipped (0) at the last evaluation.
  const std::vector<unsigned char> &block_live() const { return block_live_; }

  // The three phases of an evaluation, in this order (paper_forces and lammps_forces call them;
  // public so that bench/reference-dem/passes.cpp can time each alone): the pair differences and
  // the blocks to evaluate; the contact law's pass over those blocks into the per-pair scratch;
  // the sums of the pair forces into the discs' fx, fy, torque.
  void prepare(const Discs &d, VerletList &list);
  void paper_pass(Discs &d, VerletList &list, const PaperContactLaw &law, double dt);
  void lammps_pass(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                   LammpsEvaluation evaluation);
  void accumulate(Discs &d, const VerletList &list);
  // The same sums one double at a time: accumulate() where the CPU has no AVX2, and the
  // reference tests compare its AVX2 form with, bit for bit.
  void accumulate_scalar(Discs &d, const VerletList &list) const;

private:
  template <CoulombRule Rule>
  void paper_pairs(Discs &d, VerletList &list, const PaperContactLaw &law, double dt);
  template <bool HistoryUpdate>
  void lammps_pairs(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt);

  PairDifferences differences_;
  // each pair's force on i and torques on i and j
  StaggeredArray<double> pair_fx_ = staggered<double>(12), pair_fy_ = staggered<double>(13);
  StaggeredArray<double> pair_torque_i_ = staggered<double>(14),
                         pair_torque_j_ = staggered<double>(15);
  // per block: some pair touched at the last evaluation (all 1 for a new pair order)
  std::vector<unsigned char> block_touching_;
  std::vector<unsigned char> block_live_; // blocks evaluated this time
  // accumulate()'s sums per disc, (fx, fy, torque, unused): one 32-byte record read and
  // written per partner (AVX2 form)
  std::vector<double> disc_forces_;
  std::uint64_t list_generation_ = std::numeric_limits<std::uint64_t>::max();
};

} // namespace sandpile::dem
