x = fail("no such thing")
save {x = x} to "r.json"
