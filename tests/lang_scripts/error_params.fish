# -D must name a param of the script.
# define: radus=0.4
# define: part=1
# define: samples=undefined_thing
param radius = 0.25
param samples = 17
part = thing()
report radius, samples, part
# expect error: <command line>:1:1: error: no param named 'radus' in error_params.fish; did you mean 'radius'?
# expect error: <command line>:1:1: error: 'part' is a binding, not a param; only params can be set with -D
# expect note: error_params.fish:7:1: note: 'part' is defined here
# expect error: <command line>:1:9: error: undefined name 'undefined_thing'
