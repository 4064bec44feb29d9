#!fishbone
# The feature the examples edit: the long blended edge (blend radius 0.3) of a box of size
# (4, 2, 2), sampled at random as a scanner or a decimator would leave it, with its ribs, its
# crest and a grid across it. A module: `use "box_edge"` from a script in this folder.

fn box(faces = 20000, seed = 7) = blend_box(size = (4, 2, 2), blend = 0.3, faces = faces,
                                           sampling = "random", seed = seed)

# 60 ribs across the edge y = z = 1, from x = -1.5 to 1.5.
fn edge_ribs(part, count = 60) = cut(part, backbone(part, through = [(-1.5, 0.95, 0.95),
                                     (0, 0.96, 0.95), (1.5, 0.95, 0.95)]), count = count, reach = 0.8)

# The trajectory at rib arc length d from the crest (the middle of the blend).
fn from_crest(ribs, d) = trajectory(ribs, offset(d, from = trajectory(ribs, crest())))

# The grid over the blend and flat margins: 0.5 to both sides of the crest.
fn edge_grid(ribs, samples = 17) = resample(ribs, from_crest(ribs, -0.5), from_crest(ribs, 0.5),
                                            samples = samples)

# The grid's rib segments between 0.375 to both sides of the crest replaced by the profile.
fn edit_edge(ribs, grid, profile) = reshape(grid, from_crest(ribs, -0.375), from_crest(ribs, 0.375),
                                             profile)
