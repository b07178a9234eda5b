# io in five libraries, so that a stage links only what it reads and writes, and an
# edit of one physics folder relinks (and so reruns) only the stages that use it.
#   gr_io            files, HDF5, manifests, numbers as text, settings, the stages' inputs,
#                    the fit stage's points files
#   gr_io_runs       configs, run files, checkpoints, branch origins (dem + cg)
#   gr_io_fit        the fit stage's settings, inputs and results (fit)
#   gr_io_rheology   the transform's reading of fields files (rheology)
#   gr_io_continuum  the continuum stage's laws and outputs (continuum)
add_library(gr_io STATIC atomic_file.cpp h5_file.cpp manifest.cpp sha256.cpp number_text.cpp
            stage_inputs.cpp settings_reader.cpp fit_points.cpp)
target_include_directories(gr_io PUBLIC ${CMAKE_SOURCE_DIR}/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(gr_io PUBLIC nlohmann_json::nlohmann_json OpenSSL::Crypto CLI11::CLI11 ${HDF5_C_LIBRARIES})
target_compile_definitions(gr_io PRIVATE GR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_library(gr_io_runs STATIC config_json.cpp run_file.cpp checkpoint.cpp branch_origin.cpp steadiness_json.cpp
            ensemble_files.cpp)
target_link_libraries(gr_io_runs PUBLIC gr_io gr_dem gr_cg)

add_library(gr_io_fit STATIC fit_case.cpp fit_settings_json.cpp fits_json.cpp)
target_link_libraries(gr_io_fit PUBLIC gr_io gr_fit)

add_library(gr_io_rheology STATIC rheology_fields.cpp)
target_link_libraries(gr_io_rheology PUBLIC gr_io gr_rheology)

add_library(gr_io_continuum STATIC continuum_laws.cpp continuum_output.cpp continuum_incline.cpp continuum_bin.cpp)
target_link_libraries(gr_io_continuum PUBLIC gr_io gr_continuum)
