# One executable per stage: stages/<name>.cpp -> build/bin/<name-with-dashes>.
file(GLOB STAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${STAGE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "_" "-" exe ${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE gr_io gr_dem gr_cg gr_rheology gr_fit gr_plot gr_continuum)
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
