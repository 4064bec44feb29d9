m = load("nowhere.off")
save m to "m.obj"
