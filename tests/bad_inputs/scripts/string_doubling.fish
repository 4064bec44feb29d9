x = fold(range(40), "ab", (a, i) => a + a)
report len(x)
