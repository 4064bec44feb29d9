# Undefined names, with suggestions by edit distance.
param radius = 0.25
samples = 17
a = radus * 2
b = smaples + 1
c = totally_unknown
d = sqrtt(4)
e = map([1], x => x + y)
report a, b, c, d, e
# expect error: error_undefined.fish:4:5: error: undefined name 'radus'; did you mean 'radius'?
# expect error: error_undefined.fish:5:5: error: undefined name 'smaples'; did you mean 'samples'?
# expect error: error_undefined.fish:6:5: error: undefined name 'totally_unknown'
# expect error: error_undefined.fish:7:5: error: undefined name 'sqrtt'; did you mean 'sqrt'?
# expect error: error_undefined.fish:8:23: error: undefined name 'y'
