save {a = 1} to "r.obj"
