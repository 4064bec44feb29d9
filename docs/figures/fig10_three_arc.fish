# Paper, Figure 10: the feature of Figure 7 modelled with a richer profile (Figure 9 right):
# line, arc r1, arc r2 opening by `angle` degrees, arc r1, line.
#   bash docs/figures/make.sh   (runs this script, renders its meshes into docs/images/)
use "profiles"

param r1    = 0.08
param r2    = 0.5
param angle = 50

part   = crease(angle = 100, faces = 12000, sampling = "random", seed = 3, aliased = true)
spine  = backbone(part, through = [(-0.8, 0, 0), (0.8, 0, 0)])
ribs   = cut(part, spine, count = 40, reach = 0.7)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.6, from = crest)),
                  trajectory(ribs, offset(0.6, from = crest)), samples = 25)
edited = reshape(grid, trajectory(ribs, offset(-0.45, from = crest)),
                 trajectory(ribs, offset(0.45, from = crest)), three_arc(r1, r2, angle), taper = 4)
result = stitch(part, edited)

save result to "fig10_three_arc.obj"
report edited.profile
