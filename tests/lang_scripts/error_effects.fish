# The path of save and render must be a string.
part = thing()
save part to 42
render part to ["a"]
where = if true then 1 else "x"
save part to where
# expect error: error_effects.fish:3:14: error: the path of 'save' must be a string, not a number
# expect error: error_effects.fish:4:16: error: the path of 'render' must be a string, not a list
