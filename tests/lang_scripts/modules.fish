# `use` loads a module from the script's folder, or an embedded one (like stdlib's profiles).
use "modules/shapes"
use "profiles"
report double_thing(thing(size = unit_size)), chamfer(0.25), rounded(), half_pi == pi / 2
# expect: <thing 2>
# expect: 0.5
# expect: 1.5
# expect: true
