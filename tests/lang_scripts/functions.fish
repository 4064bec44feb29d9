# fn definitions, defaults, named arguments, recursion, closures, higher-order builtins.
fn area(width, height = width) = width * height
fn factorial(n) = if n <= 1 then 1 else n * factorial(n - 1)
fn adder(k) = x => x + k
fn twice(f, x) = f(f(x))
fn scaled(v, factor = 2, offset = factor / 2) = v * factor + offset

add3 = adder(3)
report area(3), area(3, 4), area(height = 5, width = 2), factorial(10)
# expect: 9
# expect: 12
# expect: 10
# expect: 3628800
report add3(4), twice(add3, 1), twice(x => x * x, 3), ((a, b) => a - b)(10, 4), (() => 7)()
# expect: 7
# expect: 7
# expect: 81
# expect: 6
# expect: 7
report scaled(1), scaled(1, offset = 0), scaled(1, 10)
# expect: 3
# expect: 2
# expect: 15
report map([1, 2, 3], x => x * 10), filter(range(10), n => n % 3 == 0), fold([1, 2, 3, 4], 0, (a, b) => a + b)
# expect: [10, 20, 30]
# expect: [0, 3, 6, 9]
# expect: 10
report map([4, 9], sqrt), area
# expect: [2, 3]
# expect: <fn 'area'>
