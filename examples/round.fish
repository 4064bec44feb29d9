#!fishbone
# The example of the language reference: rounding a blended edge.
#   fishbone run examples/round.fish --out out -D radius=0.4
# Round the long blended edge of a box with a rolling-ball blend of radius `radius`.
use "profiles"                                  # stdlib/profiles.fish

param radius  = 0.25                            # fishbone run box.fish -D radius=0.4
param samples = 17

part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 60, reach = 0.8)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.5, from = crest))
right  = trajectory(ribs, offset( 0.5, from = crest))
grid   = resample(ribs, left, right, samples = samples)
inner  = [trajectory(ribs, offset(-0.375, from = crest)), trajectory(ribs, offset(0.375, from = crest))]
edited = reshape(grid, inner[0], inner[1], fillet(radius))
result = stitch(part, edited)

save result to "box_rounded.obj"
save noise(result, edited) to "box_rounded.json"
render result to "box_rounded.png"
report noise(part, grid), noise(result, edited)
