# A name is bound once per script; a fn cannot take a builtin's name.
x = 1
y = 2
x = 3
fn y() = 4
fn sqrt(v) = v
report x, y
# expect error: error_duplicate.fish:4:1: error: duplicate definition of 'x'
# expect note: error_duplicate.fish:2:1: note: 'x' is first defined here
# expect error: error_duplicate.fish:5:4: error: duplicate definition of 'y'
# expect note: error_duplicate.fish:3:1: note: 'y' is first defined here
# expect error: error_duplicate.fish:6:4: error: 'sqrt' is a builtin; a fn cannot redefine it
