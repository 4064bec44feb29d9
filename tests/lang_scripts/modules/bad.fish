# A module breaking the rules: used by error_module_contents.fish.
param width = 1
save width to "no.txt"
use "bad"
