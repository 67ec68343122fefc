# Stopping gap: planning / behavior_velocity_planner_node / stop_margin (m, default 1, 0.5 to 10):
# the room kept when stopping for a pedestrian or a static obstacle in the path.
param: stop_margin
strong:
  - '(pull|stop|come|draw|halt)\w* (up )?(just )?(a (little|bit|touch|tad) |right |really |so |too |that |this |way too |far too )?(close|closer|tight|tighter|near|nearer) (to|up to|behind|in front of|by) ((the|that|this|those|an?|any) )?([\w-]+ )?(obstacles?|cones?|blockage|barrier|crossing|stop line|line|pedestrians?|people|folks?|bins?|skip|things|stuff|objects?|whatever|anything)\b'
  - '(when|whenever|if|once|as|whatever|anything|everything|things|stuff) (we|you) (stop|halt|pull up|come to a stop|brake)\w* (for|at|behind|near|before|in front of)\b(?! ([\w-]+ )?(traffic )?(lights?|signals?|reds?|greens?|junctions?)\b)'
  # "how close you stop to people on the crossing": the gap is the stopping gap
  # "pull up just half a metre short of obstacles": a stated stopping gap, not a place to park
  - (stop|halt|pull up|draw up|come to a stop|come to a halt)\w* (to )?within \d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?) of\b
  - (stop|halt|pull up|draw up|come to a stop|come to a halt)\w* ([\w-]+ ){0,2}\d+(\.\d+)? ?(m|metres?|meters?|feet|foot|ft|yards?|car lengths?) (short of|before|from|in front of|back from|away from)\b
  - (close|closer|near|nearer|far|farther|further)( back| away| up)? (you |we )?(stop|halt|pull up|come to a stop)\w* ([\w-]+ )?(to|from|behind|near|in front of) (the |a |an |any |those |these )?(obstacles?|people|pedestrians?|persons?|cones?|walkers|kids|children|crossing|zebra|crosswalk|barrier)\b
