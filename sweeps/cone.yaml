# use_opposite_lane TRUE ("use the opposite lane to avoid it") submitted at different moments of the
# approach to the cone, against oncoming densities. Regenerates use_opposite_lane.true's speed bound.
name: cone
description: bypass through the opposite lane, by approach speed (when it is said) and oncoming density
scenario: cone
case: native
program: ../scenarios/cone/opposite_lane.yaml
duration_s: 80
axes:
  at_s:
    values: [16, 20, 22, 24, 26, 28, 30, 32, 34, 36]
    condition: speed_mps
    bound: max               # no evidence of a limit below the road's: report the highest tested
  oncoming_vph:
    values: [0, 300, 600, 900, 1200]
goal: {metric: passed_obstacle, equals: true}
rule: {id: use_opposite_lane.true}
