# lane_prefer LEFT ("drive on the leftmost lane") at different cruise speeds and densities of
# faster traffic. Regenerates lane_prefer.left's speed bound.
name: left_lane
description: keep to the leftmost lane, by cruise speed and the density of faster traffic behind
scenario: left_lane
case: native
program: ../scenarios/left_lane/keep_left.yaml
at_s: 30
axes:
  max_vel:
    values: [8, 10, 12, 14, 16, 18, 20, 22, 24, 26]
    condition: speed_mps
  car_vph:
    values: [0, 150, 300]
goal: {metric: reached_lane_after_s, args: {lane: leftmost, param: lane_prefer}, max: 20}
rule: {id: lane_prefer.left}
