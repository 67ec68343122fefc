"""The clauses of a request: where a text splits into pieces, and which a correction takes back.

What is read here is the shape of a sentence, not what it asks for: the breaks between clauses
(punctuation, "and then", a request run on after a statement with no comma, a new turn of a phone
call), the clause a correction ("no wait, I meant the right one") takes back, and whether a clause
states (a subject before its verb) or leads with a filler. The offline translator
(:mod:`flexsim.translate.offline`) gives each piece its family and reads its way.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

from flexsim.translate import speech_act
from flexsim.translate import values as V

SPLIT = re.compile(
    r"\s*(?:;|[.!?]['\"\u2019\u201d]\s+|\.\s+|!\s*|\?\s+|:\s+(?!(?:disabled|enabled|off|on|true|false|yes|no|none|left|right|keep|allowed|forbidden)\s*[.!]*$)|\s+with (?:an?|1) (?=(?:minimum |maximum |min |max )?(?:gap|distance|margin|headway|time gap|buffer) of\b)|\s+with (?:an?|1) (?=[\d.]+[- ]?(?:seconds?|secs?|s)\b[- ]?(?:time )?(?:gap|headway)\b)|\s+with (?:an?|1) (?=(?:speed |top speed |max(?:imum)? speed )?(?:limit|cap|maximum) of\b)|\s+while (?=\w+ing\b)|\s[-\u2013\u2014]+\s|\u2014|(?<!between us)(?<!between me)(?<!between it)(?<!between you)(?<!between them),?\s+\b(?:and then|and also|and(?! (?:\w+ly|hard|late|early|fast|slow|soft|harsh|rough|sudden|quick|jerky|abrupt|close|smooth|gentle) (?:is|are|was|were|feels?|seems?)\b)|then|but|(?<!do you )(?<!did you )(?<!does it )(?<!are you )(?<!does the car )(?<!do we )(?<!is it )also|plus|as well as|after that|afterwards)\b\s*|,\s+|\s+(?=now that\b)"
    # "go round it via the oncoming lane after waiting 5 seconds": the wait is a request of its own
    r"|\s+(?=after (?:waiting|you'?ve waited|you wait|having waited|pausing) (?:for )?(?:\d|a |an |half))"
    # "my little brother is crying because you brake too hard": the reason is about the car
    r"|\s+(?=(?:because|cos|'cause|coz) (?:you|u)\b)"
    # "the app says speed cameras ahead so keep it under 30 mph": "so" and a verb of asking
    # opens the request the words before give the reason for
    # (not "so slow", a degree: "this lane is so slow")
    r"|\s+so (?=(?:keep|stay|slow down|go|drive|brake|use|stick|leave|wait|change|move|get|"
    r"ignore|don't|do not|please|just|stop|take|hold|make|let|give|pull|hang|drop|ease)\b)"
    r")"
)


# A clause that describes ("that bus is slow", "I'm not in a hurry") rather than asks: it gives its
# words to the clause that asks, and only makes an action of its own when nothing else asks.
_DESCRIPTIVE = re.compile(
    # (not a request announced: "i'm saying please drive slower", "i'm asking you to ...")
    r"^((i'?m|i am)(?! (saying|asking|telling|begging|requesting)\b)|we'?re|we are|you'?re|you are|"
    r"you were|your|he'?s|she'?s|(this|that) (one|1|\w+)'s|"
    r"(the|this|that|these|those) ([\w-]+ ){0,2}(one|1|lane|light|road|street|car|gap|left|right)'s|(this|that) (is|was)|"
    # "we've been stuck in the left lane for twenty minutes": a state up to now
    r"(i|we|you|they)('ve| have) been|"
    r"i (really )?(like|love|enjoy|hate)|it'?s(?! (not )?(fine|ok|okay|alright|safe|allowed|good|dangerous|too dangerous|legal|illegal) to)|"
    r"it (keeps|is|was|has|seems|looks|feels|brakes|stops)|they'?re|that'?s|"
    r"(that|this|the|these|those) \w+( \w+){0,2} (is|are|was|were|has|have|keeps?|seems?|looks?|gets?|got|"
    r"feels?|felt|hates?)\b|there'?s|there (is|are)|"
    # a figure told: "braking distance at 100 km/h is about 40 metres"
    r"(braking|stopping|following|reaction|thinking) (distances?|times?)\b[^,]{0,30} (is|are|was|were)\b|"
    # ("as" of a reason, not the condition "as soon as the lights are green, pull away gently")
    r"people|someone|somebody|i think|my|he|she|they|because|since|as(?! soon as| long as)|now that|"
    # the speaker's own doing to come: "i'll believe it when i see it" (a request is a wish:
    # "i'll need you to slow down")
    r"i'?ll|i will|i shall|"
    r"[\w-]+( light)? (means|meant|stands for)|"  # "red means stop": a definition
    # "35 km/h is pathetic": a value judged
    r"\d+(\.\d+)? ?(km/h|kmh|kph|mph|m/s|metres?|meters?|m|feet|ft|yards?|seconds?|secs?|s) "
    r"(still |just |really )?(is|was|feels|seems|looks|sounds)|"
    # "kick-off is in ten minutes", "boarding starts at nine": a time told
    r"[\w-]+ (is|starts|leaves|boards|opens|closes|ends) (in|at) )\b"
)


# a clause of one word that asks nothing: an adverb or an interjection ("honestly, ...")
INTERJECTION = re.compile(
    r"^\s*(\w+ly|anyway|well|so|yeah|yes|no|man|dude|wow|oh|right|ok|okay|sure|thanks|cheers|please|"
    r"hey|hmm|um|uh|look|listen|mate|buddy|sir|madam|gross|yuck|ew+|eh|aye|lovely|nice|cool|weird|"
    r"typical|classic|unbelievable|amazing|ridiculous|crazy|awful|terrible|brilliant|great|lol|haha|"
    # a pause asked of the one on the phone: "hang on mate, we're doing 70 ..."
    r"(hang|hold) on( a (sec\w*|minute|moment|tick))?( [a-z]+)?|one sec\w*( [a-z]+)?|"
    r"just a (sec\w*|minute|moment|tick)( [a-z]+)?|bear with me|"
    # a hedge on a figure: "..., give or take"
    r"give or take( a bit| a few| a little)?|more or less|roughly|approximately)"
    r"[\s.!?,]*$"
)


CONDITION = re.compile(
    r"^(when|whenever|while|if|once|after|before|as soon as|each time|every time|in case)\b"
)


# the car named as the one spoken to ("car, slow down", "hey car, ...")
CAR_ADDRESSED = re.compile(r"((hey|ok|okay) )?car\b")


# a turn of a call said in the same sentence: the car named, or an apology back to the caller
_TURN = re.compile(r"(?:,| -|,? --) (?=(?:(?:hey|ok|okay) )?car, |sorry, )")


def turns(body: str, start: int, end: int) -> list[tuple[int, int]]:
    """The spans of ``body[start:end]`` split where a new turn opens (see ``_TURN``), after words
    said to someone (not after a "please" alone: "please, car, ...")."""
    cuts = [start]
    for m in _TURN.finditer(body, start, end):
        if len(body[cuts[-1] : m.start()].split()) >= 3:
            cuts.append(m.end())
    cuts.append(end)
    return [(a, b) for a, b in itertools.pairwise(cuts) if b > a]


@dataclass
class Clause:
    text: str
    start: int
    family: str | None = None
    score: float = 0.0
    matched: tuple[str, ...] = ()
    core: str = ""  # the clause that made the family; its numbers win over the context's
    # the request, when everything merged into it only describes: its words alone say which way
    # ("keep to the right lane, the one on the left scares me"); "" when all the words count
    own: str = ""
    corrects: bool = (
        False  # a correction merged with what it takes back: only its own words say the way
    )


# a clause that opens with a verb of driving is an order of its own ("..., and go slower around
# here"), even when its concept is named only weakly; not a verb that only implies a concept
# ("ease off" after a clause about braking is about the braking)
IMPERATIVE = re.compile(
    r"(go|drive|slow|speed|keep|stay|get|move|pull|merge|leave|give|hold|wait|brake|accelerate|"
    r"pass|follow)\b"
)


def statement(text: str) -> bool:
    """The clause states (a subject before its verb, "that bus is slow"); it does not ask."""
    return bool(_DESCRIPTIVE.match(text) or speech_act.describes(text))


def unlead(text: str) -> str:
    return LEAD_FILLER.sub("", text.strip(" ,"))


LEAD_FILLER = re.compile(
    r"^((please|pls|kindly|just|now|ok|okay|so|and|then|also|can you|could you|would you|will you|"
    r"i want you to|i'd like you to)[\s,]+)+"
)


# a correction: "no wait, I meant the right one", "scratch that, make it 40"; "no the right lane"
# corrects as a lead and run on alike (one fragment for both)
_NO_THE_SIDE = r"no(?= the (left|right|other|middle|fast|slow|inside|outside)\b)"


_CORRECTION_ONLY = re.compile(
    # (a lone "actually" too: "maybe speed up, no, actually, keep the speed as it is")
    r"^((no ,? ?)?(wait|hang on|sorry|oops|i beg your pardon|pardon me|pardon|(i am|i'm|i'?m so|i am so|i am very) sorry|"
    r"my (mistake|bad|apologies)|excuse me)( ,? ?no)?|actually ,? ?no|"
    r"no ,? ?actually|no no|nope|no|actually)[.!]*$"
)


_CORRECTION_LEAD = re.compile(
    # "make it 30" corrects a value; "make it quicker" asks about what "it" is
    r"^((no|oh|sorry|actually|wait|oops) ,? ?)*(i meant|i mean|"
    r"(make|call) (that|it)(?! off\b)(?! (a (bit|little|touch|lot|tad) |much |way )?(\w+er|more|less)\b)"
    r"(?! (move|happen|work|count|quick|snappy|stick)\b)|"
    r"(forget that|never mind that|scratch that)(?!( [\w-]+)? (lanes?|merge|overtak\w*|request|idea|plan|thing|change|switch)\b)|"
    rf"forget it|correction|no wait|no actually|actually no|{_NO_THE_SIDE})\b( ,)? ?"
)


# "I mean" that insists on what was said rather than correcting it
_EMPHASIS = re.compile(
    r"^(and )?i mean( it)?( ,)? ?(it|that|this|the whole way|all the way|always|everywhere|the entire|"
    r"seriously|really|every|business)\b"
)
_TAKEN_BACK_ALONE = re.compile(
    r"^((no|oh|uh|um|sorry|actually) ,? ?)*(scratch|forget|strike|never ?mind|cancel|ignore) (that|it)"
    r"[.!]*$"
)


_TAKEN_BACK_LEAD = re.compile(
    r"^\s*(forget|ignore|never ?mind|scratch|disregard|cancel) (what|everything|all) (i|we) "
    r"(said|told you|asked( for)?|mentioned)( (earlier|before|just now|back there))?"
    r"( (about|regarding|on|re))?\s*"
)


# "forget the lane change to the left, go right instead": the piece before is taken back
_CANCELLED = re.compile(
    r"^((no|oh|ok|okay|actually) ,? ?)*(forget|never ?mind|scrap|scratch|cancel|drop|ditch|skip)\b"
)


_SIDE_WORD = re.compile(
    r"^\s*((the|that) )?((far|extreme|very) )?(right|left)\b"
)  # "..., no sorry, the far right one"


_NOT_TO_ME = re.compile(
    r"^\s*(not (you|u)|i (wasn'?t|was not) talking to you|(i'?m )?talking to \w+)\b"
)


_INSTEAD = re.compile(r"\s*,?\s*\binstead\b[.!]*$")


# the reason an apology gives, not a correction: "..., sorry, first week with the baby"
_FIRST_TIME = re.compile(
    r"^((it'?s|this is) )?(my |our |his |her |the baby's |only (my |our )?)?(first|second|1st|2nd) "
    r"(week|day|days|time|month|ride|trip|drive|go|night)\b"
)


# what opens a statement, not a replacement ("I'm nervous", "there's a kid" after "sorry, ...")
_TELLING = re.compile(
    r"(i|i'm|im|i've|we|we're|he|he's|she|she's|it|it's|its|there|there's|theres|they|they're|"
    r"that|that's|thats|this|you're|my|our)\b"
)


# a sentence said without punctuation ("there's a kid near the road slow down"): a request that
# follows a complete statement starts a clause of its own
_RUN_ON = re.compile(
    r"(?<=[a-z]) (?=(slow (right |it |it right |way )?down|speed up|go slower|go faster|drive slower|drive faster|"
    r"keep (left|right|back|your distance)|back off|ease off|ease up|hurry up|pull over|"
    r"stay (left|right|back|in (this|the|your) lane)|change lanes|move over|get over|"
    r"(just )?ignore (the|that|this|them|it|those)|go (round|around) (it|the|that|them)|"
    r"(can|could|would|will) (you|we) |(don'?t|do not|never) (go|drive) (any )?(faster|quicker|slower|over|above|"
    r"under|below|more)\b)\b)"
)


# a correction said straight on: "go left no wait right", "keep left sorry i mean right"
_RUN_ON_CORRECTION = re.compile(
    r"(?<=[a-z]) (?=(no wait|wait no|sorry i mean|sorry i meant|i mean|i meant|actually no|"
    rf"no actually|no sorry|{_NO_THE_SIDE})\b)|"
    # a reason run on after "please": "no more lane changes please my mum gets sick"
    r"(?<=\bplease) (?=(my|i'm|im|i|we're|we|it's|its|there's|theres|the|they|he|she|our|this|"
    r"that|you're|you are)\b)"
)


# a reason run on after a request, a new subject with its verb: "accelerate gentler my mom is
# in the back", "honk at that guy hes on his phone"
_RUN_ON_REASON = re.compile(
    # (not a relative clause after its noun: "stay in the lane we're in")
    r"(?<=[a-z])(?<!\blane)(?<!\blanes)(?<!\bone) (?=((my|our|his|her|their) [\w-]+( [\w-]+)? (is|are|was|were|gets?|got|has|have|"
    r"keeps?|feels?|hates?|can'?t|cannot|needs?|wants?)|i'?m|im|we'?re|he'?s|hes|she'?s|shes|"
    # ("keep its distance": the possessive, no "it's")
    r"it's|its(?! (distance|gap|space|room|speed|pace|lane|brakes?|braking|place|time|own|way)\b)|"
    r"they'?re|theyre|there'?s|theres|the ([\w-]+ ){1,3}(is|are|was|were)|"
    r"(he|she|it|they|we|i) (is|are|was|were|has|have|had|keeps?|gets?|just|always)|"
    # the car told what it is doing: "slow down you're scaring my mom"
    r"(you'?re|you are) ([a-z]+ing|too|so|way))\b)|"
    # the car addressed again starts an order of its own: "ill call you back car go back to ..."
    r"(?<=[a-z]) (?=((hey|ok|okay) )?car,? (please )?(go|slow|speed|keep|stay|take|stop|ignore|obey|"
    r"follow|drive|brake|accelerate|change|move|merge|pull|wait|use|leave|give|get|let|make|hold|"
    r"ease|start|listen)\b)"
)


# a request run on after a statement, opened by a verb that is no adjective: "the lights are
# working again start paying attention to them"
_RUN_ON_ASK = re.compile(
    r"(?<=[a-z]) (?=(start|stop|keep|stay|ignore|obey|follow|listen|pay|use|leave|give|wait|drive|"
    r"brake|accelerate|pull|move|merge|change|switch|let|make|hold|ease|pass|overtake|respect|"
    r"go back|get back|go round|go around)\b)"
)


# words after which a subject or a verb belongs to what comes before: "in its lane", "the stop"
_RUN_ON_BOUND = re.compile(
    r"\b(the|a|an|my|your|our|his|her|their|its|this|that|to|at|in|on|of|for|by|with|from|into|if|"
    r"when|whenever|because|since|unless|until|as|while|where|which|who|what|and|or|but|so|than|"
    r"think|know|guess|hope|mean|sure|say|said|says|anything|something|everything|nothing|anyone|"
    r"someone|everyone|whatever)$"
)


# an order opens with its verb, not with a noun phrase or a subject ("the traffic light outside
# my house has been broken")
_NOT_AN_ORDER = re.compile(
    r"^((um|uh|so|okay|ok|well|oh|and) )*(the|a|an|this|that|these|those|my|our|your|his|her|"
    r"their|its|some|every|each|there|it|he|she|they|we|i|"
    r"you(?! (can|may|could|should|must|need to|have to|are allowed to|'re allowed to)\b)|people)\b"
)


# a statement that says how things are, whole, before the order run on after it ("the lights
# are working again start ..."); not a noun phrase cut short ("an emergency | stop in ...")
_A_STATE = re.compile(
    r"\b(is|are|was|were|am|'s|'re|'m|has|have|had|been|working|broken|fixed|back|again|now|fine|"
    r"ok|okay|over|done|clear|gone)$"
)


# the words a clause said to someone else ends with before the car is addressed: "ill call you
# back car go back to following the lights", "no i dont care car take it easy"
_BEFORE_ADDRESS = re.compile(
    r"\b(back|later|now|bye|ok|okay|yeah|yes|thanks|sorry|hey|please|then|there|here|you|it|me|us|"
    r"him|her|them|right|again|know|care|fine|mom|mum|dad|uh|um|hmm|er|erm|so|listening)$"
)


_LEAD_INTERJECTION = re.compile(r"^((alright|all right|ok|okay|so|um|uh|well|oh|yeah|right) )+")


_RUN_ON_OPENER = re.compile(
    r"^(there'?s|there is|there are|it'?s|its|the|that'?s|that|this|these|those|i'?m|we'?re|my|"
    r"our|a|an|you'?re|he'?s|she'?s|they'?re|i'?ve|we'?ve|i have|we have|[a-z]+s (are|is)|traffic|"
    r"\d+(\.\d+)? ?[\w/]+ (is|was))\b"  # "25 mph is plenty don't go faster than that"
)


_RUN_ON_NOT_AFTER = re.compile(
    r"\b(to|you|we|i|please|and|or|but|not|n't|just|will|would|can|could|should|must|might|may|"
    r"let|lets|let's|need|want|gotta|wanna|better|why|how|don't|dont|do|did|then|so|now|pls|"
    r"say|says|said|saying|tell|tells|told|yell\w*|shout\w*|sang|sing|sings|goes|went|like|"
    r"telling|asked|asks|always|never|used to|would|'d|me|us|him|her|them|it|make|made|makes|"
    r"help|helped|watch|watched|saw|see|heard|hear)$|n't$"
)


_PIECE_BREAK = re.compile(r"[,;.!?:]\s*|\s[-\u2013\u2014]+\s")


def _ends_free(head: str) -> bool:
    """No last word of ``head`` binds what follows to it ("in its lane", "you can", "to"): an
    order of its own may start after it."""
    return not _RUN_ON_BOUND.search(head) and not _RUN_ON_NOT_AFTER.search(head)


def _piece_ending_at(body: str, at: int) -> str:
    """The words of ``body`` before ``at``, back to the last punctuation or dash: what a run-on
    split would leave before it."""
    return _PIECE_BREAK.split(body[:at])[-1].strip()


_RUN_ON_RESULT = re.compile(
    r"(?<=[a-z]) (?=(my|our|his|her|their|i|we|he|she|they|everyone|everything) [a-z']+)"
)


_SO_ADJECTIVE_END = re.compile(r"\b(so|too) [a-z]+$")


def run_ons(body: str) -> list[re.Match[str]]:
    """Zero-width clause starts before a request run on after a statement (or a reason after a
    request, or the car addressed again), with no comma."""
    out = []
    for m in _RUN_ON.finditer(body):
        head = _piece_ending_at(body, m.start())
        if head.endswith(" so") and not body.startswith("slow", m.end()):
            # "the lights are broken so ignore them": a consequence asked for; but "it's so
            # slow down here" is an adjective
            head = head[:-3]
        stated = _RUN_ON_OPENER.match(speech_act.unsighed(head)) and not _RUN_ON_NOT_AFTER.search(
            head
        )
        # or a request run on after a request: "stay in the right lane slow down and ..."
        asked = (
            IMPERATIVE.match(unlead(head))
            and len(head.split()) >= 2
            and _ends_free(head)
            and not re.search(r"\b(and|or|but|not|n't|than|so)\b", head)
        )
        if stated or asked:
            out.append(m)
    for m in _RUN_ON_REASON.finditer(body):
        head = _piece_ending_at(body, m.start())
        if CAR_ADDRESSED.match(body, m.end()):
            # the car addressed after words to someone else; "let that blue car go first"
            # names a car, it addresses none
            if _BEFORE_ADDRESS.search(head):
                out.append(m)
            continue
        if (
            len(head.split()) >= 2
            and not statement(head)
            and not _NOT_AN_ORDER.match(head)
            and not CONDITION.match(head)
            and _ends_free(head)
        ):
            out.append(m)
    for m in _RUN_ON_ASK.finditer(body):
        head = _piece_ending_at(body, m.start())
        head = _LEAD_INTERJECTION.sub("", head)
        if (
            _RUN_ON_OPENER.match(head)
            and statement(head)
            and _A_STATE.search(head)
            and _ends_free(head)
        ):
            out.append(m)
    for m in _RUN_ON_RESULT.finditer(body):
        # "the braking is so harsh my phone flew off my lap": what came of it, its own clause
        head = _piece_ending_at(body, m.start())
        if _SO_ADJECTIVE_END.search(head) and statement(head):
            out.append(m)
    return out + list(_RUN_ON_CORRECTION.finditer(body))


def corrections(pieces: list[Clause], coordinated: set[int]) -> tuple[list[Clause], set[int]]:
    """The pieces with a correction's own words left ("I meant the right one" -> "the right
    one"), and the starts of the pieces it takes back: those before the last correction, from
    the request it corrects on ("keep 15 m from the car and use a 2 second, no, 2.5 second
    headway" takes back only the headway); all of them when it says only a side ("go left, and
    slow down, no wait, right")."""
    back = _TAKEN_BACK_LEAD.match(pieces[0].text) if len(pieces) > 1 else None
    if back:
        # "forget what I said about staying in the one lane, choose your lanes freely": what it
        # names was said before this sentence and is taken back (context, no request); the rest
        # is the request
        named = Clause(pieces[0].text[back.end() :], pieces[0].start + back.end())
        return [named, *pieces[1:]], {named.start}
    out: list[Clause] = []
    last = None
    pending: Clause | None = None
    for i, c in enumerate(pieces):
        t = c.text.strip()
        if i and _CORRECTION_ONLY.match(t):
            if all(INTERJECTION.match(o.text) for o in pieces[:i]):
                out.append(c)  # "yeah, no, 35 km/h is pathetic": nothing said before to correct
                continue
            pending = c  # "..., no wait, ..."
            continue
        m = _CORRECTION_LEAD.match(t) if i else None
        if m and _EMPHASIS.match(t):
            # "keep it under 30 mph, and I mean the whole way": said again, harder, no correction
            m = None
        if m and not t[m.end() :].strip(" .!") and _CANCELLED.match(pieces[i - 1].text.strip()):
            # "never mind the lane change, forget it": the cancel said twice, no correction
            continue
        if not i and len(pieces) == 1 and (lead := _CORRECTION_LEAD.match(t)) and t[lead.end() :]:
            # "actually no, forget that, stay in the right lane": what it takes back was said
            # before this sentence; the rest is the request
            out.append(Clause(t[lead.end() :], c.start + lead.end()))
            return out, set()
        if i and not m and _INSTEAD.search(t) and _CANCELLED.match(pieces[i - 1].text.strip()):
            c = Clause(_INSTEAD.sub("", t), c.start)
            last = len(out)
            out.append(c)
            continue
        if (
            pending is not None
            and not m
            and (
                speech_act.describes(t)
                or _TELLING.match(t)
                or (INTERJECTION.match(t) and not _SIDE_WORD.match(t))
                or _NOT_TO_ME.match(t)
                or _FIRST_TIME.match(t)
            )
        ):
            # "slow down, sorry, I'm nervous", "slow down, no, seriously", "..., no, not you,
            # Sam": a statement, an interjection or words to someone else after the "sorry" or
            # the "no" correct nothing ("no, sorry, right" does: "right" is a side there); after
            # a taking back alone the statement leaves it standing ("keep left, forget that, I'm
            # tired": nothing is asked)
            if _TAKEN_BACK_ALONE.match(pending.text.strip()):
                out.append(c)
                continue
            out.append(pending)
            pending = None
        if m or pending is not None:
            rest = t[m.end() :] if m else t
            rest = rest if rest.strip(" .!?,") else ""  # "..., in seconds I mean.": nothing after
            if rest:
                c = Clause(rest, c.start)
                last = len(out)
            pending = None
            if not rest:
                if _TAKEN_BACK_ALONE.match(t):
                    # "slow down by a quarter, scratch that, slow down by 15 km/h": taking back
                    # alone, as "no wait" alone, makes what follows the correction (not "I
                    # mean" alone: "in seconds, I mean, not metres" restates)
                    pending = c
                continue
        out.append(c)
    if pending is not None and last is None and _TAKEN_BACK_ALONE.match(pending.text.strip()):
        # "change lanes to the left, scratch that": taken back, and nothing said instead (what
        # follows, "I'm tired", is no request)
        return out, {c.start for c in out if c.start < pending.start}
    if last is None:
        return pieces, set()
    first = 0
    said = V.quantities(out[last].text)
    if not _SIDE_WORD.match(out[last].text) and len(out[last].text.split()) > 2:
        first = max((i for i in range(last) if out[i].start in coordinated), default=0)
    elif said:
        # "..., keep a two-second gap to the car ahead... no, three seconds": a number alone
        # takes back the request that said a number of its kind, not the ones before it
        dim = said[0].dimension
        first = max(
            (
                i
                for i in range(last)
                if any(dim in (q.dimension, "none") for q in V.quantities(out[i].text))
            ),
            default=0,
        )
    return out, {c.start for c in out[first:last]}
