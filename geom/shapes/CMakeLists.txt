# fishbone_shapes (geom/shapes/):
# The test shapes with exact reference surfaces (cylinder, blend_box, curved_blend, crease)
# in their samplings (aligned, random, decimated).
# May use: geom/mesh.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_shapes STATIC ${sources})
target_link_libraries(fishbone_shapes PUBLIC fishbone_mesh)
