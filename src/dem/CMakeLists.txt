gr_library(dem OpenMP::OpenMP_CXX)
# -fno-math-errno changes no value (errno is never read); it lets the contact loop's
# sqrt vectorise.
target_compile_options(gr_dem PRIVATE -fno-math-errno)
