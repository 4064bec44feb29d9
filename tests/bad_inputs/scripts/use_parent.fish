use "../scripts/grid_base"
report 1
