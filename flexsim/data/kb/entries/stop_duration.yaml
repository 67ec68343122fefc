# Waiting before a bypass: planning / behavior_velocity_planner_node / stop_duration (s, default 2,
# 0 to 60): how long the ego stays stopped behind a static obstacle before it may go around it.
param: stop_duration
strong:
  - '(pause|wait|hold|hold on|waiting time|stop time|dwell\w*)s? ([\w.-]+ ){0,5}(behind|at|before|for) (the |a |an |any |that |this )?(blocking |parked |stopped |stalled |static |stationary |fixed |broken[- ]down |disabled |abandoned |crashed )?(obstacles?|blockages?|blockers?|cones?|cars?|vehicles?|vans?|trucks?|lorr(y|ies)|utes?|roadworks|(blocked|closed) (lanes?|roads?))(?! (in front|ahead)\b)'  # the car in front is followed, not waited for
  - '(sit|sitting|wait\w*|hang\w* about|hang\w* around|stay\w*|stand\w*|idl\w*|linger\w*) behind ([\w-]+ ){0,4}(forever|for ages|so long|too long|that long|this long|as long|for long|all day)'
  - '(sit|sitting|wait\w*|hang\w* about|hang\w* around|stay\w*|idl\w*|linger\w*) (there |here |around |about )?(forever|for ages|so long|too long|all day) behind\b'  # "don't sit there forever behind blocked stuff"
  - (wait|waiting|hold on|holding on|sit tight|stay put|pause|linger|hang on)\w* (a )?(little |bit |lot |few seconds |moment |while |tad |touch ){0,2}(longer|more|less|shorter)\b
  - (stop|stay stopped|wait|remain stopped|halt|stand)\w* (for )?(a )?(longer|shorter|bit longer|little longer|while longer|lot longer|more|less)( time| while| period)?\b
  - (wait|waits|waiting|pause|linger|hesitat|stay stopped|remain stopped|stay stationary|remain stationary|stay still|remain still|sit|sat|hang around|hang back|be patient|patient|hold)\w* ([\w.-]+ ){0,9}(before|until|till|ahead of) (you |we |any |a |the )?((consider|think\w* (of|about)|try|attempt|start|decid|even think about)\w* (to )?|(undertak|commenc|begin|initiat|perform|attempt)\w* (a |an |any |the )?)?(go|going|driv|driving|steer|pass|passing|overtak|bypass|pull|mov|try|trying|attempt|head|squeez|get|getting|slip|edg|nudg)\w*
  - (\d+(\.\d+)?) (seconds?|minutes?|s|secs?) ([\w-]+ ){0,7}(before|until) (you |we )?(go|going|driv|driving|steer|pass|passing|overtak|bypass|pull|mov|try|attempt|head)\w*
  - (go|driv|pass|overtak|steer)\w* (a)?round ([\w-]+ ){0,4}(right away|immediately|at once|straight away|without (waiting|hesitat\w*|delay|stopping))
  # "don't rush to get past it": the wait before the bypass
  - (don't|do not|no need to|never|stop|quit) (rush|hurry)\w* (to |into )?(get(ting)? past|get(ting)? round|get(ting)? around|go(ing)? round|go(ing)? around|pass|passing|overtak\w*|bypass\w*|past|round|around)\b
  # "go around blockages sooner": the wait before the bypass, shorter (or "later": longer)
  - (go|driv|pass|overtak|steer|get)\w* (a)?round ([\w-]+ ){0,3}(sooner|quicker|earlier|faster|later|less quickly)\b
  - (waiting|hesitat\w*|linger\w*) (so|too) long
  - (more|some|extra|a bit of|a little|enough|less|no) time ([\w-]+ ){0,2}(before|until) (you |we )?([\w-]+ )?(overtak|pass|go|driv|bypass|mov|steer|get)\w*
  - (pass|overtak|bypass|go past|get past|go round|go around)\w* ([\w-]+ ){0,4}(right away|immediately|at once|straight away|without (waiting|hesitat\w*|delay|stopping))
  - (stop|stopped|stay stopped|standing|stand|sit|sitting|wait\w*|idl\w*) ([\w-]+ ){0,2}(so|too) long
  - (no need to|don't have to|do not have to|needn't|don't|do not) (wait|sit|stay|hang about|hang around)\w* (that|this) long behind\b
  # "hold on behind them for about 15 sec": the wait, not how long the request holds
  - (wait|hold on|hang on|pause|sit tight)\w* behind (it|them|him|her|the [\w-]+|that [\w-]+) for (about |around |roughly )?\d+(\.\d+)? ?(seconds?|secs?|s|minutes?|mins?)\b
  - (wait|waiting|hold on|hang on|sit tight|stay put|pause|linger|stay stopped|remain stopped|stay|remain)\w* ([\w.-]+ ){0,5}(\d+(\.\d+)? |a few |a couple of |a couple |some |a |an )(more |extra )?(seconds?|secs?|minutes?|mins?|moments?) (longer|more|extra|first|beforehand)\b
  - (give|allow|leave)\w* (it|them|him|her|(the|a|an|that|this|any)( [\w-]+){1,2}|us)? ?(a good |a solid |at least |a full |about |around |another )?(\d+(\.\d+)? ?|a few |a couple of |a couple |some |a |a bit |a little |a touch )?(more |extra )?(seconds?|secs?|s|minutes?|moments?|time) ([\w-]+ ){0,4}(before|until) (you |we )?([\w-]+ ){0,3}(go|going|driv|pass|overtak|bypass|mov|steer|get|try|pull)\w*
  # "give it 1 second behind an obstacle": the seconds given right before what blocks (not "give it
  # four seconds of following time behind the lorry")
  - (give|allow)\w* (it|them) (about |around |roughly |a good |a full |at least )?\d+(\.\d+)? ?(seconds?|secs?|s|minutes?|mins?) (behind|at|for) (the |a |an |any |that |this )?(blocking |parked |stopped |stalled |static |stationary |broken[- ]down |disabled )?(obstacles?|blockages?|cones?|cars?|vehicles?|vans?|trucks?|lorr(y|ies)|utes?|roadworks|(blocked|closed) (lanes?|roads?))\b(?! (in front|ahead)\b)
  # seconds given when stuck behind something: "when stuck behind something just give it a second"
  - (when|whenever|if|once) (we're |we are |you're |you are |we get |you get |we're |getting )?(stuck|blocked|held up|boxed in) behind (something|anything|stuff|it|them|(an?|the|that|any) [\w-]+)\b([\w ,]{0,20}) (give|allow|wait|hold|pause)\w*( it| them)? (\d+(\.\d+)? |a few |a couple of |a )?(seconds?|secs?|moments?|minutes?|mins?)\b
  # seconds, then the way round: "like 1 sec max then go around"
  - (\d+(\.\d+)?|a few|a couple of) ?(seconds?|secs?|s)( max| tops| at most| or so| only)?,? (and )?then (go|drive|pass|overtak|steer|pull|get|swing)\w*( (a)?round| past| by| out)?\b
  # the wait named loosely: "the stop wait thing before a bypass"
  - (stop|stopping|stopped)[- ](wait|waiting|time)\b|\bwait(ing)?( time| thing| period)? before (a |the |any )?(bypass|pass|overtak|going (a)?round)\w*
  # "give the stalled car a bit longer before you start to pass it"
  - (give|allow)\w* (it|them|him|her|(the|that|a|an|any)( [\w-]+){1,3}) (a (good |long |fair |decent )?(bit|little|while|moment|touch|tad)|some time|more time|longer)( longer| more)?( behind [\w-]+( [\w-]+){0,2})? (before|until)\b
  # "hang on behind it a bit longer": waiting behind what stands there
  - (hang on|hold on|wait|waiting|pause)\w* (back )?behind (it|them|him|her) (for )?(a )?(little |bit |lot |while |touch |tad )?(longer|shorter|less)\b
  # stopped behind what blocks the lane, for longer or shorter
  - (stay|remain|keep|sit|wait)\w* (stopped |still |put |waiting )?(behind|at|by) (the |that |this |any |a |an )?(obstacles?|blockages?|cones?|roadworks|barriers?|bins?|skips?|(parked|stopped|stalled|broken[- ]down|blocking) [\w-]+) ([\w-]+ ){0,2}(a )?(bit |little |lot |while |touch |tad )?(longer|shorter|less|more)\b
  # the wait said after the bypass it comes before: "before you drive around something stuck in
  # the road, give it a full minute"
  - '\bbefore (you|we) ([\w-]+ ){0,2}(go|driv|pass|overtak|steer|get|mov|pull|bypass|swing|squeez|nudg)\w*( (a)?round| past| by)?\b[^.?!]{0,60}? , (?=(give|allow|wait|hold|sit|pause|hang)\w*\b)'
topic:
  - (shorter|longer|less|more|quicker|briefer|fewer|long|short) (waits?|waiting|pauses?)( times?)?( (behind|at|for) (it|them|obstacles?|blockages?|the [\w-]+))?\b
  - (wait|waiting|pause) (a (bit|little|moment|while|few)|longer|less|shorter|more|so long|too long|forever|any)
  - (quicker|faster|sooner|slower|later|quick|slow)( [\w-]+)? (to|about|at|in) ((start|begin|get|decide|think about) (to )?)?(go|get|pass|drive|steer|mov)\w* (a)?round
  - (sit|sitting|wait|waiting|stay|staying|hang|hanging)\w* (there )?(too|so|far too|way too) long
  - how long (you|we) (wait|sit|stay|hang)\w*
  - (hardly|barely|not much|no|less|little|any) (any )?waiting
  - wait for (\d+|a|the) (seconds?|minutes?|moment|while|bit)
  - (waiting|wait|obstacle wait|obstacle waiting) time
  - (stop|stopped|standstill) (time|duration)
  - (?<!a )(?<!the )(?<!our )(?<!my )patien(?!ts?\b)\w*|(be|being|more|less|so|very|stay|too) patient\b  # not "a patient in the back"
  - hesitat\w*
  - linger\w*
  - (hang|hanging|sit|sitting|hover|hovering|dawdl)\w* (around|about)
  - (before|until) (going|driving|steering|pulling|moving) (a)?round
  - (the )?wait(ing)?( time)? (behind|before|at|for (the |an? )?(obstacle|blockage|cone|roadworks|parked|stopped|broken))
  - (wait|waiting|pause|pausing|hold on|hang on|sit tight)\w* (for )?(about |around |roughly |like |maybe |say |just |only |no more than |at most |up to )?\d+(\.\d+)? (more |extra |longer )?(seconds?|secs?|minutes?|mins?|s\b)
  # "hold back 20 seconds" behind what is stuck, not behind the car in front (the time gap)
  - hold back (for )?(about |around |roughly |like |maybe |say |just )?\d+(\.\d+)? (more |extra |longer )?(seconds?|secs?|s)\b( extra| more)?(?! ([\w-]+ ){0,4}(in front|ahead)\b)
hints:
  - wait\w*
entries:
  - id: wait_more
    scenario: >-
      Something blocks the lane (a delivery van unloading, a bin lorry) and might move soon: the
      passenger wants the vehicle to wait longer behind it before trying to go around.
    phrasings:
      - Wait a bit longer behind the van before you go around it.
      - Be more patient with the stopped truck before overtaking.
      - Give the delivery driver some time before passing.
    cues:
      - 'longer'
      - 'more'
      - 'patien'
      - 'a while'
      - 'some time'
      # "wait a bit", not "cut the wait a little" (a degree, the verb says the way)
      - '(wait|hold|hold on|hang on|pause|sit|linger|stay|give (it|them|him|her))\w* (for )?a (bit|moment|little)\b'
      - 'a moment'
      - 'extra'
      - 'increase'
      - 'bigger'
      - 'until'
      - 'till'
      - 'few'
    value: {direction: up, vague: 6.0}
    opposite: wait_less
  - id: wait_less
    scenario: >-
      The vehicle stands too long behind an obstacle that will not move: the passenger wants it to
      wait less before it starts the bypass.
    phrasings:
      - Don't wait so long behind the parked car.
      - Go around the obstacle without hesitating.
      - Shorter waiting before passing the stalled bus.
    cues:
      - '(only|just) (wait|pause|stop|sit|hang on)?\w* ?(for )?(a |an )?(moment|second|sec|brief|short|split second|little while)'
      - 'less'
      - 'shorter'
      - 'rush\w*|hurr\w*'  # negated ("don't rush"): the wait, longer
      - '(so|too) long'
      - '(don.t|do not|no need to|never) (hesitate|linger|wait (so|too) long|wait around|wait forever)'
      - 'forever'
      - '!(don''t|do not|no|never) (hang|wait|sit|hover|linger) (around|about)'
      - 'for ages'
      - '!all day|all night|for an age|for an eternity'  # "no need to sit behind the bin lorry all day": a complaint, whatever negation went before
      - '!(don''t|do not|no need to|never|needn''t|need not|(don''t|do not|dont) (really )?(need|have) to) wait\b'  # "you don't need to wait behind it": no need
      - '!no (more )?(wait|waiting)\b'  # "no waiting at all behind the bin lorry"
      - '!(stop|quit|no more|enough) (hanging|waiting|sitting|hovering|lingering|dawdling) (around|about)\b'
      - 'quicker'
      - 'faster'
      - 'earlier'
      - 'hardly any|barely any|not much'
      - 'sooner'
      - 'right away'
      - 'immediately'
      - 'at once'
      - 'without'
      - 'reduce'
      - 'decrease'
      - 'impatien'
      - '!hesitat'
      - 'linger'
      - 'straight away'
      - 'no point'
    value: {direction: down, vague: 0.5}
    opposite: wait_more
