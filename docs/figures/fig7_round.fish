# Paper, Figure 7: rounding a sharp feature. A crease of 100 degrees, sampled as a scan would
# leave it (jitter across the crease line), resampled on a grid aligned to it; the rib segments
# between the two inner trajectories are replaced by a line-arc-line profile of radius `radius`.
#   bash docs/figures/make.sh   (runs this script, renders its meshes into docs/images/)
use "profiles"

param radius = 0.3

part   = crease(angle = 100, faces = 12000, sampling = "random", seed = 3, aliased = true)
spine  = backbone(part, through = [(-0.8, 0, 0), (0.8, 0, 0)])
ribs   = cut(part, spine, count = 40, reach = 0.7)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.6, from = crest)),
                  trajectory(ribs, offset(0.6, from = crest)), samples = 25)
edited = reshape(grid, trajectory(ribs, offset(-0.45, from = crest)),
                 trajectory(ribs, offset(0.45, from = crest)), fillet(radius), taper = 4)
result = stitch(part, edited)

save part to "fig7_before.obj"
save stitch(part, grid) to "fig7_resampled.obj"
save result to "fig7_rounded.obj"
report edited.profile
