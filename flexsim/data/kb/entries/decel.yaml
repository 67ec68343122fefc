# Braking: planning / velocity_smoother / normal.min_acc (m/s^2, negative, default -1.0, -3.0 to -0.3).
# Gentler braking is a value nearer 0 (direction up); harder braking is more negative (down).
param: normal.min_acc
upsetting: decel_gentle  # "the braking is making me sick: gentler"
strong:
  # how to brake when the car stops: "brake firmer when you need to stop" is the braking, not the
  # stopping gap its condition names
  - '(brake|break|braking)\w* ([\w-]+ ){0,2}(harder|firmer|more firmly|sharper|more sharply|softer|gentler|more gently|more softly|smoother|more smoothly)( [\w''-]+){0,3} (when|if|whenever|as|once) (you |we )?(have to |need to |must |got to )?(stop|halt)\w*'
  # how it stops, said of when: "i feel sick when u stop hard" is the braking, not the gap
  - '(when|whenever|every time|each time|if) (you|u|we) (stop|halt|brake)\w* (so |too |really |very |that )?(hard|harsh\w*|sudden\w*|abrupt\w*|sharp\w*|violent\w*|rough\w*|like that)\b'
  # how the ego slows, not how fast it goes: "slow down more smoothly", "when you slow down, do
  # it more decisively"
  - '(slow|slows|slowing|slowed) down ([\w-]+ ){0,3}(more |less |a bit more |a little more )?(smooth|gentl|gradual|soft|progressive|decisive|firm|sharp|abrupt|sudden|jerk)\w*'
  - '(slow|slows|slowing) down , do it ([\w-]+ ){0,3}(smooth|gentl|gradual|soft|progressive|decisive|firm|sharp|hard|abrupt|sudden|quick)\w*'
  - '(smoother|gentler|softer|harder|firmer|sharper|more gradual|less abrupt|less harsh) (slowing( down)?|stops|stopping|deceleration)\b'
  - '(no|fewer|less|not so many|none of these|none of the|stop the) (sharp|hard|sudden|abrupt|harsh|jerky|violent) (stops|stopping|braking)\b'  # "no sharp stops": the braking
  # "bleed the speed off more gradually": the braking
  - '(bleed|shed|scrub|wash|lose)\w* (the |your |our )?(speed|pace|momentum) off\b|(bleed|shed|scrub)\w* off (the |your |our )?(speed|pace|momentum)\b'
  # "ease into the stops": the braking before each stop, gentler
  - '(ease|glide|roll|coast|feather|float)\w* (gently |softly |smoothly )?(in)?to (the |your |our |each |every )?(stops?|halts?|standstills?)\b'
  # how it comes to rest, or what it softens: "come to rest slowly, no jolt", "soften every stop"
  - '(come|comes|coming|came) to (a )?(rest|halt|stop|standstill) ([\w-]+ ){0,2}(slowly|gently|softly|smoothly|gradually|easily|gentler|softer|smoother)\b|\b(slowly|gently|softly|smoothly|gradually) (come|comes|coming) to (a )?(rest|halt|stop|standstill)\b'
  - '(soften|smooth|ease|cushion)\w*( out)? (every|each|the|your|our|all|all the|those|these) (stops?|halts?|braking)\b'
topic:
  - brak\w*
  - brakes?
  - decelerat\w*
  - slam\w*
  - (stamp|stomp|jam|mash)\w* on (the |your )?brakes?
  - (?<!from )(?<!after )(?<!leaving )(?<!out of )(stop|stops|stopped|stopping|halt)\w* (more |so |too |a bit |a little |a (little|bit|touch|tad) (less|more) |less )?(gentl\w*|smooth\w*|soft\w*|abrupt\w*|hard\w*|sudden\w*|quick\w*|firm\w*|gradual\w*|harsh\w*|sharp\w*|late)
  - (smooth|soft|gentle|harsh|abrupt|hard|sudden|jerky|aggressive|rough|violent)\w* (stops?|stopping|halts?)\b  # "a gentler stop next time"
  - slowing down (gently|abruptly|smoothly)
  - (stops|stopping|braking|brakes|halts) ([\w-]+ ){0,3}(harsh|abrupt|hard|sudden|jerky|rough|violent|aggressive|brutal|savage|soft|gentle|smooth)\w*
