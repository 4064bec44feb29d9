# fishbone_profile (geom/profile/):
# Feature modelling: 2D Hermite profiles (fillet, sharp, chamfer, three_arc, the general
# solver) and reshape, which applies them rib by rib to a grid.
# May use: geom/method.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_profile STATIC ${sources})
target_link_libraries(fishbone_profile PUBLIC fishbone_method)
