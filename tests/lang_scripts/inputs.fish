# A builtin that reads inputs (Purity::reads_inputs) and one that warns.
text = read_input("mesh.obj")
report text, noisy(1)
# expect: "v 0 0 0"
# expect: 1
# expect warning: inputs.fish:3:14: warning: noisy says hello
