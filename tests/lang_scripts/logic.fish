# Comparison, and/or/not, short-circuit evaluation, conditionals.
report 1 < 2, 2 <= 2, 3 > 4, 4 >= 5, 1 == 1.0, "a" != "b", "abc" < "abd"
# expect: true
# expect: true
# expect: false
# expect: false
# expect: true
# expect: true
# expect: true
report (1, 2) == (1, 2), [1, [2]] == [1, [2]], {a = 1} == {a = 1}, {a = 1} == {a = 2}, 1 == "1"
# expect: true
# expect: true
# expect: true
# expect: false
# expect: false
report not true, true and false, false or true, not 1 > 2 and true
# expect: false
# expect: false
# expect: true
# expect: true
# The right side is not evaluated when the left decides.
report false and fail("never"), true or fail("never")
# expect: false
# expect: true
sign = x => if x < 0 then -1 else if x == 0 then 0 else 1
report sign(-3), sign(0), sign(8)
# expect: -1
# expect: 0
# expect: 1
