name: left_lane
description: >
  A straight three-lane road with slower traffic on the outer lanes. The native ADS changes lanes
  as the traffic suggests; told to keep to the leftmost lane it moves there and stays while the
  override holds, then chooses freely again. The lefthand variant is a left-hand-traffic network
  (a Japanese map, as in the paper), where the leftmost lane is SUMO's index 0.
network:
  sources: [net.nod.xml, net.edg.xml]
  variants:
    lefthand: [--lefthand, "true"]
routes: [routes.rou.xml]
ego: ego
seed: 42
duration_s: 100
cases:
  native:
    description: no instruction; the ego changes lanes as traffic suggests
    expect:
      - {metric: lane_changes, min: 1, why: overtakes the slower traffic}
      - {metric: lane_fraction, args: {lane: leftmost}, max: 0.9, why: does not keep to the leftmost lane by itself}
      - {metric: collisions, max: 0}
  keep_left:
    description: lane_prefer LEFT for 60 s; the ego moves to the leftmost lane and stays there
    instructions:
      - {autoir: keep_left.yaml, at: 3}
    expect:
      - {metric: reached_lane_after_s, args: {lane: leftmost, param: lane_prefer}, max: 15}
      - {metric: lane_fraction, args: {lane: leftmost, param: lane_prefer}, min: 0.98, why: stays while the override holds}
      - {metric: param_at_end, args: {param: lane_prefer}, equals: NONE}
      - {metric: lane_changes, args: {after_s: 63}, min: 1, why: "free again after the timer: keeps right"}
      - {metric: collisions, max: 0}
  native_lefthand:
    description: no instruction on the left-hand-traffic network
    network: lefthand
    expect:
      - {metric: lane_changes, min: 1, why: overtakes the slower traffic}
      - {metric: collisions, max: 0}
  keep_left_lefthand:
    description: the same on a left-hand-traffic network, where the leftmost lane is index 0
    network: lefthand
    instructions:
      - {autoir: keep_left.yaml, at: 3}
    expect:
      - {metric: reached_lane_after_s, args: {lane: leftmost, param: lane_prefer}, max: 15}
      - {metric: lane_fraction, args: {lane: leftmost, param: lane_prefer}, min: 0.98}
      - {metric: collisions, max: 0}
  unsafe:
    description: lane_prefer LEFT at 25 m/s (max_vel raised to 90 km/h); no lane change that fast, so it expires unapplied
    params: {max_vel: 25.0}
    instructions:
      - {autoir: keep_left.yaml, at: 40}
    expect:
      - {metric: max_speed_mps, args: {after_s: 39, until_s: 51}, min: 24.5, why: the state stays unsafe}
      - {metric: event_count, args: {kind: applied, param: lane_prefer}, equals: 0}
      - {metric: event_time_s, args: {kind: expired, param: lane_prefer}, approx: 50, tol: 0.2, why: the 10 s window ends}
      - {metric: collisions, max: 0}
# What a rule-base sweep (sweeps/*.yaml) may vary in this scenario, besides the built-in at_s,
# value and seed (flexsim/sweep/spec.py).
sweep:
  knobs:
    car_vph:
      route: {element: flow, id: car_flow, attr: vehsPerHour}
      unit: veh/h
      min: 0
      max: 3600
      description: faster traffic (22 m/s cars) joining behind the ego
    slow_vph:
      route: {element: flow, id: slow_flow, attr: vehsPerHour}
      unit: veh/h
      min: 0
      max: 3600
      description: slow traffic (9 m/s) on every lane
    max_vel:
      param: max_vel
      description: the ego's speed cap from the start (its cruise speed; the limit is 27.78 m/s)
