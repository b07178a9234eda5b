gr_library(dem OpenMP::OpenMP_CXX)
