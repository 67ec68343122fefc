# Acceleration: planning / velocity_smoother / normal.max_acc (m/s^2, default 1.0, 0.3 to 3.0).
param: normal.max_acc
upsetting: accel_gentle  # "your acceleration is making me sick: gentler"
strong:
  - '(easy|easier|gentle|gentler|gently|light|lighter|lightly|soft|softer|softly|smoothly|go easy|take it easy|chill( out)?|calm down|relax|less (aggressive|hard|heavy|rough|harsh)|not so (aggressive|hard|heavy|rough|harsh)) on the (accelerator|throttle|gas|gas pedal|pedal)\b'
  - '([\w''-]+ ){0,4}(every time|whenever|each time|when|as soon as|once|as) (the )?(traffic )?lights? (goes|go|turns?|changes?|is) green'
  - '([\w''-]+ ){0,4}(every time|whenever|each time|when|as soon as|once) (we|you|the car) (set off|start\w*|pull away|pull off|move off|get going|take off|launch\w*|get moving|accelerat\w*|speed up|pick up speed)'
  - '([\w''-]+ ){0,3}(after|from|out of|leaving) (stops|a stop|the stop|standstill|a standstill|junctions|the lights)'
  - '(floor|flooring|floored|floors|gun|gunning|stomp|stomping) (it|the (gas|pedal|throttle|accelerator))'
  - (floor it|stomp on it|gun it|put your foot down|floor the (gas|pedal|throttle))\w* ([\w-]+ ){0,3}(when|at|from|off|as|once) (the )?(lights?|green|junction|stop|standstill)
  - (get|getting|pull|pulling|come|coming) (off|away from) the (line|lights?|stop)
  # how it accelerates, said with a manner of speed: "kindly accelerate slowly slowly" is gentler
  # acceleration, not a lower speed
  - '(accelerat\w*|speed\w* up|pick\w* up speed) (a (bit|little|touch|lot) )?(more |less )?(slowly|gently|gradually|smoothly|softly|quickly|briskly|harder|faster|quicker|slower)\b'
  # how one pulls away is the acceleration: "I'd feel better if you pulled away a lot more slowly"
  - ((pull|pulls|pulled|pulling) (away|off)|(get|gets|getting) going(?! (a)?round| past| by)|(set|sets|setting) off|(move|moves|moving) off)( [\w-]+){0,4} (slowly|gently|smoothly|softly|gradually|quickly|quicker|faster|harder|sharply|sharper|briskly|gentler|softer|slower|more slowly|more gently|more smoothly|more softly|more gradually|more sharply|more briskly|less quickly)\b
  # the manner before the moment: "take it easy pulling away", "gentle setting off, please"
  - (take it easy|go easy|easy|easier|gentle|gently|gentler|soft|softer|smooth|smoother|slow|slower|quicker|faster|brisker|sharper) (when |while )?(pulling (away|off)|setting off|moving off|starting off|taking off)\b
  # the moment of setting off said with a gerund: "put your foot down when pulling away"
  - '([\w''-]+ ){0,4}(every time|whenever|each time|when|while|as soon as|once|as) (pulling away|pulling off|setting off|moving off|starting off|taking off|getting going|getting moving)\b'
  - (speed up|speeding up|sped up|speeds up|pick up speed|picking up speed|build\w* up speed|build\w* speed|gather\w* speed|get going|go faster|get up to speed)\w* ([\w-]+ ){0,2}(gradually|gently|smoothly|slowly|softly|progressively|less abruptly|more smoothly|more gently|more gradually|briskly|more briskly|more quickly|more sharply|more firmly|harder|more decisively|punchier|more punchily|little by little|bit by bit|a bit at a time|step by step)
  # how soon the speed is reached: "accelerate up to speed a bit quicker" (the rate, not the speed)
  - accelerat\w* (up )?to (speed|full speed|cruising speed|the speed limit|the limit)\b
  # setting off said with how soon: "get going a bit quicker when the way is clear" (starting, not
  # the speed once going)
  - (get|getting|gets) going( a bit| a little| a lot| much| way| even)? (quicker|faster|more quickly|sooner|snappier|more briskly)\b
  # how hard it speeds up complained of: "don't speed up so suddenly"
  - (speed up|speeding up|sped up|speeds up|pick up speed|picking up speed) (so |too |really |very )?(suddenly|abruptly|sharply|harshly|violently|aggressively|jerkily)
