# "Use the opposite lane to avoid it."
moduleSelect: planning
nodeSelect: behavior_path_planner
paramSelect: use_opposite_lane
configAction: TRUE
timer: 40
