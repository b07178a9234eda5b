gr_library(continuum Eigen3::Eigen)
