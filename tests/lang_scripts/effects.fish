# Effects run in source order, after everything they need is evaluated.
part = thing(size = 2)
save part to "part.obj"
render grow(part) to "part" + ".png"
report measure(part), metrics(part).volume
save measure(part) to "part.json"
# expect: saved <thing 2> to part.obj
# expect: rendered <thing 3> to part.png
# expect: {size = 2, volume = 8}
# expect: 8
# expect: saved {size = 2, volume = 8} to part.json
