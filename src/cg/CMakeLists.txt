gr_library(cg gr_dem Eigen3::Eigen OpenMP::OpenMP_CXX)