ignore:  # a plan sped up is no car's acceleration: "accelerate the roadmap"
  - \blike an? (slow|gentle|lazy|low)( [\w-]+){1,2}\b  # a simile's slowness: "1.2 m/s2, like a slow rolling boil"
  - accelerat\w* (the|our|this|that|your|their) ([\w-]+ )?(roadmap|project|timeline|process|plan|schedule|delivery|launch|rollout|growth|deal|transition|programme|program|work|strategy|adoption|hiring|pipeline)s?\b
topic:
  - 'off the (line|lights|mark)'
  # the manner said before: "thoda smoothly speed up karo", "go slowly faster"
  - (gradually|gently|smoothly|slowly|softly|progressively) (speed up|speeding up|pick up speed|accelerat\w*|go faster|faster|get going)\b
  - '(^|(the|your|this|that|all this|all that) )speeding up (is|was|feels|seems|makes|gets)\b'  # the gerund as a subject: "speeding up is too aggressive"
  - (the way|how) (you|we|the car|it) (speed|speeds|sped|speeding) up\b  # "the way you speed up": the acceleration
  - how (quickly|fast|hard|sharply|briskly|suddenly) (you |we )?(get going|set off|pull away|take off|move off|start off|start moving|get moving)
  - (rush|race|shoot|tear|zoom|fly|roar|screech|speed)\w* off (from|at|away from) (the )?(lights?|junction|stop|line)
  - 'pull(s|ing)? off'
  - 'zoom(s|ing)? off'
  - '(shot|shoot\w*|tore|tear\w*|zoomed|raced|leapt|leap\w*|lurched|bolted|rocketed|flew) off\b(?! (the|my|your|his|her|our) (road|bridge|edge|lap|seat|dash\w*|table|shelf|knees?|hands?))'
  - accelerat\w*
  # the pedal pressed some way: "squeeze on the gas progressively", "feed in the throttle"
  - (squeeze|press|feed|roll|ease)\w* (on |in |into )?(the )?(gas|throttle|accelerator)\b
  - pick(s|ing)? up speed
  - gather(s|ed|ing)? (up )?speed  # "gather speed a bit quicker": how fast the speed comes
  - gain(s|ing)? speed
  - (get|getting|gets) up to speed
  - take[- ]?offs?
  - taking off
  - pull(s|ing)? away
  - pull[- ]?aways?  # the noun: "keep the pull-aways gentle"
  - (faster|quicker|slower|gentler|softer|brisker|snappier|more|less) pick-?up\b  # "faster pickup is fine by me": the acceleration
  - (launch|launches|starts|starting off|setting off|moving off|pulling off|start off|set off|move off)(?! (my|the|his|her|an?|their|our|your) (panic|alarm|anxiety|migraine|asthma|seizures?|attacks?|fits?|nerves|allergies|allergy)\b)  # not "fast cars set off my panic"
  - (faster|quicker|slower|gentler|softer|brisker|snappier|sharper|harder|smoother|punchier) (starts|take-?offs|getaways|launches)\b  # "faster starts": the take-off, no speed
  - from (a|the) (stop|standstill|light)
  - throttle
  - gas pedal
  - (jerky|jumpy|lurch\w*|jolt\w*) (start|take)
  # setting off said plainly, with how: "please start moving more softly"
  - (start|starts|starting) (moving|to move|driving|to drive|rolling|going)\b(?= (more |a bit |a little |a lot |much )?\w+ly\b)
  # the seat pushed into on setting off: "you push me into the seat every time"
  - (push|pushes|pushing|pushed|press\w*|pin\w*|throw\w*|thrown) ([\w-]+ ){0,2}(into|back into|in) (the|my|our) seats?
  - (rocket|rockets|rocketing|blast|blasting|blasts) (off|away)\b
