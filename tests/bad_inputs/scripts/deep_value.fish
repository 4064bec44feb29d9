x = fold(range(2000), [], (a, i) => [a])
save {x = len(x)} to "r.json"
