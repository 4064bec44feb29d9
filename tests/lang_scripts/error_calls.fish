# Calls are checked against builtin signatures and fn definitions before anything runs.
fn area(width, height = 1) = width * height
a = area()
b = area(1, 2, 3)
c = area(1, heigth = 2)
d = area(1, width = 2)
e = area(height = 2, 3)
f = grow()
g = thing(size = "big")
h = grow(gadget(thing()), by = 1)
i = grow(thing(), by = (1, 2))
k = pi(2)
m = 3
n = m(1)
report a, b, c, d, e, f, g, h, i, k, n
# expect error: error_calls.fish:3:5: error: missing argument 'width' in the call to 'area'
# expect error: error_calls.fish:4:16: error: too many arguments to 'area': it takes 2 arguments
# expect error: error_calls.fish:5:13: error: 'area' has no parameter named 'heigth'; did you mean 'height'?
# expect error: error_calls.fish:6:13: error: argument 'width' is given twice
# expect error: error_calls.fish:7:22: error: a positional argument cannot follow a named argument
# expect error: error_calls.fish:7:5: error: missing argument 'width' in the call to 'area'
# expect error: error_calls.fish:8:5: error: missing argument 'thing' in the call to 'grow'
# expect error: error_calls.fish:9:18: error: argument 'size' of 'thing' must be a number, not a string
# expect error: error_calls.fish:10:10: error: argument 'thing' of 'grow' must be a thing, not a gadget
# expect error: error_calls.fish:11:24: error: argument 'by' of 'grow' must be a number, not a vector (x, y)
# expect error: error_calls.fish:12:5: error: 'pi' is not a function: it is a number
# expect error: error_calls.fish:14:5: error: 'm' is not a function: it is a number
