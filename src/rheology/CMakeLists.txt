gr_library(rheology gr_cg Eigen3::Eigen)
