# Benchmarks print figures; they are not part of the test suite (speed is not asserted by tests).
file(GLOB FISHBONE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${FISHBONE_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^bench_(reevaluate|real_edges)")
    target_link_libraries(${name} PRIVATE fishbone_stdlib)  # the interpreter with its builtins
  else()
    target_link_libraries(${name} PRIVATE fishbone_geom OpenMeshTools)
    target_compile_definitions(${name} PRIVATE FISHBONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
