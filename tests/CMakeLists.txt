# One GoogleTest executable per folder: tests/<area>/*.cpp -> test_<area>, linked
# against gr_<area> when that library exists (so one area builds without the
# others) and against everything for the integration folders.
include(GoogleTest)
file(GLOB TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area_dir ${TEST_AREAS})
  if(IS_DIRECTORY ${area_dir})
    get_filename_component(area ${area_dir} NAME)
    file(GLOB area_sources CONFIGURE_DEPENDS ${area_dir}/*.cpp)
    if(area_sources)
      add_executable(test_${area} ${area_sources})
      if(TARGET gr_${area} AND NOT area STREQUAL "io")
        target_link_libraries(test_${area} PRIVATE gr_${area} GTest::gtest_main)
      else()
        target_link_libraries(test_${area} PRIVATE gr_io_runs gr_io_fit gr_io_continuum gr_dem gr_cg gr_rheology gr_fit
                              GTest::gtest_main)
      endif()
      target_compile_definitions(test_${area} PRIVATE GR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                 GR_BINARY_DIR="${CMAKE_BINARY_DIR}")
      set_target_properties(test_${area} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
      # One OpenMP thread per test process: ctest -j runs several at once (tests that
      # compare thread counts set their own). A test that hangs (a schedule that waits
      # for a chunk no thread will run) fails after 10 minutes instead of holding CI.
      gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${area} ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 600)
    endif()
  endif()
endforeach()

# The integration tests run the stage executables: build those first.
foreach(pair "cg_integration:coarse-grain" "rheology_integration:transform" "fit_integration:fit"
             "io:simulate" "io:coarse-grain-frames")
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 area)
  list(GET parts 1 exe)
  if(TARGET test_${area} AND TARGET ${exe})
    add_dependencies(test_${area} ${exe})
  endif()
endforeach()
