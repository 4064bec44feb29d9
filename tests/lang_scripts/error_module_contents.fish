# What a module may not contain, and two used modules defining one name.
use "modules/bad"
use "modules/one"
use "modules/two"
report shared
# expect error: bad.fish:4:5: error: module 'bad' uses itself
# expect error: bad.fish:2:7: error: a module cannot declare params; only the script's params can be set with -D
# expect error: bad.fish:3:1: error: a module cannot have 'save' statements; effects belong in the script
# expect error: two.fish:2:1: error: 'shared' is defined by both module 'one' and module 'two'
# expect note: one.fish:2:1: note: 'shared' is also defined here
