// Built once per instruction set and chosen at run time (dem/simd_path.hpp): Highway's
// foreach_target includes this file again for each path.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dem/touching_pairs.cpp"
#include <hwy/foreach_target.h>  // must come first

#include <hwy/highway.h>

#if HWY_ARCH_X86
#include <immintrin.h>
#endif

#include "dem/domain.hpp"
#include "dem/touching_pairs.hpp"

HWY_BEFORE_NAMESPACE();
namespace dem {
namespace HWY_NAMESPACE {
namespace {

// r_j - r_i at the nearest periodic image (Domain::nearImage in x and z); returns its
// square. The one form of the distance test: the refresh and the near pairs' test must
// give the same bits (NearPairs.TheNearSkinChangesNoBit).
// Read from the centres' lines: a sphere's four values in one line, not four.
[[gnu::always_inline]] inline double pairSeparation(const PairPositions& s, std::size_t i, std::size_t j, double& dx,
                                                    double& dy, double& dz) {
  const Centre &a = s.centre[i], &b = s.centre[j];
  dx = Domain::nearImage(b.x - a.x, s.x_length);
  dy = b.y - a.y;
  dz = Domain::nearImage(b.z - a.z, s.z_length);
  return dx * dx + dy * dy + dz * dz;
}

#if HWY_TARGET == HWY_AVX3
// AVX-512 only: its transposes and compresses beat the scalar loop (bench/README.md).
// GCC 12's widening casts start from an undefined vector, and -O3 warns of it as "may
// be used uninitialized" (a false alarm in the system header).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// pairSeparation's nearImage on a vector: d - L (d > L/2) + L (d < -L/2), the same
// bits lane by lane (the correction is exactly L, -L or +0 either way).
using VecD = __m512d;
using MaskD = __mmask8;
constexpr std::size_t kLanes = 8;
[[gnu::always_inline]] inline VecD nearImageLanes(VecD d, VecD length, VecD half) {
  const VecD up = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), length);
  const VecD down = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(d, _mm512_sub_pd(_mm512_setzero_pd(), half), _CMP_LT_OQ), length);
  return _mm512_sub_pd(d, _mm512_sub_pd(up, down));
}

// The lines of spheres idx[0..7] (dem/centre.hpp) as four vectors, lane k of sphere
// idx[k]: two lines to a register, then a 4 x 4 transpose in each half.
[[gnu::always_inline]] inline void centreLanes(const Centre* __restrict c, const std::int32_t* __restrict idx, VecD& x,
                                               VecD& y, VecD& z, VecD& r) {
  auto two = [&](int a, int b) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(&c[idx[a]].x)), _mm256_load_pd(&c[idx[b]].x), 1);
  };
  // a_k = (x_k, y_k, z_k, r_k, x_k+4, y_k+4, z_k+4, r_k+4)
  const VecD a0 = two(0, 4), a1 = two(1, 5), a2 = two(2, 6), a3 = two(3, 7);
  const VecD xz01 = _mm512_unpacklo_pd(a0, a1), yr01 = _mm512_unpackhi_pd(a0, a1);  // (x0 x1 z0 z1 | x4 x5 z4 z5)
  const VecD xz23 = _mm512_unpacklo_pd(a2, a3), yr23 = _mm512_unpackhi_pd(a2, a3);
  const __m512i first = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), second = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  x = _mm512_permutex2var_pd(xz01, first, xz23);
  z = _mm512_permutex2var_pd(xz01, second, xz23);
  y = _mm512_permutex2var_pd(yr01, first, yr23);
  r = _mm512_permutex2var_pd(yr01, second, yr23);
}

