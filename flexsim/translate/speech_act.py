"""The speech act of a clause: does it ask, or does it describe, narrate or praise?

Only a clause that asks makes an action. A clause that describes the present situation as a
problem ("the light is stuck", "you're too close") is an indirect request and may make the action
its remedy; one that describes without complaint ("the bus ahead is covered in ads", "you drive
smoothly"), or tells of the past ("that red light took forever"), gives context to a clause that
asks and is otherwise talk. No tagger: English marks these at the start of a clause (subject
before a finite verb; a verb first for a request) and the marks are few.
"""

from __future__ import annotations

import re

# a subject and its finite verb: a statement ("this guy in front brakes", "you drive smoothly")
_SUBJECT = (
    # "all the way keep to the left lane": how long, not who
    r"(?!(?:all the way|the whole way|the whole time|the entire way)\b)"
    r"(?:(?:the|this|that|these|those|a|an|my|our|your|his|her|their|some|every|each|all)"
    r"(?: [\w'-]+){1,6}?|he|she|it|they|i|we|you|people|everyone|everybody|someone|somebody|"
    r"nobody|there|"
    # a mass noun needs no article: "traffic is slow", "visibility's poor" describe the world,
    # also with where: "traffic on this bridge is always slow at five"
    r"(?:traffic|visibility|parking|weather|everything|nothing|life|headway)"
    r"(?: (?:on|in|around|near|at|through|over|along) (?:the|this|that|our|my) [\w'-]+)?)"
)
_MODAL = (
    r"(?:can|could|may|might|must|should|shall|will|would|need|needs|have to|has to|had better|"
    r"ought|'d|'ll|better|are allowed|are free|don't|do not|dont|never|please|gotta|got to|"
    r"want|wanna|need to)"
)
# a place or time in front of the subject: "in germany some autobahns have no limit"
# or a time that is not now: "last winter a lorry broke down here"
_LEAD = (
    r"(?:(?:(?:in|on|at|around|across|near|over|round|here in|back in|out in) [\w'-]+(?: [\w'-]+){0,2}"
    # or a sentence adverb: "still it works somehow", "honestly people drive like mad here"
    r"|(?:here|round here|around here|over here|"
    r"still|somehow|honestly|actually|apparently|luckily|sadly|obviously|clearly|frankly|"
    r"and yet|yet|funnily enough)"
    r"|(?:last|this|that|one|the other) (?:winter|summer|spring|autumn|fall|week|night|year|month|"
    r"time|morning|evening|afternoon|day|weekend)|yesterday|earlier(?: today)?|years ago|back then)"
    r"(?: ,)? )?"
)
# nouns that look like a verb in -s or -ed after a subject: "a higher top speed please" asks
_NOUN_NOT_VERB = (
    r"(?:speed|lights|lanes|gaps|limits|seconds|secs|metres|meters|minutes|miles|kilometres|"
    r"kilometers|cars|trucks|lorries|vans|buses|signals|crossings|pedestrians|people|settings|"
    # and words in -s that are no verb at all: "a three-second time gap as well"
    r"as|us|this|his|yes|plus|thus|bus|gas|less|across|always|perhaps|towards|afterwards|"
    r"sometimes|unless|minus|is)"
)
_STATEMENT = re.compile(
    rf"^{_LEAD}{_SUBJECT}(?: (?:really|just|always|often|usually|actually|also|still|sometimes|never))?"
    rf" (?!{_MODAL}\b)(?:(?!{_NOUN_NOT_VERB}\b)[a-z]+(?:s|ed)|is|are|was|were|am|has|have|had|'s|'re|took|went|got|made|"
    rf"came|saw|ran|drove|drive|brake|go|do|did|keep|stop|look|seem|feel|like|love|hate|think|"
    # "the far left" names a side: "left" is a verb only with something after it
    rf"know|left(?=\s+\w)(?! (lane|side|one|hand|turn|most)\b)|kept|felt|caught|hit|sat|stood|held|broke|"
    rf"fell|blew|threw|spun|stuck|sped|lost|told|said|thought|swore|cut|put|shut|bit|let)\b"
)
# a noun subject with its verb contracted: "life's a long road", "the traffic's awful" (not
# "it's time to ...", whose "it" is no subject of a description)
_CONTRACTED_STATEMENT = re.compile(
    rf"^{_LEAD}(?!(?:it|there|that|he|she|what|who|where|here)'s\b){_SUBJECT}"
    r"(?<!\bwhoever)(?<!\bwho)(?<!\bwhat)(?<!\bwhere)(?<!\bthat)(?<!\bit)(?<!\bthere)(?<!\bhere)'s "
    r"(?!(?:got to|gotta|going to|gonna|time to)\b)"
)
# a pronoun subject and then any word but a modal: "you leave a gap so big", "we honk at every
# corner", "they change lanes without indicating" tell; "you can go", "you should stop" ask
_PRONOUN_STATEMENT = re.compile(
    rf"^{_LEAD}(?:i|we|you|he|she|they|i've|we've|you've|they've|everyone|everybody|nobody|"
    rf"(?:some |most |many |other |a lot of |lots of )?(?:people|drivers|folk|folks)|"
    # a share of us told of: "most of us never change lanes"
    rf"(?:most|many|some|all|none|few|a lot|lots|half|each|both) of (?:us|them|you))"
    rf"(?: (?:really|just|always|often|usually|actually|also|still|sometimes|never|all))?"
    rf" (?!{_MODAL}\b)(?!please\b)[a-z'-]+\b"
)
# what we are doing now, told: "we're doing 80 on the freeway and the road noise is shocking"
# (not "you're going to slow down", an order in the future)
_PROGRESSIVE_STATEMENT = re.compile(
    rf"^{_LEAD}(?:we're|we are|you're|you are|they're|they are|i'm|i am|it's|it is)"
    r"(?: (?:really|just|always|still|currently|now|basically|literally|only))? "
    # (nor a request announced: "i'm asking you to ...", "i'm saying please drive slower")
    r"(?!going to\b|gonna\b|about to\b|saying\b|asking\b|telling\b|begging\b|requesting\b|"
    r"suggesting\b|hoping\b|wondering\b)[a-z]+ing\b"
)
# cars of a kind, spoken of in general: "self-driving cars brake too early"
_KIND_OF_CAR = r"self-driving|autonomous|driverless|robot|electric|modern"
# a plural noun and a verb of being: "speed cameras are a way to make money"; people in general
# and what they do: "rally drivers brake with their left foot"
_PLURAL_STATEMENT = re.compile(
    # the plural subject of the main clause, not of a clause it opens: "drop me where the
    # taxis are queuing" asks
    r"^(?:(?!(?:where|wherever|when|whenever|while|until|till|if|because|since|once)\b)[\w'-]+ ){0,5}?"
    r"[\w'-]+s (?:are|were|have been|seem|look)\b|"
    rf"^(?:(?:most|many|some|all|other|the|these|those|oncoming|opposing|approaching|{_KIND_OF_CAR}|"
    r"rally|racing|taxi|cab|bus|truck|lorry|"
    r"delivery|uber|local|young|old|new|professional|german|american|british|italian|french) )*"
    # (and vehicles in general: "rocket league cars accelerate way faster than u lol")
    rf"(?:drivers|people|cyclists|racers|truckers|cabbies|pros|folks|locals|cars|trucks|lorries|"
    rf"vans|buses|bikes|motorbikes|teslas|racecars|race cars|taxis|cabs|"
    rf"tourists|americans|germans|brits|italians|londoners|new yorkers) (?!{_MODAL}\b)(?!please\b)"
    rf"[a-z]+\b"
)
# people described by what they do: "people who never indicate drive me mad"
_WHO_STATEMENT = re.compile(
    r"^(people|drivers|those|anyone|anybody|folk|everyone|someone|somebody|cyclists|guys) (who|that)\b|"
    # what everyone here does: "funny how nobody here ever uses the left lane"
    r"^(it'?s |its |it is |isn'?t it |is it not |ain'?t it )?(funny|weird|strange|odd|amazing|interesting|annoying|crazy|wild|mad) "
    r"(how|that) ([\w-]+ )?(nobody|no one|"
    r"everyone|everybody|people|drivers|they|no-one|the|a|an|some|every|my|our|his|her|their|"
    # "funny how accelerating always feels faster from the back seat": a remark on a thing
    r"[a-z]+ing)\b"
)
# a time of one's life gone by: "back in the day", "in my racing days", "back in our student days"
_BYGONE = (
    r"(back in the day|(back )?in (my|our|his|her|their|those|the old) ([\w-]+ ){0,2}days?|back then|"
    # "on the last test run we capped it at ...": a time gone by, by what happened in it
    r"(on|during|in) (the|our|my) (last|previous|first) ([\w-]+ ){0,2}(run|trip|drive|test|ride|"
    r"shift|time|journey|lap|session))"
)
_PAST = re.compile(
    rf"\b{_BYGONE}\b|"
    r"\b(was|were|did|had|took|went|got|made|came|saw|ran|drove|caught|hit|sat|stood|held|felt|"
    r"broke|fell|blew|threw|spun|sped|lost|taught|brought|bought|fought|kept|"
    # what one has done in a life: "I've never once been in the fast lane"
    r"(i|we)('ve| have) (never|always|often|ever|once|only ever)( once| ever)? (been|driven|had|seen|done|used|gone)|"
    r"yesterday|"
    r"last (time|week|night|year|month|winter|summer|spring|autumn|fall|weekend|"
    r"monday|tuesday|wednesday|thursday|friday|saturday|sunday)|ago|used to|"
    # (a participle of a unit is no past: "1 metre per second squared")
    r"once upon)\b|\b(?!\w*eed\b)(?!squared\b)\w{3,}ed\b"
)
_PRESENT = re.compile(
    # ("he always tailgated": "always" before a past verb is a past habit)
    r"\b(is|are|am|has|have|keeps?|'s|'re|'m|now|right now)\b|\b(still|always)\b(?! [a-z]{3,}ed\b)|"
    # "i get scared when you ...": a feeling of now, its participle no past
    r"\b(i|we|it|that|this) (get|gets|feel|feels)\b"
)
_HAS_VERB_FIRST = re.compile(
    r"^(?:please |kindly |just |now |ok |okay )*(?!(?:the|this|that|these|those|a|an|my|our|his|"
    r"her|their|he|she|it|they|i|we|there)\b)[a-z']+"
)


