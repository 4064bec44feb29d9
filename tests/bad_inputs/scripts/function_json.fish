fn f(x) = x
save {f = f} to "r.json"
