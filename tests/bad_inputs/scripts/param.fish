param r = 1
save {r = r} to "r.json"
