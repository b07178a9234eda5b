# UMFPACK for the Stokes system's LU (libsuitesparse-dev, a dependency of libceres-dev).
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
gr_library(continuum Eigen3::Eigen ${UMFPACK_LIBRARY})
target_include_directories(gr_continuum PUBLIC ${UMFPACK_INCLUDE_DIR})
