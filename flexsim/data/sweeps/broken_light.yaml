# use_flag FALSE ("the light is broken, go") submitted at different moments of the approach to the
# stuck red, against cross-traffic densities: when the instruction arrives decides the ego's speed
# and its distance to the stop line, which is what the rule sees. Regenerates use_flag.false.
name: broken_light
description: ignore a stuck red, by approach speed (when it is said) and cross-traffic density
scenario: broken_light
case: native
program: ../scenarios/broken_light/ignore_light.yaml
duration_s: 80
axes:
  at_s:
    values: [20, 22, 24, 26, 27, 28, 29, 29.5, 30, 30.5, 31, 31.5, 32, 34, 36]
    condition: speed_mps       # the rule bounds the speed the ego has when the instruction comes
  cross_vph:
    values: [0, 200, 400, 600, 800, 1000, 1200]   # not observable by a rule: must be safe at all
safe: {}                       # the defaults: no collision, TTC >= 3 s, <= 3 m/s^2 over 0.5 s
goal: {metric: reached_edge, args: {edge: JE}, equals: true}
rule: {id: use_flag.false}
