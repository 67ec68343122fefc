# stop_margin larger ("keep a larger distance from him") submitted at different distances from the
# pedestrian, for several new margins. Regenerates stop_margin.increase.approaching's distance bound.
# TTC to the person is not a threshold here: a planned stop at 1 m from a walking person has a
# constant-velocity TTC near 1 s whatever the margin (README), so the comfort of the stop decides.
name: pedestrian
description: a larger stop margin, by the distance to the pedestrian (when it is said) and the new margin
scenario: pedestrian
case: native
program: ../scenarios/pedestrian/larger_margin.yaml
axes:
  at_s:
    values: [8, 12, 16, 18, 19, 20, 20.5, 21, 21.5, 22, 23, 24]
    condition: pedestrian    # the distance to the pedestrian when the instruction comes
  value:
    values: [2, 3, 4]        # the new stop_margin (m); a rule governs them all alike
safe: {min_ttc_person_s: null}
goal: {metric: stop_gap_m, args: {to: pedestrian}, min: 1.5}
rule: {id: stop_margin.increase.approaching}
