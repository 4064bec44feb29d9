m = load("../meshes/index_range.off")
save m to "m.obj"
