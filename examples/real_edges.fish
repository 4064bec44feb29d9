#!fishbone
# Sharpening a sharp edge of a real, aliased CAD part (issue 10): a backbone through a few
# picked points, snapped onto the crest, ribs cut again, a grid of half-width w across the edge
# and the two tangent planes' corner rebuilt (sharp()) between inner trajectories at inner x w
# from the crest. The crest's offsets stop before a neighbouring feature (the grid narrows
# there, with a warning). A module: `use "real_edges"` from a script in this folder
# (fandisk_edges.fish, anchor_edges.fish).
use "profiles"

fn picked(part, picks) = backbone(part, through = picks)
fn first_ribs(part, picks, count, reach) = cut(part, picked(part, picks), count = count, reach = reach)
fn snapped(part, picks, count, reach) = snap(picked(part, picks), first_ribs(part, picks, count, reach))
fn edge_ribs(part, picks, count, reach) = cut(part, snapped(part, picks, count, reach), count = count,
                                               reach = reach)
fn crest_of(ribs) = trajectory(ribs, crest())
fn side(ribs, d) = trajectory(ribs, offset(d, from = crest_of(ribs)))
fn edge_grid(ribs, w, samples, surface = "faces") = resample(ribs, side(ribs, -w), side(ribs, w),
                                                             samples = samples, surface = surface)
fn sharpened(ribs, w, samples, inner, surface = "faces", sides = "straight") = reshape(
  edge_grid(ribs, w, samples, surface), side(ribs, -inner * w), side(ribs, inner * w),
  sharp(sides = sides))

# The edge's sharpened grid: edge.ribs ribs of reach reach_factor x w, `samples` across, the
# picks moved by `shift`, the corner rebuilt between inner x w (edge.inner where the edge has
# one); `surface` as resample's ("faces" or "smooth"), `sides` as sharp()'s ("straight", or
# "curved", "curved a", "curved b": a side following the rib's curvature).
fn edge_patch(part, edge, w, reach_factor = 2, samples = 9, inner = 0.35, shift = (0, 0, 0),
              surface = "faces", sides = "straight") = sharpened(
  edge_ribs(part, map(edge.picks, p => p + shift), edge.ribs, reach_factor * w), w, samples,
  if has(edge, "inner") then edge.inner else inner, surface, sides)

# The ground-truth figures within half the grid's width of the edge's true line (edge.line, a
# polyline inside the grid's ends): compare() of geom/metrics/compare.h, its band.
fn band_of(mesh, truth, edge, w) = compare(mesh, truth, band = 0.5 * w, near = edge.line).band

# One row per edge: faces in the band, the area-weighted mean angle to the ground truth's
# normal before and after (degrees), the fraction of the faces within 1 degree of it, the gain.
fn figures(part, result, truth, edge, w) = summary(
  edge.name, band_of(part, truth, edge, w), band_of(result, truth, edge, w))
fn summary(name, before, after) = {
  edge = name,
  faces_before = before.faces, faces_after = after.faces,
  angle_mean_before = before.angle_degrees.mean, angle_mean_after = after.angle_degrees.mean,
  within_1_degree_before = before.angle_degrees.within_fraction,
  within_1_degree_after = after.angle_degrees.within_fraction,
  reduction = before.angle_degrees.mean / max(after.angle_degrees.mean, 1e-12),
  distance_max_after = after.distance.max}
