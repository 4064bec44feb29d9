x = fold(range(40), [1], (a, i) => a + a)
report len(x)
