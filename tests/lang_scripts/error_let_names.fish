# A local bound twice in one let; a local is not seen outside its let, nor before it is bound.
d = let x = 1, x = 2 in x
e = (let y = 1 in y) + y
f = let u = v, v = 1 in u
report d, e, f
# expect error: error_let_names.fish:2:16: error: 'x' is bound twice in this let
# expect error: error_let_names.fish:3:24: error: undefined name 'y'
# expect error: error_let_names.fish:4:13: error: undefined name 'v'
