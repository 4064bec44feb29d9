fn f(n) = f(n + 1)
report f(0)
