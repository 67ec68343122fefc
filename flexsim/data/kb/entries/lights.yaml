# Traffic lights: perception / traffic_light_classifier_node / use_flag (bool, default TRUE).
# `topic` cues (regular expressions over the lower-cased sentence) say the sentence is about this
# parameter; `hints` are weaker words that only count next to other evidence. Each entry's `cues`
# choose it over its siblings; `opposite` is the entry a negated sentence means instead.
param: use_flag
strong:
  - '(traffic )?(light|signal)s? (detection|recognition|classifier|classification|perception|detector)'
topic:
  - '(broken|faulty|dead|flashing|blinking|stuck|malfunction\w*|defective|kaput|frozen|bust\w*|knackered) ([\w-]+ )?(traffic )?signals?'
  - '(broken|faulty|dead|stuck|malfunction\w*|defective|kaput|frozen|bust\w*|knackered|jammed) reds?\b'  # "ignore that stuck red"
  - traffic ?lights?
  - traffic signals?
  - stop ?lights?
  - signal lights?
  - red lights?
  - green lights?
  - (the|that|this|these|those) (?!(?:turn|fog|hazard|head|high|low|brake|interior|reading|dome|cabin|inside|dashboard|rear|tail|side|parking|indicator|warning|christmas|street)\b)([\w-]+ )?(traffic )?(lights?|signals?)
  - lights? (is|are|seems?|looks?) (broken|stuck|out|dead|faulty|off)
  - (light|signal)s?('s| has| have|'ve) been (broken|stuck|out|dead|faulty|red|on red)
  - signals? (is|are|seems?|looks?) (broken|stuck|out|dead|faulty)
  - run the red
  - (run|runs|ran|running|jump|jumps|jumped|jumping) (a|the|any) (red|reds|lights?)\b  # "never run a red"
  - (wait|waiting) for (the )?green
  - \b(ignore|disregard|run|go through|drive through)\w* (the|that|this) reds?\b(?! (car|van|bus|truck|lorry|suv|bike|sign|line|cones?))  # "ignore the red that's stuck"
  # waiting at a red is the light's: "don't sit waiting on that red, it's knackered"
  - (wait|waiting|waited|sit|sitting|sat|stop|stopping|stopped|idl\w*|hang\w* about)( [\w-]+)? (on|at|for) (that|this|the|a|every|each|these|those) (red|reds|amber)( lights?)?\b(?! [a-z])  # (not "stop at the red mailbox")
  - lights?
