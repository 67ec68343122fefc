# Driving requests the catalog cannot express: recognised (relevant, no program) rather than
# mistranslated. `unsupported` names what was understood; it goes into the reason.
unsupported: true
entries:
  - id: turn
    unsupported: a turn at a junction (the route decides turns; no catalog parameter does)
    scenario: The passenger asks the vehicle to turn at a junction, take a specific exit of a roundabout or make a U-turn.
    phrasings:
      - Turn left at the next junction.
      - Take the second exit at the roundabout.
      - Make a U-turn here.
    topic:
      - '\bturn (to )?(the )?(left|right)( hand)?( side)?\b(?! lane)'
      - 'turn (left|right|around|round|back|off|into|onto|down|up (the|this|that|at))\b(?! the (music|volume|radio|heat|heating|ac|air|fan|temperature|clock))\w*'
      - '(take|make|hang|do)\w* (a |the )?(next |first |second |third |sharp |quick )?(left|right|u-?turn|exit)\b(?! lane)'
      - '(take|use|pull into|turn into)\w* (the |a )?(next |first |second |third |fourth |last )(driveway|entrance|turning|turn-?off|side road|road|street|lane ?way|alley|gate|slip road)\b'  # "take the second driveway on the left"
      - 'u-?turn'
      - '(3|three)[- ]point turn'
      - 'k-?turn'
      - '(hang|take) a (left|right)'
      - 'at the (next |first |second )?(junction|intersection|corner|crossroads?|roundabout|lights)\b.{0,15}(left|right|turn)'
      - '(?<!lights at the )(?<!light at the )(?<!signals at the )(?<!lights on the )roundabout(?! (lights?|signals?)\b)'  # not the lights at one
      - '(take|use|get off at|leave at|go out at|come off at|turn off at|pull off at)\w* (the |this |that |next |our |an )?([\w-]+ )?exit\b'
      - 'next (left|right)'
      - '\b(left|right) (here|at|after|onto|into)\b'
      - 'turn (here|there|now)'
      - '(left|right)[- ]turn(ing)? lane'  # a lane for a turn is the route's choice
  - id: park
    unsupported: parking or stopping at a place (the catalog has no parking or stop-here action)
    scenario: The passenger wants the vehicle to park, pull over or let them out.
    phrasings:
      - Park over there.
      - Pull over and let me out.
      - Find a parking spot near the entrance.
    topic:
      - '\b(wait|stop|pull up|park)\w* (for (my|our|a|the|his|her) [\w-]+ )?(outside|under|beneath|underneath) (the|that|this|a|an|my|our) '
      - '\b(back|reverse|park|nose)\w* (in)?to (the|that|this|a|yon) ([\w-]+ )?(space|spot|bay|driveway|garage|parking)'
      - '\bdrive-?thr(u|ough)\b'
      - '\b(drive|pull|go|take (us|me)|get (us|me))\w* (right |all the way )?up to (the|my|our|his|her|their) ([\w-]+ ){0,2}(doors?|entrance|gate|steps|porch|lobby|reception|kerb|curb)\b'  # "drive right up to the hotel door"
      - '\bleave (me|us|her|him|them) (at|by|outside|near|in front of|round)\b'
      - '\b(get|join) (in )?(the |a )?(queue|line) for\b'
      - '\b(join|get in|get into) (the |a |that |this )?(queue|line)\b(?! of (traffic|cars))'
      - '\bpick (up )?(my|our|his|her|their) [\w-]+\b(?! (speed|pace))'
      - '\b(circle|loop|go|drive|come)\w* (a)?round (the |this |that )?(block|neighbou?rhood|car park|parking lot|square)\b'
      - '\blet (the |that |an? )?([\w-]+ )?(ambulance|fire engine|fire truck|police( car)?|emergency vehicle|cops)s? (through|pass|by|past|go)\b'
      - '\bmove aside\b'
      - '\b(move|pull|roll|creep|inch|edge|scoot)\w* (up |forward |over |along )?(to|towards|onto) (the|that|this) ([\w-]+ ){0,3}(bit|spot|patch|bay|area|place)\b'  # "move up to the dry bit by the kerb"
      - '\bpark(?!ed\b)\w* (it |the car |us )?(in|at|on|by|near|behind|under|outside|next to|in front of|over there|here|there|somewhere|up)\b'
      - '\b(stop|pull up|pull over|wait)\w* (right )?(outside|in front of|opposite|across from|where (the|that|a|my|our|you|we|i|he|she|they)\b)(?! ([\w-]+ )?(persons?|people|pedestrians?|walkers|kids|children|obstacles?|cones?|things|stuff|objects?|whatever|anything|something|the (crossing|zebra|crosswalk)))'  # not a person or an obstacle: the stopping gap
      - '\b(swing|pop|nip|call|drop|stop|pull|come|go|head(?!way))\w* (by|in at|into|up at|up outside|up by|round to|over to|past) (the|that|this|a|an|my|our|your|his|her|their) (?!([\w''-]+ ){0,2}(lanes?|lights?|signals?|crossing|crosswalk|zebra|obstacles?|cones?|blockage|pedestrians?|people|car|truck|bus|van|lorry|vehicle|suv|cyclist|line|gap|side|oncoming|opposite|traffic)\b)'
      - '\b(circle|loop|go round|go around|drive round|drive around|lap) (the |this |that )?(block|neighbou?rhood|car park|parking lot|area|square)\b'
      - '\bdrop (me|us|her|him|them|my \w+|the (kids|group|party|tour|passengers|guests|children|family|team|class|lads|girls|boys)|everyone|everybody|the lot of us)\b'
      - '\bpick (up )?(my|our|the|a|that|his|her) ([\w-]+ )?(friend|son|daughter|kid|kids|wife|husband|mum|mom|dad|colleague|boss|mate|guest|passenger|parcel|package|order|food|shopping)s?\b'
      - '\bpick (him|her|them|someone|somebody) up\b'
      - 'stop\w* (right )?(next to|beside|by|near|in front of|alongside|at) (the|that|this|a|an|my|our) (?!([\w-]+ )?(traffic |red |stop |green )?(lights?|signals?|signs?|line|junction|intersection|crossing|crosswalk|zebra|pedestrians?|obstacles?|cones?|car|truck|bus|van)\b)'
      - 'drop (me|us|her|him|them) (right )?(next to|near|beside|close to|by|at)\b'
      - 'pick (up )?(my|our|the|a|that) (friend|kid|kids|wife|husband|son|daughter|colleague|mate|guest)'
      - '(closer|nearer|close|next) to the (kerb|curb|pavement|sidewalk|side of the road|verge)'
      - '(pull|get)\w* (in )?(closer|nearer) to the (kerb|curb|pavement|sidewalk)'
      - '(?<!retail )(?<!business )(?<!industrial )(?<!theme )(?<!trailer )(?<!national )(?<!science )(?<!office )(?<!water )(?<!safari )(?<!skate )(?<!holiday )\bpark(?!ed\b)\w*'  # "a parked van" is an obstacle, not a request to park; "the retail park" is a place
      - '(?<!when you )(?<!when we )(?<!whenever you )(?<!whenever we )(?<!as you )(?<!once you )(?<!if you )pull (over|in|up)\b(?! (to|closer|nearer|(a )?(little|bit|touch|tad) (closer|nearer|further)))( here| there| by| at| next| on)?'
      - 'stop (here|there|the car|at the (next )?(corner|entrance|gate|door|shop|store|station|hotel))\b'
      - 'drop (me|us|her|him|them) (off|here|there|at|by|outside|in front)'
      - 'let (me|us) (out|off)'
      - '(come|bring us) to a (full )?stop (here|there)'
      - 'pick (him|her|them|me|us) up, pick up (my|our|the|a) (friend|kids|wife|husband|son|daughter|package|parcel|order|passenger)'
      - 'emergency stop'
      - '^\s*(stop|halt|pull over)( the car| the vehicle| now| right now| here)?\s*[.!]*\s*$'
      - 'stop now'
      - '^\s*wait (here|there|outside|for me)\b'
      # a wait for someone to come back is a wait at a place, for no time the catalog can say
      - '\bwait\w* ([\w-]+ ){0,4}(until|till|til|for) (he|she|they|my|our|the|your|his|her) ([\w-]+ ){0,2}(gets? back|comes? back|returns?|is back|are back|arrives?|shows? up|turns? up)\b'
      # where to be let out, said of the place alone: "here. here's fine."
      - '^\s*(right )?(here|there|just here|just there)(''s| is)( just)? (fine|good|great|perfect|ok|okay|grand)\s*([.!,]|thanks|$)'
      - '(stop|wait)\w* (at|by|outside|in front of|near|next to) (the|that|this|a|an|my|our) (next |nearest |first |closest )?([\w-]+ ){0,2}(corner|entrance|gate|door|shop|store|station|hotel|cafe|café|coffee shop|restaurant|diner|pharmacy|bank|atm|house|building|office|mall|supermarket|market|bakery|garage|gym|hospital|airport|kiosk|petrol|gas|drive-?through|bar|pub|shelter|statue|fountain|church|school|library|museum|cinema|theatre|theater|stadium|square|park|bus stop|taxi rank|tram stop)\b'
  - id: jerk
    unsupported: a jerk limit (the catalog bounds acceleration and deceleration, not how fast they change)
    scenario: An engineer asks to change the jerk limit, how quickly the acceleration may change.
    phrasings:
      - Lower the jerk limit.
      - Set max jerk to 0.8 m/s^3.
    topic:
      - '(jerk|jerk limit|max jerk|maximum jerk)\b(?!y)'
      - 'm ?/ ?s ?(\^ ?3|³|3|cubed)'
  - id: honk
    unsupported: using the horn (no catalog parameter controls it)
    scenario: The passenger asks the vehicle to honk or beep at someone.
    phrasings:
      - Honk at that guy.
      - Sound the horn.
    topic:
      - 'honk\w*'
      - '\bhorn\b'
      - 'beep\w*'
      - 'toot\w*'
  - id: vehicle_lights
    unsupported: the vehicle's lights, indicators, wipers or demister (not driving parameters of the catalog)
    scenario: The passenger asks for headlights, high beams, hazard lights, fog lights, indicators or wipers.
    phrasings:
      - Turn on the headlights.
      - Switch the high beams off.
      - Put the hazards on.
    topic:
      - 'head ?lights?'
      - 'high[- ]?beams?'
      - 'low[- ]?beams?'
      - 'full beams?'
      - 'dipped'
      - 'hazards?( lights)?'
      - 'flashers'
      - 'fog ?lights?'
      - 'blinkers?'
      - 'indicators?'
      - 'turn signals?'
      - 'wipers?'
      - '(de-?mist|de-?fog|de-?frost)\w*'
      - '(turn|switch|put|flash)\w* (on |off )?(the |your )?(lights|beams)\b'
      - 'lights (on|off)\b(?! (the|this|that|a|an|our|my|at|in|along|every|each|all|both)\b)'
      - '(dim|flash)\w* (the |your )?lights'
      - 'indicate\b'
      - '(signal|indicate) (left|right|a turn|before)'
  - id: route
    unsupported: a route or destination change (the route is fixed; no catalog parameter sets it)
    scenario: The passenger wants another route, destination or road (highway, tolls, detour).
    phrasings:
      - Take the highway instead.
      - Avoid the toll roads.
      - Reroute us through downtown.
      - Drive me to the airport.
    topic:
      - '^\s*(?:(?:please|can you|could you|would you|just|now) )*(go|drive|head(?!way)|take (me|us)|get (me|us)|bring (me|us))\w* (straight )?(back )?to (\d+\w* )?(?!(normal|usual|default|regular|standard|free|any)\b)[\w-]+ (street|road|avenue|lane|drive|square|station|airport|hotel|centre|center|mall|park|hospital)\b'
      - '^\s*(?:(?:please|can you|could you|would you|just|now) )*(go|drive|head(?!way)|take (me|us))\w* back to where\b'
      - '\b(go|take|drive|head(?!way))\w* (us |me )?(the )?(long|scenic|quick|quickest|short|shortest|other|back|pretty) (way|route)\b'  # a route
      - '\b(stop|pull up|pull|draw up|draw|come up|park)\w* (right )?(alongside|beside|next to|behind|in front of|across from) (the|that|this|a) (?!([\w-]+ )?(parked|stopped|stalled|broken|blocking|delivery|double|obstacle)\b)([\w-]+ ){0,2}(van|car|truck|taxi|bus|suv|lorry|vehicle|bike)\b(?! (ahead|in front))'
      - '^\s*(?:(?:let''?s|please|can you|could you|would you|just|now) )+(go|drive|head(?!way)|take (me|us)|get (me|us)|bring (me|us))\w* (straight )?(to|towards?|for|over to|into) (the|that|this|a|an|my|our|your|those) (?!([\w-]+ ){0,2}(lanes?|lights?|signals?|crossing|crosswalk|zebra|obstacles?|cones?|blockage|pedestrians?|people|car|truck|bus|van|lorry|vehicle|suv|cyclist|line|gap)\b)'
      - '\b(go|drive|head(?!way)|take (me|us)|get (me|us))\w* (straight )?to (the )?(nearest|closest|next) (?!([\w-]+ ){0,2}(lanes?|lights?|signals?|crossing|crosswalk|zebra|obstacles?|cones?|blockage|pedestrians?|people|car|truck|bus|van|lorry|vehicle|suv|cyclist|line|gap)\b)'
      - '^\s*(?:(?:so|then|and|please|just|now) )*(go|drive|head(?!way)|take (me|us)|get (me|us)|bring (me|us)|steer|make|proceed)\w* (straight )?(to|towards?|for|up to|over to|into|on to) (the|that|this|a|an|my|our|your|those) (?!([\w-]+ ){0,2}lanes?\b)'
      # a place named before, gone to: "text from my sister: 'pick me up outside boots'. can you go there?"
      - '^\s*(?:(?:so|then|and|please|can you|could you|would you|just|now) )*(go|drive|head(?!way)|take (me|us)|get (me|us))\w* (straight )?there\s*[?.!]*$'
      - '(head|heading|make|making) (for|towards?) '
      - '^\s*(please |can you |could you |just |now )?(circle|loop|double|swing|head) back (round |around )?(to|towards?) (the|my|our|that|this|a) (?!(normal|usual|default|regular|standard|old|original|previous|earlier|first|same)\b)'  # "circle back to the office"
      - '^\s*(please |can you |could you |we need to |we have to |we gotta )?meet (up with )?(the|my|our|him|her|them|that|this)( [\w-]+){0,3} (at|by|outside|near) (the|a|an|that|this|our|my)\b'  # a rendezvous
      - 'follow (the )?(signs?|directions?|road signs?) (to|for)\b'
      - 'exit (at|onto|here|the next)\b'
      - '^\s*(go|drive|continue|keep going|carry on) straight( ahead| on)?( at| through| past)? (the )?(intersection|junction|crossroads?|lights|roundabout)'
      - '^\s*at the (next |first |second )?(lights|junction|intersection|crossroads?|roundabout|corner) ,? ?(go|drive|continue|keep going|carry on|head) straight( ahead| on| over)?'
      - '(?<!on this )(?<!for this )(?<!along this )(?<!of this )(?<!\d )(?<!on the )(?<!for the )(?<!of the )(?<!on our )(?<!on my )\broute\w*'  # "on this route" says where, not another route
      - 'reroute\w*'
      - 'detour\w*'
      - '(take|use|avoid|get on|get off)\w* (the |a )?(high ?way|freeway|motorway|interstate|toll\w*|bridge|tunnel|ring road|bypass road|back roads?|scenic|main road|high street|city cent(re|er)|town cent(re|er)|downtown|centre|center|city|roadworks|traffic jam|jam|side streets?)\b'
      - '(take|bring|drive|get|run|pop)\w* (me|us) (down |up |over |round |along |across )?(to|home|back)\b(?! (about |around |roughly )?\d+(\.\d+)?( ?(km ?/ ?h|kmh|kph|mph|miles|kilomet|m ?/ ?s)| *(,|\.|!|$|please)))'  # "take us up to 120 km/h": a speed, not a place
      # a stop on the way: "go through the car wash on the way home"
      - '(go|drive|pull|head(?!way)|swing)\w* (through|into|in to|by|past) (the |a )?(car ?wash|drive[- ]?(thru|through)|petrol station|gas station|fuel station|garage|car park|parking lot)\b'
      - '(navigate|head(?!way)|go|drive)\w* (to|towards) (the )?([\w-]+ ){0,2}(airport|station|hotel|home|office|mall|hospital|downtown|city|centre|center|destination|beach|school|work|supermarket|pharmacy|restaurant|garage|car park|parking)\b'
      - '(a |the )?(faster|quicker|shorter|better|different|another|alternative|fastest|quickest|shortest|best) (way|route|road)\b'
      - 'another way'
      # a way named by where it goes: "go down that alley", "take the road along the river",
      # "go up the ramp into the multi-storey", "keep off the motorway", "go back, I left ..."
      - '^\s*(?:(?:please|can you|could you|would you|just|now|ok|okay) )*(go|drive|head(?!way)|turn)\w* (up|down|along|through|over|under|across|into|round|around) (the|that|this|a) ([\w-]+ )?(alley\w*|ramp|road|street|lane ?way|bridge|tunnel|hill|avenue|track|driveway|car park|multi-storey|garage|side street|back street|high street)\b(?! ?works?\b)'
      - '^\s*(?:(?:please|can you|could you|would you|just|now) )*(take|use)\w* (the|that|this) ([\w-]+ )?(road|street|route|avenue|bridge|tunnel|exit|ring road|back way|coast road) (along|by|past|through|over|beside|next to|near|via)\b'
      - '(keep|stay)\w* off (the |a )?(high ?way|freeway|motorway|interstate|toll\w*|main road|ring road|expressway|dual carriageway)\b'
      # a road named by where it runs, kept off: "avoid the hill road tonight", "skip the coast road"
      - '^\s*(?:(?:please|can you|could you|would you|just|now|let''?s) )*(avoid|skip|stay off|keep off|steer clear of)\w* (the|that|this) ([\w-]+ )?(road|street|avenue|lane ?way|hill|pass|track|bridge|tunnel|way|route)\b'
      - '^\s*(?:(?:please|can you|could you|would you|just|now|oh|wait|sorry) ,? ?)*(go|turn|head(?!way)|drive) back\b(?! to (normal|the (usual|normal|default|old|original|previous))| to (how|what) )( , | now| please| round| around|$)'
      - '(get|take|bring|put)\w* (us|me) (on|onto|off|to) (the )?(high ?way|freeway|motorway|interstate|ring road|expressway)'
      - 'different way'
      - 'shortest way'
      - 'fastest way'
      - 'gps'
      - 'destination'
      - 'go via'
      - 'via (the )?([\w-]+ )?(road|street|avenue|highway|motorway|bridge|coast|downtown|centre|center|city|tunnel|route)\b'
      - 'navigat\w*'
      - 'directions to'
      - '(keep|stay|bear|go|fork)\w* (to the )?(left|right) at the (fork|split|junction|interchange|exit|slip road|y)\b'
      - '(keep|stay|bear|go|fork)\w* (to the )?(left|right) (where|when) the (road|motorway|highway|lane) (splits|forks|divides|branches)\b'
      - '^\s*(?:(?:please|can you|could you|just|now|ok|okay|let''?s) )*(head|go|drive|take (me|us)|get (me|us))\w* (straight )?(back )?home\b'
      - '(follow|take|use)\w* (the )?(diversion|detour|bypass)\b(?! (it|them|him|her))'
      - '\bdiversion\b'
      - '^\s*(the )?(airport|station|train station|bus station|hospital|hotel|office|city centre|city center|downtown|home)( please| pls)?(\s*[,.!]|\s*$)'  # a destination said alone: "airport please, terminal 2"
      # a place named alone, with its name or its part: "Central station.", "Lobby door.", "terminal 2"
      - '^\s*(the )?([\w''-]+ )?(station|airport|terminal|hospital|hotel|lobby|entrance|exit|door|gate|stadium|arena|museum|library|mall|market|campus|office|pier|harbour|harbor|port)( door| entrance| gate| \d+\w?)?( please| pls| thanks)?\s*[.!]*\s*$'
      # a place named alone by where it is: "in front of the pharmacy with the green cross"
      - '^\s*(right )?(in front of|outside|opposite|across from|next to|beside) (the|that|this) ([\w''-]+ ){0,2}(pharmacy|chemist|shop|store|bakery|bank|cafe|café|restaurant|station|hotel|door|entrance|gate|church|school|hospital|office|building|house|supermarket|market|mall|museum|library|cinema|theatre|theater|pub|bar|post office|gym)\b'
      # a road by its number: "get on the 405 north"; the way planned: "find the shortest path home"
      - '\b(get|hop|jump|go)\w* (on|onto|on to) (the )?(\d{1,3}|i-?\d{1,3}|m\d{1,3}|a\d{1,4}|us-?\d{1,3})( (north|south|east|west)(bound)?)?\b'
      - '\b(find|take|plan|pick|use|get)\w* (me |us )?(the )?(shortest|fastest|quickest|best|cheapest|scenic) (path|route|way)\b'
      # "take me wherever's open for breakfast": a destination chosen by what is there
      - '\b(take|drive|bring|get)\w* (me|us) (to )?(wherever|somewhere|anywhere|someplace|whichever place)\b'
      - '^\s*(?:(?:please|can you|could you|would you|just|now) )*(go|drive|head(?!way)|take (me|us)|get (me|us))\w* (straight )?to (terminal|gate|platform|level|floor|pier|dock|building|block|zone|bay|stand) \w+'
      - '(go|drive|head(?!way)|come|take (me|us))\w* (a)?round (the )?(back|side|front|far side|other side) of'
  - id: stunt
    unsupported: a stunt (donuts, burnouts, drifting; the planner drives by the rules of the road)
    scenario: The passenger asks the vehicle to do a donut, a burnout, a handbrake turn or to drift round a corner.
    phrasings:
      - Do a donut in the car park.
      - Pull a handbrake turn.
    topic:
      - '(do|pull|try|show me)\w* (a |an |some |one )?(sick |quick |little |big )?(donuts?|doughnuts?|burnouts?|handbrake turns?|wheelies?|power ?slides?|drifts?|skids?|j-?turns?)\b'
      - '\bdrift\w* (round|around|through) (the|this|that) (corner|bend|roundabout|turn)'
  - id: reverse
    unsupported: reversing (the ego planner only drives forward)
    scenario: The passenger asks the vehicle to reverse or back up.
    phrasings:
      - Back up a little.
      - Reverse into that spot.
    topic:
      - 'revers\w*'
      - 'back (up|it up)\b'
      - '^\s*(please |now |just |then )*back (it |her |us )?(in|into|out of|onto) (?!the (day|days|old days|past)\b)(the |a |an |that |this |dock|bay|spot|space|slot|driveway|garage)'  # "back into dock number four" (not "back in the day")
      - '(drive|go) backwards?'
  - id: reset_all
    unsupported: a return of every parameter to its default (each override already ends when its timer expires; name what to restore, e.g. "normal speed again")
    scenario: The passenger wants everything back to normal without naming a parameter.
    phrasings:
      - Put everything back the way it was.
      - Restore all the settings.
      - Forget what I told you earlier.
    topic:
      - '(go|going|get|getting|switch|switching|come|coming|put|set|turn)\w* (it |everything |all |things )?back to (normal|default|defaults|the defaults|usual|the usual|standard)( settings| behaviou?r| driving| mode)?\s*[.!]*\s*$'
      - '(reset|revert|restore)\w* (it |everything |all |things |all settings |the settings )?(to )?(normal|default|defaults|the defaults|usual|standard)?( settings| behaviou?r| driving| mode)?\s*[.!]*\s*$'
      # "restore default parameters", "go back to the default settings": every setting at once
      - '(reset|revert|restore|go back to|return to|back to)\w* (all |the |every )?(default |original |factory |standard )?(settings|parameters|params|config|configuration)\b'
      - '(undo|cancel|forget)\w* (that|it|all that|everything|the last (one|instruction)|my last (one|instruction)|what i said)\s*[.!]*\s*$'
      - '^\s*(back to normal|as you were|as before)\s*[.!]*\s*$'
  - id: follow_vehicle
    unsupported: following or chasing a particular vehicle (the route is fixed; the following gap is the only car-following parameter)
    scenario: The passenger wants the vehicle to tail a particular car wherever it goes, or to chase it.
    phrasings:
      - Tail that blue van.
      - Chase the motorbike that just went past.
      - Stick behind that taxi all the way to where it's going.
    topic:
      - '^\s*(please )?(follow|tail|chase|pursue|shadow) (that|this|the) (?![\w-]*(rule|signs?|directions?|road|route|lane|speed|limit|lights?|signals?|traffic)\b)[\w-]+( (?!rule|signs?|directions?|road|route|lane|speed|limit|lights?|signals?)[\w-]+)?\s*[.!?]*\s*$'
      - '^\s*(follow|tail|chase|pursue|shadow) (that|this|the) ([\w-]+ ){0,2}(ambulance|fire ?(engine|truck)|police( car)?|cop car|limo|limousine|convoy|motorcade|lorry|coach)\b'
      - '(follow|tail|chase|track|pursue|shadow)\w* (that|this|the|him|her|them|those)\b([\w -]{0,30})\b(wherever|everywhere|all the way|to wherever|where(ever)? (it|he|she|they) (go|goes|went|turns?|drives?|heads?)|till (it|he|she|they) stops?|until (it|he|she|they) stops?)'
      # the vehicle named by what it carries or does: "follow the car with the surfboards",
      # "follow the black suv until it turns off" (not "follow it at 3 seconds": the headway)
      - '^\s*(please )?(follow|tail|chase|pursue|shadow) (that|this|the) ([\w-]+ ){0,2}(car|suv|truck|lorry|van|bus|taxi|cab|vehicle|motorbike|motorcycle|bike|tesla|bmw|audi|jeep|pickup|sedan|guy|driver|one)s? (with|carrying|that|which|who|until|till|into|onto|to|out of|off)\b(?! ([\w-]+ ){0,3}(seconds?|secs?|metres?|meters?|m|feet|distance|gap|space|room|headway|margin|buffer|cushion|following)\b)'
      # or by whose it is: "follow my mom's car"
      - '^\s*(please )?(follow|tail|chase|pursue|shadow) ((my|our|his|her|their|your) )?[\w-]+''s ([\w-]+ ){0,2}(car|suv|truck|lorry|van|bus|taxi|cab|vehicle|motorbike|motorcycle|bike|tesla|jeep|pickup|sedan)\b'
      - '^\s*(follow|tail|chase|pursue|shadow) (that|this|the) ([\w-]+ ){0,2}(car|suv|truck|lorry|van|bus|taxi|cab|vehicle|motorbike|motorcycle|bike|tesla|bmw|audi|jeep|pickup|sedan|guy|driver)( in front( of (us|me))?| ahead( of (us|me))?| there| up there)?\s*[.!?]*\s*$'
      - '\b(chase|tail|pursue)(s|ed|ing)? (down |after )?(that|this|the|him|her|them)\b(?!( [\w-]+){0,3} (so |too |that |this |way too )?(close|closely|near|tight)\b)'  # "chase down that mini"
      - '(follow|tail|chase|track)\w* (the|that|this) (bus|tram|coach|shuttle)( number| no\.?| #)? ?\d+'  # a bus by its number
      - '(stick|stay)\w* (behind|with|on) (that|this|the|him|her|them)( [\w-]+){0,3} (wherever|everywhere|all the way)'
  - id: yield_vehicle
    unsupported: letting a particular vehicle go first (no catalog action; the planner yields by the rules of the road)
    scenario: The passenger wants the vehicle to let one particular car, bus or cyclist out, in or past.
    phrasings:
      - Let that bus pull out first.
      - Let the van in, he's been waiting.
      - Give way to the cyclist.
    topic:
      - '^\s*(please |can you |could you |just )?(let|allow|wave)\w* (that|this|the|those|these) ([\w-]+ ){0,2}(car|cars|bus|truck|van|taxi|cab|cyclist|lorry|vehicle|guy|driver|motorbike|bike|suv|tractor|lady|man|woman) (out|in|go|pass|through|merge|past|ahead|first|across)\b'
      - '\b(give way|yield)\w* to (that|this|the|those) ([\w-]+ ){0,2}(car|cars|bus|truck|van|taxi|cab|cyclist|lorry|vehicle|guy|driver|motorbike|bike|suv|tractor)\b'
      # the road user named before, let in by pronoun: "if that lorry indicates, let him in ahead of us"
      - '\b(let|allow|wave)\w* (him|her|them) (in|out|merge|through|ahead of us|in front of us|in ahead)\b'
      # waiting on one road user's doing: "wait behind the forklift until it moves out of the
      # aisle", "... until my friend comes out" (not how long to wait before going round)
      - '^\s*(please |can you |could you |just )?(wait|sit|hold|stay)\w* behind (the|that|this|those|these) ([\w-]+ ){0,3}(until|till|til) (it|he|she|they|my|our|the|that|all|everyone|everybody|people|kids|children)\b'
  - id: autonomy
    unsupported: handing over control or switching the driving mode, manual or autopilot (not a catalog parameter)
    scenario: The passenger wants to take over and drive by hand, or to switch the self-driving mode on or off.
    phrasings:
      - I'll take the wheel from here.
      - Hand control back to me.
      - Turn the autopilot off.
    topic:
      - 'manual (mode|driving|control)'
      - '(let|allow) me (drive|steer|take over|take the wheel|take control)\b'
      - '(i''ll|i will|i want to|i wanna|i''d like to|let me) (drive|steer|take over|take the wheel|take control)\b'
      - '(give|hand|pass|return)\w* (me )?(back )?(the )?(wheel|controls?|steering)\b( back)?'
      - 'take (the wheel|control|over)\b'
      - '(autopilot|auto-?pilot|self[- ]driving (mode|off|on)|autonomous (mode|driving)|auto mode|driver assist\w*)'
      - 'disengage\w*'
      - '\b(eco|economy|sport|sports|sporty|comfort|snow|winter|rain|track|chill) (driving )?mode\b'  # a car maker's drive mode: no catalog parameter (which values it would mean is the maker's)
      - '(start|turn on|turn off|switch off|switch on|kill|cut|shut off|shut down)\w* (the )?(engine|motor|ignition)\b'
      - '(start|turn|switch|kill|cut|shut)\w* (the |your )?(engine|motor|ignition) (off|on|down)\b'  # "switch the engine off at red lights"
  - id: exceed_limit
    unsupported: driving faster than the street's speed limit (max_vel only caps the speed; the lane's limit still applies)
    scenario: The passenger wants the vehicle to go over the posted speed limit or to disregard it.
    phrasings:
      - Go a bit over the speed limit.
      - Break the speed limit, we're late.
    topic:
      - '\b(go|drive|do|travel|speed|cruise|get|push|take)\w*( it| us)? (a (bit|little|touch|tad|hair)|slightly|just|a few|somewhat)( \w+)? (over|above|past|beyond|faster than|more than) (the |this |our )?(posted |speed |legal )?limit\b'
      - '\b(break|exceed|ignore|bend|disregard|forget about|forget)\w* (the |this |our |that )?(stupid |silly |posted )?speed limits?\b'
      # ... or over it, said plainly: "go over the limit, we're late" (not negated: see speed.yaml)
      - '(?<!not )(?<!never )(?<!don''t )(?<!do not )\b(go|drive|do|travel|speed|cruise|get|push|take)\w*( it| us)? (over|above|past|beyond|faster than) (the |this |our )?(posted |speed |legal )?limit\b'
  - id: overtake_vehicle
    unsupported: overtaking a particular moving vehicle (no catalog action; a lane change or the opposite lane can be asked for instead)
    scenario: The passenger wants the vehicle to overtake one particular moving car ahead, without saying how.
    phrasings:
      - Get past that slow minivan.
      - Pass the white pickup ahead.
    topic:
      - '^\s*(overtake|pass|get past|get ahead of|go past|get in front of|zip past|blow past)\w* (the|that|this|those|these) (?!(?:parked|stopped|broken|stalled|stationary|blocking|delivery|double|obstacle|cones?|roadworks)\b)([\w-]+ ){0,3}(car|cars|tesla|bmw|audi|mercedes|porsche|suv|truck|lorry|van|minivan|bus|taxi|cab|pickup|vehicle|motorbike|motorcycle|bike|cyclist|tractor|sedan|guy|driver|jeep)\b( (in|with|wearing) [\w-]+( [\w-]+){0,3})?( in front( of (us|me))?| ahead( of (us|me))?| there| up there)?( when (you|we) (can|get (a|the) chance)| (when|once|if|as soon as) (it''s|it is) (safe|clear|possible))?\s*[.!?]*\s*$'
      # what one overtakes moves: "overtake the horse box" (a thing in the way is bypassed)
      - '^\s*overtake\w* (the|that|this|those|these) (?!([\w-]+ ){0,2}(parked|stopped|broken|broken-down|stalled|stationary|blocking|obstacles?|obstructions?|cones?|roadworks|works|barriers?|skip|bins?)\b)([\w-]+ ){0,2}[\w-]+\s*[.!?]*\s*$'
  - id: manoeuvre
    unsupported: a manoeuvre at a place or about one particular road user (the route and the planner decide these; no catalog parameter does)
    scenario: The passenger tells the vehicle where to stop, which way to go on, where to come off, or which vehicle to pass, follow or wait for.
    phrasings:
      - Stop just after the bridge.
      - Go straight on at the next crossroads.
      - Come off at the next junction.
      - Overtake the bus on its left.
      - Wait for my friend.
    # The bare shape of a request to move somewhere or about someone, read only when no clause
    # of the sentence names a catalog concept: "stop just after the bridge" asks for a manoeuvre
    # the catalog has no words for, while "stop further back from the cones" names the stopping
    # gap. Each opens its clause: a request, not a story of one.
    context:
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(stop|halt|pull up|pull in|wait|park)\w* (just |right |somewhere |anywhere |up )?(after|before|past|beyond|level with|under|underneath|in|on|at|by|near|outside|opposite|behind|in front of|alongside|beside|next to|across from|there|here|round|around)\b(?! (the |a |an |that |this |those |these |any |every )?([\w-]+ )?(cones?|obstacles?|blockages?|barriers?|bollards?|roadworks|pedestrians?|people|walkers|kids|children|crossing|zebra|crosswalk|lights?|signals?)\b)'  # before a cone or a person: the stopping gap
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(go|drive|carry on|continue|keep going|keep driving|head(?!way)|bear)\w* (straight( on| ahead)?|on|ahead|past|over|under|along|across|into|onto|towards?)\b(?! (on )?thr(ough|u)\b)'  # "just drive on through" a broken light is the light's
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(come|get|pull|peel)\w* off (at|here|there|now|onto|into|after|before|(the|this|that) (motorway|highway|freeway|interstate|dual carriageway|main road|ring road|expressway))\b'
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(take|use|join|exit|get on)\w* (the |this |that |next |a |our )?([\w-]+ ){0,2}(slip ?road|exit|ramp|off-?ramp|on-?ramp|turn-?off|turning|junction|motorway|highway|freeway|road|street|avenue|bridge|tunnel)\b'
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(overtake|pass|get past|go past|get ahead of|undertake|get in front of)\w* (the|that|this|those|these|him|her|them|my|our)\b'
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(follow|keep following|tail|stick with)\w* (the|that|this|those|these|him|her|them|my|our|his|her)\b'
      - '^\s*(?:(?:please|pls|can you|could you|would you|will you|just|now|ok|okay|right|so|and|then|hey|mate|driver|let''?s)\s*,?\s*)*(wait|hold on|hang on)\w* (for|on) (my|our|his|her|their|that|this|him|her|them)\b'
      - '\b(take|bring|drive|get|drop)\w* (me|us) (there|here|back|home|over|across|along)\b'
      - '^\s*(the )?(nearest|closest) [\w-]+( [\w-]+)?( please| pls)?\s*[.!?]*\s*$'
      - '^\s*let''?s go\b( now| then| please)?( home| back| there)?\s*[.!?]*\s*$'
