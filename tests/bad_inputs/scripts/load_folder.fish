m = load("folder.off")
save m to "m.obj"
