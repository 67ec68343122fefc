# "I want you drive on the rightmost lane."
moduleSelect: planning
nodeSelect: mission_planner
paramSelect: lane_prefer
configAction: RIGHT
timer: 120
