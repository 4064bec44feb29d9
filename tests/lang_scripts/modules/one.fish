# Defines `shared`, as does two.fish: used by error_module_contents.fish.
shared = 1
