#!fishbone
# The generic Hermite profiles of feature modeling (Botsch & Kobbelt 2001, section 5), built from
# line and arc elements. A profile has exactly three free parameters, solved on every rib from
# the rib's end points and tangents. Any parameter may be a function of the station parameter
# t in [0, 1] along the feature: fillet(t => 0.2 + 0.1 * t).
#
#   use "profiles"
#   edited = reshape(grid, inner_a, inner_b, fillet(0.25))

# Line, circular arc of radius r, line. fillet(0) is the sharp corner.
fn fillet(r) = profile([line(), arc(r), line()], name = "fillet")

# The two tangent lines meeting at their corner: rebuilds a sharp feature exactly. sides =
# "curved" ("curved a", "curved b": one side) extends a side along the circle of the rib's
# curvature there instead of its tangent line, for a corner beside a curved face.
fn sharp(sides = "straight") = profile([line(), arc(0), line()], name = "sharp", sides = sides)

# Line, a straight cut of width w across the corner (its ends equally far from the corner), line.
fn chamfer(w) = profile([line(), arc(0, turn = free("corner")), line(w),
                         arc(0, turn = free("corner")), line()], name = "chamfer")

# Line, arc r1, arc r2 opening by `angle` degrees, arc r1, line; symmetric about the corner's
# bisector (paper, Figure 9 right).
fn three_arc(r1, r2, angle) = profile([line(), arc(r1, turn = free("side")), arc(r2, turn = angle),
                                       arc(r1, turn = free("side")), line()], name = "three_arc")
