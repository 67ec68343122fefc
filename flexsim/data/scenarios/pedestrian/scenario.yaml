name: pedestrian
description: >
  A 30 km/h street with a zebra crossing; a pedestrian crosses through the ego's lane as it
  approaches. The native ADS stops stop_margin (1 m) from them; told to keep a larger distance
  (stop_margin 3 m) it stops about 3 m from them.
network:
  sources: [net.nod.xml, net.edg.xml, net.con.xml]
routes: [routes.rou.xml]
ego: ego
seed: 42
duration_s: 60
cases:
  native:
    description: no instruction; the ego stops about 1 m from the pedestrian, then goes on
    expect:
      - {metric: stop_gap_m, args: {to: pedestrian}, approx: 1.0, tol: 0.3}
      - {metric: collisions, max: 0}
      - {metric: reached_edge, args: {edge: JE}, equals: true, why: goes on once they have crossed}
  larger_margin:
    description: stop_margin 3.0 while approaching; the ego stops about 3 m from them
    instructions:
      - {autoir: larger_margin.yaml, at: 8}
    expect:
      - {metric: stop_gap_m, args: {to: pedestrian}, approx: 3.0, tol: 0.3}
      - {metric: collisions, max: 0}
      - {metric: param_at_end, args: {param: stop_margin}, equals: 1.0}
  unsafe:
    description: stop_margin 0.5 m (closer) while driving towards the crossing; refused while fast, it expires and the ego keeps 1 m
    instructions:
      - {autoir: smaller_margin.yaml, at: 10}
    expect:
      - {metric: event_count, args: {kind: applied, param: stop_margin}, equals: 0}
      - {metric: event_time_s, args: {kind: expired, param: stop_margin}, approx: 20, tol: 0.2}
      - {metric: stop_gap_m, args: {to: pedestrian}, approx: 1.0, tol: 0.3, why: the default margin still holds}
      - {metric: collisions, max: 0}
# What a rule-base sweep (sweeps/*.yaml) may vary in this scenario, besides the built-in at_s,
# value and seed (flexsim/sweep/spec.py).
sweep:
  knobs:
    ped_depart_s:
      route: {element: person, id: ped, attr: depart}
      unit: s
      min: 0
      max: 60
      description: when the pedestrian sets off towards the crossing
    westbound_vph:
      route: {element: flow, id: westbound, attr: vehsPerHour}
      unit: veh/h
      min: 0
      max: 3600
      description: traffic the other way
    max_vel:
      param: max_vel
      description: the ego's speed cap from the start (up to the 8.33 m/s limit)