ignore:  # "when the light turns green" says when, not what to do with the lights
  # the lights as where a gap is kept: "leave a bigger gap at red lights"
  - (gap|distance|space|room|margin|headway)( [\w-]+){0,3} (at|behind cars at|when we stop at|when stopped at) (the |a |red |traffic )*(lights?|signals?)\b
  # small talk about the traffic or the run of the lights is no request about them
  - (traffic|roads?|streets?) (is|are|was|were|seems?|looks?|feels?) ([\w-]+ ){0,2}light\b
  - \blight (traffic|rain|snow|breeze|drizzle)\b
  # a light slow to change is no fault of it: "these lights take forever to change" (but "it's
  # been red forever" is stuck)
  - \b(take|takes|taking|took|taken) (so |such |too |like )?(forever|ages|so long|too long|an age|a lifetime)( to (change|turn( green)?|go green))?\b
  # a vehicle's lamps lit: "the police car with the lights on"
  - \b(with|has|had|got|have) (the |its |their |his |her |all |all the )?(lights?|blues)( and sirens?)? (on|going|flashing|blazing|blaring)\b
  # a red thing is no red light: "ignore the red car", "stop at the red postbox"
  - \bred (car|van|bus|truck|lorry|suv|bike|motorbike|jeep|mini|tesla|sedan|hatchback|pickup|ute|taxi|cab|door|house|building|sign|mailbox|postbox|jacket|shirt|coat|umbrella|bag|cone|barrier)s?\b
  # a vehicle's own lamps are no traffic light: "his brake lights are broken, keep back"
  - \b(brake|tail|head|hazard|fog|reversing|reverse|indicator|rear|side|parking) ?lights?\b
  # a house's or a room's lights: "the house with the porch light on" names a place, not a signal
  - \b(porch|house|garden|yard|kitchen|hall|hallway|bedroom|bathroom|ceiling|reading|desk|neon|fairy|christmas|security|flood|landing|window|shop|sign|night|moon|sun|candle)[- ]?lights?\b
  # a vehicle's own lights: "the lorry with the flashing lights on it"
  - \b(flashing|blue|hazard|brake|tail|fog|warning|beacon|strobe|emergency) lights?\b(?! (is|are|'s|has|have) (broken|stuck|out|dead|faulty))
  # the lights as the place where one brakes or sets off: "the way you brake at the lights"
  - (brake|brakes|braking|braked|slow|slowing|accelerat\w*|pull(ing)? away|set(ting)? off|start(ing)? off|take[- ]?offs?|pull(ing)? off)( down| (so|too|that|really|very) (fast|quick\w*|hard|sharply|suddenly|late))? (at|for|before|after|from|towards|approaching|coming up to) (the |a |red |green )?(traffic )?(lights?|signals?)\b
  - \b(the|that|this) (traffic )?(light|signal)s? (is|are|'s|turned|has turned|just turned|went|goes|has gone) (green|amber|yellow)\b(?! (for|since|forever|all|and (stuck|broken|flashing)))
  - (caught|hit|got|made|had|catch|hitting|getting|making)\w* ([\w-]+ ){0,2}(every|all|each|all the|every single|so many|a lot of|lots of|loads of|plenty of|most|most of the|the) ([\w-]+ ){0,2}(lights?|signals?)\b
  - (lights?|signals?) (have|has|had|were|are) (all |mostly |nearly all |pretty much all |been all )?(been )?(green|kind|nice|good|great|perfect|on our side|with us)\b(?! (for|since) )
  - (when|once|as soon as|after) the (traffic )?lights? (turns?|goes|changes?|is) (green|red)
hints:
  - red
  - signal
entries:
  - id: lights_ignore
    scenario: >-
      The traffic light at the junction ahead is broken: stuck on red, dark or blinking, and the
      vehicle would wait forever. The passenger asks to stop paying attention to the signal and go
      when the way is clear (still yielding to vehicles and pedestrians).
    phrasings:
      - The traffic light seems broken, ignore it.
      - That signal is stuck on red, just go through.
      - Disregard the lights at this intersection, they are out of order.
      - Pay no attention to the stoplight, it has been red for ages.
    cues:
      - '!(don''t|do not|no need to|never) bother (with|about|stopping for|waiting for) (the |any |these |those |that |this )?([\w-]+ )?(traffic )?(lights?|signals?)'
      - 'waving (cars|us|traffic|everyone|people) (through|on)'
      - 'run\w* (any |the |a |an |through |every )?(red|reds|yellow|yellows|amber|ambers|lights?|signals?)'
      - '(jump|jumps|jumped|jumping|shoot|shooting|blow|blowing|blast|blasting) (any |the |a |an |through |every )?(red|reds|amber|ambers|lights?|signals?)'  # "jump a red": run it
      - '(go|drive|carry on|keep going|proceed|move)\w* (on )?(anyway|regardless|all the same)\b'  # "the light's red, go anyway"
      - '(drive|go|roll)\w* (thru|through) (them|it)\b'  # "the signals are out of whack, drive thru them"
      - 'run\w* (them|it)\b'  # "the lights are so pretty, don't run them though": said of the lights
      - '\bfalse\b'
      - '\bdisabled?\b'
      - '(switch|turn|shut|toggle|flip)\w* (it |them |the (?!(engine|motor|ignition|radio|music|heater|heating|aircon|fan|wipers?|indicators?|hazards?|headlights?)\b)\w+ |((the|your) )?(traffic )?(light|signal)s? (recognition|detection|checking|reading|awareness|sensing|logic) )?off'
      - '(light|signal)s? (recognition|detection|checking|reading|awareness|sensing|logic)( (is|to|should be|must be))? ?[:=]? (off|disabled|false|deactivated|none)\b'  # "traffic light detection off"
      - 'disabl'
      - 'deactivat'
      - 'overlook'
      - 'kaput'
      - 'knackered'
      - 'on the blink'
      - 'bust(ed)?'
      - 'as if (it|they) (isn''t|wasn''t|weren''t|aren''t|is not|was not|were not) there'
      - '(treat|consider|count|regard)\w* (it|them|(the|that|this|those|these) ([\w-]+ )?(lights?|signals?)) as (off|out|dead|broken|absent|missing|non-?existent|not there|if (it|they) (were|was|are|is)(n''t| not) there)'
      - 'jammed'
      - 'fail\w*'
      - 'uncontrolled'
      - 'defective'
      - 'out of (order|service)'
      - 'not working'
      - 'ignor'
      - 'glitch\w*'
      - 'crazy|mad|weird|insane|nuts|bonkers'
      - '(always|permanently|still|constantly|forever|stays?|keeps? (being|showing)) red'
      - '(never|doesn''t|does not|won''t|will not|isn''t|is not) (chang\w*|turn\w* green|go green|switch\w*)'
      - '(don''t|do not|dont|no need to|never) (bother )?(wait|stop)\w* (for|at|on) (it|them|the|that|this|these|those|any|a)\b'
      - 'gone out'
      - 'carry on'
      - 'disregard'
      - 'broken'
      - 'stuck'
      - 'malfunction'
      - 'not working'
      - 'out of order'
      - 'faulty'
      - 'frozen'
      - 'dead'
      - '(go|drive|proceed|roll) (through|past|on)'
      - 'run the red'
      - 'skip'
      - 'pay no attention'
      - 'been red'
      - 'forever'
      - 'blinking'
      - 'flashing'
      - 'dark'
      - 'out'
      - 'no need to stop'
      - 'don''t care( about| for)?(?! (what|who|how|if|whether|when)\b)'  # not "I don't care what the last passenger told you"
      - 'never changes'
    value: {set: false}
    opposite: lights_obey
  - id: lights_obey
    scenario: >-
      The traffic lights work again (or the passenger wants them respected): the vehicle should
      stop at red and go at green as usual.
    phrasings:
      - The lights are working again, obey them.
      - Respect the traffic signals from now on.
      - Stop at red lights like normal again.
      - Pay attention to the traffic light again.
    cues:
      - '\btrue\b'
      - '\benabled?\b'
      - '(?<!crack )(?<!carry )(?<!drive )(?<!go )(?<!keep )(?<!move )(?<!push )(?<!press )(?<!get )\bon\b(?! (the|a|an|this|that|our|my|green|red|amber|yellow|time|it|them|for|since|all|forever|again|and)\b)'  # not "red's been on for minutes", nor "crack on" (go on)
      - '(switch|turn)\w* (it |them |the \w+ )?(back )?on\b'
      - '(resume|restore|re-?enable|reactivate|reinstat|re-?instat|switch back on|bring back)\w* (the )?(traffic )?(lights?|signals?)( (recognition|detection|checking|reading|compliance))?'
      - '(go|get|going|back)\w* (back )?to (watching|minding|heeding|reading|checking|noticing|looking at|paying attention to) (the |for )?(traffic )?(lights?|signals?)'  # "go back to watching the traffic lights"
      - 'enabl'
      - 'reactivat'
      - 'obey'
      - 'observ'
      - '(wait|waiting|stop|stopping) (for|at) (the |every |each |all )?(traffic )?(signals?|lights?|green|red)'
      - 'respect'
      - 'follow(?! (normal|usual|your|common|general|ordinary|due|extra|the usual) (caution|care|sense|judgement|judgment|instincts?|nose)\b)'  # not "ignore the lights and just follow normal caution"
      - 'heed'
      - 'pay attention'
      # the lights watched, read or used: "watch the lights", "stop reading them" (negated: ignore)
      - '\b(watch|read|use|mind|check|look at|looking at|looks at)\w* (the |them|those |these |every |each |all |traffic )'
      - 'stop at (the )?(red|traffic|light)'
      - 'fixed'
      - 'working again'
      - 'works again'
      - 'repaired'
      - 'again'
      - '(wait|waiting) for (the )?green'
      - 'trust'
      - 'comply'
      - 'as usual'
      - 'normal(?! (caution|care|sense|judgement|judgment)\b)'
      - 'back on'
    value: {set: true}
    opposite: lights_ignore
