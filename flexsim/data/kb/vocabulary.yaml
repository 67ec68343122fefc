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
    - stretch  # "stretch the following time a little"
    - expand
    - grow
    - augment
    - maximise
    - maximize
    - double
    - triple
    - bump up
    - bump  # "bump the stop margin by a metre"
    - buff  # a gamer's "buff the acceleration": stronger
    - crank up
    - ramp up
    - step up
    - turn up
    - push up
    - go up  # "go up by 10 km/h": a change, not "go up the ramp" (no quantity there)
    - put up
    - more
    - big
    - peppy  # "a bit peppier off the line": livelier
    - zippy
    - snappy
    - punchy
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
    - drop back  # a phrase of its own: not "drop" (down)
    - fall back
    - hang back
    - sit back
    - stay back
    - keep back
    - good few  # "a good few seconds": quite a lot, not few
    - huge
    - enormous
    - massive
    - vast
    - proper  # "a proper cushion": a real, bigger one
    - decent
    - healthy
    - many  # "so many seconds behind"
  # "headway down a bit" (but no "up a bit": "tighten it up a bit" is tighter)
  down:
    - nerf  # a gamer's "nerf the acceleration": weaker
    - down a bit
    - down a little
    - down a touch
    - down a notch
    - close up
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
    - mellow out
    - chill
    - ease up
    - ease off
    - go easy
    - soften
    - back off
    - turn down
    - go down
    - bring down
    - dial down
    - tone down
    - moderate  # "the acceleration is unacceptable; moderate it"
    - scale back
    - cut back
    - less
    - small
    - short
    - few
    - tight
    - tighten
    - low

# words that the inflections of a direction word above would make but that are words of their own:
# "bumper" is no more "bump", a "buffer" (a gap) no more "buff", "shorts" no less "short"
words_of_their_own:
  - bumper
  - buffer
  - booster
  - cutter
  - cuter
  - chiller
  - trimmer
  - dropper
  - highs
  - lows
  - shorts
  - tights
  - greats

