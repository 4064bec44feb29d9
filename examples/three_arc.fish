#!fishbone
# A richer blend (paper, Figure 9 right): the blended edge of a box replaced by line, arc r1,
# arc r2 opening by `angle` degrees, arc r1, line, symmetric about the corner's bisector. The
# two r1 arcs share what is left of the 90 degree turn.
#
#   fishbone run examples/three_arc.fish --out out -D r2=0.5 -D angle=30
use "profiles"
use "box_edge"

param r1      = 0.1
param r2      = 0.3
param angle   = 40
param samples = 21

part   = box()                                  # examples/box_edge.fish
ribs   = edge_ribs(part)
grid   = edge_grid(ribs, samples)
edited = edit_edge(ribs, grid, three_arc(r1, r2, angle))
result = stitch(part, edited)

save result to "box_three_arc.obj"
save edited to "box_three_arc_grid.json"
render result to "box_three_arc.png"
report edited.profile
