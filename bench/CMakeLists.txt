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

# bench_peers (docs/benchmarks.md): fishbone side by side with CGAL, built only where CGAL is
# found (Debian: libcgal-dev, header-only). CGAL is compiled in peers_cgal.cpp alone, with its
# flags; the rest of the benchmark and the libraries never see it.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_library(fishbone_peers_cgal STATIC peers_cgal.cpp)
  target_include_directories(fishbone_peers_cgal PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fishbone_peers_cgal PRIVATE CGAL::CGAL fishbone_options)
  # GCC's middle-end warnings fire inside CGAL's and Boost's inlined headers (Surface_mesh index
  # comparisons, Boost.Graph edge descriptors), where -isystem does not reach them.
  # (Source options come after the target's, so these follow fishbone_options' warnings.)
  set_source_files_properties(peers_cgal.cpp PROPERTIES
    COMPILE_OPTIONS "-Wno-null-dereference;-Wno-maybe-uninitialized")
  add_executable(bench_peers peers.cpp)
  target_link_libraries(bench_peers PRIVATE fishbone_stdlib fishbone_peers_cgal)
endif()
