use "grid_base"
p = part()
ribs = cut(p, spine(p), count = 10, reach = 0.6)
report snap(spine(p), ribs, tolerance = 1e-300, iterations = 9e15)
