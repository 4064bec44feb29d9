# fishbone_stitch (geom/stitch/):
# Replacing a region of a target mesh by a grid's patch, watertight: the boundary embedded
# as surface paths, the region cut out, the seam mended, the faces replaced in place, and the
# one polygon triangulator the cut and the seam share.
# May use: geom/method, geom/metrics.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fishbone_stitch STATIC ${sources})
target_link_libraries(fishbone_stitch PUBLIC fishbone_method fishbone_metrics)
