"""Negation and its scope: which words negate, and which cues a negation governs.

"don't", "never", "no more", "stop X-ing", "didn't", "rather not" ... negate; a negation governs the
cues after it in its clause, a purpose included ("never use the oncoming lane to get around
obstacles"), up to a clause boundary or a contrast ("don't wait, just go around"). What a negated
cue then means is the knowledge base's: each entry names its ``opposite``.
"""

from __future__ import annotations

import re

# a complaint asked of the car: "why do you ...", "why are we ...", "why does the car ..."
COMPLAINT_ASKED = r"why (?:do|does|are|is|must|would|'re) (?:you|we|u|it|the car|this car)"

NEGATION = re.compile(
    r"\b(don'?t|do not|dont|never|stay off|keep off|stay out of|keep out of|no longer|not|no more|stop (?=\w+ing\b)|"
    # a learner's "stop to ..." for "stop ...ing" with a doing that goes on ("please stop to
    # ignore the traffic lights"; "stop to let them cross" halts for a purpose)
    r"stop to (?=(?:ignore|use|change|switch|hop|weave|tailgate|speed|follow|hog|run|jump|cut|overtake|brake|accelerate|drive)\b)|"
    r"forget about (?=\w+ing\b)|"
    # what is taken back by name: "forget what I said earlier about sticking to the left", "I
    # changed my mind about going round obstacles on the wrong side"
    r"(?:forget|ignore|scrap|never ?mind) (?:what i (?:said|told you|asked)|my (?:request|instruction))"
    r"(?: (?:earlier|before|just now|a minute ago|back there))? about|"
    r"(?:i(?:'ve| have)? )?changed my mind about|never ?mind (?=\w+ing\b)|quit|avoid|without|no need to|"
    r"nor|shouldn'?t|mustn'?t|can'?t|cannot|won'?t|isn'?t necessary|refrain from|"
    # the formal prohibition and a permission taken back: "under no circumstances are you to
    # enter ...", "I withdraw my earlier permission to use the oncoming lane"
    r"under no circumstances|on no account|in no case|"
    r"(?:withdraw|revoke|rescind|take back|retract)\w* (?:my |the |our )?(?:earlier |previous |prior )?"
    r"(?:permission|consent|ok|okay|approval|go-ahead) (?:to|for)|"
    # "no" before a noun or a doing negates it ("no lane changes", "no overtaking"); before a
    # pronoun, another interjection or a plain verb it is an interjection of its own ("no no
    # stop ignoring the lights obey them", "no i don't know car take it easy")
    # ("no one is around" is nobody: a pronoun, whose clause says who is there)
    r"no(?! (no|nope|sorry|wait|yes|yeah|ok|okay|just|actually|please|thanks|thank|i|i'm|you|one|"
    # (but "no go in the lane of opposite" is a learner's "don't go": a verb of going and where)
    r"we|he|she|they|it|it's|not|don't|dont|stop|go(?! (in|into|through|on|onto|across|over) )|keep|"
    r"stay|take|slow|obey|ignore|use|drive(?! (in|into|through|on|onto|across|over) )|"
    r"move|merge|let|make|leave|give|follow|accelerate|pull|get|listen|pay|start|come|hold|ease|"
    r"hang|back)\b)|"
    r"didn'?t|did not|wouldn'?t|would not|doesn'?t|does not|rather not|better not|"
    r"disable|deactivate|disallow|forbid|prohibit|switch off|turn off|toggle off|shut off|flip off|needn'?t|need not|"
    # "ease into the stops rather than slamming on": what follows is what is not wanted
    r"rather than|instead of|"
    # "enough with the slamming", "stop it with the lane hopping": what follows is not wanted
    r"enough (?:with|of)|(?:stop|quit|cut) it with|cut out|no more of|"
    # a complaint asked of the car is what it should not do: "why do you always slam the
    # brakes", "why are we tailgating" (a complaint cue keeps its own way: "why are you going so
    # fast"; a suggestion is no negation: "why don't you ...")
    rf"{COMPLAINT_ASKED}"
    r"(?: (?:always|constantly|still|even|have to|need to|insist on))?)\b"
)


