# One library per concern. Include direction (STYLE.md): stages -> io and the
# physics folders; io -> the physics structs; rheology -> cg -> dem; fit alone.
# gr_library(NAME DEPS...) builds every .cpp of the calling folder into gr_NAME
# (a header-only interface library while the folder has no .cpp yet).
function(gr_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(sources)
    add_library(gr_${name} STATIC ${sources})
    target_include_directories(gr_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(gr_${name} PUBLIC ${ARGN})
  else()
    add_library(gr_${name} INTERFACE)
    target_include_directories(gr_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(gr_${name} INTERFACE ${ARGN})
  endif()
endfunction()

add_subdirectory(dem)
add_subdirectory(cg)
add_subdirectory(rheology)
add_subdirectory(plot)
add_subdirectory(fit)
add_subdirectory(io)
add_subdirectory(continuum)
