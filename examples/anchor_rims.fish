#!fishbone
# Sharpening closed rims of an aliased CAD part: the rims of holes of data/anchor_remeshed.off
# (anchor_dense.off remeshed isotropically without feature constraints, genus 4), measured
# against its clean original data/anchor_dense.off. Each rim is picked by eight points on the
# circle read off the part (its centre, axis and radius, a few decimals), given a closed backbone
# (docs/closed.md), snapped onto the crest, resampled on an annulus grid of half-width w with the
# reach a user tries first (twice w), its corner rebuilt by sharp() and stitched into the part on
# its own. docs/real-meshes.md ("Closed rims") has the figures and the pictures.
#
#   fishbone run examples/anchor_rims.fish --allow-path data --out out
use "profiles"
use "real_edges"

param w = 0.04                # the grid's half-width across a rim
param reach_factor = 2        # reach = reach_factor x the half-width
param pick_shift = (0, 0, 0)  # added to every pick (how far a user's clicks may stray)
param inner = 0.35            # sharp() between the crest -+ inner x the half-width
param count = 72              # ribs all round a rim (5 degrees apart)

part  = load("../data/anchor_remeshed.off")
truth = load("../data/anchor_dense.off")

# A rim: the circle of radius r about `centre` in the plane spanned by the unit vectors a and b.
fn on_rim(rim, t) = rim.centre + rim.r * (cos(t) * rim.a + sin(t) * rim.b)
fn rim_picks(rim) = map(range(8), k => on_rim(rim, 45 * k))
# The rim's measured line: the circle closed on itself (compare(): a closed `near` has no ends).
fn rim_line(rim) = map(range(73), k => on_rim(rim, 5 * (k % 72)))

# The closed backbone through the picks, snapped onto the crest; ribs cut again round it.
fn rim_spine(part, picks) = backbone(part, through = picks, closed = true)
fn rim_ribs(part, picks, count, reach) = (
  let spine = rim_spine(part, picks),
      first = cut(part, spine, count = count, reach = reach)
  in cut(part, snap(spine, first), count = count, reach = reach))
# The rim's sharpened annulus grid (side() and crest_of() of real_edges.fish).
fn rim_patch(part, rim, reach_factor = 2, shift = (0, 0, 0)) = (
  let ribs = rim_ribs(part, map(rim_picks(rim), p => p + shift), count, reach_factor * w),
      grid = resample(ribs, side(ribs, -w), side(ribs, w), samples = 9)
  in reshape(grid, side(ribs, -inner * w), side(ribs, inner * w), sharp()))

# The lug's blind hole (radius 0.0975, axis (1, 0, 1) / sqrt 2, 0.25 deep): its rim in the lug's
# face (convex) and its bottom's rim (concave).
lug_rim    = {name = "lug hole, rim in the lug's face (convex 90 degrees)",
              centre = (0.2348, 0, 0.2869), a = (0, 1, 0), b = (-0.7071, 0, 0.7071), r = 0.0975}
lug_bottom = {name = "lug hole, rim of its bottom (concave 90 degrees)",
              centre = (0.0581, 0, 0.1101), a = (0, 1, 0), b = (-0.7071, 0, 0.7071), r = 0.0975}
# A hole through the plate (radius 0.06, axis z): its rims in the plate's lower and upper faces.
plate_lower = {name = "plate hole x = -0.375, y = -0.1875, rim in the lower face (convex 90 degrees)",
               centre = (-0.375, -0.1875, -0.1033), a = (1, 0, 0), b = (0, 1, 0), r = 0.06}
plate_upper = {name = "plate hole x = -0.375, y = -0.1875, rim in the upper face (convex 90 degrees)",
               centre = (-0.375, -0.1875, 0.0217), a = (1, 0, 0), b = (0, 1, 0), r = 0.06}

rims = [lug_rim, lug_bottom, plate_lower, plate_upper]
patches = map(rims, r => rim_patch(part, r, reach_factor, shift = pick_shift))
results = map(patches, p => stitch(part, p))
lines = map(rims, r => {name = r.name, line = rim_line(r)})
table = map(range(len(rims)), k => figures(part, results[k], truth, lines[k], w))
# All four in one part, each stitched into the result of the one before.
all_rims = fold(patches, part, (m, p) => stitch(m, p))

save results[0] to "anchor_lug_rim.off"
save results[1] to "anchor_lug_bottom.off"
save results[2] to "anchor_plate_lower.off"
save results[3] to "anchor_plate_upper.off"
save all_rims to "anchor_rims_all.off"
save {rims = table} to "anchor_rims.json"
report table[0], table[1], table[2], table[3]
