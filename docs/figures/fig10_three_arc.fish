# Paper, Figure 10: the feature of Figure 7 modelled with a richer profile (Figure 9 right):
# line, arc r1, arc r2 opening by `angle` degrees, arc r1, line.
#   bash docs/figures/make.sh   (runs this script, renders its meshes into docs/images/)
use "profiles"
use "aliased_crease"

param r1    = 0.08
param r2    = 0.5
param angle = 50

part   = crease_part()                               # docs/figures/aliased_crease.fish
ribs   = crease_ribs(part)
grid   = crease_grid(ribs)
edited = edit_crease(ribs, grid, three_arc(r1, r2, angle))
result = stitch(part, edited)

save result to "fig10_three_arc.obj"
report edited.profile
