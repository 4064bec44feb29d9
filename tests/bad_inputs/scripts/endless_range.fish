report len(range(0, 1, 1e-300))
