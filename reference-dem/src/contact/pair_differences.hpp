// The per-pair differences of the disc states the pair loop starts from,
//   dx = x_i - x_j, dy = y_i - y_j, dvx = vx_i - vx_j, dvy = vy_i - vy_j,
// for every listed pair (i = first[p], j = second[p]), into the force loop's scratch arrays; and
// for each block of pair_block_size pairs whether one of them touches (dx^2 + dy^2 < (r_i +
// r_j)^2, the force loop's test).
//
// This is where the pair loop reads the discs at random: done in the pair loop itself these
// are 8 vector gathers per 8 pairs, the largest single cost of a step. With AVX-512 the states
// are packed as (x, y, vx, vy) per disc, one 32-byte load per disc and pair side, and 8 pairs
// are transposed in registers instead. Both paths do the same four subtractions, so the results
// are bit-identical with and without AVX-512.
#pragma once

#include <cstddef>
#include <vector>

#include "model/discs.hpp"
#include "model/staggered_array.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

// The force loop evaluates the list in blocks of this many pairs (one AVX-512 vector).
inline constexpr std::size_t pair_block_size = 8;

struct PairDifferences {
  // per pair (lanes 8-11 of staggered_array.hpp; the list's arrays take 0-7, the forces 12-15)
  StaggeredArray<double> dx = staggered<double>(8), dy = staggered<double>(9);
  StaggeredArray<double> dvx = staggered<double>(10), dvy = staggered<double>(11);
  std::vector<unsigned char> block_touching_now; // per block: a pair of it touches now
  std::vector<double> packed_state;              // (x, y, vx, vy) per disc (AVX-512 path)
};

void pair_differences(const Discs &d, const VerletList &list, PairDifferences &out);

// true if this build transposes with AVX-512 (otherwise a plain loop)
bool pair_differences_use_avx512();

} // namespace sandpile::dem
