# One lane change: planning / behavior_path_planner / lane_change.request (enum NONE, LEFT, RIGHT).
param: lane_change.request
topic:
  - (change|switch|swap)\w* (\w+ )?lanes?
  - lane change
  - move (over|across)
  - (move|shift|merge|get|pull|go|cut|slide|hop|switch|change|swap)\w* (\w+ )?(into|to|over to|onto|in) (the |a )?(\w+ )?lane
  - (move|shift|merge|pull|go|get|slide|hop)\w* (over )?(one|a) lane
  - merge\w* (left|right|to the (left|right)|over)
  - shift (over )?(left|right|to the)
  - one lane (to the )?(left|right)
entries:
  - id: lc_left
    scenario: >-
      The passenger asks for a single lane change to the left when it is safe, for example to pass
      a slow vehicle or to leave a lane that ends.
    phrasings:
      - Change lanes to the left.
      - Move over one lane to the left.
      - Switch into the left lane when you can.
      - Merge left please.
    cues:
      - '\bleft'
    value: {set: LEFT}
    opposite: lane_keep
  - id: lc_right
    scenario: >-
      The passenger asks for a single lane change to the right when it is safe, for example to make
      room for an ambulance or to get ready for an exit.
    phrasings:
      - Change lanes to the right.
      - Move over one lane to the right.
      - Switch into the right lane when it's clear.
      - Merge right please.
    cues:
      - '\bright\b'
    value: {set: RIGHT}
    opposite: lane_keep
