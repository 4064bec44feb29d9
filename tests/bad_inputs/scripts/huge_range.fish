report len(range(1e9))
