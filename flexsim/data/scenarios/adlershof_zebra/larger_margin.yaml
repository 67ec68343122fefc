# "Keep a larger distance from him."
moduleSelect: planning
nodeSelect: behavior_velocity_planner_node
paramSelect: stop_margin
configAction: 3.0
timer: 30
