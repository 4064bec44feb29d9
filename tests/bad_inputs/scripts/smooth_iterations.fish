use "grid_base"
p = part()
ribs = cut(p, spine(p), count = 10, reach = 0.6)
crest = trajectory(ribs, crest())
grid = resample(ribs, trajectory(ribs, offset(-0.3, from = crest)), trajectory(ribs, offset(0.3, from = crest)), samples = 5)
save smooth(grid, iterations = 1e9) to "m.obj"
