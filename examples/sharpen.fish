#!fishbone
# Sharpening a blended edge: the long blended edge of a randomly sampled box rebuilt as the sharp
# corner of its two faces (the profile `sharp()`, a fillet of radius 0). Every rib gets a sample
# exactly on the box's edge line y = z = 1, both sides of it stay planar.
#
#   fishbone run examples/sharpen.fish --out out
use "profiles"
use "box_edge"

param samples = 17

part   = box()                                  # examples/box_edge.fish
ribs   = edge_ribs(part)
grid   = edge_grid(ribs, samples)
edited = edit_edge(ribs, grid, sharp())
result = stitch(part, edited)

save result to "box_sharpened.obj"
save edited to "box_sharpened_grid.json"
render result to "box_sharpened.png"
report edited.profile
