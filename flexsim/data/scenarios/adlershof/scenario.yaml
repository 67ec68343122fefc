name: adlershof
description: >
  Berlin-Adlershof as OpenStreetMap maps it (the network ships in the eclipse-sumo wheel,
  tools/game/DRT/osm.net.xml), with 600 random car trips in 10 minutes and 200 walkers as
  background traffic. The ego drives the east end of Rudower Chaussee (143308549#1 ->
  40191607#1: 2 car lanes beside a sidewalk, traffic lights, and a left turn
  at the end, for which the right lane ends).
network:
  net: ${SUMO_HOME}/tools/game/DRT/osm.net.xml
  # a zebra crossing where OSM has an unmarked one, and the opposite lanes of two-way streets
  patches: [zebra.con.xml]
  options: [--opposites.guess, "true"]
routes: [types.rou.xml, bg.trips.xml, walkers.rou.xml]
ego: {id: ego, from: "143308549#1", to: "40191607#1", depart: 5, type: ego_type}
seed: 42
duration_s: 150
cases:
  native:
    description: no instruction; the ego drives the arterial through its lights and turns left at the end
    duration_s: 190
    expect:
      - {metric: reached_edge, args: {edge: "40191607#1"}, equals: true}
      - {metric: collisions, max: 0}
      - {metric: red_light_runs, max: 0}
  keep_left:
    description: >
      lane_prefer LEFT for 200 s; it yields where the left lane turns off the route (and says so),
      and on the four-lane road after the left turn it takes the leftmost lane
    instructions:
      - {autoir: keep_left.yaml, at: 10}
    duration_s: 190
    expect:
      - {metric: event_count, args: {kind: yielded, param: lane_prefer}, min: 1, why: says that it yields to the route}
      - {metric: lane_fraction, args: {lane: leftmost, after_s: 150}, min: 0.9, why: leftmost where that keeps the route}
      - {metric: reached_edge, args: {edge: "40191607#1"}, equals: true, why: never stranded off its route}
      - {metric: collisions, max: 0}
  keep_right:
    description: lane_prefer RIGHT for 120 s; where the right lane leaves the route before the left turn, the preference yields to the route and says so
    instructions:
      - {autoir: keep_right.yaml, at: 10}
    expect:
      - {metric: event_count, args: {kind: yielded, param: lane_prefer}, min: 1, why: says that it yields to the route}
      - {metric: reached_edge, args: {edge: "40191607#1"}, equals: true, why: never stranded off its route}
      - {metric: collisions, max: 0}
