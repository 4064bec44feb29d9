# -D overrides replace a param's default; the value is a fish expression.
# define: radius=0.5
# define: label="big"
# define: size=(1, 2) * 2
param radius = 0.25
param label = "small"
param size = (1, 1)
param samples = 17
report radius, label, size, samples
# expect: 0.5
# expect: "big"
# expect: (2, 4)
# expect: 17
