use "grid_base"
p = part()
report cut(p, spine(p), step = 1e-9, reach = 0.6)
