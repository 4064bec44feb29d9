# A module used by modules.fish: its top-level fns and bindings become visible.
fn double_thing(t) = grow(t, by = size_of_thing(t))
fn size_of_thing(t) = measure(t).size
unit_size = 1