// The periods in x and z, and their halves, in every lane.
struct Periods {
  explicit Periods(const PairPositions& s)
      : Lx(_mm512_set1_pd(s.x_length)), Lz(_mm512_set1_pd(s.z_length)),
        hx(_mm512_set1_pd(0.5 * s.x_length)), hz(_mm512_set1_pd(0.5 * s.z_length)) {}
  VecD Lx, Lz, hx, hz;
};
// Eight pairs (spheres i[k], j[k]) as pairSeparation computes them, lane k each: r_j - r_i
// at the nearest image, its square, and R_i + R_j.
struct PairLanes {
  VecD sx, sy, sz, d2, rc;
};
[[gnu::always_inline]] inline PairLanes pairLanes(const Centre* __restrict c, const std::int32_t* __restrict i,
                                                  const std::int32_t* __restrict j, const Periods& p) {
  VecD xi, yi, zi, ri, xj, yj, zj, rj;
  centreLanes(c, i, xi, yi, zi, ri);
  centreLanes(c, j, xj, yj, zj, rj);
  PairLanes q;
  q.sx = nearImageLanes(_mm512_sub_pd(xj, xi), p.Lx, p.hx);
  q.sy = _mm512_sub_pd(yj, yi);
  q.sz = nearImageLanes(_mm512_sub_pd(zj, zi), p.Lz, p.hz);
  q.d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(q.sx, q.sx), _mm512_mul_pd(q.sy, q.sy)), _mm512_mul_pd(q.sz, q.sz));
  q.rc = _mm512_add_pd(ri, rj);
  return q;
}

// touchingLoop's pairs a vector at a time: the centres and radii read as lines, the
// touching pairs' lanes moved first and stored, all lanes at once (the block's arrays
// hold every pair). Returns the count; h is where it stopped.
std::size_t touchingLanes(const PairPositions& s, const std::int32_t* __restrict ni, const std::int32_t* __restrict nj,
                          std::size_t& h, std::size_t e, double* __restrict dx, double* __restrict dy,
                          double* __restrict dz, double* __restrict r2, std::uint32_t* __restrict slot) {
  std::size_t nh = 0;
  const Periods periods(s);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; h + kLanes <= e; h += kLanes) {
    const PairLanes q = pairLanes(s.centre, ni + h, nj + h, periods);
    const MaskD touch = _mm512_cmp_pd_mask(q.d2, _mm512_mul_pd(q.rc, q.rc), _CMP_LT_OQ);
    _mm512_storeu_pd(dx + nh, _mm512_maskz_compress_pd(touch, q.sx));
    _mm512_storeu_pd(dy + nh, _mm512_maskz_compress_pd(touch, q.sy));
    _mm512_storeu_pd(dz + nh, _mm512_maskz_compress_pd(touch, q.sz));
    _mm512_storeu_pd(r2 + nh, _mm512_maskz_compress_pd(touch, q.d2));
    const __m256i slots = _mm256_add_epi32(iota, _mm256_set1_epi32(static_cast<std::int32_t>(h)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(slot + nh), _mm256_maskz_compress_epi32(touch, slots));
    nh += static_cast<std::size_t>(__builtin_popcount(touch));
  }
  return nh;
}

