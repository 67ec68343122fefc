# "I want you drive on the leftmost lane."
moduleSelect: planning
nodeSelect: mission_planner
paramSelect: lane_prefer
configAction: LEFT
timer: 200
