# fishbone_method (geom/method/):
# The resampling method of Botsch & Kobbelt 2001 from backbone to grid: spline and backbone,
# stations, plane cuts and ribs by local tracing, trajectories (offset, orthogonal, crest,
# through), snap, untangle, the grid, its smoothing, its patch triangulation and the grid's
# along-feature variation.
# May use: geom/mesh, geom/metrics.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_method STATIC ${sources})
target_link_libraries(fishbone_method PUBLIC fishbone_mesh fishbone_metrics)
