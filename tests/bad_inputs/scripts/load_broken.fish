m = load("broken.obj")
save m to "m.obj"
