#include "dem/simd_path.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace dem {
namespace {

std::string pathName(std::int64_t target) {
  switch (target) {
#if HWY_ARCH_X86
    case HWY_AVX3_DL:
      return "avx512_dl";
    case HWY_AVX3:
      return "avx512";
    case HWY_AVX2:
      return "avx2";
    case HWY_SSE4:
      return "sse4";
    case HWY_SSSE3:
      return "ssse3";
#endif
#if HWY_ARCH_ARM
    case HWY_SVE2_128:
      return "sve2_128";
    case HWY_SVE_256:
      return "sve_256";
    case HWY_SVE2:
      return "sve2";
    case HWY_SVE:
      return "sve";
    case HWY_NEON:
      return "neon";
#endif
    case HWY_EMU128:
    case HWY_SCALAR:
      return "scalar";
    default:
      return hwy::TargetName(target);
  }
}

// The targets of a mask, best (lowest bit) first.
std::vector<std::int64_t> targetsOf(std::int64_t mask) {
  std::vector<std::int64_t> out;
  for (; mask != 0; mask &= mask - 1) out.push_back(mask & -mask);
  return out;
}

std::vector<std::string> namesOf(std::int64_t mask) {
  std::vector<std::string> out;
  for (const std::int64_t t : targetsOf(mask)) out.push_back(pathName(t));
  return out;
}

std::int64_t forced_target = 0;  // the path useSimdPath() set; 0: the best
std::int64_t runnable = 0;       // what this CPU runs of what was built, read once
bool environment_read = false;   // GR_SIMD, read once before the first choice

// Highway's choice follows its supported set: one target forced, or the CPU's (0).
void choose(std::int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

// Read before any path is forced, so the CPU's own set (Highway's follows the forcing).
std::int64_t runnableTargets() {
  if (runnable == 0) runnable = hwy::SupportedTargets() & HWY_TARGETS;
  return runnable;
}

void force(const std::string& name) {
  std::string allowed = "best";
  for (const std::int64_t t : targetsOf(runnableTargets())) {
    if (name == "best" || pathName(t) == name) {
      forced_target = name == "best" ? 0 : t;
      choose(forced_target);
      return;
    }
    allowed += ", " + pathName(t);
  }
  throw std::invalid_argument("SIMD path '" + name + "' is not one this CPU and build can run; allowed: " + allowed);
}

// GR_SIMD=NAME in the environment forces a path for a whole process (a stage run by
// make), as useSimdPath(NAME) would; an explicit useSimdPath() comes after it and wins.
void readEnvironment() {
  if (environment_read) return;
  environment_read = true;
  runnableTargets();
  if (const char* name = std::getenv("GR_SIMD")) {
    try {
      force(name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("GR_SIMD: ") + e.what());
    }
  }
}

}  // namespace

std::vector<std::string> availableSimdPaths() {
  readEnvironment();
  return namesOf(runnableTargets());
}

std::string simdPath() {
  readEnvironment();
  return pathName(forced_target != 0 ? forced_target : targetsOf(runnableTargets()).front());
}

void useSimdPath(const std::string& name) {
  readEnvironment();
  force(name);
}

}  // namespace dem
