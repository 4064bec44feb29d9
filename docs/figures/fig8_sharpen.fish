# Paper, Figure 8: a rounded feature sharpened: the rims of a cylinder with rolling-ball blends
# of radius 0.3, the upper one rebuilt with radius 0 (the sharp corner exactly), the lower one
# with a small radius, each all round the ring (a closed backbone: docs/closed.md).
#   bash docs/figures/make.sh   (runs this script, renders its meshes into docs/images/)
use "profiles"

param small = 0.05

part  = curved_blend(radius = 2, height = 1, blend = 0.3, faces = 30000, sampling = "random", seed = 4)
# The middle of a rim blend: 1.7 + 0.3 cos 45 from the axis, at height +-(0.2 + 0.3 sin 45);
# six picks all round, the loop closed by the backbone.
fn rim(z) = map([0, 60, 120, 180, 240, 300], a => for_angle(a, z))
fn for_angle(a, z) = (1.912 * cos(a), 1.912 * sin(a), z)

fn edit(mesh, z, profile) = reshape_rim(cut(mesh, backbone(mesh, through = rim(z), closed = true), count = 120, reach = 0.7), profile)
fn reshape_rim(ribs, profile) = reshape(
    resample(ribs, trajectory(ribs, offset(-0.45, from = trajectory(ribs, crest()))),
             trajectory(ribs, offset(0.45, from = trajectory(ribs, crest()))), samples = 21),
    trajectory(ribs, offset(-0.35, from = trajectory(ribs, crest()))),
    trajectory(ribs, offset(0.35, from = trajectory(ribs, crest()))), profile)

upper  = edit(part, 0.412, sharp())
lower  = edit(part, -0.412, fillet(small))
result = stitch(stitch(part, upper), lower)

save part to "fig8_before.obj"
save result to "fig8_sharpened.obj"
report upper.profile, lower.profile
