# fishbone_mesh (geom/mesh/):
# The mesh type and everything a mesh file needs: the triangle soup, exact OBJ/OFF/PLY/STL reading and writing,
# validation and repair, the one number formatter, points on a surface, the reference-surface
# interface, the error types, the seeded random engine.
# May use: nothing of geom/.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_mesh STATIC ${sources})
target_link_libraries(fishbone_mesh PUBLIC fishbone_options OpenMeshCore Eigen3::Eigen fmt::fmt)
