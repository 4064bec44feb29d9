# fishbone_features (geom/features/):
# Feature detection: creases and blends found at the scale of a band (two-plane fits, cylindrical
# bands with circle fits), traced into ordered polylines with their corners and the room beside
# them; the backbones of the method come from them.
# May use: geom/mesh.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_features STATIC ${sources})
target_link_libraries(fishbone_features PUBLIC fishbone_mesh)
