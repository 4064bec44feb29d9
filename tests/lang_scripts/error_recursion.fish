# Unbounded recursion is an error with a short trace, never a crash.
fn forever(n) = forever(n + 1)
report forever(0)
# expect error: error_recursion.fish:2:17: error: recursion too deep: too many nested calls (the limit is 200)
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
# expect note: error_recursion.fish:2:17: note: in fn 'forever' called from here
