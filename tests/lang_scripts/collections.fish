# Indexing, fields, vector components, list builtins.
xs = [10, 20, 30]
p = (1, 2, 3)
r = {name = "box", size = (4, 2, 2), tags = ["a", "b"]}
report xs[0], xs[2], xs[1 + 1], p[1], p.x, p.z, r.name, r.size.y, r.tags[1]
# expect: 10
# expect: 30
# expect: 30
# expect: 2
# expect: 1
# expect: 3
# expect: "box"
# expect: 2
# expect: "b"
