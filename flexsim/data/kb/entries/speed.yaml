# Speed cap: planning / velocity_smoother / max_vel (m/s, default 13.89 = 50 km/h, 0 to 33.4).
# `value.direction` says on which side of the default a vague request lands; `value.vague` is the
# value used when no number is stated. A stated number is converted from the spoken unit and wins.
param: max_vel
upsetting: speed_down  # "your speed is scaring me: slower"
strong:
  - '(give|giving) (it|her|the car) (some|more|a bit of|a little|a touch of)? ?(gas|juice|welly|beans|throttle)\b(?! (when|from|as|at|off|after))'
  - '(step|stepping|hit|hitting) on the (gas|accelerator)\b(?! (when|from|as|at|off|after))'
  - 'throttle back'
topic:
  - speed
  - open (it|her|things) up\b
  - (slow|slower|slowly|slowing|slowed)\b  # "I'd feel safer if you slowed down"
  - (fast|faster|quicker)\b
  - hurry
  - rush\w*(?! hours?\b)(?! to (follow|tailgate|get close|catch up))  # "rush hour" is a time of day
  - km ?/ ?h|kmh|kph|mph|miles (per|an|a) hour|kilometers? (per|an|a) hour|kilometres? (per|an|a) hour
  - velocity
  - (adaptive )?cruise (control|speed)( speed)?|\bacc\b( speed)?|cruising speed  # not "cruise along there" (a lane)
  - pace
  - crawl\w*
  - step on it
  - (get a (move|wriggle) on|chop,? chop|hurry it up|get cracking|shake a leg)(?! (off|from|away from|out of) the (line|lights?|mark|stop|junction))  # "get a move on off the line": the take-off
  - floor it
  - put your foot down
  - (go|drive|going|driving|do|doing|cruise|cruising|travel\w*) (over |above |beyond |past |under |below |at |more than |less than |up to |at most |as fast as |no more than |no faster than |around )?(about |around |roughly |exactly )?\d+(\.\d+)?\b(?! ?(m\b(?! ?/)|meters?|metres?|feet|ft|yards?|seconds?|s\b|secs?|minutes?|mins?|hours?|%|car|times))
  - (go|drive|going|driving) (over|above|beyond|under|below|more than|less than|faster than|slower than) (the )?(limit|speed)
  - (keep|stay|hold|stick)\w* (it |us |things |her )?(under|below|beneath|at|around|to|no more than|no faster than|at most|below about|under about) (about |around |roughly )?(?![1-4]\b)\d+(\.\d+)?\b(?! ?(m\b(?! ?/)|meters?|metres?|feet|ft|yards?|seconds?|s\b|secs?|minutes?|mins?|hours?|%|car|times|lanes?|o'clock|am\b|pm\b))
  # "could ye take it down a wee bit": the pace brought down (the radio's volume is the cabin's)
  - (take|bring|knock)\w* (it|things|her) down (a |one )?(wee |little |tiny |small )?(bit|notch|touch|tad|peg|gear|few)\b
  - exceed\w*
  # "cap it at 20": a bare number capped is a speed (not "cap the gap at 20 m")
  - (cap|limit)\w* (it|us|things|her|yourself|ourselves) (at|to) (about |around |roughly )?\d+(\.\d+)?\b(?! ?(m\b|met|feet|ft|yards?|sec|s\b|min|car|%))
  - too quick
  - (no|not) quicker
  - (calm|relax)\w* down
  - take it eas(y|ier)(?! on)(?! (when |while )?(pulling (away|off)|setting off|moving off|starting off|taking off))
  - (go|take it) easy(?! on)\b
  - (drive|go|driving|going)\w* (more |a bit more |a little more )?(carefully|cautiously|safely|slowly)
  - (easy|easier|gentle|light|go easy) on the speed  # on the gas, the throttle: the acceleration (accel.yaml)
  - (step on|hit) the gas
  - \b(max|maximum|top speed|top)\s*(speed\s*)?(of\s*)?\d+
  - pick (it|the pace|things) up
  # a speed pushed to: "we need to make up time, push it to 70" (a bare number is km/h)
  - (push|crank|bump|nudge|ramp|wind|open)\w* (it|her|us|things|the car)( up| down)? to (about |around |roughly |like )?\d+(\.\d+)?\b(?! ?(m\b(?! ?/)|meters?|metres?|feet|ft|yards?|seconds?|s\b|secs?|minutes?|mins?|%|percent))
  - (not|no) (racing|a race|rush|hurry)
ignore:  # a slow vehicle ahead is a description, not a request about our speed
  # slowing down as the moment of braking: "be a bit firmer when you slow down"
  - \b(when|whenever|as|while) (you|we) slow (down|up)\b
  # a lane told by who drives in it: "stay over on the left, where the slow folk go"
  - where (the )?(slow|slower|fast|faster|quick|quicker)( [\w-]+)? (folks?|people|cars|traffic|ones|drivers|lorries|trucks|vehicles) (go|goes|drive|drives|are|sit|belong|live|hang out)\b
  - (cyclists?|guy|cars?|trucks?|bus|buses|drivers?|bikes?|bikers?|motorbikes?|vans?|taxis?|lorry|lorries|tractors?|person|man|woman|everyone|everybody|people|others|he|she|they|locals|tourists) ([\w-]+ ){0,2}(is |are |was |were |'s |'re )?(riding|driving|going|moving|speeding|cycling|walking|running|racing|drives|rides|goes|go|drive|ride|move|moves|race|races)( \w+)? (really |so |too |very |pretty |quite |super |way |incredibly |insanely )?(fast|slow|slowly|quick|quickly)\b
  - (slow|slower|slow-moving|fast|faster|speeding) (cars?|trucks?|tractors?|bus|buses|vans?|vehicles?|drivers?|lorry|lorries|cyclists?|traffic|lanes?|coaches|taxis?|bikes?|motorbikes?|ones)\b
  # a road user said by its speed: "a scooter, or a cyclist, something slow anyway"
  - (something|someone|somebody|anything|anyone) (really |very |so |a bit |quite )?(slow|slower|slow-moving|fast|faster)\b
  # the traffic's pace as where we are: "3 metres is fine, no need for more in this crawl"
  - \b(in|with|during|given|through|at) (this|the|all this|that|such a) (crawl|snail'?s pace)\b(?! (please|pls|now|again|thanks))
  # a thing named after speed is no speed: "before the speed bump", "a speed camera ahead"
  - speed (bumps?|humps?|cameras?|traps?|tables?|cushions?)\b
  # the limit kept to is kept already (the lane's limit always applies): "don't go over the
  # limit" asks no change, and its negation must not turn it into a faster cap
  - (don't|do not|never|no|not) (go |drive |going |driving |speed )?(over|above|beyond|past|faster than|quicker than|exceed\w*) (the |this |our )?(speed )?limit\b
  # a slow thing of a simile or an aside is no speed: "five seconds, a long slow breath,
  # between us and the car ahead", "like a slow river"
  - \b(a|an|the|like a|like the|as a)( [\w-]+)? (slow|slower|fast|faster|quick) (breath|breaths|river|stream|song|dance|waltz|burn|dream|sunset|tide|heartbeat|sigh|walk|stroll|cloud|wave|hymn|ballad|boil|simmer|roast|cook|melt|drip|pour|bake|rise)s?\b
  - \blike an? (slow|gentle|lazy|low)( [\w-]+){1,2}\b  # "max acceleration 1.2, like a slow rolling boil": a simile's slowness
context:  # verbs that imply speed only when the clause names no other concept
  - eas(e|ing) (off|up)(?! (on|the|your|with) )
hints:
  - quick(ly)?
  - limit
entries:
  - id: speed_down
    scenario: >-
      The ride feels too fast (a school zone, rain, a nervous passenger): the passenger wants the
      vehicle to drive slower, or not above a stated speed.
    phrasings:
      - Slow down a bit.
      - You're going too fast for me.
      - Don't drive faster than 40 km/h here.
      - Reduce your speed please.
      - Take it easy, no need to rush.
    cues:
      - '!speeding\b(?! up)'  # "stop speeding", "you're speeding": too fast, whether told to stop or not
      - 'slow'
      - '(speed|velocity|pace) (is |seems |feels |appears )?(rather |somewhat |a bit |frankly |clearly )?(excessive|too high|unsafe)'
      - '(too|so|this|that|super duper|insanely|ridiculously|stupidly|crazy) (fast|quick\w*|brisk\w*|nippy|zippy|speedy)'  # a child's "super duper fast" too
      - 'eas(e|ing) (off|up)'
      - 'reduce'
      - 'decrease'
      - 'lower'
      - 'less'
      - 'calm'
      - 'take it eas(y|ier)'
      - 'not so fast'
      - '(limit|cap|keep)\w* (the |your |our )?speed(?! (as it is|as is|the same|where it is|steady|constant|unchanged))'
      - '!(drives?|goes|walks?|moves?|runs?|cycles?|could go|would go|can go) ([\w-]+ )?(slower|more slowly|more carefully|calmer) than (this|that|you|us|we (are|do|go)|we''re)\b'
      - '(over|above|beyond|exceed\w*|more than)\b(?! (you''re|you are|we''re|we are|now|currently|at the moment|the current|this|that)\b)|(faster|quicker) than (about |around |roughly )?(\d|the (speed )?limit)'  # not "a snail just overtook us"; "5 mph faster than you're going" is up, and "faster than the bus" is faster
      - 'no need to (rush|hurry|speed|go fast|race)'
      - '(plenty|loads|lots|heaps) of time'
      - 'careful'
      - '(go|take it) easy(?! on)'
      - 'crawl\w* (along|slowly|forward)|at a crawl|walking pace|snail''?s pace'
      - '(?:^|(?<=\bstop )|(?<=\bquit )|(?<=please )|(?<=n''t )|(?<=\bnot ))crawl\w*'  # "crawl past the school"; told to stop it ("stop crawling"): faster; not "the traffic's only crawling"
      - 'chill\w*'
      - 'cautious\w*'
      - 'safely'
      - '(easy|easier|gentle|light|go easy) on the speed'
      - '(not|no) (racing|a race)'
      - '(we''re|we are|i''m|i am) not in a (hurry|rush)'
      - 'no (rush|hurry)'
      - '(such a|so much of a) (rush|hurry)(?! to \w)'  # "why are you in such a hurry"
      - '!(so|too|that|this|such) much (speed|pace|velocity)\b'  # "if we weren't doing quite so much speed": slower
      - 'max(imum)?\b(?![ _.-]?(vel|speed|velocity|cap|limit|\d))'  # ("the maximum speed" names the cap: no way)
      - 'gentle'
      - 'down'
    value: {direction: down, vague: 8.33}
    opposite: speed_up
  - id: speed_up
    scenario: >-
      The passenger is in a hurry or finds the ride too slow: the vehicle may drive faster, up to a
      stated speed.
    phrasings:
      - Speed up a little.
      - We're late, go faster.
      - You're driving too slowly.
      - You can go up to 70 km/h on this road.
    cues:
      - 'open (it|her|things) up'
      - '(some|more|a bit of|a little) (gas|juice|welly|throttle)'
      - 'faster'
      - '!(this|we|you|it)(''s| is| are|''re) (even |much |way |a lot )?slower than\b'  # "this is slower than a scooter"
      # someone else goes quicker than we do: we are too slow ("my nan drives quicker than this")
      - '!(drives?|goes|walks?|moves?|runs?|cycles?|could go|would go|can go|crawls?) ([\w-]+ )?(quicker|faster) than (this|that|you|us|we (are|do|go)|we''re)\b'
      - '(is|are|so|too|painfully|terribly|ridiculously) (really |very )?slow\b(?! down)'  # "go really slow" asks for slow
      - 'get (a (move|wriggle) on|moving)'
      - '(we''re|we are|you''re|you are|it''s|like|just) crawl\w*( along)?'
      - 'quicker'
      - 'speed up'
      - 'speed (it|things|us|her) up'
      # the speaker's hurry ("we're in a rush"); not the car's ("you're in such a rush": down)
      # nor a hurry to do something else ("in such a rush to go round them": that doing)
      - '(?<!such a )(?<!so much of a )hurry(?! to \w)'
      - '(?<!such a )(?<!so much of a )rush(?! hours?\b)(?! to \w)'
      - '(too|so) slow\w*(?! down)'  # not "so slow down": so, then the request
      - 'step on it'
      - 'get a (move|wriggle) on|chop,? chop|hurry it up|look sharp|get cracking|shake a leg'  # urged on
      - 'floor it'
      - 'foot down'
      - 'pick up the pace'
      - 'increase'
      - 'raise'
      - 'higher'
      - 'more speed'
      - 'up to'
      - 'late'
      - '(step on|hit) the gas'
      - 'pick (it|the pace|things) up'
      - 'get going'
      - 'move it'
    value: {direction: up, vague: 16.67}
    opposite: speed_down