# a doing as the subject: "keeping a safe distance saved my life once"
_GERUND_STATEMENT = re.compile(
    # (a verb that only ends in -ing is no doing: "bring me to the pharmacy that is open")
    r"^(?!(bring|ring|sing|swing|sting|spring|string|fling|cling|sling|wring|thing|king|wing)\b)"
    r"[a-z]+ing\b( [\w'-]+){0,8}? (saved|was|"
    # but "passing through the other lane is allowed" permits
    r"is(?! (allowed|fine|ok|okay|permitted|alright|acceptable|no problem|good|safe)\b)|"
    r"has|had|made|makes|helped|helps|kept|got|cost|"
    r"costs|took|takes|gets|means|meant)\b"
)


# a learner's statement with its subject left out: "take the highway, not the city road, is
# faster" gives the request's reason (a request opens with a verb, never with "is"); "is possible
# to ...", "is okay to ..." ask
_SUBJECT_DROPPED = re.compile(
    r"^(?:is|was|are|were) (?:much |a lot |way |far |so |even |also )?"
    r"(?:faster|quicker|slower|shorter|longer|better|worse|easier|safer|nicer|cheaper|busier|"
    r"emptier|clearer|more direct)\b|"
    # a negated third person is told, never asked: "the taxi's stuck behind a bin lorry and
    # won't go round it" (but "won't you slow down", "can't we go round" ask)
    r"^(?:won't|wont|will not|doesn't|doesnt|does not|isn't|is not|didn't|did not|hasn't|"
    r"has not|wasn't|can't|cannot|couldn't|wouldn't)\b(?! (?:you|u|we|ya)\b)"
)


# a noun phrase asked for, its noun a verb's form: "a gentler stop next time", "a smoother ride"
# (no subject "a gentler" and verb "stop")
_NOUN_PHRASE_ASKED = re.compile(
    r"^(a|an|some)( (little|bit|lot|touch))? ([a-z]+er|more [a-z]+|less [a-z]+) "
    r"(stop|start|brake|drive|ride|go|launch|pull away)( next time| please| this time| from now on)*"
    r"[\s.!?]*$"
)


def describes(clause: str) -> bool:
    """The clause has a subject before its verb (a statement), not a verb first (a request)."""
    c = clause.strip()
    if _NOUN_PHRASE_ASKED.match(c):
        return False
    return bool(
        _GERUND_STATEMENT.match(c)
        or _STATEMENT.match(c)
        or _PRONOUN_STATEMENT.match(c)
        or _PROGRESSIVE_STATEMENT.match(c)
        or _CONTRACTED_STATEMENT.match(c)
        or _PLURAL_STATEMENT.match(c)
        or _WHO_STATEMENT.match(c)
        or _OTHERS_MOVE.match(c)
        or _SUBJECT_DROPPED.match(c)
    )


_PAST_FIRST = re.compile(
    # "..., and never once changed lanes": an adverb before the past verb still tells
    r"^(?:(?:never|always|often|once|then|also|still|just)\s+(?:once\s+|ever\s+)?)?"
    r"(was|were|did|had|took|went|got|made|came|saw|ran|drove|caught|hit|sat|stood|held|felt|"
    r"kept|left(?! (lane|side|one|hand|turn|most|lane change))|said|says|reckons|claims|insists|told|nearly|almost|broke|fell|blew|threw|spun|stuck|sped|lost|"
    # a regular past ("blocked the road for hours"); a request opens with the plain form, and
    # "proceed", "speed", "exceed" are plain forms
    r"(?!\w*eed\b)\w{3,}ed)\b"
)


def reports(clause: str) -> bool:
    """The clause opens with a past verb: it goes on telling ("..., drove my mum mad"), it asks
    for nothing."""
    return bool(_PAST_FIRST.match(clause.strip()))


# what one would do back then: "back in the day we'd floor it off the lights for a laugh"
_WOULD_BACK_THEN = re.compile(
    rf"^({_BYGONE}|when (i|we) (was|were) (young|"
    r"younger|a kid|kids|a teenager|teenagers|students?)|as (kids|teenagers|students))\s*,? "
    r"(i|we|they|he|she|my \w+|people|everyone)('d| would| used to)\b"
)


# a comparison with the past asks about now: "pull away sharper than you did last time"
_THAN_THE_PAST = re.compile(
    r"\bthan (?:(?:you|we|u|it|i) (?:did|were|was|had|used to)\b(?: it| that| so)?"
    r"(?: (?:last time|the last time|yesterday|before|earlier|this morning|last week|that time))?|"
    r"(?:last time|the last time|yesterday|before|earlier|this morning|last week|that time)\b)"
)


def narrates(clause: str) -> bool:
    """The clause tells of something past ("that red light took forever"), not of now."""
    c = _THAN_THE_PAST.sub("", clause.strip())
    # "my old Volvo used to keep a huge gap": "keep" after "used to" is the past too
    return (bool(_PAST.search(c)) and (not _PRESENT.search(c) or bool(_USED_TO.search(c)))) or bool(
        _WOULD_BACK_THEN.match(c)
    )


