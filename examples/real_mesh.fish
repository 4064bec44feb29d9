#!fishbone
# A real CAD mesh: fandisk (H. Hoppe's classic part, data/fandisk.off). Its convex cylindrical
# blend (radius about 0.05) along y at x = -0.012, z = 0.457 is tessellated near-isotropically,
# so its triangles straddle the blend at random and its normals are noisy. Three picked points
# near the blend give a backbone; snap moves it onto the blend's crest line; the blend is
# resampled on a grid of `samples` columns across and stitched back.
#
#   fishbone run examples/real_mesh.fish --allow-path data --out out --view 0.3 -0.2 1
#   fishbone render out/real_fandisk.off -o out/wire.png --view 0.3 -0.2 1 --wireframe
#
# (Paths are relative to this folder: the real meshes are in the repository's data/, outside
# it, which a script may read only with --allow-path.)

param samples = 9        # samples across the blend on every rib
param ribs_count = 30
param width = 0.06       # the grid spans the crest -+ width: the blend and a little of the flats

part   = load("../data/fandisk.off")
picked = backbone(part, through = [(-0.012, -0.14, 0.457), (-0.012, 0.05, 0.457), (-0.012, 0.22, 0.457)])
first  = cut(part, picked, count = ribs_count, reach = 0.12)
spine  = snap(picked, first)
ribs   = cut(part, spine, count = ribs_count, reach = 0.12)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-width, from = crest))
right  = trajectory(ribs, offset( width, from = crest))
grid   = resample(ribs, left, right, samples = samples)
result = stitch(part, grid)

save result to "real_fandisk.off"
save noise(part, grid) to "real_fandisk_noise_before.json"
save noise(result, grid) to "real_fandisk_noise.json"
render part to "real_fandisk_before.png"
render result to "real_fandisk_after.png"
report noise(part, grid), noise(result, grid)
