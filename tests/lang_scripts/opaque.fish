# Opaque values from builtins; a builtin calling a fish function back; exclusive options.
a = thing()
b = grow(a, by = 2.5)
c = apply(b, s => s * 2)
report a, b, c, pick(a, small = 3), pick(a, large = 3), gadget(a), metrics(a)
# expect: <thing 1>
# expect: <thing 3.5>
# expect: <thing 7>
# expect: 3
# expect: 300
# expect: <gadget>
# expect: <metrics>
