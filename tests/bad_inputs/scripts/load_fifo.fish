m = load("pipe.off")
save m to "m.obj"