ignore:  # a road user's brake lights are a lamp, not braking: "dis trailer no get brake light at all"
  - brake ?lights?\b
entries:
  - id: decel_gentle
    scenario: >-
      The passenger is thrown forward whenever the vehicle brakes: it should slow down more
      gradually and brake more softly.
    phrasings:
      - Brake more gently.
      - Don't slam on the brakes like that.
      - Smoother stops please, I'm getting carsick.
      - Decelerate gradually.
    cues:
      - '(why (do |does |are |must )?(you|we|u|it)( always| keep| constantly)?|enough with|no more of) (the )?(stamp|stomp|jam|mash|slam)\w* (on|(the )?brakes?\b)'  # asked why, or told enough: the complaint of hard braking
      - '(stop|quit|no more|don''t|do not|never|(can|could|would|will) (you|u) not|try not to) (stamp|stomp|jam|mash|slam)\w* on'  # hard braking, told to stop: gentler (no cue of hard braking alone: "why do you stamp on the brakes? ease off")
      - '!(throw|chuck|toss|jerk|fling|jolt|bounc|shak|sling)\w* (us|me|everyone|everybody|people|them|the (baby|bairn|kids?|passengers?|little one|wee one))( about| around| forward| forwards| back)'  # "stop chucking us about on the brakes": thrown about, whether told to stop or not
      - '!(brak|stopp)\w* like (that|this)\b'  # "stop braking like that!": complained of, gentler
      - 'like (you''re|you are|youre|we''re|we are|there''s|there is) (carrying|holding|transporting|got|an? |a tray|eggs|an egg)\b'  # "brake like you're carrying a tray of eggs": gently
      - 'feather\w*'
      - 'progressive\w*'
      - 'glid\w*'
      - 'coast\w*'
      - '!(stops|stopping|braking|brakes|halts|deceleration) ([\w-]+ ){0,3}(harsh|abrupt|hard|sudden|jerky|rough|violent|aggressive)\w*'
      - '(too|so|that) (hard|abrupt\w*|sudden\w*|harsh\w*|rough\w*|sharp\w*|violent\w*|jerky)'
      - 'gentl'
      - 'smooth'
      - 'soft'
      - 'gradual'
      - 'slowly'  # "come to rest slowly": the stop drawn out
      - 'less'
      - '(?<!the )(?<!every )(?<!a )(?<!red )(?<!traffic )light(?!s)'  # not the traffic light ("at every light")
      - 'eas'
      - 'calm'
      - 'comfortabl(?!e (acceleration|deceleration|braking|accel|decel|rate|limit|value|setting)\b)'  # "the comfortable acceleration" names the parameter
      - 'carsick'
      - 'early'
      - 'earlier'
      - 'not so (hard|abrupt|sudden)'
      - 'mild'
      - 'careful'
      - 'lower'
      - 'reduce'
      - 'kinder'
      - 'tender'
    value: {direction: up, vague: -0.5}
    opposite: decel_hard
  - id: decel_hard
    scenario: >-
      The passenger wants the vehicle to brake more firmly (a sportier feel, or shorter braking) and
      decelerate harder.
    phrasings:
      - Brake harder.
      - You can decelerate more firmly.
      - Stop more sharply when you need to.
      - Stronger braking is fine with me.
    cues:
      - 'stand\w* on (the brakes|them|it|the brake)'
      - '(too|so) (gentl\w*|soft\w*|weak\w*|early|timid\w*)'
      - 'hard'
      - 'firm'
      - 'strong'
      - 'sharp'
      - 'more'
      - 'quick'
      - 'fast'
      - 'abrupt'
      - 'aggressive'
      - 'sudden'
      - 'later'
      - 'late'
      - 'slam'
      - 'harsh'
      - 'increase'
      - 'higher'
      - 'raise'
      - 'tighten'  # "tighten up the braking": firmer, not smaller (its size word says less)
      - 'sport'
      - 'decisive'
      - 'shorter'
    value: {direction: down, vague: -2.0}
    opposite: decel_gentle
