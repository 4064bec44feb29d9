# fishbone_geom: meshes, IO, generators, metrics, rendering and the resampling method.
# No parsing of scripts, no printing; files only through the mesh IO module (geom/io.h).
file(GLOB FISHBONE_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_geom STATIC ${FISHBONE_GEOM_SOURCES})
target_link_libraries(fishbone_geom
  PUBLIC fishbone_options OpenMeshCore Eigen3::Eigen fmt::fmt
  PRIVATE OpenMeshTools PkgConfig::STB)
