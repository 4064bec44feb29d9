# A fillet whose radius varies along the feature: 0.1 at the first rib, 0.3 at the last. A
# profile parameter may be a function of the station parameter t in [0, 1] along the backbone.
#
#   fishbone run examples/variable_radius.fish --out out -D r_end=0.4
use "profiles"

param r_start = 0.1
param r_end   = 0.3
param samples = 17

part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 60, reach = 0.8)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.5, from = crest)),
                  trajectory(ribs, offset(0.5, from = crest)), samples = samples)
radius = t => r_start + (r_end - r_start) * t
edited = reshape(grid, trajectory(ribs, offset(-0.375, from = crest)),
                 trajectory(ribs, offset(0.375, from = crest)), fillet(radius))
result = stitch(part, edited)

save result to "box_variable_radius.obj"
save edited to "box_variable_radius_grid.json"
render result to "box_variable_radius.png"
report edited.profile
