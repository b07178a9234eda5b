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
[[gnu::always_inline]] inline double pairSeparation(const PairPositions& s, std::size_t i, std::size_t j, double& dx,
                                                    double& dy, double& dz) {
  dx = Domain::nearImage(s.x[j] - s.x[i], s.x_length);
  dy = s.y[j] - s.y[i];
  dz = Domain::nearImage(s.z[j] - s.z[i], s.z_length);
  return dx * dx + dy * dy + dz * dz;
}

#if HWY_TARGET == HWY_AVX3
// AVX-512 only: its gathers and compresses beat the scalar loop (bench/README.md); on
// AVX2 the gathers lose to it.
// GCC 12's gather intrinsics start from an undefined vector, and -O3 warns of it as
// "may be used uninitialized" (a false alarm in the system header).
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

// touchingLoop's pairs a vector at a time: the centres and radii gathered, the
// touching pairs' lanes moved first and stored, all lanes at once (the block's arrays
// hold every pair). Returns the count; h is where it stopped.
std::size_t touchingLanes(const PairPositions& s, const std::int32_t* __restrict ni, const std::int32_t* __restrict nj,
                          std::size_t& h, std::size_t e, double* __restrict dx, double* __restrict dy,
                          double* __restrict dz, double* __restrict r2, std::uint32_t* __restrict slot) {
  std::size_t nh = 0;
  const VecD Lx = _mm512_set1_pd(s.x_length), Lz = _mm512_set1_pd(s.z_length);
  const VecD hx = _mm512_set1_pd(0.5 * s.x_length), hz = _mm512_set1_pd(0.5 * s.z_length);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; h + kLanes <= e; h += kLanes) {
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ni + h));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nj + h));
    auto gather = [&](const double* a, __m256i v) { return _mm512_i32gather_pd(v, a, 8); };
    const VecD sx = nearImageLanes(_mm512_sub_pd(gather(s.x, vj), gather(s.x, vi)), Lx, hx);
    const VecD sy = _mm512_sub_pd(gather(s.y, vj), gather(s.y, vi));
    const VecD sz = nearImageLanes(_mm512_sub_pd(gather(s.z, vj), gather(s.z, vi)), Lz, hz);
    const VecD d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(sx, sx), _mm512_mul_pd(sy, sy)), _mm512_mul_pd(sz, sz));
    const VecD rc = _mm512_add_pd(gather(s.radius, vi), gather(s.radius, vj));
    const MaskD touch = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(rc, rc), _CMP_LT_OQ);
    _mm512_storeu_pd(dx + nh, _mm512_maskz_compress_pd(touch, sx));
    _mm512_storeu_pd(dy + nh, _mm512_maskz_compress_pd(touch, sy));
    _mm512_storeu_pd(dz + nh, _mm512_maskz_compress_pd(touch, sz));
    _mm512_storeu_pd(r2 + nh, _mm512_maskz_compress_pd(touch, d2));
    const __m256i slots = _mm256_add_epi32(iota, _mm256_set1_epi32(static_cast<std::int32_t>(h)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(slot + nh), _mm256_maskz_compress_epi32(touch, slots));
    nh += static_cast<std::size_t>(__builtin_popcount(touch));
  }
  return nh;
}
#pragma GCC diagnostic pop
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
#endif
  for (; h < e; ++h) {
    const std::size_t i = static_cast<std::size_t>(ni[h]), j = static_cast<std::size_t>(nj[h]);
    double sx, sy, sz;
    const double d2 = pairSeparation(s, i, j, sx, sy, sz), rc = s.radius[i] + s.radius[j];
    dx[nh] = sx; dy[nh] = sy; dz[nh] = sz; r2[nh] = d2;
    slot[nh] = static_cast<std::uint32_t>(h);
    nh += d2 < rc * rc ? 1 : 0;
  }
  return nh;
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
  // every listed pair, keeping the near ones in place from b on (a touching pair is near)
  std::size_t nn = b, nh = 0;
  for (std::size_t k = b; k < e; ++k) {
    const std::int32_t i = own[k], j = nb[k];
    double sx, sy, sz;
    const double r2 = pairSeparation(s, static_cast<std::size_t>(i), static_cast<std::size_t>(j), sx, sy, sz);
    const double rc = s.radius[i] + s.radius[j], rn = rc + near_gap;
    q.dx[nh] = sx; q.dy[nh] = sy; q.dz[nh] = sz; q.r2[nh] = r2;
    near_i[nn] = i; near_j[nn] = j; near_gamma[nn] = gamma[k];
    slot[nh] = static_cast<std::uint32_t>(nn);
    nn += r2 < rn * rn ? 1 : 0;
    nh += r2 < rc * rc ? 1 : 0;
  }
  return RefreshedPairs{nn, nh};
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
