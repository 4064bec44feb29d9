# A builtin's error points at the argument it rejects (or at the call).
small = thing(size = -1)
both = pick(thing(), small = 1, large = 2)
none = pick(thing())
callback = apply(thing(), s => "not a number")
report small, both, none, callback, sqrt(-4), fail("stop here")
# expect error: error_builtin_arguments.fish:2:22: error: the size must be positive, not -1
# expect error: error_builtin_arguments.fish:3:41: error: give only one of small or large ('small' is already given)
# expect error: error_builtin_arguments.fish:4:8: error: 'pick' needs one of small or large
# expect error: error_builtin_arguments.fish:5:12: error: the function must return a number, not a string
# expect error: error_builtin_arguments.fish:6:42: error: sqrt of a negative number (-4)
# expect error: error_builtin_arguments.fish:6:47: error: stop here
