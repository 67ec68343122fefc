# Traffic-light obedience (perception/traffic_light_classifier_node/use_flag).
# The paper's rule for use_flag FALSE: stopped, speed 0, traffic light detected.
family: traffic_light
description: >
  Ignoring traffic lights is the most dangerous override in the catalog: it is allowed only from a
  standstill at a red (or dark) light right in front of the ego, for a short time. Obeying lights
  again is always allowed, except that it waits until the ego is out of the junction.
rules:
  - id: use_flag.false
    module: perception
    node: traffic_light_classifier_node
    param: use_flag
    value: FALSE
    loosens: TRUE
    max_timer_s: 60
    watch:
      conditions: []
      why: >
        The rule asks for a standstill at the red, which stops holding the moment the ego sets off
        to cross; obeying the red again in the middle of the junction would strand it there. SUMO
        still yields to vehicles and pedestrians with right of way (speed mode 15) while it crosses.
    why: >
      The passenger judges a light broken and takes responsibility for crossing; the ADS still
      yields to vehicles and pedestrians. 60 s is enough to cross one junction, short enough that
      the next light is obeyed again.
    when:
      motion:
        is: stopped
        why: only from a standstill at the stop line can the crossing be started in a controlled way (paper)
      speed_mps:
        max: 0.51
        why: the paper's "speed = 0", with perception's standstill threshold of 0.1 m/s [derived by sweeps/broken_light.yaml, grid at_s {20, 22, 24, 26, 27, 28, 29, 29.5, 30, 30.5, 31, 31.5, 32, 34, 36} s x cross_vph 0..1200 step 200 veh/h (105 points); safe up to 0.51 m/s, the nearest unsafe point at 0.981 m/s (margin 0.471 m/s)]
      stop_reason:
        in: [red_light]
        why: the ego must be held by the light itself; stopped for a pedestrian, an obstacle or a queue, ignoring the light would not help and must not start a crossing
      traffic_light:
        present: TRUE
        state: [red, "off"]
        max_distance_m: 10
        why: a red or dark light is right ahead (the ego is first at the stop line, nothing between it and the junction); a green or yellow one needs no override
      stopped_for_s:
        min: 1.0
        why: a light that has only just turned red is not evidence of a fault; a short wait also lets the ego settle at the line

  - id: use_flag.true
    module: perception
    node: traffic_light_classifier_node
    param: use_flag
    value: TRUE
    loosens: FALSE
    max_timer_s: 3600
    why: Obeying traffic lights is the ADS's own default; going back to it is always wanted.
    when:
      in_junction:
        is: FALSE
        why: re-enabling lights inside the junction could make the ego brake for a red in the middle of cross traffic; it takes effect once the ego is out
