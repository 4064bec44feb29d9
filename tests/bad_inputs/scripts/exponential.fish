fn f(n) = if n == 0 then 0 else f(n - 1) + f(n - 1)
report f(40)