# a rule that binds this car, read out to it: "section 3.1: the vehicle shall keep a following
# distance of not less than 12 metres" asks, as "the rule book says you must" does
_THE_VEHICLE_SHALL = (
    r"(the |this |our |your )?(vehicle|car|driver) (shall|must|is to|should|has to)"
)
_WISH = re.compile(
    # (not negated: "you can't go round it" forbids)
    r"\b(you (may|can|could|might|should|must|need to|have to|ought to)(?!n?'t\b|n?t\b|not\b| not\b)|"
    r"(you('re| are)|your|ur) (allowed|permitted|free|welcome|clear|cleared|authori[sz]ed|ok|okay|fine|good) to|"
    r"(you('re| are)|ur) (allowed|permitted|cleared) (onto|on|into|in|through|across|over|round|around)|"
    r"(you )?(have|got) (my |our )?(permission|ok|okay|blessing)|"
    r"i (want|wanted|need|prefer|was hoping|am hoping|'m hoping)|i('d| would) (like|prefer|rather)|"
    r"i('m| am) (going to|gonna) (need|want|ask) you|i('ll| will) (need|want|ask) you|"
    # "I'm afraid I must ask you to slow down", "I have to ask you to stop"
    r"i (must|have to|need to|would|'d|will|'ll|am going to|'m going to|really must) (ask|beg|request|tell|urge) you\b|"
    # a request passed on: "my carer says i should ask you to go slower"
    r"(says|said|told me|wants me to|asked me to) (that )?(i should |i'd |to )?(ask|tell) you to|"
    # ... or said to the car straight: "my wife would like you to slow down", "my husband says
    # you should brake more gently", "he says could you ..."
    r"\b(wants|would like|'d like|would prefer|'d prefer|needs|asks|asked) (you|u) to\b|"
    r"\b(says|said|thinks|reckons) (that )?(you|u) (should|could|must|need to|ought to|might want to)\b|"
    r"\b(says|said|asks|asked) ,? ?(could|can|would|will) (you|u)\b|"
    r"i('m| am) (preferring|wanting|asking|requesting|begging)|"
    # a request passed on to the car by name ("car" is a filler by then: "telling the to"), not
    # the "i'm telling you, ..." that only insists
    r"i('m| am) (telling|instructing|ordering) (you|it|(the|this|our|my) (car |vehicle )?)to\b|"
    # a requirement of the ride's terms or of the party they protect, read out to the car: "the
    # policy requires a minimum following gap of 30 feet", "the insured party requests that
    # acceleration not exceed 0.8" (a rule text that states or defines tells: see _CLAIMED)
    r"\b(the |our |my |this )?(polic(y|ies)|terms( and conditions)?|contract|insurers?|insurance( policy)?|"
    r"insured( party)?|operator|client|customer|agreement|rule ?book|regulations|guidelines)"
    r" (requires?|requests?|demands?|mandates?|stipulates?|insists?)( that)?\b|"
    # ... and what it states this car shall do: "the terms state that the vehicle shall stop ..."
    rf"\b(states?|says?|stipulates?|specif(y|ies)) (that )?{_THE_VEHICLE_SHALL}\b|"
    # a choice handed over: "the lane choice is back to you"
    r"\b(is|'s|are) (back |over |all )?(up )?to you\b|"
    r"(is|are) (my|our) (preference|wish)|let'?s|we (should|need to|must|have to|could|can|'d better)|"
    r"(it's|it is) (fine|ok|okay|alright|safe|allowed) to|feel free to|"
    # "it's time to swing out one lane to the right"
    r"(it'?s|it is|now'?s|now is) (high |about |the )?(time|moment) (to|for (us|you) to)\b|"
    r"(is it|would it be|is that) (possible|ok|okay) (for you )?(to|you|that you)\b|"
    # a request said again: "i said slow down", "i told you to keep left" (not "i said that ...")
    r"^(i|i've|i have) (already |just )?(said|told you|asked you)( to)?( ,| :)? (?!(that|it|so|this|yesterday|before|to (him|her|them|my))\b)['\"]?[a-z]+|"
    # a release is a request too: "you no longer need to stick to the left lane"
    r"you (no longer|don'?t|do not|needn'?t|need not) (need|have|got) to|you no longer have to|"
    r"(should|must|needs? to|has to|have to|ought to|could) (be|get|stay|go|become)|"
    r"(would be|'d be) (nice|good|great|better|appreciated|lovely)|"
    # "I'd feel better with a longer time gap": what would ease the speaker
    r"^(i|we)('d| would) (feel|be) (better|safer|happier|calmer|more comfortable|more relaxed) (with|if)\b|"
    r"^(you|u) (choose|pick|decide) (the |your )?(lanes?|yourself)|"  # the choice handed back
    # a wish said to the car: "I wish you'd brake more smoothly", "I wish you wouldn't ..."
    r"^(honestly |really |oh )?i (just |really |do )?wish (you'?d|you would|you wouldn'?t|you would not|you could|you'?d stop)|"
    r"there('s| is) no (need|reason) to|no reason not to|nothing wrong with|(might|may) as well|"
    r"wouldn'?t (kill|hurt)( (you|us))?|"
    # a hedge that asks: "I wouldn't say no if you braked a bit more decisively"
    r"i (wouldn'?t|would not) (say no|mind|object|complain)|"
    # a formal request: "it is hereby requested that ...", "the vehicle shall not exceed 40 km/h"
    r"^(it is|it's) (hereby |kindly |respectfully |formally |therefore )?(requested|asked|required|"
    r"instructed|directed|recommended|advised|desired|expected) (that|of you)|"
    r"^(i|we) (hereby |formally |respectfully |must |would )?(request|require|instruct|direct|ask) that\b|"
    # a performative: saying it does it ("I withdraw my permission to ...", "I hereby instruct
    # the vehicle to ...")
    r"^(i|we) (hereby |formally |now |herewith )?(withdraw|revoke|rescind|retract|instruct|order|"
    r"direct|command|forbid|prohibit|permit|authori[sz]e|grant|give you permission)\b|"
    # a formal command: "under no circumstances are you to enter ...", "you are not to ..."
    r"^(under no circumstances|on no account|in no case) (are|is|should|must|may|shall|will|do) "
    r"(you|we|the (car|vehicle))\b|^(you|the (car|vehicle)) (are|is) (not )?to\b|"
    r"^(the )?(vehicle|car|ego vehicle|autopilot|system|driver)( is| are)? (shall|is to|must|should|"
    r"ought to|needs to|has to|will kindly|is required to|is requested to|is instructed to)\b|"
    r"(would be|'d be|is) (prudent|wise|sensible|advisable|preferable|desirable|appreciated)\b|"
    # what would ease the speaker: "i'm less nervous when you keep a big gap"
    r"^i('m| am| feel| get|'d feel|'d be| would feel| would be) (much |a lot |so much |way |far )?"
    r"(less (nervous|anxious|scared|stressed|tense)|more (comfortable|relaxed|at ease)|happier|calmer|"
    r"safer|better) (when|if|whenever) (you|u|we)\b|"
    r"(is it|would it be|is that) at all (possible|ok|okay))\b"
)


def wishes(clause: str) -> bool:
    """A statement that is a request by its words: permission, a wish, a suggestion
    ("you're allowed to use the other lane", "the right lane is my preference", "let's go")."""
    return bool(_WISH.search(clause))


# texts of rules a passenger may read out
_RULE_TEXT = (
    r"rule ?books?|handbooks?|highway code|code|(driver'?s )?manuals?|polic(y|ies)|terms( and conditions)?|"
    r"contracts?|regulations|the law|laws|small print|fine print|insurers?|insurance( policy)?|"
    r"policy schedule|schedule|agreement|guidelines|textbook|theory test"
)


# a sentence that asks nothing politely anywhere (a rule or a sign read out is then recited)
_NOT_ASKED_POLITELY = r"(?!.*\b(please|pls|could you|can you|would you|will you)\b)"


