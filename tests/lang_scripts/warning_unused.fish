# Definitions of the script that nothing uses are warned about; the run goes on.
param unused_param = 1
helper = 2
fn tool(x) = x
used = 3
report used
# expect warning: warning_unused.fish:2:7: warning: 'unused_param' is never used
# expect warning: warning_unused.fish:3:1: warning: 'helper' is never used
# expect warning: warning_unused.fish:4:4: warning: 'tool' is never used
# expect: 3
