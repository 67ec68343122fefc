name: broken_light
description: >
  A signalised junction whose light is stuck red for the ego's approach (green for the cross
  streams, 250 veh/h each way). The native ADS waits at the stop line for ever; told to ignore
  the light, it crosses on red while still yielding to the cross traffic.
network:
  sources: [net.nod.xml, net.edg.xml, net.con.xml, net.tll.xml]
routes: [routes.rou.xml]
ego: ego
seed: 42
duration_s: 90
cases:
  native:
    description: no instruction; the ego stops at the stuck red and waits until the end
    expect:
      - {metric: reached_edge, args: {edge: JE}, equals: false, why: never crosses the junction}
      - {metric: stop_gap_m, args: {to: light}, approx: 1.0, tol: 0.5, why: stops at the stop line}
      - {metric: stopped_at_end, equals: true}
      - {metric: collisions, max: 0}
  ignore_light:
    description: use_flag FALSE once the ego waits at the light; it crosses on red, yielding to cross traffic
    instructions:
      - {autoir: ignore_light.yaml, at: 35}
    expect:
      - {metric: reached_edge, args: {edge: JE}, equals: true, why: crosses the junction}
      - {metric: red_light_runs, min: 1, why: it does pass the stuck red}
      - {metric: collisions, max: 0, why: still yields to the cross traffic}
      - {metric: event_time_s, args: {kind: applied, param: use_flag}, approx: 35, tol: 1}
      - {metric: param_at_end, args: {param: use_flag}, equals: true, why: rolled back after its timer}
  unsafe:
    description: use_flag FALSE while the ego still drives fast towards the junction; held until it stands at the light
    instructions:
      - {autoir: ignore_light.yaml, at: 25}
    expect:
      - {metric: event_time_s, args: {kind: blocked, param: use_flag}, approx: 25, tol: 0.1, why: not while moving}
      - {metric: event_time_s, args: {kind: applied, param: use_flag}, min: 31, max: 35, why: once stopped at the red}
      - {metric: reached_edge, args: {edge: JE}, equals: true}
      - {metric: collisions, max: 0}
# What a rule-base sweep (sweeps/*.yaml) may vary in this scenario, besides the built-in at_s,
# value and seed (flexsim/sweep/spec.py).
sweep:
  knobs:
    cross_vph:
      route: {element: flow, id: [cross_ns, cross_sn], attr: vehsPerHour}
      unit: veh/h
      min: 0
      max: 3600
      description: cross traffic, each way
    max_vel:
      param: max_vel
      description: the ego's speed cap from the start (its approach speed, up to the 13.89 m/s limit)