# what is not a request whatever its words: a quotation or saying, attention drawn to something,
# an exclamation, a yes/no question about the world (not "can you ...?", which asks)
_QUOTED = re.compile(
    # a quote mark, not an apostrophe ("i'd rather you didn't cross the centre line")
    r"(?<![a-z])(['\"]).{3,}?\1(?![a-z]).{0,40}\b(song|lyric|lyrics|line|quote|movie|film|book|says?|said|sang|sings?|"
    r"goes|went|called|titled|told|asked|shouted|yelled|screamed|warned|snapped|shout|yell|scream|"
    r"bellow\w*|holler\w*|barked|nagg\w*)\b|"
    # a rule recited and its source named: "keep left unless overtaking, that's what the highway
    # code says" (but "could you cap it at 55, that's what the code says" asks it)
    rf"^{_NOT_ASKED_POLITELY}.*[,.?!] (that'?s|that is|which is) "
    rf"what (the|my|our|your) ({_RULE_TEXT}) (says|said|tells you|teaches|taught)\b|"
    # a sign's words, said with the sign after them: "vehicles must not exceed 20 mph in the
    # school zone, says that sign" (but "..., says the sign, so do that" takes them up)
    rf"^{_NOT_ASKED_POLITELY}.*[,.] (says|said|reads|read) "
    r"(the|that|this|a|an|our) ([\w-]+ )?(sign|signs|board|notice|poster|placard|banner|leaflet|billboard)\b|"
    # steps recited as how a thing is taught: "first you check your mirrors, second you signal,
    # third you change lanes. that's how they teach it"
    r"[,.?!] (that'?s|this is) (how|what) (they|we|you|instructors|people|teachers) (teach|taught|"
    r"learn|learned|learnt) (it|you|us|them|people)?\b|"
    # sung, not said: "*singing* keep on rolling down the fast lane"
    r"^\s*[*(\[]\s*(singing|sings|humming|hums|sung)\b|"
    # a sign's or someone's words reported: "the sign said 'keep left'" (not "I said ...")
    r"(?<!\bi )(?<!\bi've )(?<!\bi already )\b(said|says|read|reads|wrote|told (me|us|him|her|them))[:,]? ['\"]\w|^\s*[\u266a\u266b\U0001f3b5\U0001f3b6]|\b(song|lyric|movie|film|book|poem) (says|goes|called|titled)\b|"
    r"\b(as|like) (my|our|his|her|the|they|people|everyone|grandma|grandpa|mum|mom|dad) ([\w-]+ )?"
    r"(used to say|says|say|would say|always say|always said|said)\b|\bas the saying goes\b|"
    # someone's words reported: "my son kept shouting 'faster!'", "my instructor always said:
    # leave two seconds" (advice told of, not said to this car)
    r"\b(shout\w*|yell\w*|scream\w*|sang|sings?|singing|chant\w*|whisper\w*|mutter\w*)[:,]? ['\"]|"
    r"\b(my|our|his|her|their|the) ([\w-]+ ){0,2}(always|once|used to|would) (said|say|told|taught)\b|"
    r"\b(my|our|his|her|their|the) ([\w-]+ ){0,2}(said|told (me|us|him|her)|taught (me|us)|used to say)"
    r"\b(?=.*\b(always|once|used to|when i was|when we were|back then|years ago|as a kid|learning|"
    r"in 1[89]\d\d|in 20[01]\d)\b)|"
    r"\bwhen i was (learning|a kid|young|little|training)\b|"
    # a saying of a people or a place: "in China we say, better to be slow three minutes than ..."
    r"^(?:in [\w'-]+(?: [\w'-]+)? )?(?:we|they|people|the locals|my people) (?:always )?"
    r"(?:say|have a saying|like to say)\b(?! (?:to|you should|you must)\b)|"
    # advice told of as what everyone says: "they say you should leave two seconds"
    r"^(they|people|experts|everyone|everybody|the experts|the highway code|the manual|"
    r"instructors) (say|says|said|reckon|recommend|advise|tell you)\w* (that )?"
    r"(you|we|one|drivers|people|everyone) (should|must|ought|need|have to|are supposed to)\b|"
    # someone's opinion of how one drives, told: "my instructor said I brake too late",
    # "grandpa still insists cars were better"
    r"^(my|his|her|their|our|the) [\w-]+( [\w-]+)? (said|says|told me|reckons|thinks|claims|insists)"
    r" (that )?(i|we|you|he|she|they|cars|people|drivers)\b|"
    r"^(grandpa|grandma|granny|grandad|gran|mum|mom|dad|teacher|the teacher|our teacher|coach|miss|"
    r"my \w+|his \w+|her \w+) (still |always |"
    r"never |keeps )?(insists|says|said|reckons|thinks|claims|believes|tells|told)\b|"
    # advice the speaker gives others, told: "as an instructor I always tell pupils: brake early"
    r"\b(i|we) (always |often |usually |keep |would |used to )?(tell|told|teach|taught|remind|"
    r"reminded|warn|warned) (my |the |our |all )?(pupils|students|learners|kids|children|son|"
    r"daughter|people|everyone|them|him|her|new drivers|friends)\b|"
    # a song or a line named before its words: "this song stuck in my head, 'brake lights ...'"
    r"\b(song|lyrics?|tune|chorus|jingle|poem)\b.{0,60}['\"]\w|"
    # words followed by the song they come from, unquoted: "drive, drive, faster down the road
    # tonight, that song is stuck in my head"
    r", (that|this|the) (song|tune|track|chorus|line|lyric)s? (is|are|'s|has been|keeps|won't|was)\b|"
    r", (i )?(love|like|hate) (that|this) (song|tune|track|one)\b"
)
_ATTENTION = re.compile(
    r"^(look|see|check out|watch|listen|get a load of|wow|oh|ah|lol|haha|hey look)\b"
    r"(?! (out|ahead|carefully|where you'?re going|to (the |those |these )?(traffic )?(lights?|signals?))\b)"
    # "the lights are working again, watch them": heed what was named, no attention drawn
    # ("watch the signals from now on": how long or how closely to heed them is no sight shown)
    r"(?!(?<=watch) (them|it|those|these|the (traffic )?(lights?|signals?))"
    r"( (from now on|again|please|properly|carefully|closely|this time|for me|today|from here on|"
    r"for the rest of the (trip|ride|drive|way)))*\s*[.!]*\s*$)"
)
# an opinion offered for talk: "..., don't you think?", "if you ask me"
_OPINION = re.compile(
    r"\b(don'?t you think|wouldn'?t you say|if you ask me|in my (humble )?opinion|imho|"
    r"is (it )?(crazy|insane|mad|nuts|ridiculous)[.!?]*$|(isn'?t|aren'?t|don'?t|doesn'?t|hasn'?t|haven'?t|wasn'?t|weren'?t|didn'?t|hadn'?t) (it|they)\?$|"
    r"\b(do|would) (you|u) (think|reckon|say)\?$|"
    # what one would expect, said to wonder: "you'd think at 4am people would drive slower"
    r"^(you'?d|you would|one would|i'?d have|i would have) (think|have thought|expect|imagine)\b|"
    # a rule checked with the listener: "if the lights go out you're supposed to treat it like a
    # four-way stop, right?"
    r"\b(you'?re|you are|we'?re|we are|one is) supposed to\b.*,? (right|correct|yeah|no|isn'?t it)\s*\?+\s*$|"
    # said not to ask: "ok I'm not asking you to do anything, just saying ...", "quick question,
    # not an instruction, ..."
    r"\b(i'?m|i am) not,?( i repeat not,?| repeat not,?)? asking (you )?(to|for)\b|"
    # what someone said, asked about: "the big kids say red lights don't matter, is that true?"
    r"\b(is|was) (that|it|this) (really )?(true|right|correct|so)\s*\?*$|"
    r"\bnot an? (instruction|request|order|command)\b|^just saying\b)"
)
# "somebody should fix it": asked of the world, not of the car
_SOMEONE_SHOULD = re.compile(
    r"^(somebody|someone|they|the council|the city) (really )?(should|ought to|needs? to|has to|must)\b|"
    # "whoever designed this roundabout should be nerfed"
    r"^(whoever|anyone who|anybody who|the (guy|person|people|idiot|genius) who) [\w' -]+ "
    r"(should|ought to|needs? to|deserves?)\b"
)
# "my old Volvo used to keep a huge gap": what was done then (not "get used to it")
_USED_TO = re.compile(r"(?<!\bget )(?<!\bgot )(?<!\bbe )(?<!\bam )(?<!\bare )(?<!\bis )\bused to\b")
_HYPOTHETICAL = re.compile(
    r"^(imagine|picture this|suppose|supposing|what if|if only|wouldn'?t it be|back when|"
    r"when i was|when we were|once upon|years ago|as a kid)\b|"
    # what the speaker would never do: "I'd never have the patience to wait behind a bus"
    r"^(i'?d|i would|i could|i'?ll|i will) never (have|be|do|want|wait|drive|dare|get|manage)\b|"
    # a time of the speaker's past: "when I did deliveries we used to overtake ..."
    r"^when (i|we|he|she|they|my [\w-]+) (did|drove|worked|lived|had|used to|was|were|went|\w+ed)\b|"
    # a request only supposed: "so if I asked you to drive on the wrong side, you'd just do it?"
    r"^((so|and|but|okay|ok|right|now)( ,)? )?(even )?(what )?if (i|we|someone|somebody|anyone|a "
    r"passenger|a rider|you were) (asked|told|wanted|ordered|said|instructed|begged|were to)\b|"
    # what something would be somewhere else: "in mumbai that would be a parking spot"
    r"^in [\w'-]+( [\w'-]+)? (that|it|this|there) would (be|have been|count as|make|mean)\b"
)
# the speaker's own driving, to come: "when i get my license i'm going to drive so slow", "once
# I pass my test I'll overtake everyone" (the car is told nothing; "i'm going to need you to slow
# down" asks, and has no driving verb after the speaker)
_MY_OWN_DRIVING = re.compile(
    r"\b(when|once|after|if) (i|we) (get|got|have|pass|passed) (my|our) (own )?(licen[cs]e|test|"
    r"permit|car)\b|"
    r"^((when|once|after|if) [^,]+ )?(i'?m|i am|we'?re|we are) (going to|gonna) (drive|be driving|"
    r"speed|race|overtake|tailgate|brake)\b|"
    r"^((when|once|after|if) [^,]+ )?(i'?ll|i will|we'?ll|we will) (drive|be driving|speed|race|"
    r"overtake|tailgate)\b"
)
# a rule for the listener on their own wheels or feet: "Mr Patel says you should stay two seconds
# behind the car in front when you ride your bike" (a car rides no bike)
_NOT_AS_A_CAR = re.compile(
    r"\b(when|whenever|while|if|once) (you'?re |you are |you )(ride|riding|cycle|cycling|on) "
    r"(your |a |the )?(bike|bicycle|scooter|skateboard|horse|pony|motorbike)\b|"
    r"\b(when|whenever|while|if|once) (you'?re |you are |you )(cycling|biking|walking|skating)\b|"
    r"\b(when|whenever|while|if) (you'?re |you are |you )(walk|walking|cross|crossing) the (road|street)\b"
)


