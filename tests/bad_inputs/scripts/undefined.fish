save {a = reshap(1)} to "r.json"
