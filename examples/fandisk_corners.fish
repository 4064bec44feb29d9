#!fishbone
# Two pairs of sharp edges of data/fandisk_remeshed.off that share a corner, each edge
# sharpened up to the corner and stitched into the previous result (docs/corners.md): its
# backbone runs to the corner (picked, two decimals) and its last ribs turn to the corner's
# mitre plane (cut's end_normal), the plane halving the angles between this edge and the other
# two edges there, so the grid never crosses them. Measured against fandisk.off along each
# edge (`line`, as in fandisk_edges.fish) and along its last 0.05 before the corner (`near`,
# up to 0.02 from the corner).
#
#   fishbone run examples/fandisk_corners.fish --allow-path data --out out
use "real_edges"

param w = 0.04             # the grid's half-width across the edge
param reach_factor = 2     # reach = reach_factor x w
param mitred = true        # false: the last ribs orthogonal to the backbone, as elsewhere

part  = load("../data/fandisk_remeshed.off")
truth = load("../data/fandisk.off")

# The corner's mitre plane for the edge along d, the other edges along e1, e2 (directions from
# the corner, read off the part).
fn mitre(d, e1, e2) = if mitred then cross(unit(d) + unit(e1), unit(d) + unit(e2)) else -d
fn unit(v) = normalize(v)

# Corner 1: the front / side edge (y = -0.2555, z = 0.005) meets the back face's front edge and
# the back face's curved bottom edge at (-0.4603, -0.2552, 0.0051).
c1 = (-0.46, -0.26, 0.01)
front_low  = {name = "front / side, y = -0.256, z = 0.005, to the back corner", picks = [(0.02, -0.26, 0.01), (-0.2, -0.26, 0.01), c1],
              line = [(-0.0157, -0.2555, 0.0052), (-0.3903, -0.2555, 0.0052)],
              near = [(-0.3903, -0.2555, 0.0052), (-0.4403, -0.2553, 0.0051)],
              ribs = 48, w = w, normal = mitre((1, 0, 0), (0, 0.17, 0.985), (0, 0.987, -0.159))}
back_front = {name = "back face / front, x = -0.4603, to the same corner (short: w = 0.025)",
              picks = [(-0.46, -0.23, 0.13), (-0.46, -0.24, 0.08), c1],
              line = [(-0.4603, -0.2385, 0.1017), (-0.4603, -0.2477, 0.0495)],
              near = [(-0.4603, -0.2477, 0.0495), (-0.4603, -0.2518, 0.0251)],
              ribs = 14, w = 0.025, normal = mitre((0, 0.17, 0.985), (1, 0, 0), (0, 0.987, -0.159))}
# Corner 2: the top / side edge (y = 0.2555) meets the concave step (x = 0.0026) and the step's
# vertical edge at (0.0026, 0.2555, 0.3486). The step's edge stops 0.01 short of it: picked up to
# c2, its last ribs cross the step's staircase at a grazing angle and its grid folds (resample
# refuses it).
c2 = (0.0, 0.26, 0.35)
top_side   = {name = "top / side, y = 0.256, to the step's corner", picks = [(0.43, 0.26, 0.31), (0.23, 0.26, 0.32), c2],
              line = [(0.3903, 0.2555, 0.309), (0.0717, 0.2555, 0.3374)],
              near = [(0.0717, 0.2555, 0.3374), (0.0226, 0.2555, 0.3458)],
              ribs = 44, w = w, normal = mitre((0.987, 0, -0.16), (0, -1, 0.02), (0, 0, 1))}
step_top   = {name = "concave step / top, x = 0.003, to the same corner", picks = [(0.0, -0.16, 0.38), (0.0, 0.03, 0.36), (0.0, 0.25, 0.35)],
              line = [(0.0026, -0.119, 0.3764), (0.0026, 0.1856, 0.3497)],
              near = [(0.0026, 0.1856, 0.3497), (0.0026, 0.2355, 0.3489)],
              ribs = 42, w = w, normal = mitre((0, -1, 0.02), (0.987, 0, -0.16), (0, 0, 1))}

fn ribs_to(m, spine, e) = cut(m, spine, count = e.ribs, reach = reach_factor * e.w, end_normal = e.normal)
fn to_corner(m, e) = ribs_to(m, snap(picked(m, e.picks), ribs_to(m, picked(m, e.picks), e)), e)
fn repaired(m, e) = stitch(m, sharpened(to_corner(m, e), e.w, 9, 0.35))

edges = [front_low, back_front, top_side, step_top]
result = fold(edges, part, (m, e) => repaired(m, e))
table = map(edges, e => figures(part, result, truth, e, e.w))
corner_table = map(edges, e => figures(part, result, truth, {name = e.name, line = e.near}, e.w))

save result to "fandisk_corners.off"
save {edges = table, near_corners = corner_table} to "fandisk_corners.json"
report table[0], table[1], table[2], table[3]
report corner_table[0], corner_table[1], corner_table[2], corner_table[3]
