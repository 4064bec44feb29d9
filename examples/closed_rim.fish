#!fishbone
# A closed feature on a real part: the rim of the hole through the anchor's slanted lug
# (data/anchor_remeshed.off: anchor_dense.off remeshed without feature constraints, so the rim's
# sharp 90-degree edge is a staircase of triangles straddling it). A closed backbone through
# eight picks round the rim is snapped onto the crest, the rim is resampled on a grid that is an
# annulus (trajectory a on the lug's face, b down the hole's wall) and rebuilt with
# `fillet(radius)`, by default radius 0 (`sharp()`: both sides planar in every rib's plane, the
# corner on the edge). The result keeps the part's genus (4) and stays closed. docs/closed.md
# has the figures.
#
#   fishbone run examples/closed_rim.fish --allow-path data --out out
#   fishbone run examples/closed_rim.fish --allow-path data --out out -D radius=0.01    (the rim rounded instead)
#
# (Paths are relative to this folder: the real meshes are in the repository's data/.)
use "profiles"

param half = 0.025      # the grid spans the crest -+ half along every rib
param count = 72        # ribs all round the rim (5 degrees apart)
param radius = 0        # the rim's new radius (at most 0.0187: the profile's trajectories)

part = load("../data/anchor_remeshed.off")
# The rim in anchor_dense.off: a circle of radius 0.0975 about the hole's axis (1, 0, 1) / sqrt 2
# through (0.23484, 0, 0.28687), in the lug's face x + z = 0.52171.
centre = (0.23484, 0, 0.28687)
across = (0, 1, 0)
along  = (-0.70711, 0, 0.70711)
fn on_rim(a) = centre + 0.0975 * (cos(a) * across + sin(a) * along)

picked = backbone(part, through = map(range(0, 360, 45), on_rim), closed = true)
first  = cut(part, picked, count = count, reach = 2 * half)
spine  = snap(picked, first)
ribs   = cut(part, spine, count = count, reach = 2 * half)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-half, from = crest)),
                  trajectory(ribs, offset(half, from = crest)), samples = 9)
edited = reshape(grid, trajectory(ribs, offset(-0.75 * half, from = crest)),
                 trajectory(ribs, offset(0.75 * half, from = crest)), fillet(radius))
result = stitch(part, edited)

save result to "closed_rim.off"
save noise(part, grid) to "closed_rim_noise_before.json"
save noise(result, edited) to "closed_rim_noise.json"
render result to "closed_rim.png"
report edited.profile
