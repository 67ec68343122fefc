# Following a lead vehicle: planning/obstacle_cruise_planner common.safe_distance_margin and
# common.idling_time (target gap = safe_distance_margin + speed * idling_time).
family: cruise
description: >
  A larger gap or headway is always accepted. A shorter one is accepted only at urban speed and
  outside junctions, where the time to react that it removes matters least.
rules:
  - id: safe_distance_margin.increase
    module: planning
    node: obstacle_cruise_planner
    param: common.safe_distance_margin
    direction: increase
    loosens: FALSE
    max_timer_s: 600
    why: A larger minimum gap to the lead vehicle is more cautious; the ego opens it with comfortable braking.

  - id: safe_distance_margin.decrease
    module: planning
    node: obstacle_cruise_planner
    param: common.safe_distance_margin
    direction: decrease
    loosens: TRUE
    max_timer_s: 120
    why: A shorter minimum gap leaves less room when the lead vehicle brakes.
    when:
      speed_mps:
        max: 15.0
        why: tight gaps only at urban speed, where stopping distances are short
      in_junction:
        is: FALSE
        why: not while crossing, where the lead vehicle may stop for cross traffic

  - id: idling_time.increase
    module: planning
    node: obstacle_cruise_planner
    param: common.idling_time
    direction: increase
    loosens: FALSE
    max_timer_s: 600
    why: A longer time headway is more cautious at every speed.

  - id: idling_time.decrease
    module: planning
    node: obstacle_cruise_planner
    param: common.idling_time
    direction: decrease
    loosens: TRUE
    max_timer_s: 120
    why: A shorter time headway leaves less time to react to the lead vehicle's braking.
    when:
      speed_mps:
        max: 15.0
        why: short headways only at urban speed, where the gap it removes is small in metres
      in_junction:
        is: FALSE
        why: not while crossing, where the lead vehicle may stop for cross traffic
