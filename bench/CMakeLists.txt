# Benchmarks print figures and never assert timings.
add_executable(engine-bench engine_bench.cpp steady_state_cache.cpp restitution_probe.cpp core_latency.cpp)
target_link_libraries(engine-bench PRIVATE gr_io_runs gr_dem gr_cg OpenMP::OpenMP_CXX)
target_compile_definitions(engine-bench PRIVATE GR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(engine-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(lammps-input lammps_input.cpp steady_state_cache.cpp)
target_link_libraries(lammps-input PRIVATE gr_io_runs gr_dem gr_cg)
target_compile_definitions(lammps-input PRIVATE GR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(lammps-input PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The fits' error models on synthetic data: prints bias and coverage per scheme.
add_executable(weighting-study weighting_study.cpp)
target_link_libraries(weighting-study PRIVATE gr_fit)
set_target_properties(weighting-study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Branched members against independent runs of one case: prints how their
# scatter and means compare, field by field.
add_executable(member-independence member_independence.cpp)
target_link_libraries(member-independence PRIVATE gr_io gr_cg)
set_target_properties(member-independence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Branched members against blocks of their own spin-up's steady window: prints
# how the window means of kinetic energy and mean speed scatter.
add_executable(member-series-scatter member_series_scatter.cpp)
target_link_libraries(member-series-scatter PRIVATE gr_io_runs gr_io gr_cg)
set_target_properties(member-series-scatter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The spin-up stop rule replayed on stored runs: drift and remaining approach per check.
add_executable(approach-replay approach_replay.cpp)
target_link_libraries(approach-replay PRIVATE gr_io_runs gr_io gr_cg)
set_target_properties(approach-replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The slowest correlation time of a long run: autocorrelation and block means of its
# mean speed and kinetic energy.
add_executable(series-correlation series_correlation.cpp)
target_link_libraries(series-correlation PRIVATE gr_io_runs gr_io gr_cg)
set_target_properties(series-correlation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
