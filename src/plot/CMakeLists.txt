gr_library(plot gr_cg Eigen3::Eigen)
