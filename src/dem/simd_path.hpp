// The instruction set the engine's kernels run (src/dem/README.md): the distance tests
// (touching_pairs.hpp), the contact law's gather, loop and scatter (contact_block.hpp)
// and the integrator's kicks (verlet.hpp) are built once per path and the best path the
// CPU has is taken at run time. Every path gives the same bits, so a path is a speed
// choice only; forcing one compares them on one host.
#pragma once
#include <string>
#include <vector>

namespace dem {

// The paths built into this binary that this CPU can run, best first: on x86-64 some of
// avx512, avx2, sse4 and scalar (the compiler's baseline); on ARM sve, neon, scalar.
std::vector<std::string> availableSimdPaths();

// The path the kernels run now.
std::string simdPath();

// Runs the kernels on `name` from now on: "best" or one of availableSimdPaths().
// Throws std::invalid_argument naming the value and the paths allowed. The environment
// variable GR_SIMD=NAME does the same for a whole process, before its first step.
void useSimdPath(const std::string& name);

}  // namespace dem
