# Paper, Figure 7: rounding a sharp feature. A crease of 100 degrees, sampled as a scan would
# leave it (jitter across the crease line), resampled on a grid aligned to it; the rib segments
# between the two inner trajectories are replaced by a line-arc-line profile of radius `radius`.
#   bash docs/figures/make.sh   (runs this script, renders its meshes into docs/images/)
use "profiles"
use "aliased_crease"

param radius = 0.3

part   = crease_part()                               # docs/figures/aliased_crease.fish
ribs   = crease_ribs(part)
grid   = crease_grid(ribs)
edited = edit_crease(ribs, grid, fillet(radius))
result = stitch(part, edited)

save part to "fig7_before.obj"
save stitch(part, grid) to "fig7_resampled.obj"
save result to "fig7_rounded.obj"
report edited.profile
