save blend_box(faces = 1000) to "m.txt"