# a negated reluctance is an encouragement: "don't be afraid to brake harder", "never hesitate to
# use the other lane", "don't forget to keep your distance" ask for what follows, not its
# opposite; "not until you have waited 10 s" asks for the wait
NOT_NEGATING = re.compile(
    r"\s*(be (afraid|scared|shy|nervous|frightened|too proud|ashamed)|hesitate|forget|fail|"
    r"(kill|hurt|harm)( (you|us|anyone))?( to)?|"
    r"think twice (about|before)|wait to be told|until|till|before|"
    # "i don't know": what is not known is no request denied ("no i dont know car take it easy")
    r"know|care(?! for)|remember|understand)\b"
)


# two negations that cancel: "there's no reason not to pass", "I can't not say" ask for it
DOUBLE_NEGATION = re.compile(
    # a suggestion, not a negation: "why don't you slow down", "why not use the other lane"
    r"\bwhy (don'?t|dont|not|do not)\b|"
    # a complaint about not doing it asks for it: "why are we not using the other lane"
    r"\bwhy (aren'?t|isn'?t|doesn'?t|(are|is|do|does) (you|we|u|it) not)\b|"
    # a negative question urges it: "won't you slow down", "why can't we go a bit faster",
    # "couldn't you leave more room"
    r"\b(won'?t|wont|will not|can'?t|cannot|couldn'?t|could not|wouldn'?t) (you|u|ya|we)\b|"
    r"\b(no reason|nothing wrong with|no harm in|can'?t see why) (not )?(to |you )?(shouldn'?t |can'?t )?"
    r"|\bno reason not to\b|\bnot (unsafe|forbidden|illegal|wrong) to\b"
    # a hedge that asks: "I wouldn't say no if you braked more decisively"
    r"|\b(wouldn'?t|would not) (say no|mind|object|complain)\b"
    # a negation negated: "don't not accelerate briskly", "I wouldn't not move over"
    r"|\b(don'?t|do not|dont|wouldn'?t|would not|shouldn'?t|should not|won'?t|will not|can'?t) not\b"
)


# a verb and its particle around the object: "switch the opposite-lane bypass off"
SPLIT_OFF = re.compile(
    r"\b(switch|turn|shut|toggle|flip)\w*(?= ((the|that|this|your|its|my) )?[\w-]+( [\w-]+){0,3} off\b)"
)
# what is feared or disliked is not wanted: "going onto the wrong side frightens me"
AVERSION = re.compile(
    r"^(?=[a-z]+ing\b[\w' -]{0,60}? (frighten|scar|terrif|worr|upset|bother|stress|panic)\w* "
    r"(me|us|the kids|the children|my|our)\b)"
    r"|\b(i|we) (hate|dislike|can'?t stand|fear)\b|\b(i'?m|i am|we'?re|we are) (scared|afraid|frightened|"
    r"terrified) of\b"
)


# a negation said after what it takes back, at the clause's end: "going into the oncoming lane
# is sus, stop doing that", "you keep hopping lanes, quit it" (not "stop it with the lane
# hopping", which says what follows, nor "stop that car")
_TAKEN_BACK = re.compile(
    r"\b(?:(?:stop|quit) (?:doing )?(?:that|it|this)|(?:don'?t|do not|never) do (?:that|it|this)|"
    r"cut it out|knock it off|enough of (?:that|it|this)|"
    # a refusal of what was just proposed or asked: "is it safe to go into the oncoming lane? I'd
    # rather you didn't", "overtake him? better not"
    r"(?:i'?d|i would) (?:rather|prefer(?: it if)?) (?:you|we) (?:didn'?t|did not|don'?t|do not|wouldn'?t)|"
    r"(?:i'?d|i would) (?:rather|prefer) not|better not|let'?s not|please don'?t)"
    r"(?= ?(?:again|already|now|right now|please|ok|okay|man|bro|dude|thanks)?[\s.!?,]*$)"
)


# said to someone named just before it: "... to your left kids stop it"
_TOLD_TO = re.compile(
    r"\b(kids|children|guys|boys|girls|you two|sweetie|honey|darling|kiddo|buddy|dog|doggy)\s*,?\s*$"
)


def taken_back(text: str) -> tuple[int, int] | None:
    """The span of a negation that governs what its clause said before it, or None."""
    m = _TAKEN_BACK.search(text)
    return (m.start(), m.end()) if m and not _TOLD_TO.search(text, 0, m.start()) else None


