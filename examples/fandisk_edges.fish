#!fishbone
# Sharpening sharp edges of an aliased CAD part: data/fandisk_remeshed.off (fandisk remeshed
# isotropically without feature constraints: every sharp edge a staircase), measured against
# its clean original data/fandisk.off. Each edge is picked by three points read off the part
# (two decimals), snapped, resampled on a grid of half-width w with the reach a user tries
# first (twice w), its corner rebuilt by sharp(), and stitched into the part on its own.
# docs/real-meshes.md has the figures and the pictures.
#
#   fishbone run examples/fandisk_edges.fish --allow-path data --out out
use "real_edges"

param w = 0.04             # the grid's half-width across the edge
param reach_factor = 2     # reach = reach_factor x w
param pick_shift = (0, 0, 0)  # added to every pick (how far a user's clicks may stray)

part  = load("../data/fandisk_remeshed.off")
truth = load("../data/fandisk.off")

# picks: read off the part; line: the true edge inside the grid's ends (for the figures).
end_side   = {name = "end face / side, x = 0.46, y = 0.256 (a narrow face below part of it)",
              picks = [(0.46, 0.26, 0.28), (0.46, 0.26, -0.1), (0.46, 0.26, -0.47)],
              line = [(0.4603, 0.2555, 0.2381), (0.4603, 0.2555, -0.43)], ribs = 74}
front_low  = {name = "front / side, y = -0.256, z = 0.005",
              picks = [(0.02, -0.26, 0.01), (-0.2, -0.26, 0.01), (-0.43, -0.26, 0.01)],
              line = [(-0.0157, -0.2555, 0.0052), (-0.3903, -0.2555, 0.0052)], ribs = 45}
top_side   = {name = "top / side, y = 0.256, z from 0.308 to 0.349",
              picks = [(0.43, 0.26, 0.31), (0.23, 0.26, 0.32), (0.03, 0.26, 0.34)],
              line = [(0.3903, 0.2555, 0.309), (0.0717, 0.2555, 0.3374)], ribs = 39}
step_top   = {name = "concave step / top, x = 0.003 (concave 80 degrees)",
              picks = [(0.0, -0.16, 0.38), (0.0, 0.03, 0.36), (0.0, 0.23, 0.35)],
              line = [(0.0026, -0.119, 0.3764), (0.0026, 0.1856, 0.3497)], ribs = 38}

# Two short edges (0.14 long) of the back face, between corners: a narrower grid (w = 0.025).
back_top   = {name = "back face / side, x = -0.4603, y = 0.2555 (short, vertical)",
              picks = [(-0.46, 0.26, -0.02), (-0.46, 0.26, 0.03), (-0.46, 0.26, 0.08)],
              line = [(-0.4603, 0.2555, 0.0055), (-0.4603, 0.2555, 0.0585)], ribs = 12, w = 0.025}
back_front = {name = "back face / front, x = -0.4603, y = -0.24 (short)",
              picks = [(-0.46, -0.23, 0.13), (-0.46, -0.24, 0.08), (-0.46, -0.25, 0.02)],
              line = [(-0.4603, -0.2385, 0.1017), (-0.4603, -0.2477, 0.0495)], ribs = 12, w = 0.025}

# The back face's edge with its curved top face (whose normal turns along the edge, by about 1.5
# degrees from one of the original's facets to the next): the corner rebuilt nearer the crest
# (inner trajectories at 0.25 w), so the band's outer faces stay the curved face's own.
back_curved = {name = "back face / curved face, x = -0.4603, z from 0.10 to 0.14",
               picks = [(-0.46, 0.23, 0.1), (-0.46, 0.01, 0.11), (-0.46, -0.21, 0.14)],
               line = [(-0.4603, 0.1896, 0.1046), (-0.4603, 0.1018, 0.1079),
                       (-0.4603, -0.006534, 0.116), (-0.4603, -0.1145, 0.1282),
                       (-0.4603, -0.1656, 0.1356)], ribs = 49, inner = 0.25}

fn width(edge) = if has(edge, "w") then edge.w else w

edges = [end_side, front_low, top_side, step_top, back_top, back_front, back_curved]
patches = map(edges, e => edge_patch(part, e, width(e), reach_factor, shift = pick_shift))
results = map(patches, p => stitch(part, p))
table = map(range(len(edges)), k => figures(part, results[k], truth, edges[k], width(edges[k])))

# All seven in one part: each patch stitched into the previous result (the patches were sampled
# from the part; their boundaries are cut into the target anew).
all_edges = fold(patches, part, (mesh, patch) => stitch(mesh, patch))
whole_before = compare(part, truth).whole
whole_after = compare(all_edges, truth).whole
whole = {whole_angle_mean_before = whole_before.angle_degrees.mean,
         whole_angle_mean_after = whole_after.angle_degrees.mean,
         whole_within_1_degree_before = whole_before.angle_degrees.within_fraction,
         whole_within_1_degree_after = whole_after.angle_degrees.within_fraction,
         whole_distance_relative_max_before = whole_before.distance.relative_max,
         whole_distance_relative_max_after = whole_after.distance.relative_max}

save results[0] to "fandisk_end_side.off"
save results[1] to "fandisk_front_low.off"
save results[2] to "fandisk_top_side.off"
save results[3] to "fandisk_step_top.off"
save results[4] to "fandisk_back_top.off"
save results[5] to "fandisk_back_front.off"
save results[6] to "fandisk_back_curved.off"
save all_edges to "fandisk_all_edges.off"
save {edges = table, whole = whole} to "fandisk_edges.json"
report table[0], table[1], table[2], table[3], table[4], table[5], table[6]
report whole