def not_as_a_car(text: str) -> bool:
    """The clause says the listener is not driving the car ("when you ride your bike, ...")."""
    return bool(_NOT_AS_A_CAR.search(text))


# what others are told or taught is advice reported: "learner drivers are told to brake gently"
_TOLD_OF_OTHERS = re.compile(
    r"\b(drivers|learners|learner drivers|new drivers|pupils|students|people|kids|children|cyclists|"
    r"truckers|cabbies|taxi drivers|we|they) (are|were|get|got) (always |usually |often |all )?"
    r"(told|taught|advised|instructed|trained|warned) (to|not to)\b"
)


def told_of_others(text: str) -> bool:
    """The clause tells what others are told or taught ("learners are told to brake early")."""
    return bool(_TOLD_OF_OTHERS.search(text))


# a question about what other people do: "why do people always brake so hard here?"
_THIRD_PARTY_QUESTION = re.compile(
    r"^(why|how come|what makes) ((do|does|did|are|is|would|will|can) )?(people|drivers|everyone|"
    r"everybody|they|he|she|cars|cyclists|taxis|buses|other drivers|folks|most people|"
    # another road user pointed at: "why is that car in the left lane going so slowly?" (not "why
    # is this car ...", which is ours)
    r"(that|those) (car|cars|van|truck|lorry|bus|taxi|cab|guy|bloke|man|woman|lady|driver|cyclist|"
    r"biker|motorbike|idiot|muppet|one|person|tractor)|the (car|van|truck|lorry|bus|driver|guy) "
    r"(in front|ahead|behind|next to us|beside us|in the (left|right|other|next|middle) lane))\b"
)
# a phrase of time alone asks nothing: "..., on a Tuesday morning", "in rush hour"
_WHEN_ALONE = re.compile(
    r"^(on|in|at|during|around|about|after|before|since|until|till|by) (a |an |the |this |that |"
    r"last |next |one |my |our )?(monday|tuesday|wednesday|thursday|friday|saturday|sunday|"
    r"morning|afternoon|evening|night|weekend|day|week|rush hour|school run|holiday|christmas|"
    r"\d+ ?(am|pm|o'?clock))\w*( (morning|afternoon|evening|night|again|too|of all days))?[.!?]*$"
)
_EXCLAMATION = re.compile(
    r"^(what an?|what a|such an?|how (weird|odd|funny|strange|rude|nice|lovely|crazy))\b"
)
# a question that asks nothing: "..., can you believe it?", "you know what I mean?"
_RHETORICAL = re.compile(
    r"^((can|could|would) (you|u) (believe|imagine) (it|this|that)|you know( what i mean)?|"
    r"did (you|u) know( that)?|(right|innit|eh|huh)\??)[.!?]*$|"
    # asked to mock: "could you possibly go any slower?" (it is too slow)
    r"^(could|can|would) (you|u) (possibly |maybe |perhaps |like )?(go|drive|be|get|brake|stop|"
    r"accelerate|follow|sit) (any|even) (\w+er|more|less|closer)\b"
)
# a question about the listener's life, for talk: "do you ever get bored of waiting at lights?"
_ABOUT_YOU = re.compile(
    r"^(do|did|have|are|were) (you|u) (ever|like|enjoy|know|remember|miss|get bored|find it|"
    r"get tired)\b|"
    # "y'all ever notice the left lane is always the slowest in Atlanta?"
    r"^((do|did|have) )?(you|u|y'?all|you guys|ya) ever (notice|noticed|seen|see|wonder|wondered|"
    r"think|thought|realise|realize|realised|realized)\b|"
    # what the car does, asked: "do you also stop for the ducks crossing the road?"
    r"^(do|does) (you|u|it|the car|this car)( also| always| ever| even| usually| normally| really|"
    r" automatically| actually)? (stop|brake|slow down|wait|give way|yield|see|notice|detect|"
    r"recogni[sz]e|spot) (for|to|at|the|a|an|every|all|them|people|pedestrians|ducks|animals)\b|"
    # what just happened, asked: "did we just go through a red light?"
    r"^did (we|you|u|i|they) (just|really|actually|seriously)\b|"
    # remembering together: "remember when we got stuck behind that tractor?"
    r"^(remember|you remember|do you remember) (when|that time|the time|how|last)\b"
)
# the praise that sarcasm is said with, one list for the three forms of it below (each adds the
# words only it may open with: "right, slow down" asks, so only a lone "right." is a sarcastic lead)
_MOCK_PRAISE = r"great|brilliant|fantastic|lovely|perfect|wonderful"
# sarcasm: "oh sure, let's sit behind this bus forever" means the opposite; nothing is asked
_SARCASM = re.compile(
    rf"^(sure|yeah right|oh sure|{_MOCK_PRAISE})\s*,?\s*"
    r"(let'?s|just|go ahead and|keep|why not|wait|sit|take)\b"
)
_WORLD_QUESTION = re.compile(
    r"^(is|isn'?t|are|aren'?t|do|does|did|don'?t|doesn'?t|was|were|have|has)"
    # ("is possible to drive not more than 20?": a learner's "is it possible")
    r"(?! (you|u|we)\b)(?! (it )?(ok|okay|fine|alright|possible|safe) (for you )?(to|you|that you)\b) [\w' -]+\?\s*$"
)


# a question word opens a question: "what speed were we doing back there?" (split from its
# verb by speech-to-text or a comma); not "what about ...", "what I want is ..."
_WH_OPENED = re.compile(
    r"^(what|which|whose|who(?! cares)|how (fast|much|many|far|long|quick|close|near|big|high))\b"
    r"(?! (about|if|i|we) )(?!'s (the )?(plan|idea)\b)"
)


