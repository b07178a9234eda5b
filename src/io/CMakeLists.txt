gr_library(io gr_dem gr_cg gr_rheology gr_fit nlohmann_json::nlohmann_json OpenSSL::Crypto ${HDF5_C_LIBRARIES})
target_include_directories(gr_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gr_io PRIVATE GR_GIT_DESCRIBE="${GR_GIT_DESCRIBE}")
