gr_library(dem OpenMP::OpenMP_CXX)
# -fno-math-errno changes no value (errno is never read); each sqrt of the contact
# law compiles to one instruction, with no errno branch beside it.
target_compile_options(gr_dem PRIVATE -fno-math-errno)