# a parent, as a child calls them
_PARENT = r"mum|mom|mummy|mommy|dad|daddy|mama|papa"
# the people in the cabin called by name: a child, a partner, a tour group ("everyone, keep your
# tickets handy"); what is said to them is not said to the car
_PEOPLE_ADDRESSED = (
    r"(sweetie|sweetheart|honey|darling|kiddo|kids|guys|baby|buddy|munchkin|pumpkin|everyone|"
    r"everybody|folks|ladies and gentlemen|ladies and gents|you lot|y'all|group|"
    # family called by name: "grandpa, why does the car always stop so far back?"
    rf"grandpa|grandad|granddad|grandma|gran|granny|nana|nanna|{_PARENT})"
)
# another assistant called by its wake word: "ok google, wait, wrong assistant"
_OTHER_ASSISTANT = r"((hey|ok|okay) )?(google|siri|alexa|cortana|bixby)"
_TO_SOMEONE_ELSE = re.compile(
    rf"^((look|see|oh|wow|hey|right|ok|okay|so)\s*,?\s*)?{_PEOPLE_ADDRESSED}\b\s*[,!]|"
    rf"^{_OTHER_ASSISTANT}\b"
)
_VOCATIVE_ELSEWHERE = re.compile(
    rf"^\s*((look|see|oh|wow|hey|right|ok|okay|so)\s*,?\s*)?({_PEOPLE_ADDRESSED}|{_OTHER_ASSISTANT})"
    r"[.!]*\s*$"
)


def addresses_someone_else(piece: str) -> bool:
    """The piece is only a name for a child or a partner ("..., sweetie, ..."): what follows it
    is said to them, not to the car."""
    return bool(_VOCATIVE_ELSEWHERE.match(piece))


# praise of a manoeuvre done: "nice lane change", "that was a lovely stop" (not "smooth braking",
# which may ask for it)
_PRAISE = re.compile(
    r"^(that was |that's |what an? |such an? )?(an? )?(really |very )?(nice|good|great|lovely|neat|perfect|"
    r"beautiful|excellent|brilliant|textbook|slick|sweet|cool|tidy)( little)? (lane change|merge|stop|"
    r"overtake|move|manoeuvre|maneuver|parking|driving|job|turn|pass|take-?off|start|bit of driving)s?"
    r"( there| mate| dave| again| that)?[.!]*$"
)


def not_a_request(clause: str) -> str | None:
    """Why a clause asks for nothing whatever its words say, or None."""
    c = clause.strip()
    if _TO_SOMEONE_ELSE.match(c):
        return "said to someone else"
    if _WH_OPENED.match(c):
        return "a question"
    if _ATTENTION.match(c):
        return "draws attention to something"
    if _EXCLAMATION.match(c):
        return "an exclamation"
    if _WHEN_ALONE.match(c):
        return "a time, alone"
    if _RHETORICAL.match(c):
        return "a rhetorical question"
    if _SARCASM.match(c):
        return "sarcasm"
    if _ABOUT_YOU.match(c):
        return "a question about you, for talk"
    if _PRAISE.match(c):
        return "praise of what was done"
    if _WORLD_QUESTION.match(c) or _THIRD_PARTY_QUESTION.match(c):
        return "a question about the world"
    if _OPINION.search(c):
        return "an opinion offered for talk"
    if _SOMEONE_SHOULD.match(c):
        return "a wish about someone else"
    if _USED_TO.search(c) or _WOULD_BACK_THEN.match(c):
        return "a past habit"
    if _HYPOTHETICAL.match(c):
        return "a hypothetical"
    if _MY_OWN_DRIVING.search(c):
        return "the speaker's own driving, to come"
    if _NOT_AS_A_CAR.search(c):
        return "said to someone not driving the car"
    if _TOLD_OF_OTHERS.search(c):
        return "advice others are given, told of"
    if _QUESTION_ANNOUNCED.match(c):
        return "a question announced"
    if _CLAIMED.match(c):
        return "a claim others make, reported"
    return None


# the parts a rule text's heading is divided into: "clause 7, subsection b"
_SUBDIVISION = r"subsection|sub-section|paragraph|part|item|point"
# what people or publications claim, reported: "critics say autonomous cars hesitate too long
# behind vans", "the article I'm writing says these things brake too hard" (not a sign's or an
# app's words, which instruct, nor "my wife says you should ...", a request passed on)
_CLAIMED = re.compile(
    r"^(the |my |this |that |our |an? |some |many |most )?([\w'-]+ ){0,4}?(critics|reviewers?|experts?|"
    r"studies|study|reports?|articles?|papers?|readers|journalists|reporters|the news|research|"
    r"researchers|skeptics|sceptics|commenters|commentators|people online|the internet|twitter|"
    r"forums?|editors?|colleagues|"
    # a rule text's words: "clause 12 says the insurer is not liable ...", "the terms define
    # excessive speed as ..." (the text is read out, the car asked nothing)
    rf"{_RULE_TEXT}|(clause|article|section|paragraph|rule) [\w.]+) ([\w'-]+ ){{0,3}}?(say|says|said|"
    r"claim|claims|claimed|reckon|reckons|think|thinks|report|reports|reported|found|write|writes|"
    r"wrote|argue|argues|insist|insists|states?|define[sd]?|allows?|forbids?|prohibits?|permits?|"
    r"specif(y|ies)|lists?|covers?|excludes?)"
    rf"( that)? (?!(that )?((you|u) (should|must|need to|have to|ought to)|{_THE_VEHICLE_SHALL})\b)"
)


# a question announced before it is asked: "readers want to know: does this thing really brake
# gently?" (not "I wonder if you could ...", which asks politely)
_QUESTION_ANNOUNCED = re.compile(
    r"^([\w'-]+ ){0,3}(want|wants|wanted|would like|'d like|need|needs|are dying|is dying) to know\b"
    r"(?! (why|how) (you|u) (don'?t|can'?t|won'?t)\b)|"
    r"^(one |a |quick |another )?question( for you)?\s*[:,.]?\s*$|^let me ask (you )?(something|this|a question)\b"
)


# one's own who says what to do
_PARENT_SAYS = rf"({_PARENT}|my (mum|mom|dad|wife|husband|doctor|boss)) (says|said)"
# a request passed on is said to the car: "my carer says i should ask you to go slower"
_RELAYED = re.compile(
    r"\b(says|said|told me|wants me to|asked me to) (that )?(i should |i'd |to )?(ask|tell) you to\b|"
    # a parent's request passed on: "mum said you should stop further back" (not advice for always)
    rf"^{_PARENT_SAYS} (that )?you (should|must|have to|need to|ought to)\b(?!.*\b(always|never|every)\b)|"
    # ... or said as she said it: "mum says slow down"
    rf"^{_PARENT_SAYS},? (?=(slow (down|it)|go|keep|stop|brake|wait|leave|stay|drive|ease|take|give|"
    r"hang|back|don'?t)\b)|"
    # a permission passed on before the request: "mom says it's fine, the truck is stopped, go round"
    r"\b(says|said) (it'?s|that'?s|it is|that is) (fine|ok|okay|alright|all right|safe|allowed|legal)\b"
)


# a request endorsed by whom it comes from: "keep about three seconds behind the car in front,
# that's what my driving instructor always said" asks (the words cited are the request's own)
_ENDORSED = re.compile(
    rf"[,.?!] (that'?s|that is|which is|it'?s) (what|how) (my|our|his|her|the|they) (?!({_RULE_TEXT}) )([\w-]+ ){{0,3}}"
    r"(always |once |used to )?(said|says|say|taught|teaches|told|tell)\b|"
    # "... to the car ahead. my instructor always said so"
    r"[,.?!] (my|our|his|her|the) ([\w-]+ ){0,3}(always |once |used to )?(said|says|say) so\b|"
    # the words quoted, then taken up: '"reduce speed now", says the sign, so do that please'
    r"[,.?!] (so |then |just |and )*(do|follow|obey|heed|respect)( please)? (that|it|this|"
    r"what (it|the sign|the app|the nav|they|he|she) (says|said))\b"
)


def quotes(text: str) -> bool:
    """The sentence quotes or cites words (a song, a saying) rather than saying them to the car."""
    return bool(_QUOTED.search(text)) and not _RELAYED.search(text) and not _ENDORSED.search(text)


_IMAGINE = re.compile(
    r"^(imagine|picture this|suppose|supposing|what if|if only|wouldn'?t it be|"
    r"in an? (perfect|ideal) world)\b"
)


def imagines(text: str) -> bool:
    """The sentence sets up a hypothetical ("imagine if ...", "what if ..."): nothing in it asks."""
    return bool(_IMAGINE.match(text.strip()))


