#!fishbone
# Three sharpened edges meeting at a corner (docs/corners.md): the corner (1, 1, 1) of a box of
# size 2 whose edges and corners are rounded (blend 0.05) and sampled at random, its three
# edges sharpened one after the other, each stitched into the previous result. Each backbone
# runs to the corner; its last ribs turn (cut's end_normal, fan) towards the corner's mitre
# plane, the plane through the corner that halves the angles between this edge and each of the
# other two, so two edges' last ribs meet along the diagonal of the face between them and no
# grid crosses another edge: the three patches tile the corner like a mitred frame.
#
#   fishbone run examples/box_corner.fish --out out
use "profiles"

param w = 0.2          # the grid's half-width across each edge
param mitred = true    # false: the last ribs stay orthogonal to the backbone (for comparison)
param reverse = false  # true: the edges in the other order (C, B, A)

part = blend_box(size = (2, 2, 2), blend = 0.05, faces = 40000, sampling = "random", seed = 3)
corner = (1, 1, 1)

# The plane through the corner halving the angles between edge direction d and each of e1, e2
# (unit directions from the corner along the three edges): its normal.
fn mitre(d, e1, e2) = cross(d + e1, d + e2)

# Each edge: picks on its line ending at the corner, and its direction from the corner.
a = {picks = [(1, 1, -0.6), (1, 1, 0.2), corner], d = (0, 0, -1)}
b = {picks = [(1, -0.6, 1), (1, 0.2, 1), corner], d = (0, -1, 0)}
c = {picks = [(-0.6, 1, 1), (0.2, 1, 1), corner], d = (-1, 0, 0)}

fn end_plane(e, f, g) = if mitred then mitre(e.d, f.d, g.d) else -e.d
fn ribs_of(m, e, f, g) = cut(m, backbone(m, through = e.picks), step = 0.03, reach = 2 * w,
                             end_normal = end_plane(e, f, g))
fn side(ribs, crest, d) = trajectory(ribs, offset(d, from = crest))
fn sharpened(ribs, crest) = reshape(resample(ribs, side(ribs, crest, -w), side(ribs, crest, w), samples = 9),
                                    side(ribs, crest, -0.35 * w), side(ribs, crest, 0.35 * w), sharp())
fn repaired(m, e, f, g) = stitch(m, sharpened(ribs_of(m, e, f, g), trajectory(ribs_of(m, e, f, g), crest())))

order = if reverse then [c, b, a] else [a, b, c]
one   = repaired(part, order[0], order[1], order[2])
two   = repaired(one, order[1], order[0], order[2])
three = repaired(two, order[2], order[0], order[1])

save one to "box_corner_1.off"
save two to "box_corner_2.off"
save three to "box_corner.off"
