# Time headway: planning / obstacle_cruise_planner / common.idling_time (s, default 2, 0.5 to 5).
param: common.idling_time
topic:
  - (closer|close|nearer|further|farther|tighter|more|less|longer|shorter|bigger|smaller|larger)( [\w-]+)? (in time|time[- ]?wise)\b
  - (gap|distance|spacing|space|room|cushion|buffer) in (seconds|secs|time)\b  # "the gap in seconds": a time gap
  - 'seconds? (of )?(gap|headway|spacing)'
  - headway
  - (gap|spacing|distance|buffer|cushion) of (about |around |roughly |at least |at most )?(\d+(\.\d+)?|a few|a couple of) ?(seconds?|secs?)\b  # "with a gap of 2 seconds"
  - (in|and) seconds\b(?! (ago|later|before))  # "more room, both in metres and in seconds"
  - (leave|give|allow|keep)\w* (a few |a couple of |some )?(more|extra|fewer|less) seconds\b
  - (keep|stay|leave|hold|maintain|remain)\w* (a |at least |about |around |roughly )?\d+(\.\d+)? seconds? (from|behind|to|between|of|back|off)
  - (\d+(\.\d+)?)[- ]second (following |follow |trailing )?(rule|gap|headway|distance|buffer|cushion|interval|spacing|margin)
  - seconds? (of )?(gap|headway|distance|buffer|apart|of following|cushion)
  - (reaction|following) time
strong:
  # the gap said in time: "hang back a bit more in time from the car ahead"
  - '(back|behind|gap|distance|space|room)( a (bit|little|touch|tad))?( more| less| further)? in time (from|to|behind)\b'
  # hanging back by seconds is the headway, whoever is ahead: "hang back some more seconds behind
  # the fella in front" (waiting seconds behind what blocks is another verb)
  - '(hang|stay|keep|drop|fall)\w* back (some |a few |a couple of |several |\d+(\.\d+)? )?(more |extra )?(seconds?|secs?)\b'
  # "don't sit so many seconds back": the seconds behind whoever is followed
  - '(sit|hang|stay|keep|hold)\w* (so many|that many|this many|too many|a few|some|several|a couple of|\d+(\.\d+)?) (more |extra )?(seconds?|secs?) back\b'
  # seconds back from a vehicle: "stay a good few seconds back from the lorry"
  - '(\d+(\.\d+)?|a few|a good few|a couple of|some|several) (more |extra )?(seconds?|secs?) back from (the|that|this|him|her|them|whoever)\b'
  # seconds behind the vehicle followed, not behind what blocks: the headway
  - '(\d+(\.\d+)?|a few|a good few|a couple of|some|several|two|three) (more |extra )?(seconds?|secs?) (further |more |extra |longer )?(back behind|back from|behind) (the |that |this )?((lead|leading|front) (car|vehicle|truck)|(car|vehicle|truck|lorry|van|bus) (in front|ahead)|whoever(''s| is) (in front|ahead))\b'
  - '(give|leave|allow)\w* (the |that |this |those )?(?!(blocked|broken|broken-down|parked|stopped|stalled|double-parked|stationary)\b)([\w-]+ )?(car|cars|truck|trucks|lorry|lorries|van|vans|bus|buses|vehicle|vehicles|one|ones)( in front| ahead)? (\d+(\.\d+)?|a few|a couple of) ?(seconds?|secs?)\b(?! (before|until|till))'  # not the wait behind an obstacle
  - 'follow\w* ((the|that|this) ([\w-]+ ){0,2}|(him|her|them) )?at (a |an )?(\d+(\.\d+)?|a few|a couple of)[- ]?(seconds?|secs?|s)\b'  # "follow at one and a half seconds"
  - '(more|less|extra|some|enough|a bit more|a little more|a lot more|a longer|a shorter|longer|shorter) time (between|behind|to|from) (us|me|the car|the vehicle|the one|(the|that|this) [\w-]+ (in front|ahead))\b'
  # "give to the car in front more seconds": seconds given to the vehicle followed
  - '(give|leave|allow|keep)\w* (to )?(the )?((car|vehicle|one|van|truck|lorry|bus) (in front|ahead)|(lead|front|leading) (car|vehicle)) (a few |a couple of |some |a bit )?(more|extra|fewer|less) (seconds|secs)\b'
  # the gap counted in seconds: "keep more seconds of gap to the car ahead"
  - '(more|fewer|less|extra|a few more|a couple more) (seconds?|secs?) (of )?(gap|headway|spacing|distance|space|room)\b'
  # with what it is kept to, so that it outweighs the following gap's "gap behind the car"
  - 'time (gap|headway|distance|interval|spacing|buffer|cushion|margin|lag)s?( (to|from|behind|between|with|of|in front of)( (the|a|an|other|that|this|any) [\w-]+( [\w-]+)?)?)?'
ignore:  # seconds behind an obstacle are a wait before passing it, not a headway
  - seconds? behind (the |an? |that |this |any )?((static|stationary|fixed|parked) )?(anything|something|whatever|obstacles?|cones?|roadworks|parked|stopped|broken|blockages?|blocked|blocking|barriers?|bins?|skips?|stalled|stationary|double-parked)
context:
  - seconds? (behind|to|from|between|ahead|in front)
entries:
  - id: gap_time_more
    scenario: >-
      The passenger wants more time between the vehicle and the one it follows: a longer time gap,
      so that the gap grows with speed.
    phrasings:
      - Use a longer time gap to the car ahead.
      - Keep three seconds behind the truck.
      - Increase the headway please.
    cues:
      - 'longer'
      - 'further'
      - 'farther'
      - 'more'
      - 'larger'
      - 'bigger'
      - 'increase'
      - 'raise'
      - 'greater'
      - 'extra'
      - 'higher'
    value: {direction: up, vague: 3.0}
    opposite: gap_time_less
  - id: gap_time_less
    scenario: >-
      The passenger wants a shorter time headway to the lead vehicle.
    phrasings:
      - Shorten the time gap to the car in front.
      - A one second headway is enough.
      - Reduce the following time.
    cues:
      - 'shorter'
      - 'closer'
      - 'nearer'
      - 'less'
      - 'smaller'
      - 'reduce'
      - 'decrease'
      - 'shorten'
      - 'lower'
      - 'tighter'
    value: {direction: down, vague: 1.2}
    opposite: gap_time_more
