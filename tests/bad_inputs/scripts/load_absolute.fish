m = load("/etc/passwd.off")
save m to "m.obj"
