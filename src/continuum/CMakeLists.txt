# UMFPACK for the Stokes system's LU (libsuitesparse-dev, a dependency of libceres-dev).
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_package(Threads REQUIRED)  # solve_batch: independent solves on several cores
gr_library(continuum Eigen3::Eigen ${UMFPACK_LIBRARY} Threads::Threads)
target_include_directories(gr_continuum PUBLIC ${UMFPACK_INCLUDE_DIR})
