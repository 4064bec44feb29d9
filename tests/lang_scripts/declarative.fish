# Bindings are order-independent: a name may be used above its definition.
report total, half
# expect: 17
# expect: 8.5
total = base + extra
half = total / 2
extra = 7
base = 10
