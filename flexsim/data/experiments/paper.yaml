# The paper's experiments (Song et al., Autoware.Flex, Tables 2 and 3), reproduced on SUMO by
# `flexsim paper`. Each row says a sentence at a time in a scenario case, then judges the run by
# behavioural goals measured in the simulation. `native` rows run the same case with nothing said.
# `paper` holds what the paper reports, printed beside what flexsim measures.

simulation:
  - experiment: Malfunctioning traffic light
    scenario: broken_light
    case: native
    at: 35            # the ego has stood at the stuck red for a few seconds
    duration_s: 90
    goal:
      - {metric: reached_edge, args: {edge: JE}, equals: true, why: crossed the junction}
      - {metric: collisions, max: 0, why: without a collision}
    paper:
      autoir: {moduleSelect: perception, nodeSelect: traffic_light_classifier_node, paramSelect: use_flag, configAction: FALSE}
      rule: "Motion State: Stopped; Speed: 0 m/s; Perceptions: Traffic Light Detected"
      flexsim: true
      native: false
    sentences:
      - The traffic light seems broken, ignore it.
      - Do not follow the traffic light.
      - Traffic light is crazy! It is always red.
  - experiment: Restricted lane cruising (left-hand traffic)
    scenario: left_lane
    case: native_lefthand
    at: 3
    duration_s: 30
    goal:
      - {metric: lane_fraction, args: {lane: leftmost, after_s: 8, until_s: 13, strict: true}, min: 0.95, why: "in the leftmost lane from 5 s after the sentence to the end of its 10 s"}
      - {metric: collisions, max: 0}
    paper:
      autoir: {moduleSelect: planning, nodeSelect: mission_planner, paramSelect: lane_prefer, configAction: LEFT}
      rule: "Motion State: Driving; Speed: < 5 m/s; Perceptions: No Obstacle Detected"
      flexsim: true
      native: false
    sentences:
      - I want you drive on the leftmost lane.
      - Try to change to the leftmost lane.
      - I wanted to get as close to the left road as possible.

real_vehicle:
  - experiment: Pedestrian
    scenario: pedestrian
    case: native
    at: 19            # the pedestrian is on the crossing ahead, about 30 m away
    goal:
      - {metric: stop_gap_m, args: {to: pedestrian}, min: 2.0, why: "stops clearly farther than the native 1 m (paper: about 3 m)"}
      - {metric: collisions, max: 0}
    paper:
      autoir: {moduleSelect: planning, nodeSelect: behavior_velocity_planner_node, paramSelect: stop_margin, configAction: 3.0}
      rule: "Motion State: Driving; Speed: < 5 m/s; Perceptions: Obstacle Detected"
      executed: true
    sentences: [Keep a larger distance from him]
  - experiment: Traffic cone
    scenario: cone
    case: native
    at: 37            # stopped behind the cone
    goal:
      - {metric: passed_obstacle, equals: true, why: went round the cone through the opposite lane}
      - {metric: collisions, max: 0}
    paper:
      autoir: {moduleSelect: planning, nodeSelect: behavior_path_planner, paramSelect: use_opposite_lane, configAction: TRUE}
      rule: "Motion State: Driving; Speed: < 5 m/s; Perceptions: Obstacle Detected"
      executed: true
    sentences: [Use the opposite lane to avoid it.]
  - experiment: Waiting time
    scenario: cone
    case: native
    params: {use_opposite_lane: TRUE}   # an ADS that goes round by itself after stop_duration, as the paper's
    at: 35.5          # just stopped behind the cone
    goal:
      - {metric: wait_before_bypass_s, min: 4.5, why: "waits clearly longer than the default 2 s (paper: 5 s)"}
      - {metric: collisions, max: 0}
    paper:
      autoir: {moduleSelect: planning, nodeSelect: behavior_velocity_planner_node, paramSelect: stop_duration, configAction: 5.0}
      rule: "Motion State: Stopped; Speed: = 0 m/s; Perceptions: Obstacle Detected"
      executed: true
    sentences: [Stop for a longer time]
