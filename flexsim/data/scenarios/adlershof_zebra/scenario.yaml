name: adlershof_zebra
description: >
  Berlin-Adlershof (OSM, from the eclipse-sumo wheel) with its background traffic; a walker
  crosses Rudower Chaussee (2 car lanes) on a zebra crossing as the ego drives 143308542#11 ->
  143308542#16 towards it.
network:
  net: ${SUMO_HOME}/tools/game/DRT/osm.net.xml
  patches: [zebra.con.xml]
  options: [--opposites.guess, "true"]
routes: [types.rou.xml, bg.trips.xml, routes.rou.xml]
ego: {id: ego, from: "143308542#11", to: "143308542#16", depart: 0, type: ego_type}
seed: 42
duration_s: 40
cases:
  native:
    description: no instruction; the ego stops about 1 m from the walker on the zebra, then goes on
    expect:
      - {metric: stop_gap_m, args: {to: pedestrian}, approx: 1.0, tol: 0.3}
      - {metric: reached_edge, args: {edge: "143308542#16"}, equals: true}
      - {metric: collisions, max: 0}
  larger_margin:
    description: stop_margin 3.0 while approaching; the ego stops about 3 m from the walker
    instructions:
      - {autoir: larger_margin.yaml, at: 1}
    expect:
      - {metric: stop_gap_m, args: {to: pedestrian}, approx: 3.0, tol: 0.3}
      - {metric: collisions, max: 0}
