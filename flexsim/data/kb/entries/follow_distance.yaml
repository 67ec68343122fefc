# Following gap: planning / obstacle_cruise_planner / common.safe_distance_margin (m, default 4, 2 to 100).
param: common.safe_distance_margin
topic:
  - \bfollow\w* (a (bit|little|lot|touch) |much |way )?((further|farther) back|closer|nearer|more closely|less closely|tighter)\b  # "follow further back and slow down", "you can follow a bit closer too"
  - (close|closer|closely|near|nearer|tight|tighter|far|farther|further)\w* (to|behind|from) (the |that |this )?(car|cars|vehicle|truck|bus|van|lorry|cyclist|bike|motorbike|motorcycle|suv|trailer|taxi|cab|one|guy|driver|lead car|lead vehicle|tractor|coach|pickup)
  - '(more|less|extra|some|enough|plenty of|a bit more|a little more|a lot more|lots of|loads of|bit more|bit of) (room|space)\b'
  - '(far|farther|further|away|back) from (the|that|this|those) ([\w-]+ )?(car|vehicle|truck|lorry|van|bus|suv|cyclist|one|guy|driver)'
  - tailgat\w*
  - (?<!stop )(?<!stopping )(?<!halt )(?<!stops )(never|not|no|don't get|do not get) (any )?(closer|nearer) than (about |around |roughly )?\d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?)\b  # "never closer than 6 metres": the least gap
  - (a |an )?(wide|wider|big|bigger|good|generous|extra|more|plenty of|a lot more) berth\b  # "give the cattle truck a wide berth"
  - (give|leave|allow)\w* (him|her|them|it|the guy|that guy) (some )?(room|space)\b(?! to (merge|pass|get|pull|cross|turn))  # "you're following like a hungry dog, give him room"
  # how far behind it follows: "dont follow so far back", "you trail way too close"
  - (follow|follows|following|trail|trails|trailing) (so |too |that |way |way too |a bit |a little |much )?(far|close|closely|near|tight|tightly)( back| behind)?\b
  - (following|follow|safety|safe|trailing) (distance|gap|space|margin)
  - (?<!stop )(?<!stops )(?<!stopping )(?<!halt )(?<!pull up )(further|farther) back (from|behind) (him|her|them|that (car|guy|van|truck|lorry|bus|driver|suv|taxi|cab))\b  # "i'd feel better if we were further back from him"
  - (distance|gap|space|room|margin|buffer)\w* (to|from|behind|between|with|in front|ahead|of)
  - bumper
  # a vehicle's back end followed too close: "stop riding that cyclist's back wheel"
  - (riding|ride|rides|hugging|hug|hugs|kissing|glued to|sitting on|sniffing|crowding) ([\w']+ ){0,3}(back wheel|rear wheel|tail|exhaust|rear end|back end)\b
  - (give|leave|allow)\w* (it|the car|the truck|the bus|the van|the vehicle) (a bit |a little |some |much |a lot )?(more|extra|less|some|enough|plenty of) (room|space|distance|gap)
  - (keep|stay|hang|drop|sit|hold|remain)\w* (well |further |farther |a bit |a little |way |far )?back (from|behind)
  - \d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?) (between|from) (us|me) (and|to) (the|that|this|him|her|them) ?(next |lead |leading )?(car|vehicle|truck|lorry|van|bus|suv|taxi|cab|one|chap|guy|fellow|fella|bloke|driver|lad|man|woman|lady)?\b
  - (keep|stay|remain|leave|hold|hang|tuck\w* in to|tuck\w* in at|tuck\w* in|sit|slot\w* in)\w* (back )?(at least |about |around |a |a good |a solid |roughly |like |say |maybe |just )?\d+(\.\d+)? (m|meters?|metres?|feet|foot|ft|yards?|car lengths?) (min |minimum |at least |or so |or more )?(away )?(from|behind|to|between|of|back)
  - back (right |well |way )?off
  # a length left with nothing after it: "leave 50 feet, minimum", "give him like 30 metres"
  - (leave|give|allow)\w* (him |her |them )?(at least |about |around |a good |like |roughly )?\d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?)\b(?= *(,|\.|!|$| minimum| min\b| at least| or (so|more)| please| mate))
  - ^\s*\d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?) (to|from|behind) (the|that|this) ([\w-]+ )?(car|vehicle|truck|lorry|van|bus|one)\b  # "three metres to the car in front is fine"
  - drop back
  - hang back
  - close (up )?the gap
  - catch up
  - (stay|keep|remain|hang|sit)\w* (\d+(\.\d+)? (?!seconds?\b|secs?\b|s\b)\w+ |well |further |farther |a bit |more )?behind  # seconds behind: a time gap
  - on (his|her|their|its) (tail|bumper|back|rear)\b
  # "we're practically in that guy's boot": so close it is inside the car ahead
  - (practically|almost|basically|nearly|virtually|pretty much) (in|on|up) ([\w']+ ){0,2}(boot|trunk|bumper|exhaust|tail|back seat)\b
  - '(close|closing) (it |the gap |things )?up (on|to|behind) (the|that|this|him|her|them)\b'  # "close up on the car ahead a bit"
  - 'follow\w* (([\w-]+ ){0,3}at )?(about |just |around |roughly |only |a )?\d+(\.\d+)? ?(m|metres?|meters?|feet|ft|foot|yards?|car lengths?)( back| behind)?\b'  # "follow the shuttle at three metres": the gap, no chase
  - '(go|drop|fall|stay|keep|get)\w* back (a little |a bit |a touch |some )?from (him|her|them|it|the car|that car|the one)\b'  # "go back a little from him"
  - (distance|gap)
context:
  - (car|cars|vehicle|truck|bus|van|lorry|cyclist|bike|motorbike|motorcycle|suv|trailer|taxi|cab|one|guy|driver|lead car|lead vehicle|tractor|coach|pickup)s? (in front|ahead|before us|up front|in our lane)
  - (whoever|whatever|anyone|anybody|someone|somebody)('s|s| is)? (in front|ahead)( of (us|me))?
  - (lead|leading|front|preceding) (car|vehicle|truck)
  - (follow|following|behind) (the|that|this) (car|cars|vehicle|truck|bus|van|lorry|cyclist|bike|motorbike|motorcycle|suv|trailer|taxi|cab|one|guy|driver|lead car|lead vehicle|tractor|coach|pickup)
  - right behind
  # a bound on how near: "never get closer than 5 metres" (the gap, when no stop is named)
  - (never|don't|do not|no) (get|go|come|drive|be)\w* (any )?(closer|nearer) than \d+(\.\d+)? ?(m|metres?|meters?|feet|ft|yards?)\b
ignore:  # waiting behind an obstacle is not following a vehicle
  - behind (the |that |this |a |it|them)?(obstacle|parked|stopped|stalled|broken|blockage|cones?|roadworks|blocking|bin)
  - (closer|close|nearer|further|farther|tighter)( [\w-]+)? (in time|time[- ]?wise)  # a gap in time is the headway
  - (minutes?|mins?|hours?|an hour|days?) behind\b|behind (schedule|time)\b  # "running ten minutes behind": late
  - \bsit(ting)? tight\b  # "just sit tight behind it": wait, no closer gap
  - behind the wheel\b  # "forty years behind the wheel": driving, no one followed
  - \bclos(ed|ure|ures)\b  # "road closed ahead": shut, no nearness
hints:
  - close
  - behind
entries:
  - id: follow_more
    scenario: >-
      The vehicle follows the car ahead too closely for the passenger: it should keep a larger gap
      to the lead vehicle (heavy truck ahead, wet road, nervous passenger).
    phrasings:
      - Keep a larger distance from the car in front.
      - You're too close to that truck, back off.
      - Stop tailgating him.
      - Leave more room to the vehicle ahead.
    cues:
      - '(give|leave|allow)\w* ([\w-]+ ){0,4}(some|a bit of|a little|plenty of|enough|loads of|lots of|a good bit of) (room|space|distance)\b'  # "give the car in front some room": more than now
      - '(loads|lots|plenty|heaps|tons|a lot|a load) of (room|space)'
      - '(a good|a fair|a decent|a big|a nice|good) (bit|amount|chunk|deal) of (room|space)|(room|space) to spare'
      - 'hold\w* back'
      - '!(you''re|you are|we''re|we are) (\w+ )?(riding|on|in|sitting on|glued to|up|sticking (on|to)) ([\w'']+ ){0,2}(bumper|tail|arse|ass|back|boot|trunk|exhaust)'
      - '!like glue'
      - '(go|drop|fall|get)\w* back (a little |a bit |a touch |some )?from'
      - '!(stop|quit|don''t|do not|didn''t|never|not) (\w+ ){0,3}(ride|riding|sit|sitting|glued|hug|hugging|kiss|kissing|crowd|crowding|sniff|sniffing)\w* ([\w'']+ ){0,3}(bumper|tail|back wheel|rear wheel|exhaust|rear end|back end)'
      - '(well|further|farther|way|ease|stay|hang|drop|sit|keep|fall|pull)\w* back'
      - '(a )?(good|healthy|respectable|proper|comfortable) (distance|gap|space|margin|buffer)'
      - 'twice'
      - 'on (his|her|their|its) tail'
      - 'more'
      - 'larger'
      - 'bigger'
      - 'greater'
      - 'longer'
      - 'further'
      - 'farther'
      - 'back (right |well |way )?off'
      - 'berth'
      - '(give|leave|allow)\w* (him|her|them|it|the guy|that guy) (some )?(room|space)\b(?! to (merge|pass|get|pull|cross|turn))'  # room given is more room
      - 'drop back'
      - 'hang back'
      - '(too|so|really|very|super|awfully|dangerously|scarily|uncomfortably|way) (close|near)'
      - '(scary|frightening|worrying|alarming|terrifying|nerve-?wracking) how (close|near)'  # "it's a bit scary how close you are"
      - 'extra'
      - 'wider'
      - 'increase'
      - 'raise'
      - 'generous'
      - 'safer'
      - '(a |at a |keep a )?safe (distance|gap)'
      - '(you''re|you are|we''re|we are|stop|quit|(you|we) (keep|always|constantly)( on)?|(you''ve|you have|we''ve|we have) been) tailgat'  # the habit complained of: "you keep tailgating"
      - '!tailgat\w* (energy|vibes?|behaviou?r|mode)\b'  # "you're giving tailgater energy"
      - '!(the|all the|this|that|your|such|so much|all this) tailgating'  # the doing named as a thing, complained of: "love the speeding and the tailgating, truly relaxing"
      - 'well behind'
      - 'too near'
      - '(too|so) tight\b'
      - '(?<!is )(?<!''s )(?<!are )(?<!be )(?<!is just )(?<!''s just )plenty'  # not "half a metre's plenty": the value judged enough
      - 'decent'
      - 'keep (your |a |some |its |their |his |her |our )?distance'
      - 'stay back'
      - 'lots'
    value: {direction: up, vague: 8.0}
    opposite: follow_less
  - id: follow_less
    scenario: >-
      The vehicle leaves a big hole in front of it (others cut in): the passenger wants it to follow
      the lead vehicle more closely.
    phrasings:
      - Get closer to the car ahead.
      - Close the gap to the bus.
      - You can follow the truck more tightly.
      - Leave less space to the vehicle in front.
    cues:
      - 'close in'
      - '(creep|move|pull|edge)\w* (up )?(closer|nearer|in)'
      - '(too|so) far'
      - 'closer'
      - 'closely'
      - 'close up'
      - 'nearer'
      - 'tight'
      - 'smaller'
      - 'shorter'
      - 'less'
      - 'reduce'
      - 'decrease'
      - 'lower'
      - 'close the gap'
      - 'catch up'
      - 'too far'
      - 'so far'
      # a big gap complained of ("you're leaving a huge gap", "no need for such a big gap"), not
      # asked for ("keep a big gap to that lorry" is more)
      - '(such an?|such|that|this|these|those|what an?|leaving an?|leaving|left an?|there''s an?|there is an?) (big|huge|large|massive) (gap|hole|space)'
      - '(gap|hole|space|distance)s? (is|are|''s) (so |way too |too |really |just )?(huge|massive)'
      - 'cut in'
      - 'tailgat'
      - '(don''t|do not) (leave|keep) so much'
    value: {direction: down, vague: 2.5}
    opposite: follow_more
