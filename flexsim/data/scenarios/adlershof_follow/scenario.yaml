name: adlershof_follow
description: >
  Berlin-Adlershof (OSM, from the eclipse-sumo wheel) with its background traffic; the ego
  follows a slow car (8 m/s) along Rudower Chaussee (46039050#0 -> 143308542#0) to the real
  junction whose light is stuck red (as in adlershof_light), where both stop.
network:
  net: ${SUMO_HOME}/tools/game/DRT/osm.net.xml
  patches: [zebra.con.xml]
  options: [--opposites.guess, "true"]
routes: [types.rou.xml, bg.trips.xml, routes.rou.xml]
additional: [stuck_light.add.xml]
ego: {id: ego, from: "46039050#0", to: "143308542#0", depart: 8, type: ego_type, lane: 2}
seed: 42
duration_s: 90
cases:
  native:
    description: no instruction; the ego follows at 4 m + 2 s x speed and stops 4 m behind the lead
    params: {lane_prefer: KEEP}
    expect:
      - {metric: follow_gap_m, args: {at_s: 40}, approx: 20.0, tol: 2.0, why: "4 m + 8 m/s x 2 s"}
      - {metric: stop_gap_m, args: {to: lead}, approx: 4.0, tol: 0.5}
      - {metric: collisions, max: 0}
  farther:
    description: safe_distance_margin 6 m and idling_time 3 s; the gap grows to 6 m + 3 s x speed, the stop gap to 6 m
    params: {lane_prefer: KEEP}
    instructions:
      - {autoir: follow_farther.yaml, at: 25}
    expect:
      - {metric: follow_gap_m, args: {at_s: 45}, approx: 30.0, tol: 2.0, why: "6 m + 8 m/s x 3 s"}
      - {metric: stop_gap_m, args: {to: lead}, approx: 6.0, tol: 0.5}
      - metric: ssm_min_ttc_s
        args: {foe: lead}
        min: 3.4
        why: "SUMO measured 3.9 s; 2.9 s without the instruction"
      - {metric: collisions, max: 0}