// refreshLoop's listed pairs a vector at a time, as touchingLanes: the near pairs'
// lanes moved first into the near arrays, the touching ones' into the block, each
// with its place among the near pairs (the rank of its lane among the near lanes).
RefreshedPairs refreshLanes(const PairPositions& s, const std::int32_t* __restrict own,
                            const std::int32_t* __restrict nb, const double* __restrict gamma, double near_gap,
                            std::size_t& k, std::size_t e, std::int32_t* __restrict near_i,
                            std::int32_t* __restrict near_j, double* __restrict near_gamma, double* __restrict dx,
                            double* __restrict dy, double* __restrict dz, double* __restrict r2,
                            std::uint32_t* __restrict slot, std::size_t nn) {
  std::size_t nh = 0;
  const Periods periods(s);
  const VecD gap = _mm512_set1_pd(near_gap);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; k + kLanes <= e; k += kLanes) {
    const PairLanes q = pairLanes(s.centre, own + k, nb + k, periods);
    const VecD rn = _mm512_add_pd(q.rc, gap);
    const MaskD near = _mm512_cmp_pd_mask(q.d2, _mm512_mul_pd(rn, rn), _CMP_LT_OQ);
    const MaskD touch = _mm512_cmp_pd_mask(q.d2, _mm512_mul_pd(q.rc, q.rc), _CMP_LT_OQ);
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(own + k));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nb + k));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(near_i + nn), _mm256_maskz_compress_epi32(near, vi));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(near_j + nn), _mm256_maskz_compress_epi32(near, vj));
    _mm512_storeu_pd(near_gamma + nn, _mm512_maskz_compress_pd(near, _mm512_loadu_pd(gamma + k)));
    _mm512_storeu_pd(dx + nh, _mm512_maskz_compress_pd(touch, q.sx));
    _mm512_storeu_pd(dy + nh, _mm512_maskz_compress_pd(touch, q.sy));
    _mm512_storeu_pd(dz + nh, _mm512_maskz_compress_pd(touch, q.sz));
    _mm512_storeu_pd(r2 + nh, _mm512_maskz_compress_pd(touch, q.d2));
    const __m256i rank = _mm256_maskz_expand_epi32(near, iota);  // a near lane's place among the near lanes
    const __m256i places = _mm256_add_epi32(rank, _mm256_set1_epi32(static_cast<std::int32_t>(nn)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(slot + nh), _mm256_maskz_compress_epi32(touch, places));
    nn += static_cast<std::size_t>(__builtin_popcount(near));
    nh += static_cast<std::size_t>(__builtin_popcount(touch));
  }
  return RefreshedPairs{nn, nh};
}
#pragma GCC diagnostic pop
#endif

#if HWY_TARGET == HWY_AVX2
// AVX2: four pairs at a time, the lines read and transposed as on AVX-512, the
// touching lanes moved first by a permutation looked up from their mask (AVX2 has no
// compress).
using Vec4 = __m256d;
constexpr std::size_t kLanes4 = 4;

[[gnu::always_inline]] inline void centreLanes4(const Centre* __restrict c, const std::int32_t* __restrict idx,
                                                Vec4& x, Vec4& y, Vec4& z, Vec4& r) {
  const Vec4 a0 = _mm256_load_pd(&c[idx[0]].x), a1 = _mm256_load_pd(&c[idx[1]].x);
  const Vec4 a2 = _mm256_load_pd(&c[idx[2]].x), a3 = _mm256_load_pd(&c[idx[3]].x);
  const Vec4 xz01 = _mm256_unpacklo_pd(a0, a1), yr01 = _mm256_unpackhi_pd(a0, a1);  // (x0 x1 z0 z1)
  const Vec4 xz23 = _mm256_unpacklo_pd(a2, a3), yr23 = _mm256_unpackhi_pd(a2, a3);
  x = _mm256_permute2f128_pd(xz01, xz23, 0x20);
  z = _mm256_permute2f128_pd(xz01, xz23, 0x31);
  y = _mm256_permute2f128_pd(yr01, yr23, 0x20);
  r = _mm256_permute2f128_pd(yr01, yr23, 0x31);
}

[[gnu::always_inline]] inline Vec4 nearImageLanes4(Vec4 d, Vec4 length, Vec4 half) {
  const Vec4 up = _mm256_and_pd(_mm256_cmp_pd(d, half, _CMP_GT_OQ), length);
  const Vec4 down = _mm256_and_pd(_mm256_cmp_pd(d, _mm256_sub_pd(_mm256_setzero_pd(), half), _CMP_LT_OQ), length);
  return _mm256_sub_pd(d, _mm256_sub_pd(up, down));
}

