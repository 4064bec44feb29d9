# The feature of Figures 7 and 10: a crease of 100 degrees sampled as a scan would leave it
# (jitter across the crease line, 12k faces), its ribs and a grid across it. A module:
# `use "aliased_crease"` from a script in this folder.

fn crease_part() = crease(angle = 100, faces = 12000, sampling = "random", seed = 3, aliased = true)

# 40 ribs across the crease (the x axis), from x = -0.8 to 0.8.
fn crease_ribs(part) = cut(part, backbone(part, through = [(-0.8, 0, 0), (0.8, 0, 0)]),
                           count = 40, reach = 0.7)

fn from_crest(ribs, d) = trajectory(ribs, offset(d, from = trajectory(ribs, crest())))

# 25 samples between 0.6 to both sides of the crest.
fn crease_grid(ribs) = resample(ribs, from_crest(ribs, -0.6), from_crest(ribs, 0.6), samples = 25)

# The rib segments between 0.45 to both sides replaced by the profile, faded in over 4 ribs.
fn edit_crease(ribs, grid, profile) = reshape(grid, from_crest(ribs, -0.45), from_crest(ribs, 0.45),
                                              profile, taper = 4)
