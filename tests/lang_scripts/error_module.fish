# `use` of a missing module; a name defined both here and in a used module.
use "profile"
use "profiles"
chamfer = 1
report chamfer
# expect error: error_module.fish:2:5: error: cannot find module 'profile'; did you mean 'profiles'?
# expect error: error_module.fish:4:1: error: 'chamfer' is already defined by module 'profiles'
# expect note: profiles.fish:2:4: note: 'chamfer' is defined here
