# The geometry core, one library per stage of DESIGN.md's pipeline (see geom/README.md). No parsing
# of scripts, no printing; files only through the mesh IO of geom/mesh/. Dependencies run one way:
#   mesh <- shapes, metrics, features;  metrics <- method, render;  method <- profile, stitch
foreach(stage mesh shapes metrics method profile stitch render features)
  add_subdirectory(${stage})
endforeach()

# fishbone_geom: the whole core, for clients that use all of it (stdlib, tests, benchmarks).
add_library(fishbone_geom INTERFACE)
target_link_libraries(fishbone_geom INTERFACE fishbone_mesh fishbone_shapes fishbone_metrics
  fishbone_method fishbone_profile fishbone_stitch fishbone_render fishbone_features)
