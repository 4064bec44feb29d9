# A richer blend (paper, Figure 9 right): the blended edge of a box replaced by line, arc r1,
# arc r2 opening by `angle` degrees, arc r1, line, symmetric about the corner's bisector. The
# two r1 arcs share what is left of the 90 degree turn.
#
#   fishbone run examples/three_arc.fish --out out -D r2=0.5 -D angle=30
use "profiles"

param r1      = 0.1
param r2      = 0.3
param angle   = 40
param samples = 21

part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 60, reach = 0.8)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.5, from = crest)),
                  trajectory(ribs, offset(0.5, from = crest)), samples = samples)
edited = reshape(grid, trajectory(ribs, offset(-0.375, from = crest)),
                 trajectory(ribs, offset(0.375, from = crest)), three_arc(r1, r2, angle))
result = stitch(part, edited)

save result to "box_three_arc.obj"
save edited to "box_three_arc_grid.json"
render result to "box_three_arc.png"
report edited.profile