def negations(text: str) -> list[tuple[int, int]]:
    """Spans of negation words ("don't", "never", "stop ...ing", "no need to")."""
    cancelled = [(m.start(), m.end()) for m in DOUBLE_NEGATION.finditer(text)]
    return sorted(
        [
            (m.start(), m.end())
            for m in NEGATION.finditer(text)
            if not NOT_NEGATING.match(text, m.end())
            and not any(s <= m.start() < e for s, e in cancelled)
        ]
        + [(m.start(), m.end()) for m in SPLIT_OFF.finditer(text)]
        + [(m.start(), m.end()) for m in AVERSION.finditer(text)]
    )


NEGATION_REACH_WORDS = 10
COMPLAINT_REACH_WORDS = 6
# "don't let the gap in seconds to the car ahead get that short": what is not let happen is
# negated to the end of its clause, however far
LETTING = re.compile(r"\s*(let|allow)\b")
# a negation's scope ends at a clause boundary or where a contrast begins
SCOPE_END = re.compile(
    r" , |\b(but|unless|except|instead|rather|otherwise|just|only|and then)\b|"
    # a second thought going further: "i don't want to go any faster, maybe even slower"
    r"\b(maybe even|perhaps even|or even|if anything)\b|"
    # a consequence starts a clause of its own: "vans stop without warning, trust me, so keep
    # more space" (but "don't go so fast" keeps its "so")
    # a new subject with its verb starts a clause of its own, said without a comma: "dont
    # ignore the lights anymore theyre back on"
    r"\b(they'?re|they are|it'?s|it is|we'?re|we are|i'?m|i am|he'?s|she'?s|there'?s|that'?s)\b|"
    r"\b(so|therefore|hence|trust me)\b(?! (fast|close|long|hard|slow|quick|near|much|far|soon|"
    r"early|late|abrupt|harsh|rough|jerky|sharp|often|many|big|large|wide|small|tight|short|"
    r"little|few|huge|massive|enormous|tiny|great|quickly|slowly|harshly|suddenly|abruptly|"
    r"aggressive\w*|wildly)\b)"
)


# a plain verb a few words on starts an order of its own, said without a comma: "stop ignoring
# the lights obey the traffic signals again" (unless the words before it bind it: "don't you
# dare use", "don't wait for the light to change")
ORDER_VERB_WORDS = (
    r"obey|respect|follow|listen|use|keep|stay|take|wait|go|drive|slow|leave|give|stop|start|pull|"
    r"move|merge|let|make|hold|ease|change|switch|brake|accelerate|pass|overtake"
)
ORDER_VERBS = re.compile(rf"({ORDER_VERB_WORDS})$")
_BINDS_ORDER = re.compile(
    r"(you|dare|ever|to|even|and|or|not|n't|don't|dont|can|will|would|should|must|let|me|us|just|"
    r"please|i|we)$"
)


def _new_order(between: str, cue: str) -> bool:
    words = between.split() + cue.split()[:1]
    return any(
        ORDER_VERBS.match(w) and not _BINDS_ORDER.match(words[i - 1])
        for i, w in enumerate(words)
        if i >= 3
    )


_HESITATION = re.compile(
    r"(?: , (?:erm+|um+|uh+|er+|hmm+|what'?s the word|what do you call it|how do you say (?:it|this)?|"
    r"you know|like|i mean))+ , "
)


def governs(text: str, neg: tuple[int, int], cue_start: int) -> bool:
    """A negation governs the cues after it in its clause, a purpose included ("never use the
    oncoming lane to get around obstacles"), up to a contrast ("don't wait, just go around") or an
    order of its own run on ("stop ignoring the lights obey them")."""
    # a hesitation after the negation leaves it governing: "I'd rather you didn't, erm, what's
    # the word, borrow the lane for traffic coming the other way"
    skip = _HESITATION.match(text, neg[1])
    start = skip.end() if skip else neg[1]
    between = text[start:cue_start]
    # searched in the whole text, so that "so" sees the word after it ("don't leave so big a gap")
    end = SCOPE_END.search(text, start)
    blocked = (end is not None and end.start() < cue_start) or _new_order(
        between, text[cue_start : cue_start + 20]
    )
    letting = bool(LETTING.match(between))
    # a complaint asked ("why do you always ...") is about the doing right after it, not about
    # every word to the clause's end ("... stomp on the brakes at every light")
    reach = (
        COMPLAINT_REACH_WORDS if text[neg[0] : neg[1]].startswith("why") else NEGATION_REACH_WORDS
    )
    return not blocked and (letting or len(between.split()) <= reach)
