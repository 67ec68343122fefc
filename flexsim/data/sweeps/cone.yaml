# use_opposite_lane TRUE ("use the opposite lane to avoid it") submitted at different moments of the
# approach to the cone, against oncoming densities, over six seeds (which oncoming cars come
# when). Regenerates use_opposite_lane.true's speed bound, where the grid supports one.
name: cone
description: bypass through the opposite lane, by approach speed (when it is said), oncoming density and seed
scenario: cone
case: native
program: ../scenarios/cone/opposite_lane.yaml
duration_s: 80
axes:
  at_s:
    values: [16, 22, 28, 32, 36]
    condition: speed_mps
    bound: max               # no evidence of a limit below the road's: report the highest tested
  oncoming_vph:
    values: [0, 300, 600, 900, 1200]
  seed:
    values: [1, 2, 3, 4, 5, 6]
goal: {metric: passed_obstacle, equals: true}
rule: {id: use_opposite_lane.true}
