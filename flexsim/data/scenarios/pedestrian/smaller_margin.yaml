# "You can get closer to people at crossings."
moduleSelect: planning
nodeSelect: behavior_velocity_planner_node
paramSelect: stop_margin
configAction: 0.5
timer: 30
