# Defines `shared`, as does one.fish: used by error_module_contents.fish.
shared = 2
