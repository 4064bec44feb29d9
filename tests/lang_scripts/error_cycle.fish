# Cycles among bindings are errors that name the cycle; recursive fns are fine.
a = b + 1
b = c * 2
c = a - 1
self = self + 1
fn f(x) = x + via
via = f(1)
fn even(n) = if n == 0 then true else odd(n - 1)
fn odd(n) = if n == 0 then false else even(n - 1)
report a, self, via, even(4)
# expect error: error_cycle.fish:2:1: error: cycle among bindings: a -> b -> c -> a
# expect error: error_cycle.fish:5:1: error: cycle among bindings: self -> self
# expect error: error_cycle.fish:7:1: error: cycle among bindings: via -> f -> via