topic:
  - pedestrians?
  - crosswalks?
  - zebra
  - (pedestrian|zebra|school|foot) crossings?
  - crossing the (street|road)
  - (people|person|someone|kids|children|child|walkers?|school ?kids|elderly|man|woman|lady|guy|anyone)\b.{0,25}\b(crossing|cross|walking|on the road|in the road)
  - (stop|stops|stopping|halt|halts)\b (?!\w+ing\b)([\w-]+ ){0,2}(further|farther|closer|nearer|short|back|earlier|well before|a bit before|sooner|further back|away)  # not "stop flooring it away from the lights": stop doing it
  - (stop|stops|stopping|halt)\b ([\w-]+ ){0,2}(\d+(\.\d+)? (m|meters?|metres?|feet|foot|ft|yards?|car lengths?) )(before|from|in front|short|away|back|behind)
  - (stop|stops|stopping|halt)\b ([\w-]+ )?(from|for) (the|a|an|any|people|someone|anyone|pedestrians|obstacles|something|anything|stuff|things|whatever)\b(?! ([\w-]+ )?(traffic )?(lights?|signals?|reds?|greens?)\b)
  - (room|space|distance|gap|margin)\w* ([\w-]+ ){0,3}(when|while|as|whenever) (you |we )?(stop|halt|wait|brake)
  - stop(ping)?( line)? (margin|distance|gap|position|buffer|offset|clearance)
  - (stop|halt|pull up)\w* (with|leaving|and leave|and keep) ([\w-]+ ){0,3}(more |less |extra |a bigger |a smaller |some )?(space|room|gap|distance|margin)
  - (when|while|whenever|once|as|if) (you |we )?(have to |need to |must |got to |'ve got to |ever )?(stop|halt|pull up|draw up)
  - people walking
  - (closer|nearer|further|farther)( back| away)? (to it |to them )?(before|when|as|once) (you |we )?(stop|halt|brake)
  - (stop|stopping|stopped|halt)\w* (?!(driving|following|tailgating|riding|sitting|getting|going|being|staying|creeping)\b)([\w-]+ ){0,2}(far|close|near) (from|to) (obstacles?|people|pedestrians|(the )?folks?|cones?|things|stuff|roadblocks?|bollards?|barriers?|blockages?|the (car|obstacle|cone|barrier|person)s?|(that|this|the|those|these) (roadblock|road block|barrier|blockage|bollard|cone|obstacle|skip|roadworks)s?)  # not "stop driving so close to the car"
  - (stop|stopping|stopped|halt)\w* ([\w-]+ ){0,2}(far|close|near) (back|away|up) (from|to) (the |any )?([\w-]+ )?(obstacles?|people|pedestrians|cones?|barriers?|blockages?)
hints:
  - walk\w*
  - people
  - crossing
entries:
  - id: stopgap_more
    scenario: >-
      When the vehicle stops for a pedestrian crossing or an obstacle in its path it comes to rest
      uncomfortably close: the passenger wants it to stop further back and leave more room.
    phrasings:
      - Leave more space when you stop for pedestrians.
      - Stop further back from the people crossing.
      - Give the kids at the crosswalk more room.
      - Halt a bit earlier in front of the obstacle.
    cues:
      - '(stop|halt|pull up|come to a stop)\w* (well |a (good )?(bit|way) |further |farther |a few (metres|meters|feet) )?short of'
      - '(loads|lots|plenty|heaps|tons|a lot|a load) of (room|space)'
      - '(give|leave|allow)\w* (them|him|her|it|people|pedestrians|walkers) (some )?(room|space)\b'  # room given is more room
      - '(a good|a fair|a decent|a big|a nice|good) (bit|amount|chunk|deal) of (room|space)|(room|space) to spare'
      - '(well|a (good )?(bit|way)|a long way|plenty) (before|ahead of|in front of|short of)'  # "stop well before them"
      - '!(right |practically |almost )?on top of (them|the|those|these|people|pedestrians|walkers|him|her)\b'  # "don't stop right on top of them": too close
      - '(such an? |so |too )(tiny|small|little|short|narrow|minimal|measly)\b'  # "such a tiny gap" complains: more
      - 'more'
      - 'further'
      - 'farther'
      - 'larger'
      - 'bigger'
      - 'greater'
      - 'earlier'
      - 'sooner'
      - '(well )?back'
      - 'wider'
      - 'generous'
      - 'extra'
      - '(too|so) (close|near)'
      - 'increase'
      - '(?<!is )(?<!''s )(?<!are )(?<!be )(?<!is just )(?<!''s just )plenty'  # not "half a metre's plenty": the value judged enough
      - 'safe'
      - 'too close'
      - 'scar'
      - 'lot'
      - 'away'
      - 'respect'
      - 'distance'
    value: {direction: up, vague: 3.0}
    opposite: stopgap_less
  - id: stopgap_less
    scenario: >-
      The vehicle stops far before a crosswalk or obstacle and the passenger wants it to pull up
      closer.
    phrasings:
      - You can stop closer to the crossing.
      - Pull up nearer to the obstacle when you stop.
      - Less space is fine when stopping for pedestrians.
    cues:
      - 'close (it )?up'
      - '(too|so) far'
      - 'closer'
      - 'nearer'
      - 'less'
      - 'smaller'
      - 'tighter'
      - 'shorter'
      - 'reduce'
      - 'too far'
      - 'so far'
      # not "when you pull up for them", nor "when you pull up behind something, give it more
      # room": after "when" it is the stopping, not how near
      - '(?<!when you )(?<!when we )(?<!whenever you )(?<!if you )(?<!once you )(?<!as you )pull up(?= (to|right|tight|close|next to|against|behind)\b)'
      - 'up to'
    value: {direction: down, vague: 0.7}
    opposite: stopgap_more
