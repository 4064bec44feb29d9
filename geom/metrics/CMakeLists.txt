# fishbone_metrics (geom/metrics/):
# Figures of a mesh or a face set: normal jumps, discrete mean curvature, normal noise,
# roughness, distance and normal error against a reference surface, sampled Hausdorff, triangle
# quality, the comparison against a reference mesh (DESIGN.md, Metrics).
# May use: geom/mesh.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_metrics STATIC ${sources})
target_link_libraries(fishbone_metrics PUBLIC fishbone_mesh)
