# Where each flexsim catalog parameter lives in a real Autoware.Universe, and how to apply it.
#
# Sources: (autoware_launch 0.39.0 and head 2026-08, autoware.universe
# v0.43.0), checked against the autoware.universe, tier4_autoware_msgs and autoware_internal_msgs
# sources for node, service and message names. Nothing here was run on a vehicle.
#
# Read by flexsim/autoware.py, which checks every key (a misspelt key is an error, not ignored).
# Per parameter:
#   mechanism  param: `ros2 param set`; plugin: load/unload a planner plugin; rtc: RTC approvals
#   kind       live: the node's parameter callback re-reads it, effect at once
#              reload: `ros2 param set` is accepted but changes nothing until the module plugin
#                      that read it at start is unloaded and loaded again
#              restart: read once at start-up; needs a relaunch with the parameter file changed
#              request: not a parameter; a service call / approval does it
#   exact      the parts of the mapping that are the real thing
#   approximate the parts that are not, each with its reason
#   versions   per Autoware version, keys that replace the ones above (lists are appended)

versions:
  "0.39": autoware_launch 0.39.0 (Nov 2024) with the autoware.universe of that release
  head: autoware_launch and autoware.universe main, as read 2026-08

nodes:
  behavior_velocity_planner: /planning/scenario_planning/lane_driving/behavior_planning/behavior_velocity_planner
  behavior_path_planner: /planning/scenario_planning/lane_driving/behavior_planning/behavior_path_planner
  obstacle_cruise_planner: /planning/scenario_planning/lane_driving/motion_planning/obstacle_cruise_planner
  motion_velocity_planner: /planning/scenario_planning/lane_driving/motion_planning/motion_velocity_planner
  velocity_smoother: /planning/scenario_planning/velocity_smoother

# ~/service/load_plugin and ~/service/unload_plugin; the request field is plugin_name in both.
plugin_services:
  behavior_velocity_planner:
    "0.39":
      load: autoware_behavior_velocity_planner/srv/LoadPlugin
      unload: autoware_behavior_velocity_planner/srv/UnloadPlugin
    head:
      load: autoware_internal_planning_msgs/srv/LoadPlugin
      unload: autoware_internal_planning_msgs/srv/UnloadPlugin
  motion_velocity_planner:
    head:
      load: autoware_internal_planning_msgs/srv/LoadPlugin
      unload: autoware_internal_planning_msgs/srv/UnloadPlugin

# RTC (request to cooperate): /planning/cooperate_status/<name> (tier4_rtc_msgs/msg/CooperateStatusArray),
# /planning/cooperate_commands/<name> (tier4_rtc_msgs/srv/CooperateCommands),
# /planning/enable_auto_mode/<name> (tier4_rtc_msgs/srv/AutoMode). Value: tier4_rtc_msgs/msg/Module type.
rtc_modules:
  lane_change_left: 1
  lane_change_right: 2
  traffic_light: 7
  external_request_lane_change_left: 15
  external_request_lane_change_right: 16

