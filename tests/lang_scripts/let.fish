# Local bindings: `let a = ..., b = ... in expr`; each local sees the ones before it, shadows
# top-level names and builtins, and is seen by the lambdas made in its body.
width = 3
fn area(w, h) = let a = w * h in a
fn ring(r, t) = let outer = r + t / 2, inner = r - t / 2 in 3 * (outer * outer - inner * inner)
fn adder(k) = let step = k * 2 in x => x + step

report let a = 1, b = a + 1 in a * 10 + b
# expect: 12
report area(3, 4), ring(2, 1), adder(5)(1)
# expect: 12
# expect: 12
# expect: 11
report let width = 10 in width, width
# expect: 10
# expect: 3
report let sqrt = 4 in sqrt + 1, let xs = [1, 2, 3] in map(xs, x => x * width)
# expect: 5
# expect: [3, 6, 9]
report (let a = 2 in a) + 1, let a = 2 in a + 1, if true then let c = 7 in c else 0
# expect: 3
# expect: 3
# expect: 7
report let p = (1, 2, 3), f = v => v.x + v.z in f(p), let r = {k = 1} in r.k
# expect: 4
# expect: 1
