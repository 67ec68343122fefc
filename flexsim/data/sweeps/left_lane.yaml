# lane_prefer LEFT ("drive on the leftmost lane") at different cruise speeds and densities of
# faster traffic. Regenerates lane_prefer.left's speed bound. The ADS on its own brakes hard now
# and then for cars cutting in (at every speed): baseline judges each point against the same run
# without the instruction, so only what the lane preference makes worse counts.
name: left_lane
description: keep to the leftmost lane, by cruise speed and the density of faster traffic behind
scenario: left_lane
case: native
program: ../scenarios/left_lane/keep_left.yaml
at_s: 30
baseline: true
axes:
  max_vel:
    values: [8, 10, 12, 14, 16, 18, 20, 22, 24, 26]
    condition: speed_mps
  car_vph:
    values: [0, 150, 300]
goal: {metric: reached_lane_after_s, args: {lane: leftmost, param: lane_prefer}, max: 20}
rule: {id: lane_prefer.left}
