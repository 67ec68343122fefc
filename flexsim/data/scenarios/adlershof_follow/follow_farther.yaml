# "Keep more distance to the car in front, like three seconds."
- moduleSelect: planning
  nodeSelect: obstacle_cruise_planner
  paramSelect: common.safe_distance_margin
  configAction: 6.0
  timer: 120
- moduleSelect: planning
  nodeSelect: obstacle_cruise_planner
  paramSelect: common.idling_time
  configAction: 3.0
  timer: 120
