gr_library(plot gr_io gr_cg gr_continuum gr_fit Eigen3::Eigen nlohmann_json::nlohmann_json)