# a fact announced as a fact: "fun fact: a car at 50 km/h needs 25 m to stop" tells, not asks
_FACT = re.compile(
    # news read or heard: "read that the limit here drops to 20 mph next year"
    r"^((i|we) )?(just )?(read|heard|saw) (somewhere |online |on the news |in the (paper|news) )?that\b|"
    r"^(fun fact|random fact|interesting fact|true fact|trivia|did (you|u) know( that)?|"
    r"apparently|studies (show|say)|statistically|technically speaking)\b|"
    # a message for someone else, to pass on: "tell kev i'll be late, the car's stuck behind a
    # garbage truck" (not "tell the car to ...", nor "tell me ...")
    # (nor "text for the car: ...", a message to the car itself)
    r"^((can|could|would) (you|u) |please )?(tell|text|message|remind) (?!(the|this|our|my) (car|"
    r"vehicle)\b|for (the|this|our|my)\b( (car|vehicle))? ?[:,]|it\b|you\b|u\b|me\b|us\b)[\w'-]+ (that )?(i|i'm|i'll|i've|we|we're|we'll|we've|"
    r"the|it's|my|our)\b|"
    # a rule text read out: "in the rule book, overtaking ... is only allowed where ...", "article
    # 4 of the handbook: 'a driver shall ...'" (not "according to the manual, please keep left")
    rf"^((in|according to|under) (the|my|our|this|your|their) ({_RULE_TEXT})|(clause|article|section|"
    rf"paragraph|rule|chapter) [\w.]+(,? ({_SUBDIVISION}) [\w.()]+)*"
    rf"( of (the |my |our |this |your )?({_RULE_TEXT}))?) ?[,:]"
    rf"(?! ?(please|pls|so|you (should|must|need to|have to|ought to)|{_THE_VEHICLE_SHALL}|"
    rf"{_SUBDIVISION})\b)"
)


def tells_fact(text: str) -> bool:
    """The sentence opens by announcing a fact or a piece of trivia: what follows is told."""
    return bool(_FACT.match(text.strip()))


# someone the speaker knows: "my brother parks so close to the kerb" is about him
# someone of one's own, named: "my husband", "her driving instructor"
_SOMEONE_OF_ONES_OWN = (
    r"(my|his|her|their|our) (\w+ )?(brother|sister|dad|da|father|mum|mom|mother|wife|husband|son|"
    r"daughter|friend|mate|boss|uncle|aunt|cousin|neighbou?r|colleague|grandma|grandpa|gran|granny|"
    r"grandad|instructor|teacher|boyfriend|girlfriend|partner|kids?)\b"
)
_THIRD_PARTY = re.compile(
    # a relative named by what one calls them: "Grandpa drives forty in the fast lane"
    r"^(grandpa|grandma|grandad|granddad|gramps|grampa|nana|nan|gran|granny|pops|papa|mama|"
    r"auntie|mum|mom|dad|daddy|mommy|mummy) (drives|always|never|used to|is|was|has|had|keeps|goes|"
    r"went|drove|hates|loves)\b|"
    rf"^{_SOMEONE_OF_ONES_OWN}|"
    # someone behind us keeps their own gap: "that man behind us is very close to our bumper"
    r"^(the|that|this|some) ([\w-]+ ){0,2}(right )?(behind|following) (us|me)\b|"
    # others compared with the car: "rocket league cars accelerate way faster than u lol"
    r"^([\w-]+ ){0,3}(cars|drivers|people|trucks|lorries|bikes|racers|taxis|buses|everyone|they) "
    r"(accelerate|brake|drive|go|stop|corner|speed|overtake|pull away|set off)\w*\b.*\bthan (you|u)\b"
)


# other road users' own speed: "the traffic's too quick for us here", "everyone else is going way
# too fast" say how others drive, not how we should (a gap is between us and them: "that truck is
# too close" still complains of ours)
_OTHERS_MOVE = re.compile(
    r"^(?:(?:the |all the |these |those )?(?:other )?(?:traffic|cars|drivers|vehicles|lorries|trucks)|"
    r"everyone(?: else)?|everybody(?: else)?|they|other people|"
    r"(?:that|this|the other|the) (?:[\w-]+ )?(?:car|truck|lorry|van|bus|bike|motorbike|cyclist|"
    r"driver|guy|taxi|cab|suv)(?! (?:i'm|we're) in\b))"
    r"(?:'s|'re| is| are| was| were)(?: (?:going|moving|driving|flying|racing|travell?ing|pulling away|"
    r"taking off|speeding))?(?: (?:way|far|much|a bit|a little|so|really|just|all))* (?:too|so|very|"
    r"really|crazy|insanely) (?:fast|quick|quickly|slow|slowly|speedy|rapid)\b"
)


# the gap behind us is the follower's to keep: "I am always nervous when someone drives too close
# behind me" (the catalog's gap is to the vehicle ahead)
_BEHIND_US = re.compile(
    r"\b(close|near|tight)\w* (behind|to the back of|up behind|on the tail of) (us|me)\b|"
    r"\b(tailgat\w*|riding|sitting on|glued to) (us|me|our (bumper|tail|back end)|my (bumper|tail))\b"
)


# what annoys the speaker, when it is not the car: "left lane hogs drive me crazy" (but "your
# braking drives me mad" complains of ours)
_ANNOYED_BY_OTHERS = re.compile(
    r"^(?!.*\b(you|your|u|ur|we|our)\b)[\w' -]+ (drives?|drove|make|makes|made|send|sends) me "
    r"(crazy|mad|nuts|insane|bonkers|up the wall|round the bend|around the bend|spare)\b"
)


# people in general and what they do: "(why is it that) people brake so abruptly in tunnels"
# (but "people get nervous when you brake so hard" complains of ours)
_PEOPLE_DO = re.compile(
    r"^(?!.*\b(you|your|u|ur|we|our|us)\b)(i think |i reckon |i feel like |honestly )?(that |how )?"
    r"(some |most |many |other |a lot of |lots of )?(people|drivers|folks?|everyone|everybody|"
    # a people or a trade, in general: "singaporeans all drive in the right lane"
    r"[a-z]{3,}ans|chinese|japanese|vietnamese|taiwanese|portuguese|burmese|lebanese|maltese|"
    r"nepalese|sudanese|senegalese|congolese|brits|scots|irish|french|dutch|swiss|locals|tourists|kiwis|aussies|"
    r"yanks|cabbies|truckers|taxi drivers|bus drivers|lorry drivers|uncles|aunties|"
    # cars of a kind, in general: "i think self-driving cars brake too early"
    rf"({_KIND_OF_CAR}) (cars|vehicles|taxis)) "
    r"(really |always |never |just |often |usually |all |still )?"
    rf"(?!{_MODAL}\b)(?!please\b)[a-z]+(?<!ing)\b"
)


# a road user pointed at, doing something: "that lorry's keeping a massive gap from the car
# ahead", "the bus is doing 60" (not "the car", which may be ours; not "that van is too close",
# which complains of our gap)
_ROAD_USER_DOES = re.compile(
    r"^(that|this|those|these|the) ([\w-]+ )?(lorry|lorries|truck|trucks|van|vans|bus|buses|cab|taxi|"
    r"cyclist|cyclists|driver|drivers|guy|bloke|tractor|motorbike|biker|suv|coach)"
    # ("the guy in front has been tailgating that bus for a mile")
    r"( in front| ahead| behind( us)?| next to us)?('s| is| are|'re| was| were|'s been| has been| have been"
    r"| keeps) (keeping|averaging|doing|leaving|holding|sitting|cruising|hogging|weaving|"
    r"braking|accelerating|overtaking|running|jumping|tailgating|speeding|crawling|dawdling|"
    r"undertaking|cutting)\b"
)


_NAMED_SOMEONE = re.compile(rf"\b{_SOMEONE_OF_ONES_OWN}")
_HE_OR_SHE_DOES = re.compile(
    r"^(he|she)( always| never| just| still| really| usually)? (?!'d|would)[a-z']+"
)


