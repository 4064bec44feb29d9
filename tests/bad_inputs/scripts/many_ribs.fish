use "grid_base"
p = part()
report cut(p, spine(p), count = 1e6, reach = 0.6)
