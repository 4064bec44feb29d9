# A small crease, its ribs and a grid: the module of the geometry cases.
fn part() = crease(angle = 100, faces = 2000)
fn spine(p) = backbone(p, through = [(-0.7, 0.02, -0.01), (0.7, 0.02, -0.01)])
