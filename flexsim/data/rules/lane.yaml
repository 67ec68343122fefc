# Lane choice: planning/mission_planner/lane_prefer and planning/behavior_path_planner/lane_change.request.
# The paper's rule for lane_prefer LEFT: driving, speed < 5 m/s, no obstacle detected;
# its safety example: no lane change above 70 km/h (19.44 m/s).
family: lane
description: >
  A lane preference can cause several lane changes in a row (two on a three-lane road), so it is
  accepted only at urban speed (15 m/s, 54 km/h); a single requested lane change is accepted up to
  the paper's 70 km/h. Keeping the lane or giving the choice back to the ADS is always allowed.
  SUMO's lane-change model still checks the gaps of every change the planner makes.
rules:
  - id: lane_prefer.left
    module: planning
    node: mission_planner
    param: lane_prefer
    value: LEFT
    loosens: TRUE
    max_timer_s: 300
    watch:
      conditions: [obstacle]
      why: >
        An obstacle in the lane suspends the preference (SUMO's own lane choice goes round it);
        speed, standstill in traffic and junctions come and go on any drive and only matter when
        the preference starts.
    why: Moving to and cruising in the leftmost lane adds discretionary lane changes the ADS would not make itself.
    when:
      motion:
        is: driving
        why: lane changes are made while driving; a stopped ego (queue, light) cannot merge into moving traffic (paper)
      speed_mps:
        max: 15.0
        why: the paper tested below 5 m/s on a real car; in simulation a series of changes is still safe at urban speed, and 15 m/s keeps well clear of the 70 km/h no-lane-change limit
      obstacle:
        present: FALSE
        why: with a static obstacle ahead the bypass logic owns lateral decisions (paper)
      in_junction:
        is: FALSE
        why: no lane changes inside a junction

  - id: lane_prefer.right
    module: planning
    node: mission_planner
    param: lane_prefer
    value: RIGHT
    loosens: TRUE
    max_timer_s: 300
    watch:
      conditions: [obstacle]
      why: >
        An obstacle in the lane suspends the preference (SUMO's own lane choice goes round it);
        speed, standstill in traffic and junctions come and go on any drive and only matter when
        the preference starts.
    why: The mirror image of LEFT; the same risk, the same conditions.
    when:
      motion:
        is: driving
        why: lane changes are made while driving; a stopped ego cannot merge into moving traffic
      speed_mps:
        max: 15.0
        why: several lane changes in a row only at urban speed, well below the 70 km/h limit
      obstacle:
        present: FALSE
        why: with a static obstacle ahead the bypass logic owns lateral decisions
      in_junction:
        is: FALSE
        why: no lane changes inside a junction

  - id: lane_prefer.keep
    module: planning
    node: mission_planner
    param: lane_prefer
    value: KEEP
    loosens: FALSE
    max_timer_s: 600
    why: Forbidding discretionary lane changes only removes manoeuvres; it can never start one.

  - id: lane_prefer.none
    module: planning
    node: mission_planner
    param: lane_prefer
    value: NONE
    loosens: FALSE
    max_timer_s: 3600
    why: Free lane choice is the ADS's own default behaviour.

  - id: lane_change.left
    module: planning
    node: behavior_path_planner
    param: lane_change.request
    value: LEFT
    loosens: TRUE
    max_timer_s: 30
    watch:
      conditions: []
      why: >
        A single change, checked by SUMO's gap model while it happens; once made, the lane it asked
        for is no longer on that side, which must not read as the rule failing.
    why: One lane change to the left, made by the planner when the gap is safe; 30 s to find a gap.
    when:
      motion:
        is: driving
        why: a lane change is made while driving
      speed_mps:
        max: 19.44
        why: the paper's safety example, no lane change above 70 km/h
      lanes:
        left_available: TRUE
        why: there must be a lane to the left to change into (the request would otherwise wait for one, for its whole timer)
      in_junction:
        is: FALSE
        why: no lane changes inside a junction

  - id: lane_change.right
    module: planning
    node: behavior_path_planner
    param: lane_change.request
    value: RIGHT
    loosens: TRUE
    max_timer_s: 30
    watch:
      conditions: []
      why: >
        A single change, checked by SUMO's gap model while it happens; once made, the lane it asked
        for is no longer on that side, which must not read as the rule failing.
    why: One lane change to the right; the mirror image of LEFT.
    when:
      motion:
        is: driving
        why: a lane change is made while driving
      speed_mps:
        max: 19.44
        why: the paper's safety example, no lane change above 70 km/h
      lanes:
        right_available: TRUE
        why: there must be a lane to the right to change into
      in_junction:
        is: FALSE
        why: no lane changes inside a junction

  - id: lane_change.none
    module: planning
    node: behavior_path_planner
    param: lane_change.request
    value: NONE
    loosens: FALSE
    max_timer_s: 3600
    why: Cancelling a pending lane-change request removes a manoeuvre; the planner finishes one already under way.
