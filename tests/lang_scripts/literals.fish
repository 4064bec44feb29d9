# Literals: numbers, strings with escapes, bools, vectors, lists, records.
report 42, 1.5, 2.5e-3, 1E+2, 0.1 + 0.2
# expect: 42
# expect: 1.5
# expect: 0.0025
# expect: 100
# expect: 0.30000000000000004
report "plain", "tab\there", "quote \" and backslash \\", "\u{e9}t\u{E9}"
# expect: "plain"
# expect: "tab\there"
# expect: "quote \" and backslash \\"
# expect: "été"
report true, false
# expect: true
# expect: false
report (1, 2, 3), (0.5, -1), ((1), 2)
# expect: (1, 2, 3)
# expect: (0.5, -1)
# expect: (1, 2)
report [], [1, "two", [3]], [
  1,   # comments inside brackets
  2,
]
# expect: []
# expect: [1, "two", [3]]
# expect: [1, 2]
report {}, {a = 1, b = "x", c = {d = true}}
# expect: {}
# expect: {a = 1, b = "x", c = {d = true}}
