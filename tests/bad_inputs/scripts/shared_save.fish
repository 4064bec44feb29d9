x = fold(range(40), [], (a, i) => [a, a])
save x to "r.json"
