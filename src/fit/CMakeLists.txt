gr_library(fit Ceres::ceres Eigen3::Eigen)
