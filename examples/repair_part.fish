#!fishbone
# A real aliased part repaired in one run: fandisk remeshed without feature constraints, so every
# sharp edge is a sawtooth of staircase triangles (data/README.md). Every crease is found
# (features), then each is sharpened in turn (use "repair"): its backbone snapped onto it, a
# feature-aligned grid across it rebuilt as the sharp corner of its two sides, stitched back;
# last, the corner points are rebuilt where the sharpened sides meet.
#
#   fishbone run examples/repair_part.fish --allow-path data --out out
#
# (The mesh is in the repository's data/, outside this folder: a script reads outside its own
# folder only with --allow-path.)
use "repair"

param min_angle = 60     # creases that turn less are left as they are (degrees)

part     = load("../data/fandisk_remeshed.off")
original = load("../data/fandisk.off")      # the clean part it was remeshed from: ground truth
found    = features(part, min_angle = min_angle)
# Each grid runs to its corners, its last ribs turned to the corner's mitre plane
# (docs/corners.md), except where that fails on this part after the earlier repairs (as
# `fishbone features --fish` finds by trying each): the creases listed in `narrower` are mitred
# on a grid of 0.7 x their half-width, those in `narrowest` on 0.5 x, those in
# `short_of_corners` stop short of their corners; those in `to_free_ends` also run on to their
# free ends, where the crease fades out (`free_ends = true`).
narrower = [1, 3, 15, 27, 31]
narrowest = [2, 12]
short_of_corners = [5, 6, 16, 17, 28, 29]
to_free_ends = [4]
fn listed(i, list) = len(filter(list, j => j == i)) > 0
fn width_of(f) = (if listed(f.index, narrower) then 0.7
                  else if listed(f.index, narrowest) then 0.5 else 1) * f.width
fn repaired_by(m, f) = (if listed(f.index, short_of_corners) then sharpen(m, f)
                        else sharpen(m, f, width = width_of(f), mitred = true,
                                     free_ends = listed(f.index, to_free_ends)))
sharpened = fold(found, part, (m, f) => repaired_by(m, f))
# Last, the corner points: each rebuilt from the planes of the sides meeting there (docs/corners.md,
# "Rebuilding the corner point"); a corner that is not one of planes is left as it was, saying why.
repaired = sharpen_corners(sharpened, found)

save repaired to "fandisk_repaired.off"
render picture(part, show = found) to "fandisk_features.png"
render picture(part, beside = repaired, width = 800, height = 700) to "fandisk_before_after.png"
longest  = found[0]
close_up = picture(part, beside = repaired, around = longest.points[8], radius = 0.1, width = 800, height = 600)
render close_up to "fandisk_close_up.png"
# Mean angle (degrees) between face normals and the original's, whole part and near its sharp
# edges (compare: docs/metrics.md).
before = compare(part, original)
after  = compare(repaired, original)
report len(found), before.whole.angle_degrees.mean, after.whole.angle_degrees.mean
report before.band.angle_degrees.mean, after.band.angle_degrees.mean
