save blend_box(faces = 1000) to "m.obj"
save {a = 1} to "dir.json"
