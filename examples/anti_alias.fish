#!fishbone
# Anti-aliasing a generated scan: a box whose edges are rolling-ball blends of radius 0.3,
# sampled at random as a scanner or a decimator would leave it (normal noise all along the
# blends). One long edge is resampled on a grid aligned to the feature and stitched back.
#
#   fishbone run examples/anti_alias.fish --out out
#   fishbone run examples/anti_alias.fish --out out -D samples=25

param samples = 17                               # samples across the feature on every rib
param ribs_count = 60

part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = ribs_count, reach = 0.8)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.5, from = crest))
right  = trajectory(ribs, offset( 0.5, from = crest))
grid   = resample(ribs, left, right, samples = samples)
result = stitch(part, grid)

save part to "anti_alias_before.obj"
save result to "anti_alias.obj"
save noise(result, grid) to "anti_alias.json"
render part to "anti_alias_before.png"
render result to "anti_alias.png"
report noise(part, grid), noise(result, grid)
