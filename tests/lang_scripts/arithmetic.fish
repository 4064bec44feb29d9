# Arithmetic, precedence and associativity.
report 1 + 2 * 3, (1 + 2) * 3, 10 - 4 - 3, 2 * 3 / 4, 7 % 3, -7 % 3, 7 % -3, 5.5 % 2
# expect: 7
# expect: 9
# expect: 3
# expect: 1.5
# expect: 1
# expect: 2
# expect: -2
# expect: 1.5
report -2 * 3, - -4, -(1 + 2)
# expect: -6
# expect: 4
# expect: -3
report (1, 2, 3) + (1, 1, 1), (1, 2) - (3, 5), 2 * (1, 2), (1, 2) * 3, (2, 4) / 2, -(1, -2)
# expect: (2, 3, 4)
# expect: (-2, -3)
# expect: (2, 4)
# expect: (3, 6)
# expect: (1, 2)
# expect: (-1, 2)
report "fish" + "bone", [1] + [2, 3]
# expect: "fishbone"
# expect: [1, 2, 3]
