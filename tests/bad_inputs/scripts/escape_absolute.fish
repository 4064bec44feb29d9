save {a = 1} to "/tmp/fishbone-escaped.json"