// For each mask of four lanes, the lanes set, in order, first: as the eight 32-bit
// halves of four doubles (for vpermps), and as four lane numbers.
struct CompressTable {
  alignas(32) std::int32_t halves[16][8];
  alignas(16) std::int32_t lanes[16][4];
  CompressTable() {
    for (int m = 0; m < 16; ++m) {
      int n = 0;
      for (int l = 0; l < 4; ++l)
        if (m & (1 << l)) lanes[m][n++] = l;
      for (; n < 4; ++n) lanes[m][n] = 0;
      for (int k = 0; k < 4; ++k) halves[m][2 * k] = 2 * lanes[m][k], halves[m][2 * k + 1] = 2 * lanes[m][k] + 1;
    }
  }
};
const CompressTable kCompress;

[[gnu::always_inline]] inline void storeCompressed(double* __restrict to, Vec4 v, __m256i order) {
  _mm256_storeu_pd(to, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), order)));
}

std::size_t touchingLanes4(const PairPositions& s, const std::int32_t* __restrict ni, const std::int32_t* __restrict nj,
                           std::size_t& h, std::size_t e, double* __restrict dx, double* __restrict dy,
                           double* __restrict dz, double* __restrict r2, std::uint32_t* __restrict slot) {
  std::size_t nh = 0;
  const Vec4 Lx = _mm256_set1_pd(s.x_length), Lz = _mm256_set1_pd(s.z_length);
  const Vec4 hx = _mm256_set1_pd(0.5 * s.x_length), hz = _mm256_set1_pd(0.5 * s.z_length);
  for (; h + kLanes4 <= e; h += kLanes4) {
    Vec4 xi, yi, zi, ri, xj, yj, zj, rj;
    centreLanes4(s.centre, ni + h, xi, yi, zi, ri);
    centreLanes4(s.centre, nj + h, xj, yj, zj, rj);
    const Vec4 sx = nearImageLanes4(_mm256_sub_pd(xj, xi), Lx, hx);
    const Vec4 sy = _mm256_sub_pd(yj, yi);
    const Vec4 sz = nearImageLanes4(_mm256_sub_pd(zj, zi), Lz, hz);
    const Vec4 d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(sx, sx), _mm256_mul_pd(sy, sy)), _mm256_mul_pd(sz, sz));
    const Vec4 rc = _mm256_add_pd(ri, rj);
    const int touch = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(rc, rc), _CMP_LT_OQ));
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.halves[touch]));
    storeCompressed(dx + nh, sx, order);
    storeCompressed(dy + nh, sy, order);
    storeCompressed(dz + nh, sz, order);
    storeCompressed(r2 + nh, d2, order);
    const __m128i lanes = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.lanes[touch]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(slot + nh),
                     _mm_add_epi32(lanes, _mm_set1_epi32(static_cast<std::int32_t>(h))));
    nh += static_cast<std::size_t>(__builtin_popcount(touch));
  }
  return nh;
}
#endif

// A function of its own with unaliased pointers: inside the pass's loop the compiler
// would reload the periods and the end after every store. AVX-512's vectors first,
// then one pair at a time.
std::size_t touchingLoop(const PairPositions s, const std::int32_t* __restrict ni, const std::int32_t* __restrict nj,
                         std::size_t b, std::size_t e, double* __restrict dx, double* __restrict dy,
                         double* __restrict dz, double* __restrict r2, std::uint32_t* __restrict slot) {
  std::size_t nh = 0, h = b;
#if HWY_TARGET == HWY_AVX3
  nh = touchingLanes(s, ni, nj, h, e, dx, dy, dz, r2, slot);
#elif HWY_TARGET == HWY_AVX2
  nh = touchingLanes4(s, ni, nj, h, e, dx, dy, dz, r2, slot);
#endif
  for (; h < e; ++h) {
    const std::size_t i = static_cast<std::size_t>(ni[h]), j = static_cast<std::size_t>(nj[h]);
    double sx, sy, sz;
    const double d2 = pairSeparation(s, i, j, sx, sy, sz), rc = s.centre[i].radius + s.centre[j].radius;
    dx[nh] = sx; dy[nh] = sy; dz[nh] = sz; r2[nh] = d2;
    slot[nh] = static_cast<std::uint32_t>(h);
    nh += d2 < rc * rc ? 1 : 0;
  }
  return nh;
}

