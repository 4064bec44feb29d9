#!fishbone
# A fillet whose radius varies along the feature: 0.1 at the first rib, 0.3 at the last. A
# profile parameter may be a function of the station parameter t in [0, 1] along the backbone.
#
#   fishbone run examples/variable_radius.fish --out out -D r_end=0.4
use "profiles"
use "box_edge"

param r_start = 0.1
param r_end   = 0.3
param samples = 17

part   = box()                                  # examples/box_edge.fish
ribs   = edge_ribs(part)
grid   = edge_grid(ribs, samples)
radius = t => r_start + (r_end - r_start) * t
edited = edit_edge(ribs, grid, fillet(radius))
result = stitch(part, edited)

save result to "box_variable_radius.obj"
save edited to "box_variable_radius_grid.json"
render result to "box_variable_radius.png"
report edited.profile
