x = map(range(1e6), (i) => range(1e6))
report len(x)
