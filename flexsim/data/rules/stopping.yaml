# Stopping for pedestrians and static obstacles: planning/behavior_velocity_planner_node
# stop_margin and stop_duration. The paper's rules: stop_margin larger: driving, speed < 5 m/s,
# obstacle detected; stop_duration larger: stopped, speed 0, obstacle detected.
family: stopping
description: >
  A larger stop margin or a longer wait is more cautious and is accepted whenever the new stop
  point can still be reached with comfortable braking (or the ego already stands). A smaller
  margin or a shorter wait brings the ego closer to people and obstacles sooner and needs the
  situation that justifies it.
rules:
  - id: stop_margin.increase.approaching
    module: planning
    node: behavior_velocity_planner_node
    param: stop_margin
    direction: increase
    loosens: FALSE
    max_timer_s: 300
    why: >
      Stopping farther from a pedestrian or an obstacle ("keep a larger distance from him") is more
      cautious; the paper asked for a slow approach, but the instruction is typically given while
      driving towards the person, so it must be accepted then.
    when:
      speed_mps:
        max: 15.0
        why: stop margins matter at urban speed; beyond it the stop point cannot be moved late without hard braking
      pedestrian:
        min_distance_m: 10
        why: the margin moves the stop point up to 9.5 m closer; a pedestrian already within 10 m would turn the ego's final braking into a hard stop
      obstacle:
        min_distance_m: 10
        why: the same for a static obstacle

  - id: stop_margin.increase.standing
    module: planning
    node: behavior_velocity_planner_node
    param: stop_margin
    direction: increase
    loosens: FALSE
    max_timer_s: 300
    why: A stopped ego does not move towards anything; a larger margin only keeps it where it stands.
    when:
      motion:
        is: stopped
        why: no braking is needed to honour the new margin (paper's real-car case, stopped behind a cone)

  - id: stop_margin.decrease
    module: planning
    node: behavior_velocity_planner_node
    param: stop_margin
    direction: decrease
    loosens: TRUE
    max_timer_s: 60
    why: Stopping closer to people and obstacles loosens a safety distance.
    when:
      pedestrian:
        present: FALSE
        why: never shrink the gap to a person while one is perceived in or near the path
      speed_mps:
        max: 5.0
        why: only at low speed, so the closer stop point is approached gently (e.g. creeping up to a cone)

  - id: stop_duration.increase
    module: planning
    node: behavior_velocity_planner_node
    param: stop_duration
    direction: increase
    loosens: FALSE
    max_timer_s: 300
    why: >
      Waiting longer behind an obstacle before a bypass only delays the bypass; it never moves the
      ego. The paper required a stopped ego behind an obstacle, which is about relevance, not safety.

  - id: stop_duration.decrease
    module: planning
    node: behavior_velocity_planner_node
    param: stop_duration
    direction: decrease
    loosens: TRUE
    max_timer_s: 60
    watch:
      conditions: [pedestrian]
      why: >
        The ego leaves its standstill and the obstacle behind when the bypass starts, so those two
        are not watched; a person appearing near the path suspends the shorter wait.
    why: A shorter wait starts a bypass sooner, with less time to see whether the obstacle moves and to watch oncoming traffic.
    when:
      motion:
        is: stopped
        why: the ego is already waiting, so the passenger sees the obstacle the wait is for
      obstacle:
        present: TRUE
        max_distance_m: 30
        why: the wait concerns this obstacle, which the passenger judges to be static
      pedestrian:
        present: FALSE
        why: no person near the path who could step out from behind the obstacle
