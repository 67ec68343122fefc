# One lane change: planning / behavior_path_planner / lane_change.request (enum NONE, LEFT, RIGHT).
param: lane_change.request
base: lane_free  # "change lanes again" with no side: free lane choice, not one change
strong:
  # "take the lane to the right once": one time, one change ("once we pass it" is a time)
  - '\b(take|move|switch|change|go|get|pull|shift|hop|swap)\w* ([\w-]+ ){0,4}(left|right)( lane)? (just )?once\b(?! (we|you|it|the|i|they|there|that|this|past|clear)\b)'
  - '\b(get|move|go|pull|hop|nip|shift|scoot|slide|pop|cut|duck|swing|merge|switch|change|swap)\w* (over|across) (one|1) (to the |to |towards the )?(left|right)\b'
  - '\b(one|1|a) lane (further|farther|more|over) (to the )?(left|right)\b'  # "we need to be one lane further right"
  - '^\s*(one|1|a) lane (over|across)\s*(,\s*(to the )?(left|right)\b|[.!]*\s*$)'  # "one lane over, left": the side said after
  - '\b(1|a|one) lane (more |further )?(to|towards|over to) (the )?(left|right)\b'
  - '\b(merge|move|get|go|shift|pull|hop|nip|scoot|slide|pop)\w* (one|1) (lane )?over (to the |to |towards the )?(left|right)\b'  # "merge one over to the left"
  - (hop|move|get|pull|switch|swap|nip|slide|slip|duck|cut|jump|shift|swing)\w* (over |across )?(into|in|to) the (one|lane) (on|to) (our|the|my) (left|right)\b  # "get into the one on our left"
  - (hop|move|get|pull|switch|swap|nip|slide|slip|duck|cut|jump|shift|swing|chang)\w* (over |across )?(into|in|to) (it|that one|that lane|there)\b  # the lane the clause before named
  - '\b(get|move|pull|nip|squeeze|scoot|pop|slide|shift|hop|jump|swing|duck)\w* (over )?(in )?to the (left|right)\b(?! lane| side of| hand lane|most|-most| and stay| and keep)'
  - '(changed? (my|our) mind|change of plan|forget it|never ?mind) ([\w-]+ ){0,3}(switching|changing|the) lanes?'
  - '(?<!keep )(?<!stay )(?<!stick )(?<!remain )(into|to|in to|over to) the (next )?lane (on|to) (the|our|my|your) (left|right)'
  # "please change to left one": one change, to that side
  - '\b(change|switch|swap)\w* (lanes? )?(over )?to (the )?(left|right)( one| lane)?\b(?! (of|turn|hand|side)\b)'
topic:
  - '(pop|nip|hop|scoot|slip|duck|jump|move|get|go|shift|slide|swing|drift)\w* (over )?(into |to )?(a|one|1|the next) lane'
  - 'lane (switching|swapping|hopping|changing|weaving)'  # "less lane switching"
  - '(one|1) (time )?lane change'
  - '(one|a|1) lane (more )?(to the |towards the |over to the )?(left|right)\w*'
  - '(the )?next lane (over )?(on|to) the (left|right)'
  - (chang|switch|swap)\w* ([\w-]+ ){0,2}lanes?
  - lane changes?
  - (left|right) lane change
  - move (over|across)
  - (mov|shift|merg|get|pull|go|cut|slid|hop|switch|chang|swap|pop|nip|duck|slip|scoot|swing|squeez)\w* ([\w-]+ )?(into|to|over to|onto|in) (the |a )?(?!(?:(?:the|a) )?(?:opposite|oncoming|opposing|other|wrong|contraflow)\b)(?![\w-]*most\b)([\w-]+ )?lane
  - (mov|shift|merg|pull|go|get|slid|hop)\w* (us |me |over |across )?(over )?(one|a|1) lane
  - (mov|shift|merg|pull|go|get|slid|hop|switch|chang|swing|swung|nip|pop|duck|slip|scoot|cut|jump)\w* (out |over |across )?(left|right) (by )?(one|a|1) lane
  # "swing out one lane to the right": out of ours into the next
  - (swing|swung|pull|pulled|move|moved|step|nip|pop|duck)\w* out (by )?(one|a|1) lane (to the |towards the )?(left|right)\b
  - merge\w* (left|right|to the (left|right)|over)
  - (cancel|abort|call\w* off|scrap|undo|scratch|never ?mind|forget( about)?|revoke|withdraw|hold\w* off( on)?|skip|no need for)\w* (the |that |this |my |our |your )?(last |previous )?(lane ?change|merge|lane switch|switch)\b
  - shift (over )?(left|right|to the)
  - (one|1) lane (to the )?(left|right)
ignore:  # a lane for a turn is the route's choice (unsupported: a turn)
  - (left|right)[- ]turn(ing)? lanes?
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
      - '\bleft(wards?| hand side| side)\b'
      - '\bleft'
      - '(fast|passing|overtaking) lane'  # right-hand traffic: the fast lane is the left one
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
      - '\bright(wards?| hand side| side)\b'
      - '\b(to|into|towards|onto|over to) the right\b'  # "to the right now": a side, not "right now"
      - '(?<!all )\bright\b(?! (now|away|here|there|after|before|behind|ahead|in front|next to|then|back|on it|thing))'
      - 'slow lane'  # and the slow lane the right one (left-hand traffic is read as its sides first)
    value: {set: RIGHT}
    opposite: lane_keep
  - id: lc_cancel
    scenario: >-
      A lane change was asked for or has begun, and the passenger calls it off: the pending
      request goes back to none and the vehicle stays where it is.
    phrasings:
      - Abort the lane change.
      - Never mind switching lanes, stay put.
      - Call off that merge.
    cues:
      - 'call\w* (it|that|the \w+) off'
      # the change called off, named with its side: "never mind that merge to the right" (the side is what is off)
      - '(cancel|abort|call\w* off|scrap|undo|scratch|never ?mind|forget( about)?|drop|skip|no need for)\w* (the |that |this |my |our |your )?(last |previous )?(lane ?change|merge|lane switch|switch)( (to|towards|over to|into|onto) the (left|right)( lane)?| (left|right))?\b'
      - 'changed? (my|our) mind'
      - 'forget it'
      - 'never ?mind'
      - '(cancel|abort|call\w* off|scrap|undo|scratch|never ?mind|forget about|forget|drop|belay|revoke|withdraw|hold\w* off( on)?|skip|no need for)\w*'
    value: {set: NONE}
