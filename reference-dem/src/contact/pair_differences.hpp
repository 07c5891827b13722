// The per-pair differences of the disc states the pair loop starts from,
//   dx = x_i - x_j, dy = y_i - y_j, dvx = vx_i - vx_j, dvy = vy_i - vy_j,
// for every listed pair (i = first[p], j = second[p]), into the list's scratch arrays pair_dx,
// pair_dy, pair_dvx, pair_dvy; and for each block of VerletList::block_size pairs whether one of
// them touches (dx^2 + dy^2 < (r_i + r_j)^2, the force loop's test), into block_touching_now.
//
// This is where the pair loop reads the discs at random: done in the pair loop itself these
// are 8 vector gathers per 8 pairs, the largest single cost of a step. With AVX-512 the states
// are packed as (x, y, vx, vy) per disc, one 32-byte load per disc and pair side, and 8 pairs
// are transposed in registers instead. Both paths do the same four subtractions, so the results
// are bit-identical with and without AVX-512.
#pragma once

#include "core/discs.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

void pair_differences(const Discs &d, VerletList &list);

// true if this build transposes with AVX-512 (otherwise a plain loop)
bool pair_differences_use_avx512();

} // namespace sandpile::dem
