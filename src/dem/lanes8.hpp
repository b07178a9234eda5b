// A sphere's motion (v, w) or load (f, T) as one cache line of eight doubles,
//   lanes 0-2: the translational part,  lane 3: 0,
//   lanes 4-6: the rotational part,     lane 7: 0,
// so that a contact reads or updates each of its two spheres in one line, and each
// lane-wise operation is one 512-bit instruction (two 256-bit ones, or four 128-bit
// ones, where the CPU has no AVX-512). Lanes 3 and 7 stay 0 through every operation
// below.
#pragma once
#include <cmath>

#if defined(__AVX512F__) || defined(__FMA__)
#include <immintrin.h>
#endif

#include "dem/vec3.hpp"

namespace dem {

struct Lanes8 {
  // GCC's vector extension: portable, lowered to the widest vectors the target has
  typedef double Vector __attribute__((vector_size(64)));
  Vector v = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

  Vec3 linear() const { return {v[0], v[1], v[2]}; }
  Vec3 angular() const { return {v[4], v[5], v[6]}; }
  void setLinear(Vec3 a) { v[0] = a.x; v[1] = a.y; v[2] = a.z; }
  void setAngular(Vec3 a) { v[4] = a.x; v[5] = a.y; v[6] = a.z; }
};

// (s, s, s, s, t, t, t, t): scales the two parts apart (lanes 3 and 7 meet zeros).
inline Lanes8 splat(double s, double t) {
#if defined(__AVX512F__)
  return Lanes8{_mm512_mask_blend_pd(0xF0, _mm512_set1_pd(s), _mm512_set1_pd(t))};
#else
  return Lanes8{Lanes8::Vector{s, s, s, s, t, t, t, t}};
#endif
}

// a b + c lane by lane, rounded once per lane (as std::fma).
inline Lanes8 fma(const Lanes8& a, const Lanes8& b, const Lanes8& c) {
#if defined(__AVX512F__)
  return Lanes8{_mm512_fmadd_pd(a.v, b.v, c.v)};
#elif defined(__FMA__)
  const __m256d* pa = reinterpret_cast<const __m256d*>(&a.v);
  const __m256d* pb = reinterpret_cast<const __m256d*>(&b.v);
  const __m256d* pc = reinterpret_cast<const __m256d*>(&c.v);
  Lanes8 r;
  __m256d* pr = reinterpret_cast<__m256d*>(&r.v);
  pr[0] = _mm256_fmadd_pd(pa[0], pb[0], pc[0]);
  pr[1] = _mm256_fmadd_pd(pa[1], pb[1], pc[1]);
  return r;
#else
  Lanes8 r;
  for (int k = 0; k < 8; ++k) r.v[k] = std::fma(a.v[k], b.v[k], c.v[k]);
  return r;
#endif
}

inline Lanes8 operator*(const Lanes8& a, const Lanes8& b) { return Lanes8{a.v * b.v}; }
inline Lanes8 operator+(const Lanes8& a, const Lanes8& b) { return Lanes8{a.v + b.v}; }

}  // namespace dem
