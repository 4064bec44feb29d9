#!fishbone
# Sharpening sharp edges of an aliased CAD part: data/anchor_remeshed.off (anchor_dense.off
# remeshed isotropically without feature constraints, genus 4), measured against its clean
# original data/anchor_dense.off. Each edge is picked by three points read off the part (two
# decimals), snapped, resampled on a grid of half-width w with the reach a user tries first
# (twice w), its corner rebuilt by sharp(), and stitched into the part on its own. The four
# edges of the lug's square beam lie 0.075 apart: the grids stop before the neighbouring edges.
# docs/real-meshes.md has the figures and the pictures.
#
#   fishbone run examples/anchor_edges.fish --allow-path data --out out
use "real_edges"

param w = 0.04             # the grid's half-width across the edge
param reach_factor = 2     # reach = reach_factor x w
param pick_shift = (0, 0, 0)  # added to every pick (how far a user's clicks may stray)

part  = load("../data/anchor_remeshed.off")
truth = load("../data/anchor_dense.off")

plate_step = {name = "plate / step below, x = 0.375, z = -0.103 (concave 90 degrees)",
              picks = [(0.38, -0.28, -0.1), (0.38, 0.0, -0.1), (0.38, 0.28, -0.1)],
              line = [(0.375, -0.2425, -0.1033), (0.375, 0.2425, -0.1033)], ribs = 56}
beam_inner = {name = "beam, lower inner edge x = 0.359, z = 0.057 (concave 90 degrees)",
              picks = [(0.36, 0.17, 0.06), (0.36, 0.0, 0.06), (0.36, -0.17, 0.06)],
              line = [(0.3586, 0.13, 0.0571), (0.3586, -0.13, 0.0571)], ribs = 34}
beam_left  = {name = "beam, edge x = 0.306, z = 0.110 (concave 90 degrees)",
              picks = [(0.31, 0.17, 0.11), (0.31, 0.0, 0.11), (0.31, -0.17, 0.11)],
              line = [(0.3055, 0.13, 0.1101), (0.3055, -0.13, 0.1101)], ribs = 34}
beam_right = {name = "beam, edge x = 0.412, z = 0.110",
              picks = [(0.41, -0.17, 0.11), (0.41, 0.0, 0.11), (0.41, 0.17, 0.11)],
              line = [(0.4116, -0.13, 0.1101), (0.4116, 0.13, 0.1101)], ribs = 34}
beam_top   = {name = "beam, upper edge x = 0.359, z = 0.163",
              picks = [(0.36, -0.17, 0.16), (0.36, 0.0, 0.16), (0.36, 0.17, 0.16)],
              line = [(0.3586, -0.13, 0.1631), (0.3586, 0.13, 0.1631)], ribs = 34}

fn width(edge) = if has(edge, "w") then edge.w else w

edges = [plate_step, beam_inner, beam_left, beam_right, beam_top]
patches = map(edges, e => edge_patch(part, e, width(e), reach_factor, shift = pick_shift))
results = map(patches, p => stitch(part, p))
table = map(range(len(edges)), k => figures(part, results[k], truth, edges[k], width(edges[k])))

save results[0] to "anchor_plate_step.off"
save results[1] to "anchor_beam_inner.off"
save results[2] to "anchor_beam_left.off"
save results[3] to "anchor_beam_right.off"
save results[4] to "anchor_beam_top.off"
save {edges = table} to "anchor_edges.json"
report table[0], table[1], table[2], table[3], table[4]