params:
  use_flag:
    mechanism: plugin
    kind: request
    node: behavior_velocity_planner
    plugin: autoware::behavior_velocity_planner::TrafficLightModulePlugin
    values:
      "FALSE": {do: unload}
      "TRUE": {do: load}
    exact:
      - behavior_velocity_planner node path, its ~/service/unload_plugin and ~/service/load_plugin
        services and the traffic light plugin class name
      - effect while unloaded matches the catalog's FALSE - no stop for any traffic light, while
        crosswalk, stop line and obstacle stops (other modules) keep working
    approximate:
      - "node and parameter: Autoware has no traffic_light_classifier_node/use_flag; the classifier
        has no on/off switch. The nearest real behaviour is taking the traffic light module out of
        the planner (planning, not perception)"
      - "service type: the request type differs between releases (checked with `ros2 service type`
        before use)"
    notes:
      - "alternatives not emitted: `traffic_light.enable_rtc: true` (start-up) and an approval per
        light on /planning/cooperate_commands/traffic_light (module type 7), closer to 'I see it
        is broken, go' but one light at a time; or traffic_light_arbiter.external_priority with an
        external green"
      - "restore loads the plugin again only if it is in launch_modules (it was running at start)"

  lane_prefer:
    mechanism: rtc
    kind: request
    values:
      LEFT:
        do: approve_loop
        rtc: [external_request_lane_change_left]
      RIGHT:
        do: approve_loop
        rtc: [external_request_lane_change_right]
      KEEP:
        do: manual_mode
        rtc: [lane_change_left, lane_change_right]
        approximate:
          - "KEEP: Autoware makes no discretionary lane changes (its lane changes follow the route);
            holding the lane is done by putting lane_change_left/right under operator approval, so
            a lane change the route needs waits, and the vehicle stops before the lane ends
            rather than leave it"
          - "KEEP restore: switches approval back to automatic (the usual autoware_launch setting);
            skip it on a vehicle whose lane changes are approved by hand"
      NONE:
        do: nothing
    exact:
      - "LEFT/RIGHT are relative to the travel direction, as in the catalog, also on
        left-hand-traffic maps"
      - RTC service, topic and message names (tier4_rtc_msgs), module types 15/16
    approximate:
      - "node and parameter: mission_planner has no lane_prefer; lane choice is the route's
        preferred primitive (set_lanelet_route) or the external lane change request modules"
      - "LEFT/RIGHT: approving an external lane change request to that side every time the module
        reports it safe, while the timer runs; a lane at a time, so 'the leftmost lane' is reached
        by repeated requests. The route may pull the vehicle back after the timer"
      - "prerequisite: behavior_path_planner launched with the external request lane change
        modules (launch_external_request_lane_change_left/right, start-up only)"
    notes:
      - "route alternative not emitted: /api/routing/change_route (autoware_adapi_v1_msgs/srv/SetRoute)
        with the leftmost lanelet as each segment's preferred primitive; it needs lanelet ids from
        the vehicle's map, which flexsim does not have"
      - only statuses the module itself reports safe are approved

  use_opposite_lane:
    mechanism: param
    kind: restart
    node: behavior_path_planner
    param: avoidance.use_lane_type
    type: string
    values:
      "TRUE": {value: opposite_direction_lane}
      "FALSE":
        value: same_direction_lane
        approximate:
          - "FALSE -> same_direction_lane: Autoware may still bypass through an adjacent lane of the
            same direction; the catalog's FALSE stops and waits (current_lane is stricter than both)"
    exact:
      - behavior_path_planner node path and parameter name (static obstacle avoidance module)
      - "TRUE -> opposite_direction_lane: bypass through the opposite lane, with Autoware's own
        safety check against oncoming traffic"
    approximate:
      - "type: a three-valued string (current_lane, same_direction_lane, opposite_direction_lane),
        not a bool; the bool avoidance.use_opposite_lane existed only 2023-07 to 2024-06"
    notes:
      - "not live: the module reads it at start-up. `ros2 param set` says 'Set parameter
        successful' and nothing changes. Apply with the vehicle stopped, by editing the parameter
        file and relaunching; a timed override on a moving vehicle is not possible this way"

  lane_change.request:
    mechanism: rtc
    kind: request
    values:
      LEFT:
        do: approve_once
        rtc: [external_request_lane_change_left]
      RIGHT:
        do: approve_once
        rtc: [external_request_lane_change_right]
      NONE:
        do: nothing
    exact:
      - "the external request lane change modules of behavior_path_planner do what the catalog
        says: one lane change to that side when it is safe; RTC service, topic and message names,
        module types 15/16"
    approximate:
      - "node and parameter: behavior_path_planner has no lane_change.request parameter; the
        request is an RTC approval of the external request lane change module"
      - "prerequisite: behavior_path_planner launched with the external request lane change
        modules (launch_external_request_lane_change_left/right, start-up only)"
    notes:
      - "restore stops approving; a lane change already approved is not withdrawn (send command
        type 2, DEACTIVATE, on the same service to withdraw it)"

  stop_margin:
    mechanism: param
    kind: reload
    node: behavior_velocity_planner
    param: crosswalk.stop_position.stop_distance_from_object_preferred
    type: double
    plugin: autoware::behavior_velocity_planner::CrosswalkModulePlugin
    real_default: 3.0
    exact:
      - behavior_velocity_planner node path (the paper's behavior_velocity_planner_node is its C++
        default name), parameter name and unit (m)
    approximate:
      - "scope: pedestrians and cyclists at crosswalks only; the gap to a static obstacle or a
        pedestrian off a crosswalk is the obstacle planner's stop margin (0.39:
        obstacle_cruise_planner common.safe_distance_margin), not changed here"
      - "stop position: if the preferred gap cannot be kept within the deceleration limits, Autoware stops at
        crosswalk.stop_position.stop_distance_from_object_limit instead"
    notes:
      - "default differs: the catalog's 1.0 m, autoware_launch's 3.0 m, so the paper's 'set 3.0'
        is no change on a stock Autoware; an `add` program is resolved against the live value"
      - "not live: behavior_velocity_planner has no parameter callback; `ros2 param set` is
        accepted and nothing changes until the crosswalk plugin is unloaded and loaded again (its
        manager reads the parameter when it is created)"
      - "between unload and load the crosswalk module plans nothing: apply with the vehicle
        stopped or far from crosswalks"

  stop_duration:
    mechanism: param
    kind: reload
    node: behavior_velocity_planner
    type: double
    plugin: autoware::behavior_velocity_planner::StopLineModulePlugin
    exact:
      - behavior_velocity_planner node path and unit (s)
    approximate:
      - "meaning: by name this is the stop line module's stop duration (how long the ego stays
        stopped at a stop line); the catalog's meaning (wait behind a static obstacle before a
        bypass) is closest to behavior_path_planner
        avoidance.target_filtering.avoidance_for_ambiguous_vehicle.condition.th_stopped_time
        (3.0 s, start-up only), which is not emitted"
    notes:
      - "not live: set, then the stop line plugin is unloaded and loaded again; between the two
        the stop line module plans nothing"
    versions:
      "0.39":
        param: stop_line.stop_duration_sec
      head:
        param: stop_line.required_stop_duration_sec
        notes:
          - renamed from stop_line.stop_duration_sec in 2025-11

  max_vel:
    mechanism: param
    kind: live
    node: velocity_smoother
    param: max_vel
    type: double
    real_default: 4.17
    exact:
      - "node path, parameter name, unit (m/s) and effect: the velocity smoother's
        onParameter re-reads max_vel; the lane's limit still applies"
    approximate: []
    notes:
      - "default differs: the catalog's 13.89 m/s, autoware_launch's 4.17 m/s (11.1 package
        default); an `add` program is resolved against the live value"
      - "run-time alternative that can only lower the speed: a VelocityLimit (max_velocity [m/s],
        sender) on /planning/scenario_planning/max_velocity_default"
      - "raising it above the start-up value may still be capped by the external velocity limit
        selector's own max_vel; check /planning/scenario_planning/max_velocity"
    versions:
      "0.39":
        notes:
          - "VelocityLimit type: tier4_planning_msgs/msg/VelocityLimit"
      head:
        notes:
          - "VelocityLimit type: autoware_internal_planning_msgs/msg/VelocityLimit"

  normal.max_acc:
    mechanism: param
    kind: live
    node: velocity_smoother
    param: normal.max_acc
    type: double
    real_default: 1.0
    exact:
      - node path, parameter name, unit (m/s^2) and default; re-read by the velocity smoother's
        onParameter
    approximate: []
    notes:
      - "only the velocity smoother: other planners keep the copy of normal.* they read at start"

  normal.min_acc:
    mechanism: param
    kind: live
    node: velocity_smoother
    param: normal.min_acc
    type: double
    real_default: -1.0
    exact:
      - node path, parameter name, unit (m/s^2, negative) and default; re-read by the velocity
        smoother's onParameter
    approximate: []
    notes:
      - "only the velocity smoother: other planners keep the copy of normal.* they read at start;
        stops may still brake harder (stop_decel, the obstacle planner's limits)"

  common.safe_distance_margin:
    mechanism: param
    type: double
    versions:
      "0.39":
        kind: live
        node: obstacle_cruise_planner
        param: common.safe_distance_margin
        real_default: 4.0
        exact:
          - "node path, parameter name, unit (m) and default; re-read by the planner's parameter
            callback (LongitudinalInfo::onParam)"
        approximate:
          - "scope: obstacle_cruise_planner also uses it as its stop margin for obstacles, so a
            larger value also stops farther from a stopped obstacle"
      head:
        kind: reload
        node: motion_velocity_planner
        param: obstacle_cruise.cruise_planning.safe_distance_margin
        plugin: autoware::motion_velocity_planner::ObstacleCruiseModule
        exact:
          - motion_velocity_planner node path, parameter name and unit (m)
        approximate:
          - "node: obstacle_cruise_planner was folded into motion_velocity_planner's obstacle_cruise
            module; the stop margin is now a separate parameter of obstacle_stop"
          - "reload, as read (not tried on a vehicle): the module copies cruise_planning.* into its
            cruise planner at init and update_parameters passes only the planner's own gains on"
        notes:
          - "between unload and load motion_velocity_planner has no obstacle_cruise module: no
            cruise behind a lead vehicle for that moment (obstacle_stop is a separate module)"

  common.idling_time:
    mechanism: param
    type: double
    versions:
      "0.39":
        kind: live
        node: obstacle_cruise_planner
        param: common.idling_time
        real_default: 2.0
        exact:
          - "node path, parameter name, unit (s) and default; re-read by the planner's parameter
            callback (LongitudinalInfo::onParam)"
        approximate:
          - "formula: Autoware's target gap is RSS-based (idling time plus the braking distances
            of ego and lead), not the catalog's safe_distance_margin + speed * idling_time"
      head:
        kind: reload
        node: motion_velocity_planner
        param: obstacle_cruise.cruise_planning.idling_time
        plugin: autoware::motion_velocity_planner::ObstacleCruiseModule
        exact:
          - motion_velocity_planner node path, parameter name and unit (s)
        approximate:
          - "node: obstacle_cruise_planner was folded into motion_velocity_planner's obstacle_cruise
            module"
          - "formula: RSS-based gap, not safe_distance_margin + speed * idling_time"
          - "reload, as read (not tried on a vehicle): cruise_planning.* is copied into the cruise
            planner at init"
        notes:
          - "between unload and load motion_velocity_planner has no obstacle_cruise module: no
            cruise behind a lead vehicle for that moment (obstacle_stop is a separate module)"
