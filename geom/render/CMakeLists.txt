# fishbone_render (geom/render/):
# The deterministic software renderer (specular shading, curvature colours) and PNG output.
# May use: geom/metrics.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_render STATIC ${sources})
target_link_libraries(fishbone_render PUBLIC fishbone_metrics PRIVATE PkgConfig::STB)
