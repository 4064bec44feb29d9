save load("broken.obj", weld = -1) to "m.obj"