// Every listed pair, keeping the near ones in place from b on (a touching pair is
// near): AVX-512's vectors first, then one pair at a time.
RefreshedPairs refreshLoop(const PairPositions s, const std::int32_t* __restrict own, const std::int32_t* __restrict nb,
                           const double* __restrict gamma, double near_gap, std::size_t b, std::size_t e,
                           std::int32_t* __restrict near_i, std::int32_t* __restrict near_j,
                           double* __restrict near_gamma, double* __restrict dx, double* __restrict dy,
                           double* __restrict dz, double* __restrict r2q, std::uint32_t* __restrict slot) {
  std::size_t nn = b, nh = 0, k = b;
#if HWY_TARGET == HWY_AVX3
  const RefreshedPairs v =
      refreshLanes(s, own, nb, gamma, near_gap, k, e, near_i, near_j, near_gamma, dx, dy, dz, r2q, slot, nn);
  nn = v.near_end;
  nh = v.touching;
#endif
  for (; k < e; ++k) {
    const std::int32_t i = own[k], j = nb[k];
    double sx, sy, sz;
    const double r2 = pairSeparation(s, static_cast<std::size_t>(i), static_cast<std::size_t>(j), sx, sy, sz);
    const double rc = s.centre[i].radius + s.centre[j].radius, rn = rc + near_gap;
    dx[nh] = sx; dy[nh] = sy; dz[nh] = sz; r2q[nh] = r2;
    near_i[nn] = i; near_j[nn] = j; near_gamma[nn] = gamma[k];
    slot[nh] = static_cast<std::uint32_t>(nn);
    nn += r2 < rn * rn ? 1 : 0;
    nh += r2 < rc * rc ? 1 : 0;
  }
  return RefreshedPairs{nn, nh};
}

}  // namespace

std::size_t touchingNearPairsPath(const PairPositions& s, const std::int32_t* first, const std::int32_t* second,
                                  std::size_t b, std::size_t e, ContactBlock& q, std::uint32_t* slot) {
  return touchingLoop(s, first, second, b, e, q.dx.data(), q.dy.data(), q.dz.data(), q.r2.data(), slot);
}

RefreshedPairs refreshNearPairsPath(const PairPositions& s, const std::int32_t* own, const std::int32_t* nb,
                                    const double* gamma, double near_gap, std::size_t b, std::size_t e,
                                    std::int32_t* near_i, std::int32_t* near_j, double* near_gamma,
                                    ContactBlock& q, std::uint32_t* slot) {
  return refreshLoop(s, own, nb, gamma, near_gap, b, e, near_i, near_j, near_gamma, q.dx.data(), q.dy.data(),
                     q.dz.data(), q.r2.data(), slot);
}

}  // namespace HWY_NAMESPACE
}  // namespace dem
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace dem {

HWY_EXPORT(touchingNearPairsPath);
HWY_EXPORT(refreshNearPairsPath);

std::size_t touchingNearPairs(const PairPositions& s, const std::int32_t* first, const std::int32_t* second,
                              std::size_t b, std::size_t e, ContactBlock& block, std::uint32_t* slot) {
  return HWY_DYNAMIC_DISPATCH(touchingNearPairsPath)(s, first, second, b, e, block, slot);
}

RefreshedPairs refreshNearPairs(const PairPositions& s, const std::int32_t* own, const std::int32_t* nb,
                                const double* gamma, double near_gap, std::size_t b, std::size_t e,
                                std::int32_t* near_first, std::int32_t* near_second, double* near_gamma,
                                ContactBlock& block, std::uint32_t* slot) {
  return HWY_DYNAMIC_DISPATCH(refreshNearPairsPath)(s, own, nb, gamma, near_gap, b, e, near_first, near_second,
                                                    near_gamma, block, slot);
}

}  // namespace dem
#endif
