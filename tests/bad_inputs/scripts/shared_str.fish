x = fold(range(40), [], (a, i) => [a, a])
report str(x)
