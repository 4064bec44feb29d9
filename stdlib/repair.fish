#!fishbone
# Repairs of detected features (features(mesh); docs/features.md). Each takes the mesh to repair
# and a feature record and returns the repaired mesh: a backbone through the feature's points
# (closed for a closed feature, so a rim is repaired all round),
# snapped onto its crest line, ribs one mesh spacing apart reaching twice the grid's half-width,
# a grid of 9 samples across the crest -+ the half-width, stitched back. The half-width is the
# record's `width` (sized from the room beside the feature) unless given.
#
#   use "repair"
#   repaired = fold(features(part), part, (m, f) => sharpen(m, f))
#
# Once every feature is repaired, `sharpen_corners(repaired, features(part))` (a builtin of the
# features module) rebuilds the corner points from the sharpened sides (docs/corners.md).
use "profiles"

# The ribs of feature f on mesh m, for a grid of half-width w: mitred, the backbone runs to each
# corner end that has a mitre plane (f.to_corners) and the last ribs there turn to that plane
# (docs/corners.md); otherwise (the default) it stops a half-width short of the corners
# (f.through). A mitred repair reaches the corners but fails more often where an earlier repair
# met the same corner; `fishbone features --fish` tries it first for every feature. With
# free_ends, the backbone also runs on to each free end (where the crease fades out or turns less
# than the detection's min_angle) instead of stopping a half-width short of it: the last ribs
# there are sharpened with their own sides' tangents, so the profile's angle follows the rib's.
fn feature_ribs(m, f, w, mitred = false, free_ends = false) = snapped_ribs(m,
    backbone(m, through = ends_of(f, if mitred then f.to_corners else f.through, free_ends),
             closed = f.closed), f, w, if mitred then f.start.mitre else (0, 0, 0),
    if mitred then f.end.mitre else (0, 0, 0))
# The picks with the free ends' points (f.start.point, f.end.point) put back, with free_ends.
fn ends_of(f, picks, free_ends) = (if not free_ends or f.closed then picks else
    with_ends(picks, f, free_end(f.start, picks[0]), free_end(f.end, picks[len(picks) - 1])))
fn free_end(end, pick) = if end.corner or distance(end.point, pick) == 0 then 0 else 1
fn with_ends(picks, f, a, b) = map(range(len(picks) + a + b), i => if i < a then f.start.point
    else if i >= len(picks) + a then f.end.point else picks[i - a])
fn snapped_ribs(m, picked, f, w, start, end) = ribs_along(m, snap(picked,
    ribs_along(m, picked, f, w, start, end)), f, w, start, end)
fn ribs_along(m, spine, f, w, start, end) = cut(m, spine, step = f.spacing, reach = 2 * w,
                                                start_normal = start, end_normal = end)

fn grid_across(ribs, crest, w) = resample(ribs, trajectory(ribs, offset(-w, from = crest)),
                                          trajectory(ribs, offset(w, from = crest)), samples = 9)
fn half_width(f, width) = if width > 0 then width else f.width

# Resampled on a feature-aligned grid and stitched back: the paper's anti-aliasing.
fn anti_alias(m, f, width = 0, mitred = false, free_ends = false) = resampled(m,
    feature_ribs(m, f, half_width(f, width), mitred, free_ends), half_width(f, width))
fn resampled(m, ribs, w) = stitch(m, grid_across(ribs, trajectory(ribs, crest()), w))

# Rebuilt as the sharp corner of its two sides. Its middle, within `inner` x the half-width of
# the crest on each side, is rebuilt from the tangents fitted outside it (0: sharp_inner).
fn sharpen(m, f, width = 0, mitred = false, inner = 0, free_ends = false) = profiled(m, f,
    half_width(f, width), sharp(), mitred, sharp_inner(f, half_width(f, width), inner), free_ends)

# Where a sharpened middle ends by default: 1.3 mesh spacings from the crest, just past an aliased
# crease's staircase (about one edge wide), so that a curved side's turn between there and the
# crease, which the straight sides miss, is small; at most 0.75 of the half-width, the fraction
# a blend keeps (docs/features.md, "From detection to repair").
fn sharp_inner(f, w, inner) = if inner > 0 then inner else min(0.75, 1.3 * f.spacing / w)

# Rounded by a rolling-ball blend of the given radius.
fn blend(m, f, radius, width = 0, mitred = false, free_ends = false) = profiled(m, f,
    half_width(f, width), fillet(radius), mitred, 0.75, free_ends)

# The grid's middle, within inner x w of the crest, follows `shape` (a profile of
# stdlib/profiles.fish).
fn profiled(m, f, w, shape, mitred, inner, free_ends) = profiled_on(m,
    feature_ribs(m, f, w, mitred, free_ends), w, shape, inner)
fn profiled_on(m, ribs, w, shape, inner) = profiled_crest(m, ribs, trajectory(ribs, crest()), w,
                                                          shape, inner)
# Each side's tangent is the parabola's where its curvature is significant, else the line's
# (tangent_fit = "automatic", docs/reshape.md "Tangents").
# Only the edited middle, between the trajectories at -+ inner x w, is stitched: outside it the
# mesh keeps its own faces, which the resampled grid would only re-chord (docs/reshape.md,
# "Stitching only the edited part").
fn profiled_crest(m, ribs, crest, w, shape, inner) = stitch(m, reshape(grid_across(ribs, crest, w),
    trajectory(ribs, offset(-inner * w, from = crest)), trajectory(ribs, offset(inner * w, from = crest)),
    shape, tangent_fit = "automatic"), edited_only = true)