# a man told of, doing something: "and he's easing off the throttle here" (a commentator's; "he"
# is never this car)
# (but what he has to do asks it of the car a commentator calls "he": "and he's got to switch
# one lane left", "he needs a parking spot")
_HE_DOES = re.compile(
    r"^((and|now|so|oh|look|and now) )?he('s| is| was| has)? (?!'d\b|would\b|got to\b|gotta\b|"
    r"has to\b|needs?\b|should\b|must\b|'ll\b|will\b|wants?\b|ought\b|can\b|could\b)[a-z]+"
)
# what another road user may do, feared as the reason: "don't follow so close to that taxi, later
# he jam brake we kena" (his braking, not ours), "otherwise they brake and we crash"
_FEARED_OF_THEM = re.compile(
    r"^(later|otherwise|or else|else|if not|in case|because|cos|'cause) (he|she|they|that (guy|"
    r"driver|taxi|cab|car|bus|van|truck|lorry|cyclist))\b(?! ('d|would)\b)"
)


def said_of_them(before: str, clause: str) -> bool:
    """The clause says what the person named just before does: "you're a better driver than my
    husband, he always brakes too hard" (his braking, not ours)."""
    return bool(_HE_OR_SHE_DOES.match(clause.strip()) and _NAMED_SOMEONE.search(before))


def about_others(clause: str) -> bool:
    """The clause is about what other people do ("people who never indicate drive me mad", "my
    brother parks so close to the kerb", "someone drives too close behind me")."""
    c = clause.strip()
    return bool(
        _WHO_STATEMENT.match(c)
        or _THIRD_PARTY.match(c)
        or _BEHIND_US.search(c)
        or _ANNOYED_BY_OTHERS.match(c)
        or _PEOPLE_DO.match(c)
        or _ROAD_USER_DOES.match(c)
        or _FEARED_OF_THEM.match(c)
        or _HE_DOES.match(c)
    )


# an interjection before a clause leaves the clause: "ugh, just pull a u-turn" asks, "huh, that
# car just changed lanes" tells. Some are words of their own only with a comma after them ("well,
# ...", "look, ..."; but "look out", "no more ...")
_SIGH = re.compile(
    r"^(?:(?:ugh+|jeez|geez|god|man|oh+|ah+|argh+|sigh|honestly|seriously|ok|okay|alright|all right|"
    r"yeah|yep|yup|uh huh|um+|uh+|erm|"
    # "right lane, stay there": a side said of a lane is no interjection
    r"right(?!\s+(?:lane|hand|side|most|one)\b)|omg|lol|ngl|tbh|imo|fr|lowkey|"
    r"wow|huh|gosh|blimey|crikey|yikes|whoa|phew|dude|bro|haha|hah|ooh|aww?|meh|hey)(?:\s*[,!.]+)?\s+"
    r"|(?:funny|interesting|fascinating|true|well|look|listen|dear|darling|love|mate|anyway|actually|so|yeah|yes|hmm+|um+|uh+|"
    r"er+|no|nah|fine|alright|sorry|man|wait|hang on|hold on|one sec|one second|one moment|just a sec|"
    r"just a second)\s*[,!.]+\s*)+"
)


# a clause of sarcasm that the next clause is said under: "oh sure, let's sit here forever"
_SARCASTIC_LEAD = re.compile(
    rf"^(oh |yeah |ah )?(sure|right|yes|yeah|{_MOCK_PRAISE}|good idea|great idea)[.!]*$"
)


_HYPERBOLE = re.compile(
    r"\b(forever|for ever|till christmas|until christmas|all day|all night|for (hours|ages|days|"
    r"a year|years|eternity)|until (next week|doomsday|the cows come home|we die|i retire|we retire|"
    r"the end of time|kingdom come)|till (we die|i retire|we retire|kingdom come|"
    r"next week|doomsday))\b"
)


# the mock request itself ("let's sit here forever"); a statement after "oh great" ("another red
# light we'll wait at forever") is a sincere complaint
_MOCK_REQUEST = re.compile(r"^(let'?s|just|go ahead and|wait|sit|keep|stay|take|why not)\b")


# a lead that mocks what follows it (not a plain "yes," or "right,")
_MOCKING_LEAD = r"(oh (yes|yeah|sure|right)|sure|yeah,? right)"
# sarcasm said in the sentence's own words: "tailgate him some more, why don't you", "another
# lane change, just what my stomach needed"
_MOCKING = re.compile(
    rf"^(oh |yeah |go on |ah )?(sure|right|{_MOCK_PRAISE}|yes|go on)\b.*"
    r"\bwhy (don'?t|dont) (you|we)\s*[?!.]*$|\bjust what (i|we|my [\w-]+|the [\w-]+) "
    r"(needed|wanted|asked for)\b|"
    # "launch like a rocket every time, my stomach just loves it"
    r"\b(my|our|his|her|the kids'?) (stomach|back|neck|nerves|spine|coffee|head)s? (just |really |"
    r"absolutely |totally )?(loves?|enjoys?|adores?|appreciates?) (it|this|that)\b|"
    r"\b(thanks a lot|thanks for nothing|"
    r"real smooth|very smooth|nice going|way to go)\b|"
    # a verdict of mock praise closing a request: "oh sure, tailgate him, great idea", "..., what
    # could possibly go wrong"
    r",\s*(great|brilliant|genius|fantastic|smart|wonderful|clever|top|fab) (idea|plan|move|"
    r"thinking|stuff|call)\s*[.!]*$|\bwhat could (possibly )?go wrong\s*[.!?]*$|"
    # a mocking lead with mock praise or a boast of time to spare after it: "oh yes, let's crawl
    # along at 20, brilliant", "sure, go slower, i've got all day"
    # (not a plain "yes," or "right,": "right, keep left, great" is glad of it)
    rf"^{_MOCKING_LEAD}\b.*,\s*({_MOCK_PRAISE}|genius|marvellous|super)\s*[.!]*$|"
    rf"^{_MOCKING_LEAD}\b.*\b((i'?ve|i have|we'?ve|we have) (got )?all (day|night|the time in the "
    r"world)|it'?s not like (i'?m|we'?re|i am|we are) (late|in a hurry|in a rush))\b|"
    # "don't mind me, just keep tailgating him"
    r"^don'?t mind (me|us),? (just )?(keep|carry on|go on|continue)\b|"
    # "oh great, another red light. i just love waiting"
    rf"^(oh |ah |yeah )?({_MOCK_PRAISE}|super|awesome|fabulous|marvellous)\b.*\bi (just |really |"
    r"absolutely |simply |so )?(love|adore|enjoy)\w* (waiting|sitting|stopping|crawling|queu\w*|"
    r"it|this|that|being)\b"
)
# what is going on, said under mock praise: "oh great, tailgating a cement mixer"
_PRAISE_LEAD = re.compile(
    rf"^(oh |ah |yeah )?({_MOCK_PRAISE}|super|awesome|fabulous|marvellous)[.!]*$"
)
_DOING = re.compile(r"^[\w-]+ing\b")


def mocks(text: str) -> bool:
    """The sentence mocks what it names: nothing in it is asked as said."""
    return bool(_MOCKING.search(text.strip()))


def sarcastic(lead: str, clause: str) -> bool:
    """A request said under a sarcastic lead and with an exaggeration ("oh sure, let's sit behind
    this bus forever") means its opposite: nothing in it is asked. "Right, slow down" asks."""
    return bool(
        _SARCASTIC_LEAD.match(lead.strip())
        and _MOCK_REQUEST.match(clause.strip())
        and _HYPERBOLE.search(clause)
    )


def mock_praised(lead: str, clause: str) -> bool:
    """What is going on, said under mock praise ("oh great, tailgating a cement mixer"): a
    complaint about it, no request to do it."""
    return bool(_PRAISE_LEAD.match(lead.strip()) and _DOING.match(clause.strip()))


def unsighed(clause: str) -> str:
    """The clause without a sigh or interjection in front ("ugh, just pull a u-turn")."""
    return _SIGH.sub("", clause.strip())


def opening(clause: str) -> int:
    """Where in ``clause`` the words after any interjection in front begin: what
    :func:`unsighed` keeps starts there."""
    m = _SIGH.match(clause.strip())
    return len(clause) - len(clause.lstrip()) + (m.end() if m else 0)


def opines(text: str) -> bool:
    """The sentence offers an opinion for talk ("..., don't you think?", "if you ask me")."""
    return bool(_OPINION.search(text))


def others_move(clause: str) -> bool:
    """The clause says how fast other road users go ("the traffic's too quick for us here"): their
    speed, not a complaint about ours."""
    return bool(_OTHERS_MOVE.match(clause.strip()))
