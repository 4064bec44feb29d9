save {a = 1} to "../../escaped.json"
