// A sphere's motion (v, w) or load (f, T) as one cache line of eight doubles,
//   lanes 0-2: the translational part,  lane 3: 0,
//   lanes 4-6: the rotational part,     lane 7: 0,
// so that a contact reads or updates each of its two spheres in one line, and each
// lane-wise operation is one 512-bit instruction (two 256-bit ones, or four 128-bit
// ones, on a narrower path). Lanes 3 and 7 stay 0 through every operation below.
//
// Every operation is forced inline: the engine's dispatched kernels (src/dem/README.md)
// call them inside their own instruction set, never an out-of-line copy built for
// another (whose calling convention for a 64-byte vector differs).
#pragma once
#include "dem/vec3.hpp"

namespace dem {

// 64-byte aligned on every path: GCC aligns a vector type to at most the widest
// register the file is built for, and the paths must agree on the layout.
struct alignas(64) Lanes8 {
  // GCC's vector extension: portable, lowered to the widest vectors the path has
  typedef double Vector __attribute__((vector_size(64), aligned(64)));
  Vector v = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

  [[gnu::always_inline]] Vec3 linear() const { return {v[0], v[1], v[2]}; }
  [[gnu::always_inline]] Vec3 angular() const { return {v[4], v[5], v[6]}; }
  [[gnu::always_inline]] void setLinear(Vec3 a) { v[0] = a.x; v[1] = a.y; v[2] = a.z; }
  [[gnu::always_inline]] void setAngular(Vec3 a) { v[4] = a.x; v[5] = a.y; v[6] = a.z; }
};

// (s, s, s, s, t, t, t, t): scales the two parts apart (lanes 3 and 7 meet zeros).
// Two broadcasts and a blend, not a list of eight: a path built without SLP
// vectorisation (cmake/CompilerChecks.cmake) would assemble the list on the stack.
[[gnu::always_inline]] inline Lanes8 splat(double s, double t) {
  const Lanes8::Vector zero = {};
  return Lanes8{__builtin_shufflevector(zero + s, zero + t, 0, 1, 2, 3, 12, 13, 14, 15)};
}

// a b + c lane by lane, the product rounded, then the sum: never fused, so that every
// instruction set, with FMA or without, gives the same bits (CMakeLists.txt).
[[gnu::always_inline]] inline Lanes8 mulAdd(const Lanes8& a, const Lanes8& b, const Lanes8& c) {
  return Lanes8{a.v * b.v + c.v};
}

[[gnu::always_inline]] inline Lanes8 operator*(const Lanes8& a, const Lanes8& b) { return Lanes8{a.v * b.v}; }
[[gnu::always_inline]] inline Lanes8 operator+(const Lanes8& a, const Lanes8& b) { return Lanes8{a.v + b.v}; }

}  // namespace dem
