gr_library(dem OpenMP::OpenMP_CXX hwy::hwy)
# -fno-math-errno changes no value (errno is never read); each sqrt of the contact
# law compiles to one instruction, with no errno branch beside it.
target_compile_options(gr_dem PRIVATE -fno-math-errno)
# The kernels built once per instruction set (simd_path.hpp): the paths the compiler
# check allows (cmake/CompilerChecks.cmake), with the flags it asks for.
if(GR_SIMD_DISABLED_TARGETS)
  target_compile_definitions(gr_dem PRIVATE "HWY_DISABLED_TARGETS=${GR_SIMD_DISABLED_TARGETS}")
endif()
set(GR_SIMD_KERNELS contact_block.cpp touching_pairs.cpp verlet.cpp)
if(GR_SIMD_KERNEL_FLAGS)
  set_source_files_properties(${GR_SIMD_KERNELS} PROPERTIES COMPILE_OPTIONS "${GR_SIMD_KERNEL_FLAGS}")
endif()
