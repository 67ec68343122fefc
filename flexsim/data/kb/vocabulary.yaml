# What the translator knows about words, as data: each word with its sense. Read by
# flexsim/translate/vocabulary.py. A word is written as its lemma; its inflections are read too
# ("enlarge" covers enlarges, enlarged, enlarging; "widen" widens, widened, widening; "big" bigger).
# Patterns of the knowledge-base entries (kb/entries/*.yaml) are more specific and win over these.

# Bare particles ("up", "down") are no direction words: "tighten up", "calm down".
# direction: words that say "more" or "less" of whatever quantity the sentence names. They speak
# only when no entry cue of the parameter does: "enlarge the gap" is a larger gap, "boost the
# speed" a higher speed. A word that is in neither list gives no direction, and a request with no
# direction is not understood (it is never guessed from the nearest knowledge-base text).
direction:
  up:
    - increase
    - raise
    - boost
    - enlarge
    - widen
    - extend
    - lengthen
    - expand
    - grow
    - augment
    - maximise
    - maximize
    - double
    - triple
    - bump up
    - crank up
    - ramp up
    - step up
    - turn up
    - push up
    - more
    - big
    - large
    - great
    - long
    - high
    - further
    - farther
    - wide
    - extra
    - additional
    - generous
  down:
    - decrease
    - reduce
    - lower
    - cut
    - shrink
    - shorten
    - narrow
    - trim
    - lessen
    - diminish
    - minimise
    - minimize
    - halve
    - drop
    - throttle back
    - back off
    - turn down
    - dial down
    - tone down
    - scale back
    - cut back
    - less
    - small
    - short
    - few
    - tight
    - low

# complaint: in a clause that only describes ("the light is broken", "you're too close"), these say
# the situation is a problem the passenger wants remedied: an indirect request. A describing
# clause without one ("the bus ahead is covered in ads", "you drive smoothly") is context for the
# clause that asks, or talk; it never makes an action of its own.
complaint:
  - (too|so|way too|far too|a bit too|a little too|much too) \w+
  - (broken|stuck|faulty|dead|malfunction\w*|glitch\w*|bust(ed)?|frozen|defective|jammed|blinking|flashing)
  - out of order
  - not working
  - (isn't|is not|aren't|are not|doesn't|does not|won't|will not|never) (working|work|chang\w*|turn\w* green|go green|switch\w*|moving|move)
  - (always|permanently|still|constantly|forever|stays?|stuck on|keeps?( on)?( being| showing)?) red
  - (for ages|forever|for ever|for a while now|all day)
  - (crazy|mad|weird|insane|nuts|bonkers)
  - (scary|scared|scaring|frighten\w*|terrif\w*|nervous|anxious|uncomfortable|unsafe|dangerous|sick|carsick|dizzy|queasy|nauseous)
  - (tailgat\w*|speeding|crawling|dawdling|racing|rushing|hesitat\w*)
  - (harsh|abrupt|jerky|rough|violent|aggressive|sudden)\w*
  - (late|in a hurry|in a rush|running behind|short on time)
  - (not in a hurry|not in a rush|no hurry|no rush|plenty of time|loads of time|lots of time|all the time in the world)
  - (barely|hardly) moving
  - (blocked|blocking|in the way|parked|stalled|broken down|double[- ]parked)
  - (kids|children|pedestrians|school ?kids|cyclists) (around|about|everywhere|nearby|crossing|playing)
  - (raining|snowing|icy|slippery|wet|foggy|dark)
  - (cut(ting)? in|cuts in)
  - (close|near) (behind|to)
  - (i|we) (hate|can't stand|don't like|do not like|dislike)
