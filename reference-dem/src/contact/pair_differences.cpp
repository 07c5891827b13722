// The per-pair differences of the disc states that the pair loop starts from.
#include "contact/pair_differences.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() (a self-initialised variable) as the
// unused merge source, which -Wmaybe-uninitialized reports at every use.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif

namespace sandpile::dem {

bool pair_differences_use_avx512()
{
#if defined(__AVX512F__)
  return true;
#else
  return false;
#endif
}

void pair_differences(const Discs &d, const VerletList &list, PairDifferences &out)
{
  const std::size_t np = list.pairs();
  out.dx.resize(np);
  out.dy.resize(np);
  out.dvx.resize(np);
  out.dvy.resize(np);
  const std::uint32_t *first = list.first().data(), *second = list.second().data();
  double *dx = out.dx.data(), *dy = out.dy.data();
  double *dvx = out.dvx.data(), *dvy = out.dvy.data();
  const double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  const double *rad_i = list.radius_i().data(), *rad_j = list.radius_j().data();
  constexpr std::size_t bs = pair_block_size;
  out.block_touching_now.assign((np + bs - 1) / bs, 0);
  unsigned char *touch_now = out.block_touching_now.data();
  std::size_t p = 0;
#if defined(__AVX512F__)
  const std::size_t n = d.size();
  out.packed_state.resize(4 * n);
  double *s = out.packed_state.data();
  for (std::size_t k = 0; k < n; ++k) {
    s[4 * k] = x[k];
    s[4 * k + 1] = y[k];
    s[4 * k + 2] = vx[k];
    s[4 * k + 3] = vy[k];
  }
  static_assert(pair_block_size == 8, "one block of pairs per 8-lane vector");
  // 8 discs' (x, y, vx, vy) into the four vectors X, Y, VX, VY (lane l = disc idx[l])
  const __m512i even_pairs = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i odd_pairs = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const auto load = [s](std::uint32_t a, std::uint32_t b) {
    // [x_a y_a vx_a vy_a | x_b y_b vx_b vy_b]
    return _mm512_insertf64x4(_mm512_zextpd256_pd512(_mm256_loadu_pd(s + 4 * std::size_t{a})),
                              _mm256_loadu_pd(s + 4 * std::size_t{b}), 1);
  };
  const auto transpose = [&](const std::uint32_t *idx, __m512d &X, __m512d &Y, __m512d &VX,
                             __m512d &VY) {
    const __m512d z0 = load(idx[0], idx[4]), z1 = load(idx[1], idx[5]);
    const __m512d z2 = load(idx[2], idx[6]), z3 = load(idx[3], idx[7]);
    const __m512d t0 = _mm512_unpacklo_pd(z0, z1); // x0 x1 vx0 vx1 | x4 x5 vx4 vx5
    const __m512d t1 = _mm512_unpackhi_pd(z0, z1); // y0 y1 vy0 vy1 | y4 y5 vy4 vy5
    const __m512d t2 = _mm512_unpacklo_pd(z2, z3); // x2 x3 vx2 vx3 | x6 x7 vx6 vx7
    const __m512d t3 = _mm512_unpackhi_pd(z2, z3); // y2 y3 vy2 vy3 | y6 y7 vy6 vy7
    X = _mm512_permutex2var_pd(t0, even_pairs, t2);
    VX = _mm512_permutex2var_pd(t0, odd_pairs, t2);
    Y = _mm512_permutex2var_pd(t1, even_pairs, t3);
    VY = _mm512_permutex2var_pd(t1, odd_pairs, t3);
  };
  for (; p + 8 <= np; p += 8) {
    __m512d xi, yi, vxi, vyi, xj, yj, vxj, vyj;
    transpose(first + p, xi, yi, vxi, vyi);
    transpose(second + p, xj, yj, vxj, vyj);
    const __m512d ddx = _mm512_sub_pd(xi, xj), ddy = _mm512_sub_pd(yi, yj);
    _mm512_storeu_pd(dx + p, ddx);
    _mm512_storeu_pd(dy + p, ddy);
    _mm512_storeu_pd(dvx + p, _mm512_sub_pd(vxi, vxj));
    _mm512_storeu_pd(dvy + p, _mm512_sub_pd(vyi, vyj));
    // touching: dx dx + dy dy < (r_i + r_j)^2, the force loop's test
    const __m512d rsq = _mm512_add_pd(_mm512_mul_pd(ddx, ddx), _mm512_mul_pd(ddy, ddy));
    const __m512d rsum = _mm512_add_pd(_mm512_loadu_pd(rad_i + p), _mm512_loadu_pd(rad_j + p));
    touch_now[p / bs] = _mm512_cmp_pd_mask(rsq, _mm512_mul_pd(rsum, rsum), _CMP_LT_OQ) != 0;
  }
#endif
  for (; p < np; ++p) {
    const std::uint32_t i = first[p], j = second[p];
    dx[p] = x[i] - x[j];
    dy[p] = y[i] - y[j];
    dvx[p] = vx[i] - vx[j];
    dvy[p] = vy[i] - vy[j];
    const double rsum = rad_i[p] + rad_j[p];
    touch_now[p / bs] |= dx[p] * dx[p] + dy[p] * dy[p] < rsum * rsum;
  }
}

} // namespace sandpile::dem
