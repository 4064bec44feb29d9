# Runtime errors point at the failing expression; a failing run runs no effect at all.
fn inverse(x) = 1 / x
fn outer(x) = inverse(x - 2)
xs = [1, 2, 3]
save thing() to "never.obj"
report outer(2)
report xs[3], xs[0.5], {size = 1}.sise, (1, 2).z, 1 + "a", if 1 then 2 else 3, -"s"
# expect error: error_runtime.fish:2:17: error: division by zero
# expect note: error_runtime.fish:3:15: note: in fn 'inverse' called from here
# expect note: error_runtime.fish:6:8: note: in fn 'outer' called from here
# expect error: error_runtime.fish:7:11: error: index 3 is out of range for a list of 3 elements
# expect error: error_runtime.fish:7:18: error: the index must be a whole number, not 0.5
# expect error: error_runtime.fish:7:35: error: the record has no field 'sise'; did you mean 'size'?
# expect error: error_runtime.fish:7:48: error: a vector of 2 components has no field 'z'
# expect error: error_runtime.fish:7:51: error: cannot apply '+' to a number and a string
# expect error: error_runtime.fish:7:63: error: the condition of 'if' must be a bool, not a number
# expect error: error_runtime.fish:7:80: error: cannot apply '-' to a string
