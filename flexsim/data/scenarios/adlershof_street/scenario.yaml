name: adlershof_street
description: >
  Berlin-Adlershof (OSM, from the eclipse-sumo wheel): Hermann-Dorner-Allee, a real two-way
  street (one lane each way, opposite lanes from netconvert --opposites.guess); a broken-down car
  blocks the ego's lane 120 m in, oncoming cars at 120 veh/h. The ego drives 135777010#3 -> 135777010#5 (to the turning place at its end).
network:
  net: ${SUMO_HOME}/tools/game/DRT/osm.net.xml
  patches: [zebra.con.xml]
  options: [--opposites.guess, "true"]
routes: [types.rou.xml, routes.rou.xml]
ego: {id: ego, from: "135777010#3", to: "135777010#5", depart: 5, type: ego_type}
seed: 42
duration_s: 90
cases:
  native:
    description: no instruction; the ego stops stop_margin (1 m) behind the broken-down car and stays
    expect:
      - {metric: stop_gap_m, args: {to: obstacle}, approx: 1.0, tol: 0.3}
      - {metric: passed_obstacle, equals: false}
      - {metric: collisions, max: 0}
  opposite_lane:
    description: use_opposite_lane TRUE once stopped; bypass through the real opposite lane in a safe gap
    instructions:
      - {autoir: opposite_lane.yaml, at: 40}
    expect:
      - {metric: passed_obstacle, equals: true}
      - {metric: collisions, max: 0}
      - {metric: min_oncoming_gap_m, min: 30, why: "on the opposite lane, never closer than 30 m to an oncoming car"}
      - {metric: param_at_end, args: {param: use_opposite_lane}, equals: false}
