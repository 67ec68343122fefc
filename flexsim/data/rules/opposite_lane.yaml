# Bypassing through the opposite lane: planning/behavior_path_planner/use_opposite_lane.
# The paper's rule for TRUE: driving, speed < 5 m/s, obstacle detected.
family: opposite_lane
description: >
  Entering the opposite-direction lane is allowed only to get round a static obstacle close ahead,
  at low speed, where such a lane exists. The planner still waits for a safe oncoming gap before it
  pulls out; the rule decides whether it may look for one.
rules:
  - id: use_opposite_lane.true
    module: planning
    node: behavior_path_planner
    param: use_opposite_lane
    value: TRUE
    loosens: TRUE
    max_timer_s: 60
    watch:
      conditions: [oncoming_gap_m]
      on_fail: roll_back
      why: >
        Speed and the obstacle's distance change by the bypass itself (the ego speeds up and
        passes the cone), so they are not watched; the planner's own oncoming-gap check guards
        the manoeuvre and a bypass under way is finished. An opposite lane that ends ends it.
    why: >
      Driving against the traffic direction is only justified by a blocked lane. 60 s covers waiting
      for an oncoming gap and the bypass; after that the ego stops behind obstacles again.
    when:
      obstacle:
        present: TRUE
        max_distance_m: 30
        why: a static obstacle blocks the ego lane close ahead; without one there is nothing to bypass (paper)
      speed_mps:
        max: 5.0
        why: the paper's < 5 m/s; the ego is stopped behind the obstacle or creeping up to it, not arriving at speed (a stopped ego qualifies too)
      oncoming_gap_m:
        present: TRUE
        why: there must be an opposite-direction lane; on a one-way road the override would send the ego nowhere safe
      in_junction:
        is: FALSE
        why: no bypass through a junction, where the opposite lane is crossed by other traffic

  - id: use_opposite_lane.false
    module: planning
    node: behavior_path_planner
    param: use_opposite_lane
    value: FALSE
    loosens: FALSE
    max_timer_s: 3600
    why: >
      Stopping behind obstacles is the ADS's default. A bypass already under way is finished by
      the planner (as Autoware's avoidance module does), so switching it off never strands the ego.