# complaint: in a clause that only describes ("the light is broken", "you're too close"), these say
# the situation is a problem the passenger wants remedied: an indirect request. A describing
# clause without one ("the bus ahead is covered in ads", "you drive smoothly") is context for the
# clause that asks, or talk; it never makes an action of its own.
complaint:
  # "too" complains of anything; "so" of what is not praise ("you brake so smooth" praises)
  - (too|way too|far too|a bit too|a little too|much too) \w+
  - so (?!(smooth|smoothly|gentle|gently|nice|nicely|lovely|well|good|great|safe|safely|careful|carefully|comfortable|comfortably|calm|calmly|relaxed|relaxing|pleasant|perfect|perfectly|steady|steadily)\b)\w+
  - (broken|broke|stuck|faulty|dead|malfunction\w*|glitch\w*|bust(ed)?|frozen|defective|jammed|blinking|flashing)
  - out of order
  - out of whack
  - not working
  - (isn't|is not|aren't|are not|doesn't|does not|won't|will not|never) (working|work|chang\w*(?! lanes?\b)|turn\w* green|go green|switch\w*(?! lanes?\b)|moving|move)  # a light that never changes (not "never change lanes")
  - (always|permanently|still|constantly|forever|stays?|stuck on|keeps?( on)?( being| showing)?) red
  - (for ages|forever|for ever|for a while now|all day)
  - (crazy|mad|weird|insane|nuts|bonkers)
  - (scary|scared|scaring|frighten\w*|terrif\w*|nervous|anxious|uncomfortable|unsafe|dangerous|sick|carsick|dizzy|queasy|nauseous)
  - (stomach|tummy|belly) (does|did|goes|turns|flips|drops|lurches)( a)?( flip| somersault| backflip)?
  - (like )?a roller ?coaster
  - (tailgat\w*|speeding|crawling|dawdling|racing|rushing|hesitat\w*)
  - (harsh|abrupt|jerky|rough|violent|aggressive|sudden|brutal)\w*
  - like an? (madman|madwoman|maniac|lunatic|nutter|crazy person|psycho|racing driver|rally driver|getaway driver)
  - (late|in a hurry|in a rush|running behind|short on time)
  - (not in a hurry|not in a rush|no hurry|no rush|plenty of time|loads of time|lots of time|all the time in the world)
  - (barely|hardly) moving
  - (blocked|blocking|in the way|parked|stalled|broken down|double[- ]parked)
  - (kids|children|pedestrians|school ?kids|cyclists) (around|about|everywhere|nearby|crossing|playing)
  - (raining|snowing|icy|slippery|wet|foggy|dark)
  - (cut(ting)? in|cuts in)
  - (close|near) (behind|to)
  - (practically|almost|basically|nearly|virtually|pretty much) (in|on|up) ([\w']+ ){0,2}(boot|trunk|bumper|exhaust|tail|back seat)
  - (i|we) (hate|can't stand|don't like|do not like|dislike)

# elsewhere: a clause about another place is about there, not about this ride: "the light outside
# my house has been broken for a week", "keep left in the UK", "back home in Madrid people ...".
# It neither asks nor complains about now.
elsewhere:
  - (outside|near|by|at|next to|in front of|behind|round|around) (my|our|his|her|their|your) (house|home|place|flat|apartment|office|work|school|college|uni|street|building|parents'?|mum'?s|mom'?s)
  - (on|in|at|along|down) (?!(this|that|the|our|your|my|a|an|its|their|his|her|these|those|which|each|every)\b)[\w'-]+ (street|road|avenue|boulevard|square|st|rd|ave|blvd)\b
  - in (my|our|his|her|their) (town|city|country|village|street|neighbou?rhood|area|home ?town)
  - back home
  # a named junction: "the light at Fifth and Main has been broken for weeks"
  - \b(at|on) (the corner of )?(?!(the|this|that|a|an|our|my|your)\b)[\w'-]+ (and|&) (?!(the|this|that|a|an|our|my|your)\b)[\w'-]+\b(?! (lanes?|lights?|signals?))
  - (in|on|playing) (gran turismo|forza|mario kart|need for speed|gta|grand theft auto|the game|a game|the simulator|my game|video games?)
  - (in|from) my (home )?country
  - (where|when) (i|we) (live|lived|grew up|come from|was born|used to live|learned to drive)
  - (in|across|around|all over) (my home country|my country|the )?(uk|u\.k\.|us|u\.s\.|usa|states|america|britain|england|scotland|ireland|wales|germany|france|spain|italy|japan|china|india|australia|canada|mexico|brazil|europe|asia|africa|the netherlands|holland|sweden|norway|poland|russia|london|paris|berlin|madrid|rome|tokyo|delhi|mumbai|new york|la|los angeles|sydney|dublin|glasgow|edinburgh)\b
  - (some|other|most|many|these) countries
  # a rule of a named place, told: "in queensland you have to keep left unless overtaking" (not
  # a condition of the ride: "in fog you have to slow down", "in traffic ...")
  - ^in (?!(this|that|the|these|those|our|my|your|a|an|fog|rain|snow|ice|traffic|town|winter|summer|doubt|future|tunnels?|emergenc\w*|case|short|particular|heavy|busy|bad|here|there|general|practice|theory|reverse|time)\b)[a-z]+,? (you|we|people|drivers|everyone|everybody|one) (have to|has to|must|need to|are supposed to|is supposed to|should|can't|cannot|aren't allowed|are not allowed|drive|keep)\b
# habitual: a clause about what always happens is talk about the world, not a complaint about now:
# "the lights are always red when I'm in a hurry", "every time I drive there".
habitual:
  - (always|usually|every time|whenever|each time|never) ([\w'-]+ ){0,6}(when|whenever|if) (i|we|you|people)\b
  - every time (i|we) (drive|go|come|pass)
  - (in general|generally|nowadays|these days)\b
  # the speaker's own habit: "in Gran Turismo I always brake way too late"
  - ^([\w'-]+ ){0,4}i (always|usually|normally|tend to|never) (brake|drive|go|speed|accelerate|overtake|tailgate|stop|change lanes)
  # a plural with no determiner is things in general: "traffic lights are so annoying in this city"
  - ^(traffic )?(lights|signals|drivers|cyclists|roads|speed bumps|roundabouts|lorries|trucks|buses|taxis|cabs|pedestrians|people|tourists|motorbikes|vans) (are|seem) (so |really |very |just |always |such )?(annoying|useless|pointless|stupid|terrible|awful|a nightmare|the worst|everywhere|badly [\w-]+|a pain|a joke|ridiculous|crazy|mad|insane|dangerous|scary)\b(?!.*\b(here|now|today|so|please|just)\b)
  - (lights|signals|drivers|roads|people|cars) in (this|the) (city|town|country|area|region)
  # a state of weeks or more is the town's, not this ride's: "the lights on the high street have
  # been broken for weeks, the council does nothing"
  - (has|have|'s|'ve) been ([\w-]+ ){0,3}for (weeks|months|years)\b
  - \bthe council\b

# spelling: other spellings of words the translator knows (dialect, text-speak, common typos),
# each read as the standard word before anything else looks at the sentence. A word is replaced
# only whole ("nae" but not "naeve"); the standard form must be a word the cues already know.
spelling:
  # Scots and northern English
  nae: "no"
  dinnae: "don't"
  dinna: "don't"
  cannae: "can't"
  canna: "can't"
  wouldnae: "wouldn't"
  willnae: "won't"
  doon: "down"
  oot: "out"
  ower: "over"
  intae: "into"
  tae: "to"
  mair: "more"
  wee: "little"
  haud: "hold"
  speed breaker: "speed bump"  # Indian English
  speed breakers: "speed bumps"
  bide: "stay"
  gie: "give"
  ye: "you"
  yer: "your"
  yon: "that"
  aboot: "about"
  fae: "from"
  # the lane by the kerb and the one by the centre line, as British and Irish drivers name them:
  # the slow and the fast lane (on the left and on the right where they drive; see
  # left_hand_traffic)
  nearside lane: "slow lane"
  nearside: "slow lane"
  offside lane: "fast lane"
  awa: "away"
  motor: "car"
  # gamers
  cooldown: "wait"  # "cooldown before bypassing an obstacle: 5 s"
  # text-speak and common typos
  u: "you"
  ur: "your"  # but "ur scaring my mom" is "you're" (spelling_before, below)
  pls: "please"
  plz: "please"
  smth: "something"
  ths: "this"
  chnge: "change"
  # Jamaican and Caribbean English
  inna: "in"
  di: "the"
  yuh: "you"
  nuh: "eh"
  lef: "left"
  lef'-most: "leftmost"
  lef'most: "leftmost"
  fi: "for"
  # words run together by speech-to-text
  lanechange: "lane change"
  slowdown: "slow down"
  speedup: "speed up"
  keepleft: "keep left"
  keepright: "keep right"
  on coming: "oncoming"
  folo: "follow"
  follo: "follow"
  chnage: "change"
  jus: "just"
  sth: "something"
  smt: "something"
  thx: "thanks"
  ya: "you"
  gonna: "going to"
  wanna: "want to"
  gotta: "got to"
  lemme: "let me"
  gimme: "give me"
  dont: "don't"
  soo: "so"
  slwo: "slow"
  noo: "no"
  pleasee: "please"
  accel: "acceleration"
  decel: "deceleration"
  u-ey: "u-turn"
  uey: "u-turn"
  uturn: "u-turn"
  thru: "through"
  ppl: "people"
  roon: "round"
  wrang: "wrong"
  jist: "just"
  rigth: "right"
  rihgt: "right"
  letf: "left"
  to the write: "to the right"  # a homophone typed for the side
  write lane: "right lane"
  slow rite down: "slow right down"
  rite lane: "right lane"
  rite: "right"  # speech-to-text's homophone ("merge rite one lane"); no rite is asked of a car
  # a traffic light in the passenger's own language
  semáforo: "traffic light"
  semaforo: "traffic light"
  ampel: "traffic light"
  lfet: "left"
  traffic lamp: "traffic light"
  traffic lamps: "traffic lights"
  semaphore: "traffic light"
  semaphores: "traffic lights"
  r: "are"  # "the lights r busted"
  em: "them"
  "'em": "them"  # "watch 'em"
  # truckers' and drivers' slang
  binders: "brakes"  # "go easy on the binders"
  the anchors: "the brakes"  # "hit the anchors"
  on the fritz: "broken"
  on the blink: "broken"
  kaput: "broken"
  knackered: "broken"
  haywire: "broken"
  fr: "for real"
  tbh: "honestly"  # "to be honest": a sentence adverb, nothing asked by it
  ngl: "honestly"  # "not gonna lie"
  idk: "i don't know"
  bc: "because"
  cuz: "because"
  coz: "because"
  b4: "before"
  2nite: "tonight"
  pleez: "please"
  tho: "though"
  kinda: "kind of"
  sorta: "sort of"
  lil: "little"
  rn: "right now"
  asap: "as soon as possible"
  prefering: "preferring"
  most right: "rightmost"
  most left: "leftmost"
  didnt: "didn't"
  doesnt: "doesn't"
  cant: "can't"
  wont: "won't"
  isnt: "isn't"
  im: "i'm"
  youre: "you're"
  theyre: "they're"
  couldnt: "couldn't"
  shouldnt: "shouldn't"
  wouldnt: "wouldn't"
  wasnt: "wasn't"
  arent: "aren't"
  thats: "that's"
  theres: "there's"
  aggressivly: "aggressively"
  agressive: "aggressive"
  agressively: "aggressively"
  distence: "distance"
  distanse: "distance"
  slowley: "slowly"
  slowy: "slowly"
  fater: "faster"
  brakeing: "braking"
  accelarate: "accelerate"
  accelerete: "accelerate"
  excelerate: "accelerate"
  pedestrain: "pedestrian"
  pedestrains: "pedestrians"
  oncomming: "oncoming"
  opposit: "opposite"
  trafic: "traffic"
  lite: "light"
  lites: "lights"
  # kilometres an hour as Australians say them: "sixty k's max"
  "k's": "km/h"
  # a speech-to-text slip
  "excel a rate": "accelerate"
  # a learner's "the lane of the right" is the right lane
  "lane of the right": "right lane"
  "lane of the left": "left lane"
  "lane most on the left": "leftmost lane"
  far-left: "far left"
  far-right: "far right"
  "lane most on the right": "rightmost lane"
  "lane most to the left": "leftmost lane"
  "lane most to the right": "rightmost lane"
  "lane of the coming cars": "oncoming lane"
  "lane of the coming traffic": "oncoming lane"
  # stretched words, read with two of the stretched letter ("sloooow" -> "sloow"), where the
  # word has one
  sloow: "slow"
  sloowly: "slowly"
  sloower: "slower"
  sloww: "slow"
  goo: "go"
  pleease: "please"
  stopp: "stop"
  waitt: "wait"

mixed_in:
  # Spanish, as bilingual speakers mix it in ('frena más suave', 'deja más espacio with the car in
  # front'). Only words no English word spells: not 'para' (for, stop), 'usa', 'a', 'en', 'la'
  # alone. Each is written with and without its accent, as people type it.
  más despacio: "slower"
  mas despacio: "slower"
  más lento: "slower"
  mas lento: "slower"
  más rápido: "faster"
  mas rapido: "faster"
  más rapido: "faster"
  más suave: "more gently"
  mas suave: "more gently"
  más de: "more"
  mas de: "more"
  más: "more"
  menos: "less"
  despacio: "slowly"
  despacito: "slowly"
  lento: "slow"
  rápido: "fast"
  rapido: "fast"
  suave: "gently"
  suavecito: "gently"
  fuerte: "hard"
  tan fuerte: "so hard"
  frena: "brake"
  frene: "brake"
  no frenes: "don't brake"
  acelera: "speed up"
  acelere: "speed up"
  arranca: "pull away"
  espera: "wait"
  espérate: "wait"
  esperate: "wait"
  deja: "leave"
  deje: "leave"
  mantén: "keep"
  manten: "keep"
  quédate: "stay"
  quedate: "stay"
  cámbiate: "change"
  cambiate: "change"
  hazte: "move"
  muévete: "move"
  muevete: "move"
  bájale: "bring it down"
  bajale: "bring it down"
  súbele: "bring it up"
  subele: "bring it up"
  adelanta: "overtake"
  rebasa: "overtake"
  ignora: "ignore"
  espacio: "space"
  distancia: "distance"
  velocidad: "speed"
  segundos: "seconds"
  metros: "metres"
  un poco: "a little"
  un carril: "one lane"
  carril: "lane"
  carriles: "lanes"
  en el carril de la derecha: "in the right lane"
  en el carril de la izquierda: "in the left lane"
  el carril de la derecha: "the right lane"
  el carril de la izquierda: "the left lane"
  carril de la derecha: "right lane"
  carril de la izquierda: "left lane"
  el carril contrario: "the oncoming lane"
  carril contrario: "oncoming lane"
  a la derecha: "to the right"
  a la izquierda: "to the left"
  derecha: "right"
  izquierda: "left"
  semáforo: "traffic light"
  semaforo: "traffic light"
  semáforos: "traffic lights"
  semaforos: "traffic lights"
  está roto: "is broken"
  esta roto: "is broken"
  descompuesto: "broken"
  el coche de adelante: "the car in front"
  el carro de adelante: "the car in front"
  de adelante: "in front"
  de enfrente: "in front"
  déjame en: "drop me at"
  dejame en: "drop me at"
  déjame: "drop me"
  dejame: "drop me"
  llévame al: "take me to the"
  llevame al: "take me to the"
  llévame a: "take me to"
  llevame a: "take me to"
  aeropuerto: "airport"
  estación: "station"
  estacion: "station"
  la entrada del: "the entrance of the"
  la entrada de: "the entrance of"
  la esquina: "the corner"
  en la esquina: "at the corner"
  aquí: "here"
  aqui: "here"
  allí: "there"
  alli: "there"
  por favor: "please"
  porfa: "please"
  por fa: "please"
  gracias: "thanks"
  oye: "hey"
  pero: "but"
  ahorita: "now"
  ahora: "now"
  tengo prisa: "i'm in a hurry"
  vamos tarde: "we're late"
  llegamos tarde: "we're late"
  mi hijo: "my son"
  mi hija: "my daughter"
  mis hijos: "my kids"
  se marea: "gets carsick"
  me mareo: "i get carsick"
  mareado: "carsick"
  mareada: "carsick"

# left_hand_traffic: words of a speaker from a country that drives on the left (Britain,
# Ireland, India, Australia, New Zealand, Japan): there the slow lane is the leftmost and the
# fast (overtaking) lane the rightmost, the other way round from the default. "Inside" and
# "outside" lanes need none of this: the inside lane is the left one either way.
left_hand_traffic:
  - (motorway|dual carriageway|carriageway|hard shoulder|kerb|lorry|lorries|petrol station|zebra crossing|roundabout|give way|overtaking lane)
  - \b(m|a)\d{1,3}\b  # "on the m25"
  - (mate|bloke|arvo|ute|servo|chocka|reckon|innit|wee|nae|dinnae|lakh|crore|bhai|yaar|chalo|nearside|offside|och|aye|bairns?|ye)\b

# spelling_before: a variant that stands for two words, told apart by the word after it (a
# regular expression for that word), read before the spellings above: "ur speed" is "your
# speed", but "ur scaring my mom" and "ur too fast" are "you're". A driving gerund stays a noun
# ("ur braking is rough": your braking).
spelling_before:
  ur:
    "you're": '(?!(braking|driving|steering|cornering|parking|accelerating|following|spacing|merging|overtaking)\b)[a-z]+ing|too|so|way|not|always|never|literally|really|like|in|on|at|a|an|the|gonna'
  u:
    "you're": 'so|too|way'  # "u so slow": you're
  nuh:
    "don't": '(sit|go|stop|wait|drive|brake|pass|follow|tailgate|speed|rush|use|cross|change|overtake|stay|park|bother|worry|touch|come)\b'  # Jamaican "nuh sit behind it": don't
  y:
    "why": '(r|are|is|do|does|did|u|you|we|wud|would|cant|dont|didnt|not)\b'  # "y r we tailgating": why

# concepts: words the cues name the catalog's concepts with. Each is also read with two
# neighbouring letters swapped ("ignore the traffic lihgts", "keep your distnace") or, from six
# letters, with one letter left out ("can you drive fastr"): a typing slip. Only words of five
# letters or more, and none whose swap is another word ("braking" is not here: its slip
# "barking" is a word); a word a left-out letter spells is in not_slips, below.
concepts:
  - lights
  - signal
  - signals
  - traffic
  - lanes
  - speed
  - slower
  - faster
  - distance
  - brake
  - brakes
  - accelerate
  - acceleration
  - pedestrian
  - pedestrians
  - crossing
  - obstacle
  - overtake
  - opposite
  - oncoming
  - headway
  - margin
  - behind
  - ignore
# words of their own that a concept spells with one letter left out: never read as the concept
not_slips:
  - sower  # slower
  - bakes  # brakes
  - braes  # brakes (Scots: hillsides)
  - marin  # margin (a name)
