# "Stop for a longer time" before going around it.
moduleSelect: planning
nodeSelect: behavior_velocity_planner_node
paramSelect: stop_duration
configAction: 8.0
timer: 60