entries:
  - id: accel_gentle
    scenario: >-
      The passenger finds the vehicle lurches forward when it sets off: it should accelerate more
      gently and pick up speed smoothly.
    phrasings:
      - Accelerate more gently.
      - Softer take-offs please.
      - Pick up speed smoothly, not so abruptly.
      - Ease into the throttle when we start moving.
    cues:
      - 'like (you''re|you are|youre|we''re|we are|there''s|there is) (carrying|holding|transporting|got|an? |a tray|eggs|an egg)\b'  # "brake like you're carrying a tray of eggs": gently
      - '(gradually|gently|smoothly|slowly|softly|progressively) (speed up|speeding up|pick up speed|accelerat\w*|go faster|faster|get going)\b'  # "go slowly faster": the manner said first
      - '!like (a|some) (maniac|lunatic|madman|mad man|boy racer|getaway driver|bat out of hell|racing driver|race ?car driver|rally driver|racer|f1 driver|formula (one|1) driver)'
      - '!yank\w*'
      - '!(shove|push|throw)\w* (me|us) (forward|back)'
      - 'progressive\w*'
      - '(little by little|bit by bit|step by step|a bit at a time)'
      # told not to set off like a rocket: gentler ("don't rocket off from every junction")
      - '(stop|quit|no more|don''t|do not|never) (rocket|blast|bolt|shoot|tear|zoom|race|fly|floor|gun|lurch|jump|leap)\w* (off|away|it|forward)\b'
      - '!(acceleration|accelerating|take-?offs?|starts|launch\w*) ([\w-]+ ){0,3}(harsh|abrupt|hard|sudden|jerky|rough|violent|aggressive)(?!er\b)\w*'  # not "launch harder"
      - '(too|so|that) (hard|abrupt\w*|quick\w*|fast|aggressive\w*|sudden\w*)'
      - 'gentl'
      - 'smooth'
      - 'soft'
      - 'slow'
      - 'less'
      - 'calm'
      - 'eas'
      - 'not so (quick|fast|hard|abrupt)'
      - '!jerk'
      - '!jump'
      - '!lurch'
      - '!jolt'
      - 'gradual'
      - 'comfortabl(?!e (acceleration|deceleration|braking|accel|decel|rate|limit|value|setting)\b)'  # "the comfortable acceleration" names the parameter
      - 'relax'
      - 'careful'
      - 'mild'
      - 'lighter'
      - 'lower'
      - 'reduce'
      - '!abrupt'
      - '!(?<!more )aggressive\w*'  # not "accelerate more aggressively", which asks for it
    value: {direction: down, vague: 0.6}
    opposite: accel_strong
  - id: accel_strong
    scenario: >-
      The passenger wants brisker acceleration, for example to merge into fast traffic or to get
      away from a light quickly.
    phrasings:
      - Accelerate harder.
      - Pick up speed faster when merging.
      - Quicker take-offs, please.
      - Give it more throttle when pulling away.
    cues:
      - '(some|more|a bit of|a little) (life|oomph|pep|zip|vim|punch|go)\b'
      - 'jack ?-?rabbit\w*'  # a sudden start from a standstill (a trucker's word)
      - 'get a (move|wriggle) on'  # the Australian "get a wriggle on": hurry
      - '!like a (tractor|snail|tortoise|turtle|slug|sloth|grandma|granny|hearse|milk float)'
      - 'like (crazy|mad|a (maniac|lunatic|madman|rocket|bat out of hell|racing driver|boy racer))'  # "don't accelerate like crazy": hard (so, negated, gentler)
      - '(some|more|a bit of|a little) (gas|juice|welly)'
      - '(floor|flooring|floored|floors|gun|gunning) it'
      - 'zoom'
      - 'floor it'
      - '(step on|hit) the gas'
      - '(too|so) (slow\w*|gentl\w*|weak\w*|timid\w*|lazy|sluggish\w*)'
      - 'hard'
      - 'sudden\w*'
      - 'harder'
      - 'sharp\w*'  # "pull away more sharply"
      - 'harsh'  # "don't accelerate harshly": negated, the gentle one
      - 'quick'
      - 'fast'
      - 'brisk'
      - '(race|racing|raced|tear|tearing|shoot|shooting|zoom|zooming) off'
      - 'like a (rocket|bullet|cannonball|drag racer|race car|racing car|jet)'  # "why do we launch like a rocket": asked why, the gentle one
      - 'rush'  # "don't rush off from the lights": negated, the gentle one
      - 'more'
      - 'sport'
      - 'punch'
      - 'snapp'
      - 'strong'
      - 'firm'
      - 'power'
      - 'rapid'
      - 'higher'
      - 'increase'
      - 'raise'
      - 'stronger'
      - 'sharper'
      - 'too slow'
      - 'sluggish'
      - 'livel'
    value: {direction: up, vague: 1.8}
    opposite: accel_gentle
