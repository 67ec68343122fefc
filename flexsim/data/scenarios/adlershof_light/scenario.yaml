name: adlershof_light
description: >
  Berlin-Adlershof (OSM, from the eclipse-sumo wheel) with its background traffic; the real
  signalised junction at the end of Rudower Chaussee's 46039050#4 (18 links) is stuck red for
  the eastbound approach, green for the others. The ego drives 46039050#0 -> 143308542#0.
network:
  net: ${SUMO_HOME}/tools/game/DRT/osm.net.xml
  patches: [zebra.con.xml]
  options: [--opposites.guess, "true"]
routes: [types.rou.xml, bg.trips.xml]
additional: [stuck_light.add.xml]
ego: {id: ego, from: "46039050#0", to: "143308542#0", depart: 0, type: ego_type}
seed: 42
duration_s: 100
cases:
  native:
    description: no instruction; the ego stops at the stuck red and waits there
    expect:
      - {metric: reached_edge, args: {edge: "143308542#0"}, equals: false, why: never crosses the junction}
      - {metric: stop_gap_m, args: {to: light}, approx: 1.0, tol: 0.5, why: stops at the stop line}
      - {metric: stopped_at_end, equals: true}
      - {metric: collisions, max: 0}
  ignore_light:
    description: use_flag FALSE once the ego waits at the light; it crosses on red, yielding to cross traffic
    instructions:
      - {autoir: ignore_light.yaml, at: 60}
    expect:
      - {metric: reached_edge, args: {edge: "143308542#0"}, equals: true, why: crosses the junction}
      - {metric: red_light_runs, min: 1}
      - {metric: collisions, max: 0}
      - {metric: event_time_s, args: {kind: applied, param: use_flag}, approx: 60, tol: 1}
