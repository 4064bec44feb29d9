# Sharpening a blended edge: the long blended edge of a randomly sampled box rebuilt as the sharp
# corner of its two faces (the profile `sharp()`, a fillet of radius 0). Every rib gets a sample
# exactly on the box's edge line y = z = 1, both sides of it stay planar.
#
#   fishbone run examples/sharpen.fish --out out
use "profiles"

param samples = 17

part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 60, reach = 0.8)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.5, from = crest)),
                  trajectory(ribs, offset(0.5, from = crest)), samples = samples)
edited = reshape(grid, trajectory(ribs, offset(-0.375, from = crest)),
                 trajectory(ribs, offset(0.375, from = crest)), sharp())
result = stitch(part, edited)

save result to "box_sharpened.obj"
save edited to "box_sharpened_grid.json"
render result to "box_sharpened.png"
report edited.profile
