x = (1 +
save x to "r.json"
