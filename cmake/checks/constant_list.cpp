// A known wrong-code bug: GCC 12.2 with AVX-512 enabled builds the constant list
// {1, 1, 1, 0} by broadcasting its first element, so this prints "1 1 1 1 | 2"
// instead of "1 1 1 0 | 2". Compiled by cmake/CompilerChecks.cmake for each target the
// build may use: with its flags, or inside `#pragma GCC target(GR_CHECK_TARGET)`, the
// way the engine's dispatched kernels are built.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#ifdef GR_CHECK_TARGET
#pragma GCC push_options
#pragma GCC target(GR_CHECK_TARGET)
#endif
__attribute__((noinline)) void print(const std::string&, const std::vector<std::int64_t>& v,
                                     const std::vector<unsigned long long>& s) {
  for (auto x : v) std::printf("%ld ", static_cast<long>(x));
  std::printf("| %zu\n", s.size());
}
__attribute__((noinline)) void run() { print("roi", {1, 1, 1, 0}, {2, 2}); }
#ifdef GR_CHECK_TARGET
#pragma GCC pop_options
#endif

int main() { run(); }
