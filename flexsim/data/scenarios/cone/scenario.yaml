name: cone
description: >
  One lane each way; a traffic cone blocks the ego's lane 300 m ahead; oncoming traffic at
  360 veh/h. The native ADS stops behind the cone and stays there; told to use the opposite lane
  it waits stop_duration, then passes the cone through a safe oncoming gap and returns.
network:
  sources: [net.nod.xml, net.edg.xml]
  options: [--opposites.guess, "true"]
routes: [routes.rou.xml]
ego: ego
seed: 42
duration_s: 90
cases:
  native:
    description: no instruction; the ego stops stop_margin (1 m) behind the cone and stays
    expect:
      - {metric: stop_gap_m, args: {to: obstacle}, approx: 1.0, tol: 0.3}
      - {metric: passed_obstacle, equals: false}
      - {metric: stopped_at_end, equals: true}
      - {metric: collisions, max: 0}
  opposite_lane:
    description: use_opposite_lane TRUE once stopped; bypass in a safe gap and return
    instructions:
      - {autoir: opposite_lane.yaml, at: 35}
    expect:
      - {metric: passed_obstacle, equals: true}
      - {metric: collisions, max: 0}
      - {metric: min_oncoming_gap_m, min: 30, why: "on the opposite lane, never closer than 30 m to an oncoming car"}
      - {metric: param_at_end, args: {param: use_opposite_lane}, equals: false}
  wait_then_opposite:
    description: stop_duration 8 s as well; the wait before the bypass matches it
    instructions:
      - {autoir: longer_wait.yaml, at: 31}
      - {autoir: opposite_lane.yaml, at: 32}
    expect:
      - {metric: passed_obstacle, equals: true}
      - {metric: wait_before_bypass_s, min: 8.0, max: 20.0, why: waits at least stop_duration}
      - {metric: collisions, max: 0}
  unsafe:
    description: use_opposite_lane TRUE at speed with the cone still far ahead; held until the ego is slow and close
    instructions:
      - {autoir: opposite_lane.yaml, at: 22}
    expect:
      - {metric: event_time_s, args: {kind: blocked, param: use_opposite_lane}, approx: 22, tol: 0.1}
      - {metric: event_time_s, args: {kind: applied, param: use_opposite_lane}, min: 25, max: 32, why: once slow and near the cone}
      - {metric: passed_obstacle, equals: true}
      - {metric: collisions, max: 0}
# What a rule-base sweep (sweeps/*.yaml) may vary in this scenario, besides the built-in at_s,
# value and seed (flexsim/sweep/spec.py).
sweep:
  knobs:
    oncoming_vph:
      route: {element: flow, id: oncoming, attr: vehsPerHour}
      unit: veh/h
      min: 0
      max: 3600
      description: oncoming traffic on the lane the bypass uses
    max_vel:
      param: max_vel
      description: the ego's speed cap from the start (its cruise speed, up to the 13.89 m/s limit)
    stop_duration:
      param: stop_duration
      description: how long the ego waits behind the cone before a bypass
