# Preferred lane: planning / mission_planner / lane_prefer (enum NONE, LEFT, RIGHT, KEEP).
# Right-hand traffic words: the fast/passing lane is the left one, the slow lane the right one.
param: lane_prefer
strong:
  # lane changes complained of: "you keep switching lanes every few seconds" asks to keep one
  - (keep|keeps|kept|always|constantly|forever|stop|quit|no more) (switching|changing|swapping|hopping|weaving|jumping) (between )?lanes\b
  # the lane choice given back: "go back to picking lanes freely", "choose the lanes yourself"
  - (go|get|going)\w* back to (choosing|picking|selecting|deciding on) (the |your |its )?(own )?lanes?
  - (choos|pick|select)\w* (the |your |its )?(own )?lanes? (yourself|freely|for yourself|on your own|again|as you (like|want|see fit|please))
  # lane changes complained of: "I get carsick whenever you switch lanes" asks to keep the lane
  - '(carsick|car sick|sick|nauseous|queasy|dizzy|hate it|can''t stand it|don''t like it)\w* ([\w-]+ ){0,3}(when|whenever|every time|each time|if) (you|we) (switch|change|swap|hop|jump)\w* lanes?'
topic:
  # ("hang out in the right lane", "sit in the slow lane", "camp in the left lane": stay there)
  - (stay|keep|kept|remain|stick|stuck(?! ([\w-]+ )?(in|on|within)\b)|driv|drove|cruis|travel|hold|held|continu|hang|sit|chill|camp)\w* ([\w-]+ )?(in|to|on|with|within)( the| this| that| your| our| my| a)? (?!(?:(?:the|this|that|your|our|my|a) )?(?:[\w-]+ )?(?:opposite|oncoming|opposing|other|wrong|contraflow)\b)([\w-]+ )?([\w-]+ )?lane
  - keep (to the )?(left|right)\b
  # "do the rest of this motorway in the left lane": where to spend the way
  - (the rest of|the remainder of|all of|the whole( of)?) (this |the |our )?(motorway|highway|freeway|trip|drive|ride|way|road|journey|route|stretch|leg|dual carriageway) (in|on) the (far )?(left|right)([- ]hand)?([- ]?most)? lane
  - ^\s*(so |then |and |now )?(just )?(please )?(stay|drive|hug|sit|cruise|ride) (left|right)( please| pls| thanks| now| for now)?\s*[.!]*\s*$  # "Stay left.", "so stay right please"
  - (hopping|weaving|switching|changing|swapping|darting|jumping|flitting|bouncing) (between |across |in and out of |from lane to )?lanes?
  - (as )?(close|near)\w* (as possible )?to the (left|right)( side| edge| road| lane| kerb| curb)?
  - as far (left|right) as possible
  - (driv|stay|keep|cruis|go|remain|stick|hug)\w* (on|in|to) the (far |extreme )?(left|right)( side| hand side| edge| one)?\s*[.!]*\s*$
  - ^\s*(the )?(far |extreme )?(left|right)([- ]hand)?( most)? lane\s*[.!]*\s*$  # "Right lane. Stay there.": the lane named alone is an order
  - (keep|hold|stay in|maintain|stick with)\w* (your|this|our|the current|my|the same|current) lane
  # "keep the lane you're in": the lane named by where we are
  - (keep|hold|maintain|stick with)\w* (the|this) lane (you'?re|you are|we'?re|we are) (in|on)\b
  # "keep the right lane, drive max 80": a side's lane kept, said without "to" or "in"
  - (keep|hold|take|ride|cruise|use|follow)\w* (the |a )?(far |extreme )?(left|right)([- ]hand)?([- ]?most)? lane\b
  - (left|right)most
  - (get|move|go|pull|head|shift)\w* (over )?to the (far|extreme) (left|right)\b  # "get over to the far left": its outermost lane
  - far (left|right) lane
  - (fast|slow|passing|outer|inner|inside|outside|overtaking) lane
  - (us(?:e|ing)|prefer|tak|choos|pick)\w* (the |a )?(?!(?:(?:the|a) )?(?:[\w-]+ )?(?:opposite|oncoming|opposing|other|wrong|contraflow)\b)([\w-]+ )?lane
  - weav\w*
  - lane changes
  - (any|whichever|which ever|whatever) lane
  - (chang|switch)\w* lanes? (as|when|whenever|if) (you|it)
  - (stay|stayed|keep|kept|stick|remain)\w* (over )?(on|to) the (left|right)\b(?! (of|at|turn))
  - (free|normal|usual|default|regular|standard|own) (lane choice|lane selection|choice of lanes?)
  # the choice named and handed over: "lane choice is back to you"
  - (the )?(lane (choice|selection|picking)|choice of lanes?)( is| 's)? (back |over )?(up )?to you
hints:
  - lanes?
ignore:  # a lane for a turn is the route's choice (unsupported: a turn)
  - (left|right)[- ]turn(ing)? lanes?
entries:
  - id: lane_left
    scenario: >-
      The passenger wants the vehicle to move to and then cruise in the leftmost lane of a
      multi-lane road, for example because the right lanes are full of slow buses or merging traffic.
    phrasings:
      - Stay in the left lane.
      - Keep to the leftmost lane please.
      - Drive in the fast lane for a while.
      - I'd prefer the left lane on this road.
    cues:
      - '\bleft'
      - 'leftmost'
      - 'fast lane'
      - '(lane|one) where (the )?(cars|traffic|people|everyone|everybody) (go|goes|drive|drives|are going|is going|move|moves) (fast|faster|quick|quicker)'  # the fast lane, described
      - 'passing lane'
      - 'overtaking lane'
      - 'inner lane'
      - 'inside lane'
    value: {set: LEFT}
    subsumes: [lane_keep]  # staying in that lane keeps it: "the rightmost lane, no weaving about"
    opposite: lane_free  # "no longer stick to the left lane": the choice given back
  - id: lane_right
    scenario: >-
      The passenger wants the vehicle to move to and then cruise in the rightmost lane, for example
      to take an exit soon or to let faster traffic pass.
    phrasings:
      - Stay in the right lane.
      - Keep to the rightmost lane please.
      - Use the slow lane from here on.
      - I'd rather be in the right lane.
    cues:
      - '\b(to|into|towards|onto|over to) the right\b'  # "to the right now": a side, not "right now"
      - '(?<!all )\bright\b(?! (now|away|here|there|after|before|behind|ahead|in front|next to|then|back|on it|thing))'
      - 'rightmost'
      - 'slow lane'
      - '(lane|one) where (the )?(cars|traffic|people|everyone|everybody|trucks|lorries) (go|goes|drive|drives|are going|is going|move|moves) (slow|slower|slowly)'  # the slow lane, described
      - 'outer lane'
      - 'outside lane'
    value: {set: RIGHT}
    subsumes: [lane_keep]  # staying in that lane keeps it: "the rightmost lane, no weaving about"
    opposite: lane_free
  - id: lane_keep
    scenario: >-
      The passenger wants no discretionary lane changes: the vehicle should stay in its current
      lane instead of weaving between lanes.
    phrasings:
      - Stay in this lane, no lane changes.
      - Stop weaving between lanes.
      - Keep your current lane.
      - Don't switch lanes anymore.
    cues:
      - 'lane[- ]?keep(ing)?( mode| setting)?( on| enabled| active)?\b'  # "lane keep mode on": the setting by its name
      - '(stay|keep|remain|stick|hold)\w* ((in|to|on|with) )?(whatever|whichever|which ever|the|this) lane (, )?(you''re|you are|we''re|we are|you|we) (in|on)\b'  # not the free choice of "whatever lane"
      - '(keep|stay|remain|stick)\w* (in|to|within) (the |your |this |our )?lane\b(?! (on|to) the)'  # "stay in lane"
      - '(this|current|your|our|same|present|my) lane(?!s)'
      - '!(keep|keeps|kept|always|constantly|forever|stop|quit|no more) (switching|changing|swapping|hopping|weaving|jumping) (between )?lanes'  # complained of, or told to stop
      - '\b(to|at|=|:) keep\b'  # the enum's own word
      - 'no lane changes?'
      - '!weav'  # weaving is complained of, told to stop or not wanted: the lane kept
      - '!(don''t|do not|never|no) (leave|exit|drift out of|change out of|switch out of|move out of) (this|your|the current|our|my|the) lane'
      - '(stop|quit|no|don''t|do not|no more|avoid|without) ([\w-]+ )?(weav\w*|switching|changing|swapping|hopping|jumping|darting|flitting|bouncing|lane changes?|changing lanes|switching lanes)'
      - 'don''t (change|switch)'
      - 'stop (changing|switching)'
      - 'not (change|switch)'
      - 'hold (the|this|your) (lane|one)'
      - '(carsick|car sick|sick|nauseous|queasy|dizzy|hate it|can''t stand it|don''t like it)\w* ([\w-]+ ){0,3}(when|whenever|every time|each time|if) (you|we) (switch|change|swap|hop|jump)'
      - '(pick|choose) (a lane|one) (, )?(and )?(stick|stay|keep)'
      - '(pick|choose) (a|one|1) lane\b(?! (you like|you want|yourself))'  # "pick a lane and stick to it"
      - 'where you are'
      - 'put'
    value: {set: KEEP}
    opposite: lane_free
  - id: lane_free
    scenario: >-
      The passenger lets the vehicle choose its lane freely again: lane changes are allowed
      whenever the planner wants them.
    phrasings:
      - Change lanes whenever you like.
      - Any lane is fine, choose freely.
      - You're free to pick the lane again.
    cues:
      - 'free lane choice'
      - '\bno (more )?lane preference'  # "no lane preference any more"
      - '!(clear|reset|remove|drop|cancel|forget|scrap|lose)\w* (the |my |any |that |this )?(lane (preference|choice|thing)|keep[- ](left|right)( thing| rule| idea)?)'  # "forget the keep-left thing": no preference
      - '^\s*you (choose|pick|decide)\w* (the )?lanes?'
      - '!(don''t|do not|no need to|needn''t|not|never) (have to |need to |got to |gotta )?(stick|keep|stay|remain|hold)\w* (to|in|with|on) (any|a|one|a single|a particular|the same) (particular |specific |single |one )?lane'  # "you don't have to stick to any lane": a release
      - '(normal|usual|default|regular|standard|free|own) (lane choice|lane selection|choice of lanes?|lane picking)'
      - '\b(to|back to|at|=) none\b'  # the enum's own word
      - '(any|whichever|whatever) lane (you like|you want|is best)'
      - '(lane changes?|changing lanes?) (are|is) (fine|ok|okay|allowed|alright|permitted)'
      - 'whenever (you|it''s|it is) ([\w-]+ )?(like|want|wish|please|see fit|need|can|suits?|fits?|makes sense|safe|think (it''s |it is )?best|think is best|feel like)'  # not "whenever something blocks us, ...": a condition
      - '(any|whichever|whatever) lane'
      - '(use|take|pick|choose) (whichever|whatever|any) (one|1)( you| that you)? (like|want|prefer|fancy|wish|please)'  # "use whichever one you like" (of the lanes)
      - 'freely'
      - 'free to'
      - 'as you (like|wish|please|see fit|want|think best)'
      - 'up to you'
      - '(lane (choice|selection|picking)|choice of lanes?)( is| ''s)? (back |over )?(up )?to you'  # handed back
      - 'you choose'
      - '(choos|pick|select)\w* (the |your |its )?(own )?lanes? (yourself|for yourself|by yourself|on your own|alone)'
      - '!(choos|pick|select)\w* (your|its) own lanes?'  # "pick your own lanes again": the choice handed back
      - '(whatever|whichever) (you think |you feel |you reckon )?is best'
      - 'back to (choosing|picking|selecting|deciding on)'
      - 'your choice'
      - 'doesn''t matter'
      - 'free choice'
      - '(choos|pick|select)\w* (the|any|a|whichever|whatever) lane (you|that you) (want|like|prefer|wish)'  # "you can choose the lane you want again"
      - '(no|don''t have a|do not have a|have no|haven''t got a) (particular )?preference (of|for|about|on|over) (the )?lanes?'
      - '!(lane|lanes) (restriction|rule|limit)s?'  # "drop the lane restriction": what is dropped is a rule, no lane
      - '(i )?(don''t|do not) mind (which|what) lane'
    value: {set: NONE}
    opposite: lane_keep
