report len(linspace(0, 1, 1e8))
