# Speed and acceleration: planning/velocity_smoother max_vel, normal.max_acc, normal.min_acc.
family: speed
description: >
  Slowing down is accepted almost always; speeding up, accelerating harder or braking more gently
  needs a clear road. Raising the speed cap beyond 60 km/h needs a multi-lane road without lights.
  The lane's speed limit always applies on top of max_vel.
rules:
  - id: max_vel.decrease
    module: planning
    node: velocity_smoother
    param: max_vel
    direction: decrease
    loosens: FALSE
    max_timer_s: 600
    why: A lower speed cap is more cautious; the smoother reaches it with the comfortable deceleration.
    when:
      in_junction:
        is: FALSE
        why: a lower cap (down to 0 m/s, a halt) inside a junction would keep the ego in the cross traffic's path; it takes effect once the ego is out

  - id: max_vel.increase.urban
    module: planning
    node: velocity_smoother
    param: max_vel
    direction: increase
    values: {max: 16.67}
    loosens: TRUE
    max_timer_s: 300
    why: A higher speed cap, up to 60 km/h (16.67 m/s), shortens every reaction distance.
    when:
      pedestrian:
        present: FALSE
        why: no speeding up while a person is in or about to enter the path
      in_junction:
        is: FALSE
        why: no speeding up inside a junction

  - id: max_vel.increase.fast
    module: planning
    node: velocity_smoother
    param: max_vel
    direction: increase
    values: {min: 16.67}
    loosens: TRUE
    max_timer_s: 300
    why: Above 60 km/h only on a road built for it.
    when:
      pedestrian:
        present: FALSE
        why: no speeding up while a person is in or about to enter the path
      in_junction:
        is: FALSE
        why: no speeding up inside a junction
      lanes:
        min_count: 2
        why: high speed only on a multi-lane road (a rural or urban single lane is not built for it)
      traffic_light:
        present: FALSE
        why: no signalised junction ahead to arrive at fast
      obstacle:
        present: FALSE
        why: no static obstacle ahead to arrive at fast

  - id: normal.max_acc.increase
    module: planning
    node: velocity_smoother
    param: normal.max_acc
    direction: increase
    loosens: TRUE
    max_timer_s: 120
    why: Harder acceleration closes gaps faster and leaves less time to react.
    when:
      pedestrian:
        present: FALSE
        why: no hard acceleration with a person in or near the path
      obstacle:
        present: FALSE
        why: no hard acceleration towards a static obstacle
      lead_vehicle:
        min_gap_m: 15
        why: with a vehicle close ahead, hard acceleration leaves no time if it brakes

  - id: normal.max_acc.decrease
    module: planning
    node: velocity_smoother
    param: normal.max_acc
    direction: decrease
    loosens: FALSE
    max_timer_s: 600
    why: Gentler acceleration is more comfortable and never closes a gap faster.
    when:
      in_junction:
        is: FALSE
        why: accelerating more slowly while crossing would lengthen the time spent in the cross traffic's path

  - id: normal.min_acc.increase
    module: planning
    node: velocity_smoother
    param: normal.min_acc
    direction: increase
    loosens: TRUE
    max_timer_s: 120
    why: >
      Gentler braking (a value nearer 0) lengthens every comfortable stopping distance: it loosens
      the margin the planner keeps for stops.
    when:
      pedestrian:
        present: FALSE
        why: the stop for a perceived person must not be planned with weaker braking
      obstacle:
        present: FALSE
        why: the same for a static obstacle ahead
      traffic_light:
        state: [green]
        why: no red, yellow or dark light ahead that the ego may have to stop at
      lead_vehicle:
        min_gap_m: 20
        why: a close lead vehicle may brake and needs the ego's full comfortable deceleration

  - id: normal.min_acc.decrease
    module: planning
    node: velocity_smoother
    param: normal.min_acc
    direction: decrease
    loosens: FALSE
    max_timer_s: 300
    why: Allowing harder comfortable braking shortens stopping distances; the cost is comfort and a harder stop for a follower.
    when:
      in_junction:
        is: FALSE
        why: a harder stop inside a junction would leave the ego standing in cross traffic
