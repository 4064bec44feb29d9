save {x = 1 / 0} to "r.json"
