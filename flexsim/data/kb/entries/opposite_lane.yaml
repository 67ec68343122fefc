# Bypass through the opposite lane: planning / behavior_path_planner / use_opposite_lane (bool, default FALSE).
param: use_opposite_lane
base: opp_allow   # the bare request ("use the oncoming lane"), before negation
strong:  # staying in the lane behind what blocks it is not going round it
  - '(stick|stay|keep|remain)\w* (to |in )(our|my|your|this|the) (own )?(lane|side) (behind|rather than|instead of)\b'
  # "stay in our own lane": every writer so far meant not going round through the other side
  - '(stick|stay|keep|remain)\w* (strictly |firmly |always )?(to |in |within )(our|my|your|the) own lane'
  # "when there is obstacle you stay in our lane and you wait": no way round what blocks
  - (when|if|whenever|once) (there('s| is| are) )?(an? |any |some )?(obstacles?|blockages?|(something|anything)( is|'s)? (in the way|blocking)|(parked|stopped|stalled|broken[- ]down) [\w-]+)( ,)? ([\w-]+ ){0,4}(, )?(you |we )?(stay|keep|remain|stick)\w* (in|to|within) (our|my|your|this|the same) (own )?lane\b
  - (stay|wait|sit|remain)\w* behind (anything|everything|whatever|something|stuff|things) (that'?s |that is |which is )?(stopped|parked|stalled|broken down|blocking)\b
  - (rather|sooner) (wait|stay|sit|stop|hang)\w* ([\w-]+ ){0,4}than ([\w-]+ ){0,3}(other|oncoming|opposite|opposing|wrong) (side|lane)
  # waiting behind it instead of going round: "wait behind blockages instead of swinging out"
  - (wait|stay|sit|stop|remain|hold)\w* (back )?behind ([\w-]+ ){0,3}(rather than|instead of) ([\w-]+ ){0,2}(go|going|swing|swinging|pull|pulling|pass|passing|overtak|driv|us|cross|head|veer|nip|duck|dart)\w*
  # "wait behind the parked van dont cross into the other lane": the wait said with the way round
  # it refused, the refusal is the request
  - (wait|stay|sit|remain|hold)\w* (back )?behind ([\w-]+ ){0,4}(,? )?(and )?(don'?t|dont|do not|never|not) (cross|go|swing|pull|use|drive|pass|cut|move)\w* (into |in |through |onto |over |over into |across )?(the )?(other|oncoming|opposite|opposing|wrong) (lane|side)
  # "don't go round it, wait behind it": waiting behind it, said with no how long, is no way round
  - ^\s*(just |and |then )?(wait|stay|sit|remain|hold)\w* (back )?behind (it|them|him|her)( then| instead)?\s*[.!]*\s*$
  # "just wait behind them instead": instead of going round
  - (wait|stay|sit|remain|hold)\w* (back )?behind (it|them|that|those|these|the [\w-]+|that [\w-]+)( [\w-]+)? instead\b
  # "stay behind the parked van until it moves": no way round it
  - (wait|stay|sit|remain|hold)\w* (back )?behind (the |that |this |any |a )?([\w-]+ )?(parked|stopped|stalled|broken[- ]down|blocking|double[- ]parked|delivery|bin) [\w-]+ (until|till|til) (it|they|he|she|the [\w-]+) ([\w-]+ )?(moves?|goes|leaves?|drives? off|pulls? (away|off|out)|is gone|clears?)\b
  # the oncoming lane named by who uses it: "the lane for oncoming cars"
  - (the |a )?lane (for|of|with) (the )?(oncoming|incoming|opposite|opposing|other|contrary)( direction)?( traffic| cars| vehicles| side)?
  - (the |a )?lane (for|of|with) (the )?(traffic|cars|vehicles) (coming|going|heading|driving) (the other way|the opposite way|towards us|at us)
  # a learner's Gegenfahrbahn, contresens: "use the counter lane to go around that truck"
  - (use|take|into|in|through|via|across|over)\w* (the |a )?(counter|contrary)[- ]?(lane|side)\b
topic:
  - '(our|my|your|this|the right|the correct) (own )?side of the road'
  - '(stay|keep|remain)\w* on (our|my|your|this|the right|the correct) (own )?side\b'
  - (opposite|oncoming|opposing|other|wrong|contraflow)\w*[- ](direction('s|s)? )?(lane|side|carriageway)
  - (lane|side) of (the )?(oncoming|incoming|opposing|other|contrary) (traffic|direction)
  - (into|in|through|across) (the )?(oncoming|opposing) (traffic|cars)
  - (oncoming|incoming) traffic
  - other side of the road
  - (cent(er|re)|middle|dividing|double|yellow|solid) ?(line|lines)
context:
  - (go|driv|get|steer|swing|pull|mov|going|driving|getting|steering)\w* (a)?round (it|the|that|this|them|those)
  - bypass\w*
  - (pass|overtak|overtaking|passing) (the |that |this )?(parked|stopped|broken|stalled|stationary|blocking|delivery|double|obstacle)
  - (pass|overtak|overtaking|passing)\w* (anything|anyone|anybody|any (cars?|vehicles?|one|of them))\b  # "not overtake anything today": no way round anything
ignore:  # "there are kids around": people about, not a way round an obstacle
  - \b(forward to|up to|stop at|wait at|to|at|behind) the (yellow|white|stop) lines?\b  # "pull forward to the yellow line": a place to stop, no crossing
  - (you'?re|you are|we'?re|we are|i think we'?re) (in|on) (the |a )?wrong lane  # a lane to leave, not the oncoming one
  - (kids|children|people|pedestrians|cyclists|walkers|someone|somebody|anyone|anybody|nobody|no one|no-one|students|dogs|animals|folks|everyone|police|cops)('s)? ([\w-]+ ){0,2}around\b
  - around (here|this (area|school|neighbou?rhood|town|city|block|corner|part)|the (school|area|neighbou?rhood|block|town|city))\b
  - around (\d+|noon|midnight|lunch)\b
hints:
  - (parked|stopped|broken[- ]down|stalled|stationary|blocking) (car|truck|van|bus|vehicle|lorry)
  - (cones?|obstacles?|roadworks?|road works|construction|debris|blockage)
  - blocked
  - around
entries:
  - id: opp_allow
    scenario: >-
      A parked truck, cones or another static obstacle blocks the ego lane. The passenger allows
      the vehicle to go around it through the opposite lane when there is a safe gap in oncoming
      traffic, instead of waiting behind it.
    phrasings:
      - You can use the opposite lane to get around the parked truck.
      - Go around the cones through the oncoming lane when it's clear.
      - It's fine to cross the center line to pass that stalled van.
      - Borrow the other side of the road to bypass the obstacle.
    cues:
      - '\btrue\b'
      - '\benabled?\b'
      - '!(bypass\w*|overtak\w*|passing|going round|opposite[- ]lane|oncoming[- ]lane)([\w -]{0,30})?:\s*(enabled|on|true|yes|allowed)\b'  # a setting said as "name: value"
      - 'swerv\w*'
      - '(?<!\bi )(?<!\bhe )(?<!\bshe )(?<!\bthey )(?<!\bso we )\bcan\b(?! (we|you|i|us) not\b)'  # not the speaker's own ability: "... so i can talk to the workman"
      - 'may\b'  # not "maybe"
      - 'allow'
      - 'allowed'
      - 'permit'
      # said as a permission, not as an interjection ("ok i'm back" says nothing of the lane)
      - '\b(fine|ok(ay)?)\b(?= (to|if|by me|with me|for you|now)\b)|\b(is|''s|be|are|''re|seems|sounds) (perfectly |totally |absolutely |quite |completely )?(fine|ok(ay)?)\b'
      - 'go ahead'
      - 'feel free'
      - 'use'
      - 'go around'
      - 'around it'
      - 'borrow'
      - 'cross'
      - 'pass'
      - 'overtake'
      - 'bypass'
      - 'get around'
      - 'swing out'
      - 'it''s safe'
      - 'let''s go'
    value: {set: true}
    opposite: opp_forbid
  - id: opp_forbid
    scenario: >-
      The passenger does not want the vehicle to enter the lane of oncoming traffic: when something
      blocks the lane it should stop behind it and wait.
    phrasings:
      - Never use the opposite lane.
      - Stay on our side of the road, even if we are blocked.
      - Don't cross into oncoming traffic, just wait behind it.
      - No driving in the lane of the other direction.
    cues:
      - '(until|till|til) (it|they|he|she|the [\w-]+) ([\w-]+ )?(moves?|goes|leaves?|drives? off|pulls? (away|off|out)|is gone|clears?)\b'  # waiting it out, no way round
      - '\bfalse\b'
      - 'own lane'
      # "I hate it when you swing out into the other lane, stop doing that": what is hated is not wanted
      - '!(hate|dislike|can''t stand|don''t like|do not like)\w* (it )?(when|whenever|every time|if) (you|we) ([\w-]+ ){0,2}(swing|pull|go|drive|cut|veer|nip|move|head|dart|duck|pop)\w* (out )?(in)?to (the )?(other|oncoming|opposite|opposing|wrong)'
      - '\bdisabled?\b'
      - '!(rather|sooner|prefer to) (wait|stay|sit|stop)\w* ([\w-]+ ){0,4}than\b'  # what is preferred to the way round
      - '!(bypass\w*|overtak\w*|passing|going round|opposite[- ]lane|oncoming[- ]lane)([\w -]{0,30})?:\s*(disabled|off|false|no|forbidden|not allowed)\b'  # a setting said as "name: value"
      - '!(opposite|oncoming)[- ]lane (borrowing|bypass\w*|use|usage|passing|overtaking|avoidance) (off|disabled|false|forbidden|not allowed)\b'  # "opposite lane borrowing off"
      - 'never'
      - '(stay|wait|remain)\w* (behind|on our side|on this side|on your side|in our lane)'
      - '(stay|keep|remain|stick)\w* (in|to|within) (our|my|your|this|the same) (own )?lane'  # not round what blocks
      - '(our|my|your) (own )?side'
      - 'this side'
      - 'no driving'
      - 'forbid'
      - 'not allowed'
      - 'prohibit'
      - 'too dangerous'
      - '!(?<!not )(?<!isn''t )(?<!never )\b(dangerous|unsafe|risky)'  # a danger named is no permission, whatever negation went before
      - 'no (overtaking|passing)'
      - 'keep out'
      - '(out of|off|away from|clear of) (the |that )?(oncoming|opposite|opposing|other|wrong)'
      - '(stick|stay|keep|remain)\w* (to |in )(our|my|your|this|the) (own )?(lane|side) (behind|rather than|instead of)\b'
      - 'avoid\w* (the |using |driving in |going into )?(opposite|oncoming|opposing|other|wrong)'
    value: {set: false}
    opposite: opp_allow
