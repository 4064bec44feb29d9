save blend_box(faces = 1e9) to "m.obj"
