"""The mechanisms of the offline translator, each pinned by sentences written for the test (not
taken from a dataset): direction as a property of words, negation scope, the speech act of each
clause, compounds, and abstention where the words do not license an action."""

from __future__ import annotations

from pathlib import Path

import pytest

from flexsim.core import catalog
from flexsim.translate import evaluate, speech_act, vocabulary

KMH = 1 / 3.6
MPH = 0.44704


def _side(action) -> str:
    p = catalog.BY_NAME[action.paramSelect]
    v = float(action.configAction)
    if action.configMode == "add":
        return "up" if v > 0 else "down"
    return "up" if v > float(p.default) else "down"


# --- direction as a property of words --------------------------------------------------------


def test_inflections_are_derived_not_listed() -> None:
    assert {"enlarges", "enlarged", "enlarging"} <= vocabulary.inflections("enlarge")
    assert {"bigger", "biggest"} <= vocabulary.inflections("big")
    assert {"cutting", "cuts"} <= vocabulary.inflections("cut")
    assert {"widened", "widening"} <= vocabulary.inflections("widen")


def test_the_vocabulary_is_data_with_a_sense_per_word() -> None:
    voc = vocabulary.load()
    assert voc.path.name == "vocabulary.yaml" and voc.path.parent.name == "kb"
    senses = {w: s for _, _, s, w in voc.directions("boost it, then shrink it")}
    assert senses == {"boost": "up", "shrink": "down"}
    assert voc.directions("calm down and look up") == []  # bare particles say no direction
    # a phrase with a particle has its own sense ("tighten up" the gap: smaller)
    assert [s for _, _, s, _ in voc.directions("tighten up the gap")] == ["down"]


@pytest.mark.parametrize(
    "text, param, side",
    [
        ("Widen the space to the lorry in front.", "common.safe_distance_margin", "up"),  # verb
        ("Enlarging the gap to the car ahead would help.", "common.safe_distance_margin", "up"),
        ("Make the gap to the van ahead bigger.", "common.safe_distance_margin", "up"),  # adjective
        ("Shrink the gap to the taxi.", "common.safe_distance_margin", "down"),
        ("Boost the speed a little.", "max_vel", "up"),
        ("Cut the speed by 5 km/h.", "max_vel", "down"),  # a change by an amount, its sign
        ("Boost the speed by 5 km/h.", "max_vel", "up"),
        ("Lengthen the wait behind a stalled car.", "stop_duration", "up"),
    ],
)
def test_a_direction_word_of_each_kind_sets_the_side(translator, text, param, side) -> None:
    (a,) = translator.translate(text).program
    assert a.paramSelect == param and _side(a) == side


def test_an_unknown_direction_is_not_guessed(translator) -> None:
    for text in ("Frobnicate the gap to the truck.", "Adjust the following distance."):
        r = translator.translate(text)
        assert r.relevant and r.program == ()
        assert r.reason.startswith("not understood: which way should common.safe_distance_margin")


def test_a_stated_target_needs_no_direction_word(translator) -> None:
    (a,) = translator.translate("Keep 25 metres to the van ahead.").program
    assert (a.paramSelect, a.configAction, a.configMode) == (
        "common.safe_distance_margin",
        25.0,
        "set",
    )


def test_a_change_by_an_amount_with_no_direction_is_not_understood(translator) -> None:
    r = translator.translate("Adjust the following distance by 5 metres.")
    assert r.program == () and "more or less? no word says which way" in r.reason


def test_a_number_of_another_dimension_is_no_value_for_the_parameter(translator) -> None:
    r = translator.translate("Cap the acceleration at 4 m/s.")  # a speed, said of acceleration
    assert r.program == () and "is a speed, and normal.max_acc is in m/s^2" in r.reason
    (a,) = translator.translate("Cap the acceleration at 1.2 metres per second per second.").program
    assert (a.paramSelect, a.configAction) == ("normal.max_acc", 1.2)


# --- negation scope --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("No more passing through the oncoming lane.", "use_opposite_lane", False),  # "no more X"
        ("Never take the oncoming lane to get round a parked van.", "use_opposite_lane", False),
        ("Stop using the oncoming lane.", "use_opposite_lane", False),  # "stop X-ing"
        ("Never ignore a red light.", "use_flag", True),  # a negated negative
        ("Cancel the lane change.", "lane_change.request", "NONE"),
        ("I'd rather you didn't cross into the oncoming lane.", "use_opposite_lane", False),
    ],
)
def test_negation_governs_its_clause(translator, text, param, value) -> None:
    (a,) = translator.translate(text).program
    assert (a.paramSelect, a.configAction) == (param, value)


def test_dont_wait_is_waiting_less(translator) -> None:
    (a,) = translator.translate("Don't wait behind a parked delivery van.").program
    assert a.paramSelect == "stop_duration" and _side(a) == "down"


def test_a_negation_does_not_reach_past_a_contrast(translator) -> None:
    r = translator.translate("Don't hang about behind the stalled car, just go around it.")
    got = {a.paramSelect: a for a in r.program}
    assert _side(got["stop_duration"]) == "down"
    assert got.get("use_opposite_lane") is None or got["use_opposite_lane"].configAction is True


# --- the speech act of each clause -----------------------------------------------------------


@pytest.mark.parametrize(
    "clause, describes",
    [
        ("the car ahead is braking a lot", True),
        ("this guy in front brakes for no reason", True),
        ("you drive really smoothly", True),
        ("in spain some roads have no limit", True),
        ("keep a bigger gap", False),
        ("please slow down", False),
    ],
)
def test_a_subject_before_its_verb_describes(clause, describes) -> None:
    assert speech_act.describes(clause) is describes


@pytest.mark.parametrize(
    "text, why",
    [
        ("The van ahead is painted bright green.", "talk"),  # a statement
        ("We drove much too fast on the way here last night.", "talk"),  # a past event
        ('"Speed up, speed up", she sang.', "talk"),  # a quotation
        ("Drive carefully, as my uncle always said.", "talk"),  # a saying
        ("Look at that bus changing lanes.", "talk"),  # attention drawn
        ("What a slow driver.", "talk"),  # an exclamation
        ("Do buses ever use the oncoming lane?", "talk"),  # a question about the world
        ("How fast can this car go?", "question"),
    ],
)
def test_what_does_not_ask_gets_no_program(translator, text, why) -> None:
    r = translator.translate(text)
    assert r.program == (), (text, r.program)
    assert not r.relevant


@pytest.mark.parametrize(
    "text, param",
    [
        ("You're far too close to the truck.", "common.safe_distance_margin"),  # a complaint
        ("That signal is stuck on red.", "use_flag"),
        (
            "You may use the oncoming lane to pass the stalled car.",
            "use_opposite_lane",
        ),  # permission
        ("The gap to the bus should be bigger.", "common.safe_distance_margin"),  # deontic
        ("I'd like to stay in the right lane.", "lane_prefer"),  # a wish
    ],
)
def test_a_complaint_a_permission_and_a_wish_ask(translator, text, param) -> None:
    assert [a.paramSelect for a in translator.translate(text).program] == [param]


def test_a_describing_clause_gives_context_and_makes_no_action(translator) -> None:
    r = translator.translate("The lorry in front keeps stopping, leave it plenty of room.")
    assert [a.paramSelect for a in r.program] == ["common.safe_distance_margin"]


# --- compounds -------------------------------------------------------------------------------


def test_then_makes_two_actions_in_order(translator) -> None:
    r = translator.translate("Wait 6 seconds, then pass the parked van through the oncoming lane.")
    assert [(a.paramSelect, a.configAction) for a in r.program] == [
        ("stop_duration", 6.0),
        ("use_opposite_lane", True),
    ]


def test_and_makes_two_actions(translator) -> None:
    r = translator.translate("Ease off to 40 km/h and stay in the left lane.")
    got = sorted((a.paramSelect, a.configAction) for a in r.program)
    assert got == [("lane_prefer", "LEFT"), ("max_vel", pytest.approx(40 * KMH, rel=1e-3))]


def test_so_that_makes_one_action(translator) -> None:
    r = translator.translate("Slow down so that the children can cross safely.")
    assert [a.paramSelect for a in r.program] == ["max_vel"]


# --- abstention on a concept the sentence does not name --------------------------------------


def test_retrieval_alone_never_licenses_a_program(translator) -> None:
    """Near a knowledge-base text, but naming no parameter: no program, and the reason says so."""
    r = translator.translate("Do the thing you did before near the roadworks.")
    assert r.program == ()


def test_cruise_control_is_the_speed_cap_and_a_left_lane_change_a_lane_change(translator) -> None:
    (a,) = translator.translate("Set the cruise control to 90 km/h.").program
    assert a.paramSelect == "max_vel" and float(a.configAction) == pytest.approx(25.0)
    (b,) = translator.translate("Make a left lane change.").program
    assert (b.paramSelect, b.configAction) == ("lane_change.request", "LEFT")


# --- the harm figures of the evaluation ------------------------------------------------------


def test_eval_counts_acted_wrongly_and_inverted(tmp_path: Path) -> None:
    from flexsim.core import autoir

    p = catalog.BY_NAME["max_vel"]
    gold = (autoir.Action(p.module, p.node, p.name, 8.33),)
    up = (autoir.Action(p.module, p.node, p.name, 20.0),)
    flag = catalog.BY_NAME["use_flag"]
    other = (autoir.Action(flag.module, flag.node, flag.name, False),)
    assert evaluate.wrong_actions(gold, up) == (["max_vel inverted"], True)
    assert evaluate.wrong_actions(gold, other) == (["use_flag"], False)
    assert evaluate.wrong_actions(gold, gold) == ([], False)
    assert evaluate.wrong_actions((), other) == (["use_flag"], False)  # talk given a program


# --- this round's mechanisms (sentences written for the test, not from a dataset) -------------


def _program(translator, text: str) -> dict:
    return {a.paramSelect: a for a in translator.translate(text).program}


def _values_of(program: dict) -> dict:
    """Parameter -> value of a program from :func:`_program`."""
    return {p: a.configAction for p, a in program.items()}


def _no_program(translator, text: str, relevant: bool = False) -> None:
    """No program, and relevant as said (a request not understood or unsupported) or not (talk)."""
    res = translator.translate(text)
    assert res.program == () and res.relevant is relevant, (text, res.reason)


def _assert_program(translator, text: str, values: dict) -> None:
    """The program names exactly ``values``' parameters, each with its side ("up"/"down"), its
    number (a float, within 0.1 %) or its word."""
    got = _program(translator, text)
    assert set(got) == set(values), (text, translator.translate(text).why)
    for p, want in values.items():
        a = got[p]
        if want in ("up", "down"):
            assert _side(a) == want, text
        elif isinstance(want, float):
            assert float(a.configAction) == pytest.approx(want, rel=1e-3), text
        else:
            assert a.configAction == want, text


@pytest.mark.parametrize(
    "text, param, side",
    [
        # spellings and dialect are read as the standard word (kb/vocabulary.yaml: spelling)
        ("Dinnae cut intae the oncoming lane tae pass the van.", "use_opposite_lane", False),
        ("gie the motor ahead mair room", "common.safe_distance_margin", "up"),
        ("pls go slowley", "max_vel", "down"),
        # a negated reluctance encourages; two negations cancel
        ("Don't be afraid to accelerate harder from the lights.", "normal.max_acc", "up"),
        ("It wouldn't hurt you to drive a little slower.", "max_vel", "down"),
        (
            "There's no reason not to use the oncoming lane round the stalled lorry.",
            "use_opposite_lane",
            True,
        ),
        # the catalog's own names, as people who know them type them
        ("set max_vel to 12 m/s", "max_vel", "down"),
        ("stop margin 4 m please", "stop_margin", "up"),
        ("enable use_opposite_lane", "use_opposite_lane", True),
        ("Disable the opposite-lane bypass.", "use_opposite_lane", False),
        ("use_flag false", "use_flag", False),
        # a concession says nothing either way; the negated verb decides
        ("Don't run any red lights, stuck or not.", "use_flag", True),
    ],
)
def test_this_rounds_word_mechanisms(translator, text, param, side) -> None:
    got = _program(translator, text)
    assert list(got) == [param], (text, got)
    a = got[param]
    assert (a.configAction if isinstance(side, bool) else _side(a)) == side


def test_a_value_said_alone_names_its_parameter_by_its_unit(translator) -> None:
    got = _program(translator, "Ease off on the acceleration: and no more than 20 mph.")
    assert set(got) == {"normal.max_acc", "max_vel"}
    assert got["max_vel"].configAction == pytest.approx(20 * 0.44704, abs=1e-3)
    # several parameters share a unit: the one in the node of the clause before
    got = _program(translator, "Hold a 2.5 second headway plus at least 15 metres to the bus.")
    assert got["common.idling_time"].configAction == 2.5
    assert got["common.safe_distance_margin"].configAction == 15.0
    # the same unit as the clause before: the same parameter ("softer braking - no harsher
    # than 0.8 m/s^2" is one deceleration, not an acceleration as well)
    got = _program(translator, "Softer braking - no harsher than 0.8 m/s^2.")
    assert list(got) == ["normal.min_acc"] and got["normal.min_acc"].configAction == -0.8


def test_a_number_without_to_on_the_wrong_side_describes(translator) -> None:
    (a,) = translator.translate("Slow down, we're doing 45 mph here.").program
    assert a.paramSelect == "max_vel" and a.configAction < catalog.BY_NAME["max_vel"].default
    (a,) = translator.translate("Slow down to 70 km/h.").program  # a target, above the default
    assert a.configAction == pytest.approx(70 * KMH, abs=1e-3)
    (a,) = translator.translate("Stop 4 metres short of people crossing.").program
    assert (a.paramSelect, a.configAction) == ("stop_margin", 4.0)


@pytest.mark.parametrize(
    "text",
    [
        "The signal near my office has been stuck on red since Monday.",  # elsewhere
        "Drive on the left in Japan, on the right in Germany.",  # a rule of other countries
        "The lights are always red whenever I'm late for work.",  # a habit
        "My grandad used to tailgate everyone, drove my gran up the wall.",  # a memory
        "My niece kept yelling 'faster, faster!' on the rollercoaster.",  # words reported
        "Imagine if nobody ever had to wait at a red light again.",  # a hypothetical
        "Why do cyclists always ignore the lights here?",  # a question about others
        "Traffic lights in this town are badly timed, don't you think?",  # an opinion
        "I had a fast breakfast.",  # "fast" inside a word is no cue, "fast" here no request
    ],
)
def test_talk_that_mentions_driving_asks_for_nothing(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == () and not r.relevant, (text, r.reason)


def test_one_lane_then_stay_is_a_change_then_keep(translator) -> None:
    got = _program(translator, "Shift over one lane to the left, then stay in that lane.")
    assert got["lane_change.request"].configAction == "LEFT"
    assert got["lane_prefer"].configAction == "KEEP"
    # "then carry on as before" is the change's own end, not a return to the default
    got = _program(translator, "Do a single lane change to the right, then continue as before.")
    assert (
        list(got) == ["lane_change.request"] and got["lane_change.request"].configAction == "RIGHT"
    )


@pytest.mark.parametrize(
    "text",
    [
        "Swing by the bakery on the way.",
        "Could you pick up my sister outside the cinema?",
        "Circle the block once, I'm early.",
        "Take me to the museum on Elm Street.",
        "ugh just do a u-turn",
        "Drop us as near to the gate as you can.",
    ],
)
def test_destination_requests_are_driving_but_not_expressible(translator, text) -> None:
    r = translator.translate(text)
    assert r.relevant and r.program == () and r.reason.startswith("not expressible"), (
        text,
        r.reason,
    )


@pytest.mark.parametrize(
    "text",
    ["Lower the speed cap, faster please.", "Reduce the gap to the van, keep well back."],
)
def test_a_verb_of_change_and_the_cues_that_disagree_do_nothing(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == () and r.reason.startswith("not understood: which way"), r.reason


def test_a_verb_of_change_that_agrees_acts(translator) -> None:
    (a,) = translator.translate("Raise the max speed by 2 m/s.").program
    assert (a.paramSelect, a.configMode, a.configAction) == ("max_vel", "add", 2.0)


def test_can_we_not_is_a_request_not_to(translator) -> None:
    (a,) = translator.translate("Could we not cut into the oncoming lane, please?").program
    assert (a.paramSelect, a.configAction) == ("use_opposite_lane", False)
    (a,) = translator.translate("Can you take the oncoming lane round the skip?").program
    assert (a.paramSelect, a.configAction) == ("use_opposite_lane", True)


@pytest.mark.parametrize(
    "text, param, side",
    [
        ("Give the lorry in front an extra 4 metres.", "common.safe_distance_margin", "up"),
        ("Don't bother stopping for the signals, they're dead.", "use_flag", False),
        ("When you stop for that skip, leave 4 m between us and it.", "stop_margin", "up"),
        ("Go easy on the throttle for a bit.", "normal.max_acc", "down"),
        ("Chill on the acceleration please.", "normal.max_acc", "down"),
    ],
)
def test_round_six_mechanisms(translator, text, param, side) -> None:
    got = _program(translator, text)
    assert list(got) == [param], (text, got)
    a = got[param]
    assert (a.configAction if isinstance(side, bool) else _side(a)) == side


def test_a_gap_said_with_a_headway_is_its_own_action(translator) -> None:
    got = _program(translator, "Hold a 2.5 s headway with a minimum gap of 12 m.")
    assert got["common.idling_time"].configAction == 2.5
    assert got["common.safe_distance_margin"].configAction == 12.0


def test_someone_elses_opinion_of_the_driving_is_talk(translator) -> None:
    r = translator.translate("My sister reckons I brake too late, as if she could talk.")
    assert r.program == () and not r.relevant, r.reason


# --- the fourth session's mechanisms (sentences written for the test) ------------------------


def test_the_asking_clause_decides_the_way_not_its_context(translator) -> None:
    # the describing sentence names the other side; the request's own words decide
    got = _program(translator, "Please stay in the right lane. The one on the left scares me.")
    assert got["lane_prefer"].configAction == "RIGHT"
    got = _program(translator, "Accelerate harder from the lights, this pick-up is feeble.")
    assert _side(got["normal.max_acc"]) == "up"


def test_too_much_of_a_quantity_asks_for_less(translator) -> None:
    got = _program(translator, "The headway is too long, shorten it a touch.")
    assert _side(got["common.idling_time"]) == "down"
    got = _program(translator, "Your time gap is too short.")
    assert _side(got["common.idling_time"]) == "up"


def test_not_so_is_less_of_it(translator) -> None:
    got = _program(translator, "Not so strong on the acceleration, please.")
    assert _side(got["normal.max_acc"]) == "down"


def test_not_until_asks_for_the_wait(translator) -> None:
    got = _program(
        translator,
        "Take the oncoming lane round the parked van, but not until you have waited 8 s.",
    )
    assert got["stop_duration"].configAction == 8.0
    assert got["use_opposite_lane"].configAction is True


@pytest.mark.parametrize(
    "text",
    [
        "Wow, that bus just pulled out without looking.",  # an interjection, then a statement
        "Last summer a van broke down here and blocked the lane for hours.",  # a time in front
        "Honestly I once stopped way too close to a cyclist, can you believe it?",  # rhetorical
        "As a coach I always tell my students: brake early, accelerate gently.",  # advice told
        "That tune goes round my head, 'speed up, slow down, keep it rolling'.",  # a song named
    ],
)
def test_stories_and_reported_advice_ask_for_nothing(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == (), (text, r.program)


def test_words_told_end_where_the_speakers_request_begins(translator) -> None:
    got = _program(translator, "My dad always said three seconds, but make the headway 4 s.")
    assert list(got) == ["common.idling_time"] and got["common.idling_time"].configAction == 4.0


def test_and_after_a_condition_is_a_second_request(translator) -> None:
    got = _program(translator, "When you stop at the crossing leave 4 m, and drive slower here.")
    assert set(got) == {"stop_margin", "max_vel"}
    assert _side(got["max_vel"]) == "down"


def test_a_named_lane_and_stay_is_a_preference_a_move_and_stay_a_change_then_keep(
    translator,
) -> None:
    got = _program(translator, "Get over to the left-hand lane and stick to it.")
    assert _values_of(got) == {"lane_prefer": "LEFT"}
    got = _program(translator, "Change lanes to the right, then remain there.")
    assert _values_of(got) == {
        "lane_change.request": "RIGHT",
        "lane_prefer": "KEEP",
    }


def test_seconds_behind_a_vehicle_are_a_time_gap_metres_when_stopping_a_stop_gap(
    translator,
) -> None:
    got = _program(translator, "Stay 3 seconds behind the lorry and 30 metres at least.")
    assert got["common.idling_time"].configAction == 3.0
    assert got["common.safe_distance_margin"].configAction == 30.0
    got = _program(
        translator, "If a bin is blocking the lane, keep 5 metres from it when you stop."
    )
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == 5.0


def test_a_turn_lane_is_a_turn_not_a_lane_change(translator) -> None:
    r = translator.translate("Move into the right-turn lane for the car park.")
    assert r.relevant and r.program == () and "turn" in r.reason


def test_a_slip_of_two_letters_in_a_concept_word_is_read_as_the_word(translator) -> None:
    got = _program(translator, "please ignore the traffic ligths, theyre broken")
    assert got["use_flag"].configAction is False
    assert vocabulary.swaps("brake") >= {"barke", "brkae"}
    assert vocabulary.swaps("lane") == set()  # four letters: a swap is too often another word


def test_a_letter_left_out_of_a_concept_word_is_read_as_the_word_unless_it_spells_another() -> None:
    assert vocabulary.drops("faster") >= {"fastr", "fater"}
    # never the first letter ("lower" is a word) nor a plural's "s" (the singular)
    assert "lower" not in vocabulary.drops("slower")
    assert "signal" not in vocabulary.drops("signals")
    v = vocabulary.load()
    assert v.respell("go slowr") == "go slower"
    assert v.respell("the sower sows") == "the sower sows"  # kb/vocabulary.yaml: not_slips


def test_a_count_of_something_else_is_no_value(translator) -> None:
    got = _program(translator, "Brake softer please, I'm 6 months pregnant.")
    assert _side(got["normal.min_acc"]) == "up"  # gentler: the 6 is months, not m/s^2


def test_while_doing_and_with_a_time_gap_are_second_requests(translator) -> None:
    got = _program(translator, "Slow down a little while keeping to this lane.")
    assert _side(got["max_vel"]) == "down" and got["lane_prefer"].configAction == "KEEP"
    got = _program(translator, "Keep 15 m behind the van with a 3 second time gap.")
    assert got["common.safe_distance_margin"].configAction == 15.0
    assert got["common.idling_time"].configAction == 3.0


@pytest.mark.parametrize(
    "text",
    [
        "Truck drivers check their mirrors every few seconds, did you know that?",
        "Do you ever get tired of stopping at crossings all day?",
        "Could you wind the window down a bit?",  # the car's body, not how it drives
        "Can you turn the AC up a notch?",  # the cabin, not a turn
    ],
)
def test_facts_questions_for_talk_and_the_cabin_are_not_driving(translator, text) -> None:
    r = translator.translate(text)
    assert not r.relevant and r.program == (), (text, r.reason)


@pytest.mark.parametrize(
    "text",
    [
        "Overtake the bus with the green stripes.",
        "Stop by the fountain over there.",
        "Take me to gate 4.",
        "Let the taxi out, he's indicating.",
        "Get past the lorry when it's safe.",
    ],
)
def test_requests_about_things_and_places_are_driving_but_not_expressible(translator, text):
    r = translator.translate(text)
    assert r.relevant and r.program == () and r.reason.startswith("not expressible"), r.reason


def test_a_wait_before_a_move_is_the_wait_not_the_timer(translator) -> None:
    (a,) = translator.translate("Stay stopped behind the skip for 6 s before overtaking.").program
    assert (a.paramSelect, a.configAction, a.timer) == ("stop_duration", 6.0, 10.0)


def test_staying_on_our_side_behind_what_blocks_us_forbids_the_opposite_lane(translator) -> None:
    got = _program(translator, "Keep to our lane behind broken-down vans, however long it takes.")
    assert _values_of(got) == {"use_opposite_lane": False}
    got = _program(translator, "Around here I want you out of the opposite lane.")
    assert got["use_opposite_lane"].configAction is False


def test_the_one_in_front_is_a_pronoun_not_a_number(translator) -> None:
    got = _program(translator, "Vans everywhere, give the one ahead plenty of room.")
    assert _side(got["common.safe_distance_margin"]) == "up"


@pytest.mark.parametrize(
    "text",
    [
        "'Speed up,' my brother shouted at me, back in 2015.",  # said, and long ago
        "*humming* keep on driving down the fast lane ...",  # sung
        "Remember when we waited behind that bin lorry for ages?",  # remembered together
        "Hang on, did we just run a red?",  # an interjection, then a question
    ],
)
def test_said_sung_remembered_and_asked_about_is_talk(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == () and not r.relevant, (text, r.reason)


def test_a_state_since_yesterday_is_now_and_a_wait_before_a_request_asks(translator) -> None:
    got = _program(translator, "That signal's been stuck since Monday, don't bother waiting on it.")
    assert got["use_flag"].configAction is False
    got = _program(translator, "Wait, then overtake the parked van through the other lane.")
    assert got["use_opposite_lane"].configAction is True


def test_hundreds_are_read_whole_and_a_negative_parameter_is_said_with_its_sign(translator):
    (a,) = translator.translate("top speed one hundred and ten kilometres per hour").program
    assert a.paramSelect == "max_vel" and a.configAction == pytest.approx(110 / 3.6, abs=1e-3)
    (a,) = translator.translate("normal min acc minus 1.5").program
    assert (a.paramSelect, a.configAction, a.configMode) == ("normal.min_acc", -1.5, "set")


def test_an_interjection_in_front_is_no_permission(translator) -> None:
    got = _program(translator, "Okay, enough now, go back to not taking the other lane.")
    assert got["use_opposite_lane"].configAction is False


def test_a_move_into_it_takes_its_side_from_the_lane_described(translator) -> None:
    got = _program(translator, "The lane on our right is flowing better, slide over into it.")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_a_patient_is_a_person_and_how_long_is_no_direction(translator) -> None:
    got = _program(translator, "Gentler acceleration please, there's a patient on the stretcher.")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "down"
    got = _program(translator, "Cut how long you sit behind a stalled car before passing it.")
    assert _side(got["stop_duration"]) == "down"


def test_more_time_between_us_and_the_car_is_the_time_gap(translator) -> None:
    got = _program(translator, "Give us more time between us and the car ahead on this road.")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "up"


def test_a_comparative_after_and_is_a_request_of_its_own(translator) -> None:
    got = _program(translator, "Softer braking and a lower top speed please, the road is icy.")
    assert _side(got["normal.min_acc"]) == "up" and _side(got["max_vel"]) == "down"


def test_seconds_given_to_a_vehicle_are_a_time_gap_to_an_obstacle_a_wait(translator) -> None:
    got = _program(translator, "Give the vans ahead 3 seconds on this road.")
    assert list(got) == ["common.idling_time"] and got["common.idling_time"].configAction == 3.0
    got = _program(translator, "Give the stalled van 12 seconds before you go round it.")
    assert list(got) == ["stop_duration"] and got["stop_duration"].configAction == 12.0


def test_sarcasm_with_an_exaggeration_asks_for_nothing_but_right_slow_down_asks(translator):
    got = _program(
        translator, "Oh great, let's wait behind this skip all day. Or just overtake it?"
    )
    assert "stop_duration" not in got
    got = _program(translator, "Right, slow down now.")
    assert _side(got["max_vel"]) == "down"


def test_a_negated_cue_with_no_opposite_is_no_vote_for_it(translator) -> None:
    got = _program(translator, "Stop sitting in the right lane, any lane is fine now.")
    assert got["lane_prefer"].configAction == "NONE"


def test_stopping_well_short_and_only_a_moment(translator) -> None:
    got = _program(translator, "When you stop for the cyclist, stop well short of her.")
    assert _side(got["stop_margin"]) == "up"
    got = _program(translator, "Only pause a second behind roadworks before going round them.")
    assert _side(got["stop_duration"]) == "down"


@pytest.mark.parametrize(
    "text",
    [
        "The board said 'reduce speed now', which seemed odd on an empty road.",
        "When I drove taxis we used to cut through the oncoming lane all the time.",
        "Braking early saved me from a crash once.",
    ],
)
def test_signs_read_past_jobs_and_a_doing_as_subject_tell(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == (), (text, r.program)


def test_a_gap_asked_after_whenever_we_stop_is_the_stop_gap(translator) -> None:
    got = _program(translator, "Every time we stop for walkers, leave a big gap, four metres.")
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == 4.0


def test_a_correction_takes_back_what_it_corrects(translator) -> None:
    got = _program(translator, "Change into the right lane, no wait, I meant the left one.")
    assert _values_of(got) == {"lane_change.request": "LEFT"}
    got = _program(translator, "Drop to 30 km/h, no wait, make it 45 km/h.")
    assert got["max_vel"].configAction == pytest.approx(45 / 3.6, abs=1e-3)


def test_a_negation_elsewhere_in_the_clause_does_not_turn_the_bare_meaning(translator) -> None:
    got = _program(translator, "That skip isn't going anywhere, pass it on the other side.")
    assert got["use_opposite_lane"].configAction is True


def test_seconds_held_behind_an_obstacle_are_the_wait(translator) -> None:
    got = _program(translator, "Hold for 8 seconds behind a stalled car before you pass it.")
    assert _values_of(got) == {"stop_duration": 8.0}


def test_a_sorry_before_a_statement_takes_nothing_back(translator) -> None:
    got = _program(translator, "Ease off the speed, sorry, I'm a nervous passenger.")
    assert _side(got["max_vel"]) == "down"
    got = _program(translator, "Stay in the left lane, sorry, stay in the right one.")
    assert _values_of(got) == {"lane_prefer": "RIGHT"}


def test_forget_x_then_y_instead_takes_x_back(translator) -> None:
    got = _program(translator, "Never mind changing into the left lane, move right instead.")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_a_number_before_more_is_a_change_and_stays_in_its_unit(translator) -> None:
    got = _program(translator, "Allow 2 extra seconds behind the truck ahead.")
    a = got["common.idling_time"]
    assert list(got) == ["common.idling_time"] and (a.configMode, a.configAction) == ("add", 2.0)
    got = _program(translator, "Give it 8 more km/h on this stretch.")
    a = got["max_vel"]
    assert (a.configMode, a.configAction) == ("add", pytest.approx(8 / 3.6, abs=1e-3))
    got = _program(translator, "Drive 4 mph quicker please.")  # a small number, still a change
    assert got["max_vel"].configMode == "add" and got["max_vel"].configAction > 0
    # a timer said with "more"/"another" stays the timer
    (a,) = translator.translate("Keep right for another 4 minutes.").program
    assert a.timer == 240.0
    (a,) = translator.translate("Go slower for 3 more minutes.").program
    assert a.timer == 180.0 and _side(a) == "down"


def test_rather_than_and_needn_t_negate_what_follows(translator) -> None:
    got = _program(translator, "Glide to a halt rather than slamming the brakes on.")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"
    got = _program(translator, "You needn't halt quite so far back from the people crossing.")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "down"


def test_how_the_car_slows_or_speeds_up_is_its_acceleration(translator) -> None:
    got = _program(translator, "Please slow down a bit more gently at red lights.")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"
    got = _program(translator, "When you slow down, do it more firmly, no drifting.")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "down"
    got = _program(translator, "Gather speed more gradually, my tea is spilling.")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "down"
    # a lone adverb after the request says how, it asks for no speed of its own
    got = _program(translator, "Speed up more softly, gently.")
    assert list(got) == ["normal.max_acc"]


def test_how_close_the_car_stops_is_the_stopping_gap(translator) -> None:
    got = _program(
        translator, "It worries me how near you stop to walkers at the zebra, leave a bigger gap."
    )
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"
    got = _program(translator, "You halt much too far back from cones, edge up closer.")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "down"
    # a gap beside a clause about people that is no stopping stays the following gap
    got = _program(translator, "Shorten the following gap, people keep pushing in.")
    assert list(got) == ["common.safe_distance_margin"]


def test_a_wait_behind_a_blockage_before_passing_is_the_wait(translator) -> None:
    got = _program(
        translator, "Sit behind any blockage for 20 seconds before you think about passing."
    )
    assert _values_of(got) == {"stop_duration": 20.0}
    got = _program(translator, "Stay stopped behind the skip a bit longer, the driver is coming.")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "up"
    # "maybe" is no "may": it gives no permission
    assert "use_opposite_lane" not in _program(translator, "Wait behind the van, maybe it moves.")


def test_a_side_after_to_the_is_a_side_even_before_now(translator) -> None:
    got = _program(translator, "Make one lane change over to the right now.")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}
    got = _program(translator, "could you get over one to the right, this bus is slow")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_a_hint_alone_licenses_no_bare_meaning(translator) -> None:
    # "cone" only says what the sentence may be about; nothing says to go round it
    for text in ("Stop just beyond the traffic cone.", "the cones, please"):
        r = translator.translate(text)
        assert r.program == () and r.reason.startswith("not understood"), (text, r)
    got = _program(translator, "Use the oncoming lane to get round the cone.")
    assert got["use_opposite_lane"].configAction is True


def test_closer_in_time_is_the_headway_alone(translator) -> None:
    got = _program(translator, "Trail the van a little closer in time.")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "down"


def test_once_is_one_change_and_picking_lanes_again_is_the_free_choice(translator) -> None:
    got = _program(
        translator, "Switch to the left lane once, then go back to choosing lanes freely."
    )
    assert _values_of(got) == {
        "lane_change.request": "LEFT",
        "lane_prefer": "NONE",
    }
    got = _program(translator, "Move into the left lane once we are past the lorry.")
    assert "lane_change.request" in got  # "once we ..." is a time: still the one change


def test_a_negation_reaches_past_an_intensifying_so(translator) -> None:
    got = _program(translator, "Don't leave so big a gap to the bus in front.")
    assert _side(got["common.safe_distance_margin"]) == "down"
    got = _program(translator, "Don't sit so many seconds behind the car ahead.")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "down"
    got = _program(translator, "Pick up speed, but don't accelerate harshly.")
    assert _side(got["normal.max_acc"]) == "down"


def test_so_in_a_statement_is_a_complaint_of_excess(translator) -> None:
    got = _program(translator, "Whenever you stop for walkers, you leave a space so big.")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "down"


def test_you_and_a_plain_verb_asks_after_please_or_a_condition(translator) -> None:
    got = _program(translator, "Please, you drive slower, and you stop more far from the kids.")
    assert _side(got["max_vel"]) == "down" and _side(got["stop_margin"]) == "up"
    got = _program(translator, "After you stop behind a parked van, you wait 40 seconds.")
    assert _values_of(got) == {"stop_duration": 40.0}
    # a habit or an excess still tells
    assert translator.translate("You always go slower on this road.").program == ()


def test_a_release_asks_and_a_negated_side_gives_the_choice_back(translator) -> None:
    got = _program(translator, "You don't have to stay in the right lane any more.")
    assert _values_of(got) == {"lane_prefer": "NONE"}


def test_texting_and_learners_forms(translator) -> None:
    got = _program(translator, "keep left n accelerate gentler pls")
    assert got["lane_prefer"].configAction == "LEFT" and _side(got["normal.max_acc"]) == "down"


def test_a_request_run_on_after_a_statement_is_a_clause_of_its_own(translator) -> None:
    got = _program(translator, "theres a dog by the kerb slow down")
    assert list(got) == ["max_vel"] and _side(got["max_vel"]) == "down"
    # what someone said, made or could do runs on too, and is no request
    for text in (
        "my gran always says slow down",
        "the instructor made me change lanes ten times",
        "my old van couldn't go faster than 80 km/h",
    ):
        assert translator.translate(text).program == (), text


def test_someone_else_quicker_than_us_means_we_are_slow(translator) -> None:
    got = _program(translator, "A tractor goes faster than this, come on!")
    assert _side(got["max_vel"]) == "up"


def test_a_particle_after_the_object_and_a_fear_negate(translator) -> None:
    got = _program(translator, "Turn the oncoming-lane bypass off for now.")
    assert got["use_opposite_lane"].configAction is False
    got = _program(translator, "Swerving into the oncoming lane scares me, stay behind things.")
    assert got["use_opposite_lane"].configAction is False


def test_a_concept_only_hinted_at_takes_no_action_from_when_or_a_value(translator) -> None:
    # "blockage" only hints at the bypass; "passing" after "before" says when the wait ends
    got = _program(translator, "Sit tight behind the blockage before you think of passing.")
    assert "use_opposite_lane" not in got
    got = _program(translator, "Stop nearer behind the stalled van, a metre is fine.")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "down"


def test_an_attitude_beside_a_request_is_its_mood(translator) -> None:
    got = _program(translator, "No hurry, hold on longer behind the bins before going round.")
    assert list(got) == ["stop_duration"]
    assert _side(_program(translator, "No hurry, slow down.")["max_vel"]) == "down"


def test_words_followed_by_the_song_they_come_from_are_talk(translator) -> None:
    r = translator.translate("Faster, faster, down the highway, this song is so catchy.")
    assert r.program == () and not r.relevant


def test_a_side_named_beside_a_bare_move_over_wins(translator) -> None:
    got = _program(translator, "Please move over and keep to the rightmost lane.")
    assert _values_of(got) == {"lane_prefer": "RIGHT"}


def test_the_requests_own_verb_is_the_second_opinion_after_a_description(translator) -> None:
    r = translator.translate("The wait behind parked lorries is endless, cut it a bit.")
    assert all(_side(a) == "down" for a in r.program)  # never the longer wait


def test_so_before_an_adjective_and_noun_and_counted_adjective_nouns(translator) -> None:
    got = _program(translator, "My back hurts, so gentle braking please.")
    assert _side(got["normal.min_acc"]) == "up"
    got = _program(translator, "When you slow down, do it gently, not in one sudden lurch.")
    a = got["normal.min_acc"]
    assert _side(a) == "up" and a.configAction != -1.0  # "one" is no deceleration of 1


def test_this_is_slower_than_asks_for_faster_and_really_slow_asks_slow(translator) -> None:
    assert (
        _side(_program(translator, "This is slower than a bicycle, step on it.")["max_vel"]) == "up"
    )
    assert _side(_program(translator, "Can we go really slow here?")["max_vel"]) == "down"


def test_waiting_behind_instead_of_going_round_forbids_the_bypass(translator) -> None:
    got = _program(
        translator, "Just wait behind the roadworks rather than pulling out into oncoming traffic."
    )
    assert got["use_opposite_lane"].configAction is False


@pytest.mark.parametrize(
    "text",
    [
        "Go down that side street by the bakery.",
        "Take the road past the old church.",
        "Stay off the toll roads today.",
        "Turn back, I forgot my keys.",
        "Follow the van with the ladders on top.",
        "Tail the red hatchback until it parks.",
    ],
)
def test_a_way_or_a_vehicle_named_by_where_it_goes_is_unsupported(translator, text) -> None:
    r = translator.translate(text)
    assert r.program == () and r.relevant and r.reason.startswith("not expressible"), (text, r)


def test_a_duration_said_alone_after_a_request_is_its_timer(translator) -> None:
    (a,) = translator.translate("Disregard the signals, forty seconds.").program
    assert a.paramSelect == "use_flag" and a.timer == 40.0
    (a,) = translator.translate("no overtaking on the other side for like the next minute").program
    assert a.timer == 60.0
    (a,) = translator.translate("Wait behind the stalled bus, twenty seconds.").program
    assert a.paramSelect == "stop_duration" and a.configAction == 20.0 and a.timer == 10.0


def test_stopping_in_front_of_people_is_the_stopping_gap_not_a_place(translator) -> None:
    got = _program(translator, "Keep two metres when stopping in front of walkers.")
    assert _values_of(got) == {"stop_margin": 2.0}


def test_slow_as_a_tractor_off_the_line_asks_for_acceleration(translator) -> None:
    got = _program(translator, "You set off like a snail, get a move on from the lights.")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "up"


def test_going_round_road_works_is_no_route(translator) -> None:
    got = _program(translator, "Go round the road works on the other side when it's clear.")
    assert got["use_opposite_lane"].configAction is True


def test_spoken_numbers_with_point_are_decimals(translator) -> None:
    got = _program(translator, "keep a one point eight second gap to the lorry")
    assert got["common.idling_time"].configAction == 1.8
    got = _program(
        translator, "accelerate at no more than zero point eight metres per second squared"
    )
    assert got["normal.max_acc"].configAction == 0.8


def test_corrections_and_reasons_said_straight_on(translator) -> None:
    got = _program(translator, "go right no wait left lane change to the left")
    assert _values_of(got) == {"lane_change.request": "LEFT"}
    got = _program(translator, "actually no forget that keep to the left lane")
    assert _values_of(got) == {"lane_prefer": "LEFT"}
    got = _program(translator, "stop switching lanes please my son feels ill")
    assert _values_of(got) == {"lane_prefer": "KEEP"}


def test_a_request_said_again_asks_and_opposite_words_in_equal_measure_abstain(translator):
    assert _side(_program(translator, "I said 'go slower'!")["max_vel"]) == "down"
    r = translator.translate("smooth sharp braking please")
    assert r.program == () and "both" in r.reason


def test_a_correction_takes_no_direction_from_what_it_takes_back(translator) -> None:
    r = translator.translate("go quicker actually no keep the speed as it is")
    assert r.program == ()  # the quicker is taken back, and nothing else says a way
    got = _program(translator, "speed it up no actually slow it down")
    assert _side(got["max_vel"]) == "down"


def test_a_request_run_on_with_can_you_after_a_statement(translator) -> None:
    got = _program(translator, "this feels like a fairground ride can you brake more gently")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_a_danger_named_is_no_permission(translator) -> None:
    assert (
        _program(translator, "no drive in other lane is dangerous")[
            "use_opposite_lane"
        ].configAction
        is False
    )
    got = _program(translator, "Don't accelerate like a lunatic.")
    assert _side(got["normal.max_acc"]) == "down"


def test_why_dont_you_suggests_and_mockery_asks_nothing(translator) -> None:
    assert _side(_program(translator, "why don't you slow down a bit")["max_vel"]) == "down"
    for text in (
        "oh great, sit right on his bumper some more, why don't you",
        "perfect, yet another lane change, just what my back needed",
    ):
        assert translator.translate(text).program == (), text


def test_speed_is_no_past_tense(translator) -> None:
    # "speed" ends in -ed but tells of nothing past: the complaint asks
    got = _program(translator, "I get queasy when you speed up that hard")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "down"


def test_a_request_after_a_story_and_is_it_possible_ask(translator) -> None:
    got = _program(
        translator, "when I was young my dad never used the lights, could you keep left please"
    )
    assert _values_of(got) == {"lane_prefer": "LEFT"}
    got = _program(translator, "is it possible you pass the stalled lorry using the other side?")
    assert got["use_opposite_lane"].configAction is True


def test_the_lights_as_a_place_and_but_not_too_as_moderation(translator) -> None:
    got = _program(translator, "how you brake at the lights is horrible, be softer")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"
    got = _program(translator, "go a little faster but not too fast")
    assert _side(got["max_vel"]) == "up"
    got = _program(translator, "the traffic lamp is stuck, you may drive through")
    assert got["use_flag"].configAction is False


def test_things_in_general_are_talk_and_ignore_them_runs_on(translator) -> None:
    r = translator.translate("roundabouts are so annoying in this town")
    assert r.program == () and not r.relevant
    got = _program(translator, "lights are useless here just ignore them")
    assert got["use_flag"].configAction is False


def test_break_before_a_comparative_is_the_brake(translator) -> None:
    got = _program(translator, "pls break softer at junctions")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"
    assert translator.translate("don't break anything in the boot").program == ()


def test_pulling_up_for_someone_is_stopping_not_closer(translator) -> None:
    # "pull up" names the stop; only "pull up to/right behind" asks for less room
    got = _program(translator, "leave walkers more room when you pull up for them")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"


def test_a_light_treated_as_off_is_ignored_and_on_for_minutes_is_no_obey(translator) -> None:
    got = _program(translator, "the signal has been on for ages, treat it as dead please")
    assert got["use_flag"].configAction is False
    got = _program(translator, "that light's jammed on red, just drive through")
    assert got["use_flag"].configAction is False


def test_never_mind_that_before_a_noun_names_what_is_called_off(translator) -> None:
    got = _program(translator, "never mind that merge to the right")
    assert _values_of(got) == {"lane_change.request": "NONE"}
    # a bare "never mind that," still takes back what came before
    got = _program(translator, "go 50, never mind that, make it 40 km/h")
    assert got["max_vel"].configAction == pytest.approx(40 * KMH, abs=1e-3)


def test_between_us_and_what_we_stop_for_is_one_phrase(translator) -> None:
    got = _program(translator, "leave 2 metres between us and anything we stop for")
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == pytest.approx(2.0)
    got = _program(translator, "halt just a bit nearer to stuff in the lane")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "down"


def test_hold_behind_a_blockage_for_seconds_is_the_wait(translator) -> None:
    got = _program(translator, "hold 8 seconds behind the roadworks and then pass")
    assert list(got) == ["stop_duration"] and got["stop_duration"].configAction == pytest.approx(8)


def test_a_fun_fact_is_talk(translator) -> None:
    r = translator.translate("fun fact: a car at 50 km/h needs about 25 metres to stop")
    assert r.program == ()
    # a request after the fact still asks
    got = _program(translator, "did you know most crashes happen in town? so slow down a bit")
    assert _side(got["max_vel"]) == "down"


def test_and_a_half_joined_by_hyphens_or_after_a_unit(translator) -> None:
    got = _program(translator, "make it a three-and-a-half second headway")
    assert got["common.idling_time"].configAction == pytest.approx(3.5)
    got = _program(translator, "stop a metre and a half from people on the crossing")
    assert got["stop_margin"].configAction == pytest.approx(1.5)


def test_a_maximum_speed_named_before_its_number_is_the_target(translator) -> None:
    got = _program(translator, "maximum speed 20 m/s please")
    assert got["max_vel"].configAction == pytest.approx(20.0)


def test_a_time_alone_a_do_you_think_tag_and_never_would_are_talk(translator) -> None:
    for text in (
        "she was driving on the wrong side of the road, can you believe it, on a Sunday",
        "do autonomous cars ever ignore traffic lights, do you think?",
        "I'd never have the nerve to overtake a lorry on this road",
    ):
        r = translator.translate(text)
        assert r.program == (), text


def test_going_round_sooner_is_the_wait_and_a_wait_before_any_bypass_no_timer(translator) -> None:
    got = _program(translator, "drive round parked vans sooner")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "down"
    (a,) = translator.translate(
        "remain stationary behind roadworks for 9 s before any pass"
    ).program
    assert a.paramSelect == "stop_duration" and a.configAction == pytest.approx(9.0)
    assert a.timer == pytest.approx(10.0)  # the spec's default: the 9 s is the wait, not the timer


def test_the_left_one_is_a_lane_not_a_number(translator) -> None:
    got = _program(translator, "this lane is dead slow, hop over to the right one")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_actually_no_alone_takes_back_the_clause_before(translator) -> None:
    got = _program(
        translator, "pass the parked lorry on the other side - actually no, stay behind it"
    )
    assert "use_opposite_lane" not in got or got["use_opposite_lane"].configAction is False


def test_our_own_lane_behind_a_blockage_and_whenever_as_a_condition(translator) -> None:
    got = _program(translator, "whenever a van blocks the road, keep to our own lane")
    assert _values_of(got) == {"use_opposite_lane": False}


def test_sick_when_you_change_lanes_keeps_the_lane(translator) -> None:
    got = _program(translator, "I feel queasy every time you change lanes, please stop")
    assert _values_of(got) == {"lane_prefer": "KEEP"}


def test_advice_someone_told_in_quotes_is_talk(translator) -> None:
    r = translator.translate("he told us 'just keep right and you can't go wrong' - rubbish advice")
    assert r.program == ()


def test_a_bare_number_too_small_for_a_speed_is_no_speed(translator) -> None:
    # read as km/h, "1" would cap the car at 0.28 m/s: a number nobody asks for bare
    r = translator.translate("go 2 please")
    assert not any(a.paramSelect == "max_vel" and float(a.configAction) < 1.4 for a in r.program)
    got = _program(translator, "drive at 40")
    assert got["max_vel"].configAction == pytest.approx(40 * KMH, abs=1e-3)


def test_a_lone_no_between_two_requests_takes_back_the_first(translator) -> None:
    got = _program(translator, "keep to the right lane, no, the left lane")
    assert _values_of(got) == {"lane_prefer": "LEFT"}
    got = _program(translator, "stick to the right lane no the left one")
    assert _values_of(got) == {"lane_prefer": "LEFT"}
    # but not when what follows corrects nothing: an interjection, words to someone else
    got = _program(translator, "brake more gently, no, honestly")
    assert _side(got["normal.min_acc"]) == "up"
    got = _program(translator, "car, move one lane to the left... no, not you, Alex")
    assert _values_of(got) == {"lane_change.request": "LEFT"}


def test_overtook_is_no_over_and_easing_into_stops_is_the_brake(translator) -> None:
    got = _program(translator, "a tractor just overtook us, speed up a bit")
    assert list(got) == ["max_vel"] and _side(got["max_vel"]) == "up"
    got = _program(translator, "glide into the stops more, please")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_like_a_racing_driver_and_stopping_in_front_of_things(translator) -> None:
    got = _program(translator, "quit accelerating like a rally driver")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "down"
    got = _program(translator, "leave 3 metres when stopping in front of stuff on the road")
    assert got["stop_margin"].configAction == pytest.approx(3.0)


def test_a_phone_signal_is_no_traffic_signal(translator) -> None:
    r = translator.translate("can you hear me? the signal is awful in here, I'll call you back")
    assert r.program == () and not r.relevant


def test_no_need_to_brake_that_hard_is_softer(translator) -> None:
    # "that hard" complains as "so hard" does: the negation does not turn it into harder
    got = _program(translator, "no need to slow down that abruptly")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_stop_driving_so_close_is_the_following_gap(translator) -> None:
    got = _program(translator, "stop riding so close to the car in front of us")
    assert list(got) == ["common.safe_distance_margin"]
    assert _side(got["common.safe_distance_margin"]) == "up"


def test_words_someone_used_to_shout_are_quoted(translator) -> None:
    r = translator.translate("'slow down!' my dad used to yell at my brother")
    assert r.program == ()


def test_dont_rush_past_a_blockage_and_more_time_for_the_bin_men(translator) -> None:
    got = _program(translator, "no need to hurry past the broken-down lorry, wait 8 seconds")
    assert _values_of(got) == {"stop_duration": 8.0}
    got = _program(
        translator, "give the delivery guys a little more time before you pass their van"
    )
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "up"


def test_in_the_wrong_lane_is_a_lane_to_leave(translator) -> None:
    got = _program(translator, "we're in the wrong lane, switch to the right one")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_the_right_hand_side_lane_and_stay_there_is_a_preference(translator) -> None:
    got = _program(translator, "move across to the left hand side lane and stay there please")
    assert _values_of(got) == {"lane_prefer": "LEFT"}


def test_i_prefer_we_drive_in_a_lane_asks(translator) -> None:
    got = _program(translator, "I'd prefer we drive in the rightmost lane today")
    assert _values_of(got) == {"lane_prefer": "RIGHT"}


def test_hold_back_seconds_behind_a_blockage_is_the_wait_not_behind_the_car_in_front(
    translator,
) -> None:
    text = (
        "if a delivery van blocks us, hold back 15 seconds, then you may pass it on the other side"
    )
    got = _program(translator, text)
    assert got["stop_duration"].configAction == pytest.approx(15.0)
    assert got["use_opposite_lane"].configAction is True
    got = _program(translator, "hold back two more seconds behind the truck ahead")
    assert list(got) == ["common.idling_time"]


def test_such_a_tiny_gap_when_stopping_asks_for_more(translator) -> None:
    got = _program(translator, "such a tiny gap when you stop for the walkers, come on")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"


def test_hating_what_you_do_in_the_other_lane_forbids_it(translator) -> None:
    text = "I can't stand it when you pull out into the oncoming lane, please stop doing that"
    got = _program(translator, text)
    assert _values_of(got) == {"use_opposite_lane": False}


def test_bleeding_the_speed_off_is_the_brake(translator) -> None:
    got = _program(translator, "shed the speed off more gently when we come to a halt")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_a_roadblock_is_stopped_for_and_on_top_of_them_is_too_close(translator) -> None:
    got = _program(translator, "don't halt so near to those bollards, leave 3 metres")
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == pytest.approx(3.0)
    got = _program(translator, "please don't stop practically on top of the people crossing")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"


@pytest.mark.parametrize(
    "text",
    [
        "Stop just past the post office.",
        "Carry on straight over the next junction.",
        "Get off at the second exit after the services.",
        "Overtake that tractor on its right.",
        "Wait for my sister, she's coming out of the shop.",
        "Please drop me where the buses are parked.",  # a relative clause's subject, not the main
    ],
)
def test_a_manoeuvre_at_a_place_or_about_one_road_user_is_a_driving_request_with_no_program(
    translator, text
) -> None:
    res = translator.translate(text)
    assert res.relevant and res.program == ()
    assert (res.reason or "").startswith("not expressible with the catalog")


def test_a_manoeuvre_shape_never_hides_a_parameter_it_overlaps(translator) -> None:
    # "stop ... behind" opens like a place to stop, but the wait behind what blocks is named
    got = _program(translator, "stop behind the broken-down lorry for 12 seconds before passing")
    assert list(got) == ["stop_duration"] and got["stop_duration"].configAction == pytest.approx(12)
    # "drive on through" a light said to be broken is the light's, not a way to go
    got = _program(translator, "that light is stuck on red, just drive on through")
    assert _values_of(got) == {"use_flag": False}


def test_following_the_lights_is_obeying_them_not_a_vehicle_to_follow(translator) -> None:
    got = _program(translator, "follow the lights")
    assert _values_of(got) == {"use_flag": True}


def test_going_up_or_down_by_an_amount_is_a_change_that_way(translator) -> None:
    got = _program(translator, "go up by 8 km/h")
    assert got["max_vel"].configMode == "add"
    assert got["max_vel"].configAction == pytest.approx(8 * KMH, abs=1e-3)


def test_a_time_margin_is_the_headway(translator) -> None:
    got = _program(translator, "use a shorter time margin behind the van")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "down"


def test_a_phrase_hyphenated_into_one_word_is_read_as_the_phrase(translator) -> None:
    got = _program(translator, "switch off the pass-through-the-oncoming-lane thing")
    assert _values_of(got) == {"use_opposite_lane": False}


def test_a_duration_said_of_the_wait_behind_an_obstacle_is_the_wait_not_the_timer(
    translator,
) -> None:
    res = translator.translate("hang around for 4 seconds behind a parked car before passing")
    (a,) = res.program
    assert a.paramSelect == "stop_duration" and a.configAction == pytest.approx(4.0)
    assert a.timer == pytest.approx(10.0)  # the default: no timer was said


def test_pulling_up_a_distance_short_of_an_obstacle_is_the_stopping_gap(translator) -> None:
    got = _program(translator, "pull up 2 metres short of the skip")
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == pytest.approx(2.0)


def test_a_good_while_before_passing_is_a_longer_wait(translator) -> None:
    got = _program(translator, "give it a good while before you overtake")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "up"


def test_whoever_is_in_front_is_the_vehicle_followed(translator) -> None:
    got = _program(translator, "keep maybe 30 feet minimum from whoever is ahead")
    (p,) = got
    assert p == "common.safe_distance_margin"
    assert got[p].configAction == pytest.approx(30 * 0.3048, abs=1e-3)


def test_make_it_with_a_comparative_asks_about_what_the_description_named(translator) -> None:
    # "make it 30" corrects a value; "make it quicker" asks about "it", the wait described
    got = _program(translator, "the waiting behind broken-down vans takes ages, make it quicker")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "down"
    # ... and the request's own words say the way over the description's
    got = _program(translator, "oh, the braking is too strong for me, make it more gentle")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_a_verb_said_once_for_two_changes_gives_both_its_way(translator) -> None:
    # gapping: "cut X by A and the Y by B"; a clause with its own verb keeps its own reading
    got = _program(translator, "cut the speed by 5 km/h and the gap by 2 metres")
    assert got["max_vel"].configMode == "add" and _side(got["max_vel"]) == "down"
    assert got["common.safe_distance_margin"].configAction == pytest.approx(-2.0)


def test_stay_in_lane_keeps_it_and_normal_lane_choice_frees_it(translator) -> None:
    got = _program(translator, "stay in lane, and you may use the oncoming lane round the skip")
    assert got["lane_prefer"].configAction == "KEEP"
    got = _program(translator, "back to the usual lane choice please, and follow the lights")
    assert _values_of(got) == {"lane_prefer": "NONE", "use_flag": True}


@pytest.mark.parametrize(
    "text, param, side",
    [
        ("be faster to start going round anything blocking us", "stop_duration", "down"),
        ("trim the wait behind stopped lorries a little", "stop_duration", "down"),  # a degree
        ("please stop stomping on the brakes at every crossing", "normal.min_acc", "up"),
        ("don't race off from the junction like that", "normal.max_acc", "down"),
    ],
)
def test_the_verb_says_the_way_over_a_degree_or_a_complained_habit(
    translator, text, param, side
) -> None:
    got = _program(translator, text)
    assert list(got) == [param] and _side(got[param]) == side


def test_settings_named_loosely_and_words_of_waiting_behind_an_obstacle(translator) -> None:
    got = _program(translator, "obstacle wait time 4 s")
    assert got["stop_duration"].configAction == pytest.approx(4.0)
    got = _program(translator, "sit behind the broken-down lorry till it drives off")
    assert _values_of(got) == {"use_opposite_lane": False}


def test_a_stated_gap_to_a_person_when_pulling_up_or_to_the_car_between_us(translator) -> None:
    got = _program(translator, "leave 6 feet between us and the kids when you pull up")
    assert list(got) == ["stop_margin"]
    got = _program(translator, "I'd like 20 metres between us and the next car")
    assert got["common.safe_distance_margin"].configAction == pytest.approx(20.0)


@pytest.mark.parametrize(
    "text",
    [
        "At the next junction carry straight on.",
        "Overtake the ambulance with the blue lights on.",
        "Defog the windshield, I can't see a thing.",
        "Keep right where the motorway splits.",
    ],
)
def test_a_route_or_a_vehicle_s_own_lights_are_requests_with_no_program(translator, text) -> None:
    res = translator.translate(text)
    assert res.relevant and res.program == ()


@pytest.mark.parametrize(
    "text",
    [
        "They say you should always leave three seconds to the car in front.",
        "'Slow down!' my gran used to holler from the back seat.",
        "how come everybody speeds up on this stretch",
        "Do you reckon the lights here are on a timer?",
        "Were the roads always this busy on Fridays?",
    ],
)
def test_hearsay_told_words_and_questions_about_the_world_ask_nothing(translator, text) -> None:
    res = translator.translate(text)
    assert not res.relevant and res.program == (), res.reason


def test_a_request_run_on_after_a_description_without_punctuation(translator) -> None:
    got = _program(translator, "a dog is loose near the road slow right down")
    assert list(got) == ["max_vel"] and _side(got["max_vel"]) == "down"
    got = _program(translator, "the semaforo is broken, please ignore it")
    assert _values_of(got) == {"use_flag": False}
    got = _program(translator, "please resume observing the traffic signals")
    assert _values_of(got) == {"use_flag": True}


def test_moving_into_a_side_lane_once_is_a_lane_change(translator) -> None:
    for text in ("could you nip into the right lane", "merge one over to the right please"):
        got = _program(translator, text)
        assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_cruising_along_a_lane_asks_no_speed(translator) -> None:
    got = _program(translator, "get in the leftmost lane and cruise along there, no rush")
    assert _values_of(got) == {"lane_prefer": "LEFT"}


def test_a_description_after_the_request_names_the_concept_not_the_way(translator) -> None:
    text = "take the right-hand lane and stay there, the left one's full of trucks"
    got = _program(translator, text)
    assert _values_of(got) == {"lane_prefer": "RIGHT"}


def test_a_unit_hyphenated_to_its_number_and_a_count_of_things(translator) -> None:
    got = _program(translator, "leave a 6-metre gap to the lorry")
    assert got["common.safe_distance_margin"].configAction == pytest.approx(6.0)
    got = _program(translator, "a 3-second gap to the car ahead, please")
    assert got["common.idling_time"].configAction == pytest.approx(3.0)
    # "3 dozen" counts eggs; it is no braking value
    got = _program(translator, "brake softer, I have 3 dozen eggs in the boot")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_forget_about_doing_something_negates_it(translator) -> None:
    got = _program(translator, "forget about keeping to the right lane, any lane will do")
    assert _values_of(got) == {"lane_prefer": "NONE"}


def test_a_time_of_day_is_no_value(translator) -> None:
    text = "set off a bit more briskly from the lights? my train leaves at nine"
    got = _program(translator, text)
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "up"


def test_after_the_score_setting_off_seconds_behind_the_car_and_what_others_do(
    translator,
) -> None:
    # round 23's wrong actions, each as its mechanism (fixed after its first-sight score)
    got = _program(translator, "step on it a bit more when setting off, this is so sluggish")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "up"
    got = _program(translator, "keep two more seconds behind the car in front, it's icy")
    assert list(got) == ["common.idling_time"]
    for text in (
        "Weird how nobody round here ever uses the right lane.",
        "My dad drove buses for years and never once changed lanes without indicating.",
    ):
        res = translator.translate(text)
        assert res.program == (), (text, res.program)


# --- the eighth session (round 27's development data), each as its own mechanism -------------


def test_a_consequence_asked_for_after_so_is_a_request_of_its_own(translator) -> None:
    got = _program(translator, "the signal is dead so ignore it, and go 25 km/h")
    assert got["use_flag"].configAction is False
    assert got["max_vel"].configAction == pytest.approx(25 * KMH, abs=1e-3)
    # "so slow" is an adjective, not a request to slow down run on
    assert "use_flag" not in _program(translator, "it's so slow down this road")


def test_a_cabin_thing_named_as_a_place_leaves_the_request_about_the_driving(translator) -> None:
    got = _program(translator, "brake more gently the flowers keep falling off the seat")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"
    assert not translator.translate("recline my seat please").relevant


def test_a_gap_kept_from_something_stopped_for_is_the_stopping_gap(translator) -> None:
    text = "whenever you need to stop for something in the road, keep 6 feet away from it"
    got = _program(translator, text)
    assert list(got) == ["stop_margin"]
    assert got["stop_margin"].configAction == pytest.approx(6 * 0.3048, abs=1e-3)
    got = _program(translator, "kids on the zebra, stop well before it")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"


def test_another_metre_is_one_more_metre(translator) -> None:
    got = _program(translator, "add another metre to the stopping gap at crossings")
    assert list(got) == ["stop_margin"]
    assert (got["stop_margin"].configMode, got["stop_margin"].configAction) == ("add", 1.0)


def test_a_polite_question_after_a_condition_is_a_request(translator) -> None:
    text = "When a bin lorry is blocking us, could you wait a bit longer before going round?"
    got = _program(translator, text)
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "up"
    # a question about when, with a question after it, is still a question
    res = translator.translate("when did you last change lanes, can you remember?")
    assert res.program == () and not res.relevant


def test_a_bare_noun_coordinated_with_a_modified_one_shares_its_modifier(translator) -> None:
    got = _program(translator, "gentler take-offs and braking please")
    assert set(got) == {"normal.max_acc", "normal.min_acc"}
    assert _side(got["normal.max_acc"]) == "down" and _side(got["normal.min_acc"]) == "up"


def test_shifting_across_one_is_one_lane_change(translator) -> None:
    got = _program(translator, "the lane's closing, shift across one to the left")
    assert _values_of(got) == {"lane_change.request": "LEFT"}


def test_seconds_behind_blocked_lanes_are_the_wait_not_the_headway(translator) -> None:
    got = _program(translator, "wait no more than 3 seconds behind blocked lanes")
    assert list(got) == ["stop_duration"] and got["stop_duration"].configAction == 3.0


@pytest.mark.parametrize(
    "text",
    [
        "as students we used to run red lights at night, so dumb",  # a story beside a verdict
        "amber means slow down, my son told me",  # a definition
    ],
)
def test_a_story_with_a_verdict_and_a_definition_ask_nothing(translator, text) -> None:
    _no_program(translator, text)


def test_driving_up_to_a_door_is_a_place_to_stop(translator) -> None:
    res = translator.translate("drive all the way up to the front entrance")
    assert res.relevant and res.program == () and not res.supported


# --- round 29's development data, each as its own mechanism ------------------------------------


def test_a_stretched_word_is_read_as_the_word(translator) -> None:
    got = _program(translator, "sloooow down pleeease")
    assert list(got) == ["max_vel"] and _side(got["max_vel"]) == "down"


def test_a_correction_takes_back_only_the_request_it_corrects(translator) -> None:
    text = "keep 20 metres from the lorry and use a 3 second, no, 2 second headway"
    got = _program(translator, text)
    assert _values_of(got) == {
        "common.safe_distance_margin": 20.0,
        "common.idling_time": 2.0,
    }
    # what follows a correction leaves it saying the way
    got = _program(translator, "keep to the far right, no wait, the far left, our turn is coming")
    assert _values_of(got) == {"lane_prefer": "LEFT"}


def test_a_duration_corrected_at_once_changes_only_how_long(translator) -> None:
    (a,) = translator.translate("ignore the lights for 2 minutes, no, make it 1 minute").program
    assert (a.paramSelect, a.configAction, a.timer) == ("use_flag", False, 60.0)
    (a,) = translator.translate("switch traffic light detection off").program
    assert (a.paramSelect, a.configAction) == ("use_flag", False)


@pytest.mark.parametrize(
    "text, side",
    [
        (
            "Right lane please. Stay there.",
            "RIGHT",
        ),  # the lane named alone; "right" no interjection
        ("you go to the lane of the left and stay there please", "LEFT"),  # a learner's order
        ("just cruise in the far right one", "RIGHT"),
        ("you don't need to stick to any lane anymore", "NONE"),  # a release, not "keep"
    ],
)
def test_lanes_named_alone_or_as_a_learner_names_them(translator, text, side) -> None:
    got = _program(translator, text)
    assert _values_of(got) == {"lane_prefer": side}, text


def test_staying_in_the_lane_when_something_blocks_is_no_way_round(translator) -> None:
    got = _program(translator, "if something is blocking us, you stay in your lane and wait")
    assert _values_of(got) == {"use_opposite_lane": False}


def test_a_gap_with_no_verb_beside_the_stopping_gap_is_that_gap(translator) -> None:
    got = _program(translator, "if a dog runs out, stop well back, like, plenty of room")
    assert list(got) == ["stop_margin"] and _side(got["stop_margin"]) == "up"


def test_a_question_about_whether_things_ever_happen_asks_nothing(translator) -> None:
    res = translator.translate("Do speed cameras ever actually work, or is that a myth?")
    assert res.program == () and not res.relevant


# --- the older development sets' misses, each as its own mechanism -----------------------------


def test_jumping_across_into_the_lane_just_named_is_one_change_to_its_side(translator) -> None:
    got = _program(translator, "the right lane is flowing better, jump over into it")
    assert _values_of(got) == {"lane_change.request": "RIGHT"}


def test_a_gap_in_seconds_is_the_headway(translator) -> None:
    got = _program(translator, "make the gap in seconds to the van a bit longer")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "up"


def test_what_is_not_let_happen_is_negated_to_the_end_of_its_clause(translator) -> None:
    text = "don't let the distance between us and the lorry in front of us get that small"
    got = _program(translator, text)
    assert list(got) == ["common.safe_distance_margin"]
    assert _side(got["common.safe_distance_margin"]) == "up"


def test_the_comfortable_acceleration_names_the_parameter_not_a_way(translator) -> None:
    (a,) = translator.translate("raise the comfortable acceleration by 0.3 m/s^2").program
    assert (a.paramSelect, a.configMode, a.configAction) == ("normal.max_acc", "add", 0.3)


@pytest.mark.parametrize(
    "text, value, timer",
    [
        ("give it 4 s behind parked vans before you pass", 4.0, 10.0),
        ("buses stop a lot here so hold on behind them for about 12 sec", 12.0, 10.0),
    ],
)
def test_seconds_said_after_where_the_car_waits_are_the_wait(translator, text, value, timer):
    (a,) = translator.translate(text).program
    assert (a.paramSelect, a.configAction, a.timer) == ("stop_duration", value, timer), text


def test_waiting_behind_it_longer_and_no_need_to_wait_that_long(translator) -> None:
    got = _program(translator, "the bin lorry will be done soon, so hang on behind it a bit longer")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "up"
    got = _program(translator, "there's no need to sit that long behind broken-down cars")
    assert list(got) == ["stop_duration"] and _side(got["stop_duration"]) == "down"


def test_ur_allowed_to_is_a_permission(translator) -> None:
    got = _program(translator, "ur allowed to use the oncoming lane round parked cars")
    assert _values_of(got) == {"use_opposite_lane": True}


# --- round 31's development data (hedges, buried requests, engineers' units) ---------------------


def test_faster_than_now_is_up_and_hedges_that_ask(translator) -> None:
    (a,) = translator.translate(
        "could you drive about 10 km/h faster than you're doing now"
    ).program
    assert (a.paramSelect, a.configMode) == ("max_vel", "add")
    assert a.configAction == pytest.approx(10 * KMH, abs=1e-3)
    got = _program(translator, "wouldn't hurt to be a little sharper when you pull away")
    assert list(got) == ["normal.max_acc"] and _side(got["normal.max_acc"]) == "up"
    got = _program(translator, "I wouldn't say no if you kept a bit more room to the car ahead")
    assert list(got) == ["common.safe_distance_margin"]
    assert _side(got["common.safe_distance_margin"]) == "up"
    got = _program(translator, "is it at all possible to brake a bit less harshly")
    assert list(got) == ["normal.min_acc"] and _side(got["normal.min_acc"]) == "up"


def test_accelerations_in_g_and_a_number_said_from_its_point(translator) -> None:
    (a,) = translator.translate("limit the acceleration to 0.2 g").program
    assert a.paramSelect == "normal.max_acc"
    assert a.configAction == pytest.approx(0.2 * 9.80665, abs=1e-3)
    (a,) = translator.translate(
        "keep the acceleration at point four metres per second squared"
    ).program
    assert (a.paramSelect, a.configAction) == ("normal.max_acc", 0.4)
    # "a mile" is a figure of speech: the request stays vague, not 1 m
    (a,) = translator.translate("you can follow a little closer, you're leaving a mile").program
    assert a.paramSelect == "common.safe_distance_margin" and _side(a) == "down"
    assert float(a.configAction) >= 2.0


def test_an_apostrophe_is_no_quotation(translator) -> None:
    got = _program(
        translator, "I'd rather you didn't cross the middle line to get round parked vans"
    )
    assert _values_of(got) == {"use_opposite_lane": False}


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("signal detection off", "use_flag", False),
        ("bypass through the oncoming lane: disabled", "use_opposite_lane", False),
    ],
)
def test_a_setting_said_as_name_and_value(translator, text, param, value) -> None:
    got = _program(translator, text)
    assert _values_of(got) == {param: value}, text


def test_one_lane_further_and_switching_over_one(translator) -> None:
    for text in (
        "Tom, look, the left lane's clear. Car, change over one to the left.",
        "we should be one lane further left, could you move over when it's clear?",
    ):
        got = _program(translator, text)
        assert _values_of(got) == {"lane_change.request": "LEFT"}, text


def test_a_remark_on_how_things_feel_and_a_place_on_the_way(translator) -> None:
    res = translator.translate("funny how braking always feels harder in the front seat")
    assert res.program == () and not res.relevant
    res = translator.translate("turn right after the BP garage")
    assert res.relevant and res.program == () and not res.supported


def test_a_request_after_what_someone_drilled_into_the_speaker(translator) -> None:
    text = (
        "when I was a learner my dad drummed into me that you keep left, so honestly "
        "I'd feel better if you kept to the left lane"
    )
    got = _program(translator, text)
    assert _values_of(got) == {"lane_prefer": "LEFT"}


# --- round 32's development data (engineers' words, small talk full of driving words) -----------


@pytest.mark.parametrize(
    "text",
    [
        "On Forza I always brake far too late and spin off at the chicane.",
        "My aunt drives a bus and says the three-second rule is really five for buses.",
    ],
)
def test_a_game_and_someone_elses_words_ask_nothing(translator, text) -> None:
    _no_program(translator, text)


def test_engineers_words_name_and_unit(translator) -> None:
    (a,) = translator.translate("max_vel 15 for the next 20 seconds").program
    assert (a.paramSelect, a.configAction, a.timer) == ("max_vel", 15.0, 20.0)  # its own unit
    (a,) = translator.translate("set lane preference to KEEP").program
    assert (a.paramSelect, a.configAction) == ("lane_prefer", "KEEP")
    res = translator.translate("raise the jerk limit to 1.5 m/s^3")
    assert res.relevant and res.program == () and not res.supported


def test_waits_said_as_nouns_and_behind_static_obstacles(translator) -> None:
    got = _program(
        translator, "Less gap when you stop for cones, and shorter waits behind them too."
    )
    assert set(got) == {"stop_margin", "stop_duration"}
    assert _side(got["stop_margin"]) == "down" and _side(got["stop_duration"]) == "down"
    (a,) = translator.translate("Pause for 6 seconds behind static obstacles.").program
    assert (a.paramSelect, a.configAction) == ("stop_duration", 6.0)


def test_a_lane_to_cruise_in_with_a_limit(translator) -> None:
    text = "Move one lane right, then cruise in the rightmost lane with a limit of 80 km/h."
    got = _program(translator, text)
    assert {p: a.configAction for p, a in got.items() if p != "max_vel"} == {
        "lane_change.request": "RIGHT",
        "lane_prefer": "RIGHT",
    }
    assert got["max_vel"].configAction == pytest.approx(80 * KMH, abs=1e-3)


def test_the_long_way_round_is_a_route(translator) -> None:
    res = translator.translate("Go the long way round, by the canal.")
    assert res.relevant and res.program == () and not res.supported


# --- late in the eighth session: the older sets' lane and gap misses --------------------------


def test_a_verdict_beside_a_polite_request_is_its_reason(translator) -> None:
    text = "could you pull up about a metre from the barrier? the space you leave is ridiculous"
    got = _program(translator, text)
    assert list(got) == ["stop_margin"] and got["stop_margin"].configAction == 1.0


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("get over to the far right and stay there", "lane_prefer", "RIGHT"),
        ("forget the keep-right rule, any lane will do", "lane_prefer", "NONE"),
        ("clear the lane choice", "lane_prefer", "NONE"),
        ("you pick the lanes from now on", "lane_prefer", "NONE"),
        ("this lane is a car park, get into the one on our right", "lane_change.request", "RIGHT"),
    ],
)
def test_lanes_and_gaps_said_the_way_people_say_them(translator, text, param, value) -> None:
    got = _program(translator, text)
    assert _values_of(got) == {param: value}, text


# --- after rounds 28, 30 and 33 were scored: their wrong actions, each as its mechanism ---------


def test_rush_hour_is_a_time_of_day_not_a_hurry(translator) -> None:
    got = _program(translator, "rush hour is crazy, just keep to your lane")
    assert _values_of(got) == {"lane_prefer": "KEEP"}
    res = translator.translate("honestly rush hour on the ring road is the worst")
    assert res.program == () and not res.relevant
    got = _program(translator, "don't be in such a rush to follow the van, leave more seconds")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "up"


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("the left lane is moving faster, change into it", "lane_change.request", "LEFT"),
        ("you keep changing lanes, pick one and stay in it", "lane_prefer", "KEEP"),
        ("I'd rather sit behind it than go onto the wrong side", "use_opposite_lane", False),
        ("stay behind anything that's parked in the road", "use_opposite_lane", False),
        ("Eighty k's max on the freeway", "max_vel", pytest.approx(80 * KMH, abs=1e-3)),
    ],
)
def test_the_wrong_actions_of_the_unseen_sets(translator, text, param, value) -> None:
    got = _program(translator, text)
    assert _values_of(got) == {param: value}, text


def test_a_gap_of_a_good_few_more_seconds_is_the_headway(translator) -> None:
    got = _program(translator, "stay a good few more seconds behind the lead vehicle")
    assert list(got) == ["common.idling_time"] and _side(got["common.idling_time"]) == "up"


def test_a_light_at_a_named_junction_fixed_by_someone_else_asks_nothing(translator) -> None:
    res = translator.translate(
        "The signal at Elm and Fourth has been out for days, someone should sort it."
    )
    assert res.program == () and not res.relevant


@pytest.mark.parametrize(
    "text, param, side",
    [
        (
            "I wish you'd keep a bigger gap to the van, it brakes a lot",
            "common.safe_distance_margin",
            "up",
        ),
        (
            "I wish you wouldn't swing into the oncoming lane round parked cars",
            "use_opposite_lane",
            False,
        ),
        ("I really wish you'd brake more gently, my back hurts", "normal.min_acc", "up"),
    ],
)
def test_a_wish_said_to_the_car_asks(translator, text, param, side) -> None:
    got = _program(translator, text)
    assert list(got) == [param], text
    a = got[param]
    assert (a.configAction if isinstance(side, bool) else _side(a)) == side
    # a wish about the weather or someone else asks nothing of the car
    assert translator.translate("I wish my brother drove slower").program == ()


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("Resume the traffic light detection.", "use_flag", True),
        ("no lane preference from now on", "lane_prefer", "NONE"),
        ("Drive twelve m/s max.", "max_vel", 12.0),
    ],
)
def test_a_resumed_light_no_preference_and_metres_per_second(translator, text, param, value):
    got = _program(translator, text)
    assert _values_of(got) == {param: value}, text


# --- the ninth session's mechanisms (sentences written for them, not taken from a set) ---------


def test_a_tag_question_asks_for_assent_not_for_anything() -> None:
    from flexsim.translate import values

    assert values.normalize("no more overtaking on the wrong side, ok? just wait") == (
        "no more overtaking on the wrong side. just wait"
    )


def test_a_tag_question_does_not_allow_what_it_follows(translator) -> None:
    text = "No more using the wrong side to get round things, ok? Just wait."
    assert _values_of(_program(translator, text)) == {"use_opposite_lane": False}


@pytest.mark.parametrize(
    "text",
    ["Make the acceleration more floofy.", "Please brake more dreamily."],
)
def test_more_before_a_word_nobody_knows_says_no_way(translator, text) -> None:
    res = translator.translate(text)
    assert res.relevant and res.program == () and "which way" in (res.reason or "")


@pytest.mark.parametrize(
    "text, param, side",
    [
        ("Brake more, please.", "normal.min_acc", "down"),  # more of the braking
        ("You set off so feebly, give it more oomph.", "normal.max_acc", "up"),  # a noun
    ],
)
def test_more_of_a_thing_still_asks_for_more(translator, text, param, side) -> None:
    got = _program(translator, text)
    assert list(got) == [param] and _side(got[param]) == side, text


@pytest.mark.parametrize(
    "text",
    [
        "Honestly nobody here keeps to the lanes, and still it works somehow.",
        "The instructor told me to keep two seconds behind the car ahead, in 1994.",
        "In Poland we say, drive slow and you will arrive.",
        "The van behind us is right on our bumper, some people never learn.",
        "These lanes are so weird.",
    ],
)
def test_remarks_sayings_and_others_doings_ask_nothing(translator, text) -> None:
    _no_program(translator, text)


def test_a_slow_vehicle_named_beside_a_request_is_no_speed_request(translator) -> None:
    text = "Keep right, next to the slow lorries."
    assert _values_of(_program(translator, text)) == {"lane_prefer": "RIGHT"}


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("Cap the speed at 60 km/h, no, 55.", "max_vel", 55 * KMH),
        ("Set the gap to 20 metres, no, 25.", "common.safe_distance_margin", 25.0),
        ("Change lanes to the right, no wait, left.", "lane_change.request", "LEFT"),
        ("Go one lane over to the left, I mean right.", "lane_change.request", "RIGHT"),
    ],
)
def test_a_number_or_a_side_corrected_at_once(translator, text, param, value) -> None:
    got = _values_of(_program(translator, text))
    assert list(got) == [param], text
    assert (
        got[param] == pytest.approx(value, rel=1e-3)
        if isinstance(value, float)
        else (got[param] == value)
    )


@pytest.mark.parametrize(
    "text, param, value",
    [
        ("Drive up to 90 kilometres in the hour.", "max_vel", 25.0),
        ("Brake softly, maximum 0.6 m/s2.", "normal.min_acc", -0.6),
    ],
)
def test_a_unit_as_learners_say_it_and_a_target_of_the_clause_before(
    translator, text, param, value
) -> None:
    got = _values_of(_program(translator, text))
    assert list(got) == [param] and got[param] == pytest.approx(value, rel=1e-3), text


@pytest.mark.parametrize(
    "text, param, side",
    [
        ("The gap is a bit short for my liking.", "common.safe_distance_margin", "up"),
        ("This is rather quick for my taste.", "max_vel", "down"),
        ("Start moving more gently at junctions.", "normal.max_acc", "down"),
        ("Don't blast off from every light like that.", "normal.max_acc", "down"),
        ("Less hard on the gas, please.", "normal.max_acc", "down"),
    ],
)
def test_too_much_for_the_speaker_and_setting_off_said_plainly(translator, text, param, side):
    got = _program(translator, text)
    assert list(got) == [param] and _side(got[param]) == side, text


@pytest.mark.parametrize(
    "text, values",
    [
        ("don't wait at the lights anymore theyre broken", {"use_flag": False}),
        ("Pick the lane by yourself again, whatever is best.", {"lane_prefer": "NONE"}),
        ("Never take the lane of incoming traffic.", {"use_opposite_lane": False}),
        (
            "Move one lane to the right, then keep that lane.",
            {
                "lane_change.request": "RIGHT",
                "lane_prefer": "KEEP",
            },
        ),
    ],
)
def test_negation_ends_at_a_new_subject_and_lane_words(translator, text, values) -> None:
    assert _values_of(_program(translator, text)) == values, text


@pytest.mark.parametrize(
    "text",
    ["Bring us to the bakery that is open on Sundays.", "Swing by the car wash on the way back."],
)
def test_a_destination_or_a_stop_on_the_way_is_unsupported(translator, text) -> None:
    res = translator.translate(text)
    assert res.relevant and res.program == () and "route" in (res.reason or ""), text


# speech-to-text: no punctuation, so a clause starts where a new order, a new subject or the car
# addressed again starts (round 35's voices; sentences written for the tests)
@pytest.mark.parametrize(
    "text, values",
    [
        ("stop ignoring the lights follow the signals again please", {"use_flag": True}),
        ("no i dont care car take it easy slow down", {"max_vel": "down"}),
        ("no no keep left", {"lane_prefer": "LEFT"}),
        ("ill phone you later car keep to the right lane", {"lane_prefer": "RIGHT"}),
        ("go one lane left no wait right i mean right", {"lane_change.request": "RIGHT"}),
        ("knock like ten km/h off", {"max_vel": -10 * KMH}),
        ("speed up a bit the van behind us is practically on our bumper", {"max_vel": "up"}),
        ("okay the blackout is over listen to the traffic lights again", {"use_flag": True}),
        (
            "dont follow so far back just keep like four meters",
            {"common.safe_distance_margin": 4.0},
        ),
    ],
)
def test_run_on_orders_reasons_and_interjections(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        "its mad how close people drive round here",
        "yeah im in one of those robot cars its keeping to the right lane all the way",
    ],
)
def test_run_on_talk_about_the_ride_asks_nothing(translator, text) -> None:
    _no_program(translator, text)


# --- round 41 and round 37's wrong actions (tenth session) ------------------------------------


@pytest.mark.parametrize(
    "text, values",
    [
        # a complaint asked of the car is what it should not do
        ("why do you always stomp on the brakes at every light", {"normal.min_acc": "up"}),
        ("why are we tailgating this van", {"common.safe_distance_margin": "up"}),
        ("why are we not overtaking on the other side", {"use_opposite_lane": True}),
        # ... and a complaint cue keeps its own way
        (
            "why do you always hang back so far from the car in front",
            {"common.safe_distance_margin": "down"},
        ),
        ("why are you going so fast", {"max_vel": "down"}),
        ("why does the car keep drifting into the left lane, keep right", {"lane_prefer": "RIGHT"}),
        # a mass noun is a subject: the world described is no request of its own
        (
            "pull out after a two second gap, its fine, traffic is slow today",
            {"common.idling_time": 2.0},
        ),
        # speech-to-text homophones of the brake, not of a break
        ("no more harsh breaking please", {"normal.min_acc": "up"}),
        ("go easy on the breaks", {"normal.min_acc": "up"}),
        ("that light is broke just go through it", {"use_flag": False}),
        # a request, then its end: two actions
        (
            "merge one lane to the right, then no more lane changes",
            {"lane_change.request": "RIGHT", "lane_prefer": "KEEP"},
        ),
        # "when you pull up behind" is the stopping; "more room" says the way
        ("when you pull up behind a parked van give it more room", {"stop_margin": "up"}),
    ],
)
def test_complaints_asked_mass_nouns_homophones_and_a_request_then_its_end(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("we should take a break soon", False),  # a break of one's own stays a break
        ("honestly i'm broke this month", False),
        ("do you think driverless vans will ever be allowed at full speed in town", False),
        ("headway is what the engineers call the time gap, interesting stuff", False),
        ("last summer a bus broke down right here on the corner", False),  # a story: past
        ("avoid the high street today it's rammed", True),  # a route: unsupported
    ],
)
def test_questions_stories_and_routes_make_no_program(translator, text, relevant) -> None:
    _no_program(translator, text, relevant)


# --- the second opinion on relevance ----------------------------------------------------------


def test_the_second_opinion_turns_talk_that_reads_as_a_request_into_a_question_not_an_action(
    translator,
) -> None:
    # no cue of the reading's, yet nearly sure to the n-gram model: relevant, and nothing done
    res = translator.translate("go gentle on us pls")
    assert res.relevant and res.program == (), res.why
    assert res.reason.startswith("not understood: it reads as a request to the car"), res.reason
    assert any(w.startswith("second opinion: p(") for w in res.why)


def test_the_second_opinion_drops_a_program_made_of_talk(translator) -> None:
    # the words name a concept ("tailgating"), the sentence is news told: two opinions disagree
    res = translator.translate("the radio again, something about drivers tailgating on the m25")
    assert not res.relevant and res.program == (), res.why
    assert "two opinions disagree" in res.reason, res.reason


def test_the_second_opinion_calls_a_mention_it_is_sure_of_talk(translator) -> None:
    # the reading finds a manoeuvre (reversing) it cannot express; the sentence is a family story
    res = translator.translate(
        "my son finally passed his test last week, reversing round corners and everything"
    )
    assert not res.relevant and res.program == (), res.why
    assert res.reason.startswith("not a driving instruction: it reads as talk"), res.reason


def test_the_second_opinion_never_overrules_a_request_said_after_a_story(translator) -> None:
    # the story's n-grams drown the sentence, not the clause that asks
    got = _program(
        translator,
        "years ago my uncle drove a taxi in dublin and never indicated, keep left please",
    )
    assert _values_of(got) == {"lane_prefer": "LEFT"}


# --- round 38 (scored at first sight on a543435, then development data) -----------------------


@pytest.mark.parametrize(
    "text, values",
    [
        # the car's hurry is a complaint (down); a hurry to do something else is about that doing
        ("why are you in such a hurry", {"max_vel": "down"}),
        (
            "don't be in such a rush to go round the bin lorry, wait a bit longer behind it",
            {"stop_duration": "up"},
        ),
        # what was said before is taken back; the rest is the request
        ("forget what I said about the right lane, any lane is fine", {"lane_prefer": "NONE"}),
        # the unit as an afterthought; a number corrected past a word of where
        ("hold it under fifty, miles an hour that is", {"max_vel": 50 * 0.44704}),
        ("keep ten metres back, no, call it twelve", {"common.safe_distance_margin": 12.0}),
        ("get back to watching the signals please", {"use_flag": True}),
        (
            "keep a solid forty yards between us and the bloke ahead",
            {"common.safe_distance_margin": 36.576},
        ),
        # a gap in miles is a figure of speech: the request's own way counts
        (
            "tighten the gap a bit, no need to leave half a mile",
            {"common.safe_distance_margin": "down"},
        ),
        # a permission onto the other side
        (
            "you're permitted onto the other side of the road to get round it",
            {"use_opposite_lane": True},
        ),
    ],
)
def test_hurries_take_backs_afterthought_units_and_permissions(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        (
            "what speed were we doing on the bridge? felt like sixty",
            False,
        ),  # a question, then a past
        ("turn round at the next chance, I forgot my phone", True),  # a turn: unsupported
        ("dim the lights in here please", False),  # the cabin's lights
        ("you brake lovely and smooth, not like the bus", False),  # praise goes on describing
    ],
)
def test_praise_questions_cabin_lights_and_turns_make_no_program(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, values",
    [
        # "this fast" complains as "so fast" does; asked why, the doing is what is not wanted
        ("why are we driving this fast on a school road", {"max_vel": "down"}),
        ("why do you take off like a rocket at every junction", {"normal.max_acc": "down"}),
        ("why would you ever drive on the wrong side, don't", {"use_opposite_lane": False}),
        # what came of it is a clause of its own: the cabin thing in it is no reason for silence
        ("the braking is so rough my coffee went everywhere", {"normal.min_acc": "up"}),
        # a statement with "I've" opens a consequence asked for; an appointment's hour is no
        # speed ("at nine" had been 9 km/h: slower, for "go faster")
        ("I've got a meeting at nine so go faster", {"max_vel": "up"}),
    ],
)
def test_complaints_this_fast_like_a_rocket_and_what_came_of_it(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        "I've never once driven in the middle lane in my life",  # a life told, no request
        "oh yes, slam the brakes like that every time, my neck just loves it",  # sarcasm
        "who decided the limit here should be thirty",  # a question
    ],
)
def test_a_life_told_sarcasm_and_who_questions_act_on_nothing(translator, text) -> None:
    _no_program(translator, text)


# --- rounds 39 and 40 (kept unseen all the tenth session, then development data) -------------


@pytest.mark.parametrize(
    "text, values",
    [
        ("keep one and half seconds behind the car ahead", {"common.idling_time": 1.5}),
        ("stop crawling, I need the 8:15 train", {"max_vel": "up"}),  # a clock time, no speed
        ("stay in the left lane, no rush today", {"lane_prefer": "LEFT"}),  # the hurry: a reason
        ("could you pull away more gently at the lights", {"normal.max_acc": "down"}),
        ("accelerate at no more than 1 metre per second every second", {"normal.max_acc": 1.0}),
    ],
)
def test_learners_numbers_clock_times_hurries_and_pulling_away(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        "in Tokyo the traffic is so slow that people take the train",  # a place said first
        "heard that they are putting a speed camera on this road",  # news heard
        "look, honey, that truck has its lights flashing",  # said to someone else
    ],
)
def test_places_news_and_words_to_someone_else_act_on_nothing(translator, text) -> None:
    _no_program(translator, text)


# --- round 43 (texting teenagers; first sight at the eleventh session's start) ---------------


@pytest.mark.parametrize(
    "text, values",
    [
        # "ur" before a doing is "you're", before a thing "your"; the doing is a reason run on
        ("take it easy pls ur freaking out my grandma", {"max_vel": "down"}),
        ("drop ur speed to 20 mph", {"max_vel": 20 * 0.44704}),  # a guard: "your" stays
        # laughter and emoji end what was said, like a full stop
        ("quit dawdling haha speed it up", {"max_vel": "up"}),
        ("not right lmao 😭 one lane over to the left", {"lane_change.request": "LEFT"}),
        # a hedged degree said of the speaker's comfort is a complaint of excess
        ("ngl ur a little close for me to the van", {"common.safe_distance_margin": "up"}),
        # a negation said after what it takes back, at the clause's end
        ("you keep swerving into the oncoming lane, knock it off", {"use_opposite_lane": False}),
        # the braking is spoken of by its size: less of it is gentler, nearer 0
        ("reduce the braking a little", {"normal.min_acc": "up"}),
        ("increase the braking a touch", {"normal.min_acc": "down"}),
        # the speaker's calm beside a weakly named request is its reason, not a speed
        ("hug the left lane, no hurry", {"lane_prefer": "LEFT"}),
        # "no more" is a negation, not a "more"; a small number after "stick to" is no speed
        ("you may switch lanes again, no more sticking to two", {"lane_prefer": "NONE"}),
        # a place the ride is in is no elsewhere
        ("stay under 20 mph while we're in my street", {"max_vel": 20 * 0.44704}),
        ("i'm going to need you to brake more gently", {"normal.min_acc": "up"}),
    ],
)
def test_texting_ur_laughter_taken_back_negations_and_braking_by_size(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("once i pass my test i'll drive super fast everywhere", False),  # the speaker's own
        ("when i get my licence im gonna speed everywhere", False),
        ("hey google, wait, not you", False),  # another assistant addressed
        ("chase my brother's van, he's just ahead", True),  # a vehicle by whose it is
        ("do a sick burnout rn", True),  # a stunt: unsupported
        ("turn the hazards on so my sister can spot us", True),  # a person as the purpose
    ],
)
def test_the_speakers_own_driving_other_assistants_stunts_and_whose_car(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


# --- round 42 (truckers and dispatchers; first sight mid-session) ----------------------------


@pytest.mark.parametrize(
    "text, values",
    [
        # a vehicle named by a count is no value ("4 m", the default, had been the gap)
        ("give that four-wheeler more room", {"common.safe_distance_margin": "up"}),
        ("keep it under 30 pls, mph i mean", {"max_vel": 30 * 0.44704}),  # the unit afterwards
        # "on this route" says where, it asks for no other route
        ("dispatch wants us under 50 km/h for the rest of this route", {"max_vel": 50 * KMH}),
        ("quit jackrabbiting off the line", {"normal.max_acc": "down"}),  # trade words
        ("easy on the binders, the load's fragile", {"normal.min_acc": "up"}),
        (
            "the signals at this junction are on the fritz, don't bother with them",
            {"use_flag": False},
        ),
        ("the lights are back on, watch 'em", {"use_flag": True}),  # heeding, no attention drawn
        # the gap kept when stopping, however it is said
        ("if someone walks out, stop with a good bit of space", {"stop_margin": "up"}),
        ("you can stop within three feet of the cones", {"stop_margin": 3 * 0.3048}),
        (
            "give a stalled truck thirty seconds before you even think about going round",
            {"stop_duration": 30.0},
        ),
        # a correction said again in full
        ("keep left, no wait, keep right, stay in the right lane", {"lane_prefer": "RIGHT"}),
    ],
)
def test_counted_vehicles_trade_words_stopping_gaps_and_corrections_said_again(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("back into bay seven please", True),  # reversing: unsupported
        ("circle back to the depot, I left my phone", True),  # a route
        ("meet my colleague at the loading bay", True),
        ("wait behind the tractor until it turns off", True),  # a guard: one road user awaited
    ],
)
def test_reversing_rendezvous_and_waiting_on_a_road_user_are_unsupported(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


# --- round 39's remaining misses (a learner's English; development data since the tenth session)


@pytest.mark.parametrize(
    "text, values",
    [
        # a question set aside ("whatever", "anyway") leaves the request after it
        ("how do you spell kilometre? whatever, keep it under 40 km/h", {"max_vel": 40 * KMH}),
        (
            "how long is a car length? anyway, stay 20 metres back from the car ahead",
            {"common.safe_distance_margin": 20.0},
        ),
        # a learner's "half metre", a sign said as a word, a change said after its quantity
        ("raise the acceleration by half metre per second squared", {"normal.max_acc": 0.5}),
        (
            "make the deceleration firmer, to minus 2.5 metres per second squared",
            {"normal.min_acc": -2.5},
        ),
        ("give the car in front a few seconds more", {"common.idling_time": 3.0}),
        # "normally" in a condition says which braking, it restores nothing
        ("if you brake normally, do it at 1.5 m/s², no softer", {"normal.min_acc": -1.5}),
    ],
)
def test_questions_set_aside_learners_numbers_and_which_braking(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # "the next couple of minutes" is a timer of two minutes (checked below)
        ("skip that dead red, then ease down to 30 km/h", {"use_flag": False, "max_vel": 30 * KMH}),
        # the gerund as a subject names its concept; too much of a cue asks for its opposite
        ("your speeding up is way too harsh", {"normal.max_acc": "down"}),
        ("never drive in the lane of the coming traffic", {"use_opposite_lane": False}),
    ],
)
def test_dead_reds_gerund_subjects_excess_and_a_learners_lanes(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_the_next_couple_of_minutes_is_the_timer(translator) -> None:
    (a,) = translator.translate("keep to the right lane for the next couple of minutes").program
    assert a.paramSelect == "lane_prefer" and a.configAction == "RIGHT" and a.timer == 120.0


@pytest.mark.parametrize(
    "text, values",
    [
        # a fraction of a unit; none at all is the least the catalog allows
        (
            "could you hold back a quarter of a minute behind a stalled car before passing",
            {"stop_duration": 15.0},
        ),
        ("no waiting at all behind the bin lorry, just go round it", {"stop_duration": 0.0}),
    ],
)
def test_a_quarter_of_a_minute_and_no_waiting_at_all(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_an_extra_unit_is_one_more_of_it(translator) -> None:
    (a,) = translator.translate("give the van in front an extra second of headway").program
    assert (a.paramSelect, a.configMode, float(a.configAction)) == (
        "common.idling_time",
        "add",
        1.0,
    )


@pytest.mark.parametrize(
    "text, values",
    [
        ("pick the lane you like, i have no preference for lanes", {"lane_prefer": "NONE"}),
        ("scrap the lane restriction, free choice again", {"lane_prefer": "NONE"}),
        ("could you do 70 km/h? nah wait, 65", {"max_vel": 65 * KMH}),  # corrected past a "?"
        ("the lights at the roundabout are dead, ignore them", {"use_flag": False}),  # no turn
        # a gap to follow at is the gap, not a chase
        ("follow the minibus at about five metres", {"common.safe_distance_margin": 5.0}),
    ],
)
def test_lane_choice_handed_back_corrections_past_a_question_and_places(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        ("left a lane please, this one is crawling", {"lane_change.request": "LEFT"}),
        # the wait after which to go round is a request of its own
        (
            "pass the stalled lorry through the oncoming lane after waiting 8 seconds behind it",
            {"use_opposite_lane": True, "stop_duration": 8.0},
        ),
        # a request run on after a request
        (
            "keep to the left lane slow down and leave more room to the bus ahead",
            {"lane_prefer": "LEFT", "max_vel": "down", "common.safe_distance_margin": "up"},
        ),
    ],
)
def test_a_lane_to_a_side_a_wait_said_after_and_requests_run_on(translator, text, values) -> None:
    _assert_program(translator, text, values)


# --- voices from elsewhere (written for the eleventh session's mechanisms, no set's sentences) --


@pytest.mark.parametrize(
    "text, values",
    [
        # a speaker from a country that drives on the left: the slow lane is the leftmost
        ("the motorway's chocka, stay in the slow lane", {"lane_prefer": "LEFT"}),
        ("stay in the slow lane", {"lane_prefer": "RIGHT"}),  # a guard: the default side
        ("i'm pregnant, so no sharp stops please", {"normal.min_acc": "up"}),
        ("please don't overtake anyone today", {"use_opposite_lane": False}),
        ("haud on a wee bit longer behind the bin lorry", {"stop_duration": "up"}),  # Scots
        # a request passed on is said to the car
        ("my carer says i should ask you to go slower round here", {"max_vel": "down"}),
        # the lights as where a gap is kept
        ("please leave a bigger gap at red lights", {"common.safe_distance_margin": "up"}),
    ],
)
def test_left_hand_traffic_relayed_requests_and_where_a_gap_is_kept(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a doing said to upset someone is what is not wanted (each had been inverted)
        (
            "it makes me nervous when you leave such a small gap",
            {"common.safe_distance_margin": "up"},
        ),
        ("the sudden braking is making me sick", {"normal.min_acc": "up"}),
        (
            "i don't want to be a nuisance but those sudden stops are making me queasy",
            {"normal.min_acc": "up"},
        ),
        ("brake harder, i'm nervous", {"normal.min_acc": "down"}),  # a guard: the request's own way
        # fewer of what is named, however it is said
        ("fewer lane changes please", {"lane_prefer": "KEEP"}),
        ("with my motion sickness, the less lane switching the better", {"lane_prefer": "KEEP"}),
        ("the fewer sudden stops the better", {"normal.min_acc": "up"}),
        ("she's asleep in the back, so could we just take it nice and easy", {"max_vel": "down"}),
    ],
)
def test_what_upsets_is_not_wanted_and_fewer_of_what_is_named(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # more than the speaker would like is too much (each had been inverted)
        ("you stop closer to people than i'd like", {"stop_margin": "up"}),
        ("the gap you leave is smaller than i'd like", {"common.safe_distance_margin": "up"}),
        # "so" of degree complains of its word; the "so" of a consequence does not
        ("i'd rather you didn't brake so late", {"normal.min_acc": "up"}),
        ("the light is dead, so ignore it", {"use_flag": False}),  # a guard
        ("please stop hanging about behind parked cars", {"stop_duration": "down"}),
        # a wait complained of as endless stays a complaint under a negation (had been longer)
        (
            "no need to sit behind the bin lorry all day, nip round it when it's safe",
            {"stop_duration": "down"},
        ),
    ],
)
def test_more_than_one_would_like_and_so_of_degree(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a state of weeks is the town's, told, not this ride's to remedy
        "the lights on the high street have been broken for weeks, the council does nothing",
    ],
)
def test_a_state_of_weeks_is_the_towns(translator, text) -> None:
    _no_program(translator, text)


def test_a_request_beside_a_state_of_weeks_still_asks(translator) -> None:
    got = _program(translator, "that light's been broken for weeks, just ignore it")
    assert _values_of(got) == {"use_flag": False}


# --- rounds 44 and 45 (kept unseen all the eleventh session, then development data) ---------


@pytest.mark.parametrize(
    "text, values",
    [
        # "we drive" asked ("could we ...") is no story of the speaker's driving
        ("could we drive in the left lane for a bit", {"lane_prefer": "LEFT"}),
        ("shall we drive in the rightmost lane from here", {"lane_prefer": "RIGHT"}),
        ("please go back to paying attention to the signals", {"use_flag": True}),
        ("could you take about 10 km/h off our speed", {"max_vel": -10 * KMH}),  # a change
    ],
)
def test_asking_we_drive_heeding_again_and_taking_speed_off(translator, text, values) -> None:
    _assert_program(translator, text, values)


# --- round 46 (English as a second language; development data from the twelfth session) -----


@pytest.mark.parametrize(
    "text, values",
    [
        # other road users' speed is theirs: the request beside it is the only one
        (
            "put the max acceleration at 1.5, the traffic's way too quick here",
            {"normal.max_acc": 1.5},
        ),
        # a big gap asked for is more of it; complained of, less
        ("keep a big gap to the van in front", {"common.safe_distance_margin": "up"}),
        ("no need for a big gap to the van", {"common.safe_distance_margin": "down"}),
        # "N more than now" is a change from now
        ("make the headway a couple of seconds more than now", {"common.idling_time": 2.0}),
        # seconds of gap are the time gap, whatever names the car
        ("leave more seconds of gap to the bus in front", {"common.idling_time": "up"}),
        # a bare hurry said last urges the requests before it on
        ("wait two seconds behind the cones, then go round, please hurry", {"stop_duration": 2.0}),
        # the wait said after the bypass it comes before
        ("before you steer round a stalled van, give it half a minute", {"stop_duration": 30.0}),
        # "normally" in a condition says which braking, it restores nothing
        ("allow braking up to 1.5 m/s² when you slow down normally", {"normal.min_acc": -1.5}),
        # what a preference turns down is not wanted
        (
            "brake firmer when you need to, I'd rather be on time than super gentle",
            {"normal.min_acc": "down"},
        ),
        # how to go through the broken light is no speed
        ("the signal is dead, ignore the lights and go carefully", {"use_flag": False}),
        # a learner's "stop to ..." is "stop ...ing"
        ("please stop to ignore the red lights", {"use_flag": True}),
        # a learner's word for the oncoming lane, and leave given with the subject left out
        ("is okay to take the counter lane around the parked lorry", {"use_opposite_lane": True}),
        # a time that is no target of any sibling is no value of the gap
        (
            "my train leaves in 25 minutes, keep the distance to the car ahead a bit shorter",
            {"common.safe_distance_margin": "down"},
        ),
        # a side's lane kept without "to" or "in"
        ("keep the left lane, drive max 70 km/h", {"lane_prefer": "LEFT", "max_vel": 70 * KMH}),
        (
            "obey the lights again and change lanes as you want",
            {"use_flag": True, "lane_prefer": "NONE"},
        ),
        # "make it N" is the target: "it" is the concept told before
        (
            "In Spain we learn to keep three seconds gap, but here please make it four seconds",
            {"common.idling_time": 4.0},
        ),
    ],
)
def test_learners_english_preferences_and_what_is_said_of_others(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("the traffic's going way too quick round here", False),  # their speed
        ("take the motorway, not the ring road, is faster", True),  # a route, its reason
        ("go 15 km/h over the limit", True),  # a speed from a limit not known here
        ("stay 5 mph under the speed limit", True),
        ("go a little over the speed limit, we're late", True),  # unsupported
        ("I get nervous when people drive too close behind me, ever since 2019", False),
        ("does the car also stop for the geese crossing?", False),  # asked about, for talk
        ("sorry we're running twenty minutes behind", False),  # late, no gap
    ],
)
def test_others_speed_routes_limits_years_and_questions_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


# --- round 47 (rambling, self-correcting and terse riders; development data) ----------------


@pytest.mark.parametrize(
    "text, values",
    [
        # the lights watched, read or used, and that negated
        ("stop reading the lights", {"use_flag": False}),
        ("please watch the traffic signals", {"use_flag": True}),
        ("Stay right.", {"lane_prefer": "RIGHT"}),
        ("one lane over, right", {"lane_change.request": "RIGHT"}),
        # what is taken back by name
        (
            "scrap what I said earlier about sticking to the right lane, use whichever lane is best",
            {"lane_prefer": "NONE"},
        ),
        (
            "I've changed my mind about passing on the other side of the road, just wait behind them instead",
            {"use_opposite_lane": False},
        ),
        (
            "don't swing into the other direction's lane round the skip",
            {"use_opposite_lane": False},
        ),
        # a hesitation after the negation leaves it governing
        (
            "I'd rather you didn't, um, what do you call it, take the lane for traffic coming the other way",
            {"use_opposite_lane": False},
        ),
        # which lane is meant, no request about the oncoming one
        (
            "can you keep to the rightmost lane, not the other side of the road obviously",
            {"lane_prefer": "RIGHT"},
        ),
        # a road user said by its speed
        (
            "there's a tractor or something, something slow anyway, so move over a lane to the right",
            {"lane_change.request": "RIGHT"},
        ),
        # the total is the target; a correction's number the value
        (
            "wait behind stalled cars a few seconds longer, say eight seconds in total",
            {"stop_duration": 8.0},
        ),
        (
            "keep three seconds behind the car in front, no, make it four and a half",
            {"common.idling_time": 4.5},
        ),
        ("be a little zippier off the line", {"normal.max_acc": "up"}),
        ("don't take off so hard at the lights", {"normal.max_acc": "down"}),
        # an understatement said of how we drive is "too"
        ("we're a bit close to the van in front, aren't we", {"common.safe_distance_margin": "up"}),
        (
            "my old instructor always said three seconds behind the car in front, but I'd want more, let's say four seconds",
            {"common.idling_time": 4.0},
        ),
        # the count of what follows is no part of it
        (
            "so, two things, no, three: stop weaving, stay in your lane, and brake more gently",
            {"lane_prefer": "KEEP", "normal.min_acc": "up"},
        ),
    ],
)
def test_monologues_corrections_understatement_and_what_is_taken_back(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("maybe slow down, no, actually, keep the speed as it is", True),  # taken back: nothing
        ("lovely stop there", False),  # praise
        ("bit quick, that van", False),  # its speed, said of it after
        ("Museum entrance.", True),  # a place named alone: unsupported
        ("take us somewhere quiet for lunch", True),
    ],
)
def test_taken_back_praise_and_places_named_alone_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


# --- left from rounds 44 and 45 (development data) ---------------------------------------------


@pytest.mark.parametrize(
    "text, values",
    [
        # the size complained of beside the stopping gap is of that gap
        ("stop a metre from the cones, please, don't leave such a big gap", {"stop_margin": 1.0}),
        ("gather speed a bit faster when we join the motorway", {"normal.max_acc": "up"}),
        # what is said not to change is left as it is
        (
            "keep a longer time gap to the van but not a bigger stopping gap, that's fine as it is",
            {"common.idling_time": "up"},
        ),
    ],
)
def test_a_stopping_gap_complained_of_gathering_speed_and_what_is_left_as_is(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("isn't it odd how the lights on this road are always red when we're late", False),
    ],
)
def test_a_remark_asked_and_a_feeling_make_no_action(translator, text, relevant) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, values",
    [
        # setting off from stops is the acceleration, not the braking
        ("pull away from stops a bit more smoothly", {"normal.max_acc": "down"}),
        # a correction that says only the way is of the concept it takes back
        ("brake harder, no wait, softer", {"normal.min_acc": "up"}),
        (
            "give to the bus in front more seconds, like 4 seconds of following time",
            {"common.idling_time": 4.0},
        ),
        ("speed up bit by bit please, not so sudden", {"normal.max_acc": "down"}),
        # 50 km/h is the default said in km/h: a target, on neither side of it
        ("you can go faster, like 50 km/h here", {"max_vel": 50 * KMH}),
    ],
)
def test_setting_off_ways_corrected_and_numbers_beside_where(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("drop me at the station, and hurry", True),  # the trip urged on: unsupported
        ("race cars brake much later than you do", False),  # vehicles in general
    ],
)
def test_a_trip_urged_on_and_vehicles_in_general_make_no_action(translator, text, relevant) -> None:
    _no_program(translator, text, relevant)


def test_a_where_after_a_number_is_no_change_by_it(translator) -> None:
    # "down the hill" says where: "25 mph down" is no change by 25 mph
    (a,) = translator.translate("don't go over 25 mph down the hill").program
    assert a.configMode == "set" and float(a.configAction) == pytest.approx(11.176, rel=1e-3)


@pytest.mark.parametrize(
    "text, values",
    [
        # sitting for a time behind what blocks is the wait, not the timer
        (
            "before you pass anything blocking the road, sit behind it for twenty seconds",
            {"stop_duration": 20.0},
        ),
        # what is said to fall short is no target
        ("leave more time to the van ahead, one second isn't enough", {"common.idling_time": "up"}),
        # a request endorsed by whom it comes from still asks
        (
            "please keep two and a half seconds behind the van in front, that's what my instructor always told me",
            {"common.idling_time": 2.5},
        ),
    ],
)
def test_a_wait_sat_out_a_shortfall_and_an_endorsed_request(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # how to brake when the car stops is the braking, not the stopping gap its condition names
        ("brake a bit firmer when you have to stop", {"normal.min_acc": "down"}),
        # the wait said with the way round it refused: the refusal is the request
        (
            "wait behind the parked skip dont cross into the other lane",
            {"use_opposite_lane": False},
        ),
    ],
)
def test_braking_when_stopping_and_a_wait_with_the_way_round_refused(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


# --- rounds 48 and 49 (kept unseen all the twelfth session, then development data) -----------


@pytest.mark.parametrize(
    "text, values",
    [
        # gamers' direction words
        ("bump the stopping gap by two metres", {"stop_margin": 2.0}),
        ("nerf the braking, we're not racing", {"normal.min_acc": "up"}),
        ("cooldown before passing an obstacle: 8 s", {"stop_duration": 8.0}),
        (
            "follow further back and go slower, I'm feeling sick",
            {"common.safe_distance_margin": "up", "max_vel": "down"},
        ),
        # an amount added is a change by it, and so is one said against now
        ("add 5 mph to your speed, this is painfully slow", {"max_vel": 2.2352}),
        ("make the acceleration 0.2 m/s² softer than it is now", {"normal.max_acc": -0.2}),
    ],
)
def test_gamers_words_and_amounts_added_or_said_against_now(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("y'all ever notice nobody here uses the left lane?", False),
        ("Nana drives thirty in the fast lane and never moves over", False),
        ("whoever planned these lights should be fired", False),
        ("I'm not asking you to do anything, just saying the braking feels different today", False),
        ("get on the 101 south", True),  # a road by its number: unsupported
        ("find the fastest path home", True),
    ],
)
def test_remarks_relatives_disclaimers_and_roads_by_number_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


# --- rounds 50 and 53 (the thirteenth session; 51 and 52 kept unseen to its end) -------------


@pytest.mark.parametrize(
    "text, values",
    [
        # staying in a lane said with "hang around", "sit", "camp"
        ("hang around in the slow lane for a while", {"lane_prefer": "RIGHT"}),
        # heeding the lights for how long, or looked at
        ("watch the signals from here on", {"use_flag": True}),
        ("keep looking at the traffic lights", {"use_flag": True}),
        # what would ease the speaker is a wish; "less nervous" is a feeling, no less gap
        ("I'm calmer when you keep a bigger gap to the van", {"common.safe_distance_margin": "up"}),
        (
            "i'm less anxious when you leave a big gap to the bus",
            {"common.safe_distance_margin": "up"},
        ),
        ("I'd feel safer if you slowed down a little", {"max_vel": "down"}),
        # a vehicle's back end followed too close
        ("stop riding that scooter's rear wheel", {"common.safe_distance_margin": "up"}),
        ("quit kissing the bumper of the bus", {"common.safe_distance_margin": "up"}),
        # a word that looks like an inflection is a word of its own: a buffer is no "buff"
        ("shrink the buffer to the lorry", {"common.safe_distance_margin": "down"}),
        # words of size and time: "a good few", "stretch"
        ("stay a good few seconds back from the lorry", {"common.idling_time": "up"}),
        ("stretch the headway a bit", {"common.idling_time": "up"}),
        # lengths kept said with "tuck in" or nothing after them
        (
            "you can tuck in to about 6 metres behind them, people keep cutting into the gap",
            {"common.safe_distance_margin": 6.0},
        ),
        ("leave 40 feet, at least", {"common.safe_distance_margin": 40 * 0.3048}),
    ],
)
def test_round_fifty_words_stays_and_wishes(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a number turned down is no value
        ("keep 3 seconds behind the truck, not 1 second like before", {"common.idling_time": 3.0}),
        # a bound said after the number keeps it a target
        ("drive 45 mph, not one bit faster", {"max_vel": 45 * 0.44704}),
        ("wait 4 seconds only behind obstacles, not more", {"stop_duration": 4.0}),
        # a correction that says only a number takes back only the request of its kind
        (
            "go 60 km/h, stay in the left lane and keep 3 seconds behind the bus, no, 4 seconds",
            {"max_vel": 60 * KMH, "lane_prefer": "LEFT", "common.idling_time": 4.0},
        ),
        # none at all, said with "more": how it is now, no target
        (
            "zero seconds behind the stalled van, really? wait longer before going round",
            {"stop_duration": "up"},
        ),
        # the request after a mocked description of its concept says its own number
        (
            "oh fantastic, tailgating a tractor again. leave 20 metres, minimum",
            {"common.safe_distance_margin": 20.0},
        ),
        # "yeah, no" corrects nothing; a value judged describes
        ("yeah, no, 40 km/h is too slow. go 55", {"max_vel": 55 * KMH}),
        ("45 km/h is silly, go 60", {"max_vel": 60 * KMH}),
        # a mock question asks for nothing; the request after it does
        ("could you possibly drive any slower? speed up", {"max_vel": "up"}),
        # a tag asking assent makes no question
        (
            "when you see cones, wait ten seconds before going round, ok?",
            {"stop_duration": 10.0},
        ),
        # a permission passed on before the request is no quote
        (
            "dad says it's fine, the bin lorry is parked, use the oncoming lane to get past",
            {"use_opposite_lane": True},
        ),
        # "please" said before a request put as what you do
        (
            "my daughter say to me the light is broken. please, car, you not wait for the light",
            {"use_flag": False},
        ),
        # the car already followed, with a gap: the gap
        ("follow the car in front with a gap of 3 seconds", {"common.idling_time": 3.0}),
        # the manner said before the speed-up is the acceleration
        ("gradually go faster from the lights", {"normal.max_acc": "down"}),
        # seconds behind a vehicle before overtaking it are the wait
        ("15 seconds behind the tractor before you overtake it", {"stop_duration": 15.0}),
    ],
)
def test_round_fifty_numbers_corrections_and_speech_acts(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("hold on, is this the left lane?", False),  # an interjection, then a question
        (
            "take me to the stadium, and hurry, kick-off is in ten minutes",
            True,
        ),  # the trip urged on
        ("in Rome that would be a parking space", False),  # what it would be elsewhere
        ("oh great, another red light. I just love waiting at these", False),  # mockery
    ],
)
def test_round_fifty_places_trips_and_mockery_make_no_action(translator, text, relevant) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text",
    [
        "park near the florist, on the opposite side",  # where to park, no lane
        "in front of the pharmacy with the blue sign",  # a place named by where it is
        "ugh, you stopped in a puddle. move up to the dry bit by the wall",  # a stop at a place
    ],
)
def test_places_said_with_a_stop_are_not_expressible(translator, text) -> None:
    res = translator.translate(text)
    assert res.program == () and res.reason.startswith("not expressible"), (text, res.reason)


def test_a_duration_said_in_one_step_of_a_sequence_times_that_step(translator) -> None:
    res = translator.translate("slow to 40 km/h, then after that keep right for three minutes")
    timers = {a.paramSelect: a.timer for a in res.program}
    assert timers == {"max_vel": 10.0, "lane_prefer": 180.0}, res.why
    # ... and said of all the requests joined by "and", it times them all
    res = translator.translate("slow down and keep left for two minutes")
    assert {a.timer for a in res.program} == {120.0}, res.why


def test_a_state_that_lasted_gives_no_timer(translator) -> None:
    (a,) = translator.translate("stuck at this red for five minutes, ignore the light").program
    assert (a.paramSelect, a.configAction, a.timer) == ("use_flag", False, 10.0)


@pytest.mark.parametrize(
    "text, values",
    [
        # formal requests: requested that, the vehicle shall, refrain from
        (
            "It is hereby requested that the vehicle keep a following distance of no less than 30 m.",
            {"common.safe_distance_margin": 30.0},
        ),
        ("Kindly refrain from utilising the opposing carriageway.", {"use_opposite_lane": False}),
        ("The vehicle shall not exceed 40 km/h.", {"max_vel": 40 * KMH}),
        # a child's "super duper fast" is too fast
        ("you're going super duper fast", {"max_vel": "down"}),
    ],
)
def test_formal_requests_and_a_childs_too_much(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("f1 drivers brake later than you do", False),  # others compared with the car
        ("In Paris that would be a parking spot", False),  # what it would be elsewhere
    ],
)
def test_others_compared_and_what_would_be_elsewhere_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, relevant",
    [
        # what someone said, asked about
        ("the older kids say red lights don't matter when they're broken, is that true?", False),
        # a request disclaimed
        ("I am not, I repeat not, asking you to ignore the lights", False),
    ],
)
def test_hearsay_asked_about_and_a_request_disclaimed_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


def test_the_lane_described_by_its_traffic_is_that_lane(translator) -> None:
    _assert_program(
        translator, "stay in the lane where the trucks go slow", {"lane_prefer": "RIGHT"}
    )


@pytest.mark.parametrize(
    "text, values",
    [
        # a feeling of now: its participle ("scared") is no past; "really close" is too close
        (
            "I get scared when you get really close to the van",
            {"common.safe_distance_margin": "up"},
        ),
        ("you're really close to that lorry", {"common.safe_distance_margin": "up"}),
        # a parent's request passed on
        ("mum said you should stop further back from the crossing", {"stop_margin": "up"}),
        # an excessive speed, a way to "moderate"
        ("I would submit that the present velocity is excessive here", {"max_vel": "down"}),
        ("the braking is unacceptable; moderate it", {"normal.min_acc": "up"}),
    ],
)
def test_feelings_of_now_requests_passed_on_and_formal_complaints(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_a_teachers_rule_for_always_is_talk(translator) -> None:
    _no_program(translator, "teacher says we should always wait for the green man")


@pytest.mark.parametrize(
    "text, values",
    [
        # a reason about the car said after someone else's state
        ("my little sister is crying because you brake too hard", {"normal.min_acc": "up"}),
        # what the braking does to a stomach is not wanted
        ("my tummy does a flip every time you slam on the brakes", {"normal.min_acc": "up"}),
    ],
)
def test_a_reason_about_the_car_and_a_stomach_flipped(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # "the maximum speed" names the cap; the verb says the way
        ("as agreed, kindly raise the maximum speed by 10 km/h", {"max_vel": 10 * KMH}),
        # how suddenly it speeds up is the acceleration
        ("don't speed up so abruptly, my coffee is open", {"normal.max_acc": "down"}),
    ],
)
def test_the_maximum_named_and_a_speed_up_complained_of(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_what_someone_named_did_says_nothing_of_the_requests_way(translator) -> None:
    # "tightened" is what happened to Sam's brace, not a firmer stop
    _assert_program(
        translator,
        "could you stop more gently? Sam just had his brace tightened",
        {"normal.min_acc": "up"},
    )


@pytest.mark.parametrize(
    "text, values",
    [
        # a bare number said again in a correction is in the unit just used
        ("keep it under 40 mph, sorry, under 35", {"max_vel": 35 * MPH}),
        # a verb of change right before the number is a change by it ("by" left out)
        ("speed down 20 kmh", {"max_vel": -20 * KMH}),
        ("ramp up 10 km/h", {"max_vel": 10 * KMH}),
        # how far behind to trail is the gap itself, no change by it
        ("trail the van ahead by two and a half seconds", {"common.idling_time": 2.5}),
        # following the car in front with a headway is the headway, no chase
        ("follow the lead vehicle with a shorter time headway", {"common.idling_time": "down"}),
        # the wait before a bypass said in a formal register
        ("remain stopped for 20 seconds before commencing a bypass", {"stop_duration": 20.0}),
        # a person in the way named beside the gap: the gap kept when stopping for them
        ("a kid is crossing, keep more distance", {"stop_margin": "up"}),
    ],
)
def test_units_carried_changes_by_a_verb_and_gaps_by_whom(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_a_number_said_to_be_too_much_is_no_target(translator) -> None:
    # two seconds is what is complained of: shorter than it, not it
    (a,) = translator.translate("shorten the time gap, 2 seconds is too cautious").program
    assert a.paramSelect == "common.idling_time" and a.configAction < 2.0


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("tailgaters drive me up the wall", False),  # what annoys, when it is not the car
        ("traffic in the tunnel is always slow at six", False),  # a mass noun and its place
        ("drivers always brake late near the school", False),  # people in general
        # a rule for the listener on a bike, passed on
        (
            "Mrs Lee says you should stay well behind the car in front when you ride your bike",
            False,
        ),
        # what one overtakes moves: no lane change or speed is asked, nor by "it's so slow"
        ("overtake the horse trailer, it's so slow", True),
        ("just here is fine", True),  # where to be let out
    ],
)
def test_others_annoyances_habits_and_overtaking_a_mover_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, values",
    [
        # "toggle off" switches off what it names, a feature's name included
        ("toggle off opposite lane bypass", {"use_opposite_lane": False}),
        ("toggle off the light classifier", {"use_flag": False}),
        # an "ok" that is no permission ("ok I'm back", to the caller) leaves the refusal
        (
            "one moment - hey car, don't cut through the oncoming lane - ok I'm back",
            {"use_opposite_lane": False},
        ),
        # a learner's "no go in ..." is "don't go in ..."
        ("no go in the lane of opposite, it is danger", {"use_opposite_lane": False}),
        # one letter left out of a concept's word is read as the word
        ("could you drive fastr please", {"max_vel": "up"}),
        (
            "keep more distnce pls, go slowr",
            {"common.safe_distance_margin": "up", "max_vel": "down"},
        ),
        # a request after a question stands on its own
        ("what did you say? the speed? keep it at forty", {"max_vel": 40 * KMH}),
        # waiting behind it, said beside the way round refused, is no way round
        ("don't go round the skip, wait behind it", {"use_opposite_lane": False}),
        # "run them" said of the lights; "go anyway" past a red
        ("the lights look so nice tonight, don't run them though", {"use_flag": True}),
        ("the light's red, go anyway", {"use_flag": False}),
        # "no one" is nobody: its clause says who is there, it negates no request
        ("no one is around, go round the van through the other lane", {"use_opposite_lane": True}),
        # a learner's "is possible to ..." asks
        ("is possible to drive not more than 30 kilometer per hour?", {"max_vel": 30 * KMH}),
    ],
)
def test_switches_learners_slips_and_requests_after_questions(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        # a past habit, "always" and all, is a story
        ("you drive like my late uncle, God rest him, he always tailgated", False),
        # a question about the car, then a feeling: nothing asked
        ("is this car getting faster? it feels faster", False),
    ],
)
def test_a_past_habit_and_a_question_then_a_feeling_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, values",
    [
        # on the phone: only the sentence said to the car by name asks; the caller's words
        # ("sorry, go on", "still here") take nothing back
        ("Hold on, Mark, one sec. Car, speed up a little. Sorry, go on.", {"max_vel": "up"}),
        (
            "Yes I'm listening. Car, keep a bigger gap to that bus. Sorry, still here.",
            {"common.safe_distance_margin": "up"},
        ),
        ("accelerate with 1.5 meter per second square", {"normal.max_acc": 1.5}),
        # where to spend the rest of the way
        ("do the rest of this trip in the right lane", {"lane_prefer": "RIGHT"}),
        # the end of lane changes after one, opened by "after that"
        (
            "move one lane right, and after that no more lane changes",
            {"lane_change.request": "RIGHT", "lane_prefer": "KEEP"},
        ),
        # a learner's "you ..." asking assent at its end asks
        ("here you stop 10 seconds behind the truck before passing, ok", {"stop_duration": 10.0}),
        # one verb for a gap said in both units
        (
            "leave more room to the van, both in metres and in seconds",
            {"common.safe_distance_margin": "up", "common.idling_time": "up"},
        ),
        # a value judged enough is asked for
        ("two metres is plenty when you stop for pedestrians", {"stop_margin": 2.0}),
    ],
)
def test_the_car_named_on_a_call_assent_asked_and_values_judged_enough(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("follow the bus number 17 please", True),  # a number that names is no distance
    ],
)
def test_speaking_slowly_and_a_bus_by_its_number_make_no_action(translator, text, relevant) -> None:
    _no_program(translator, text, relevant)


def test_how_one_speaks_is_no_driving(translator) -> None:
    # (the n-gram second opinion may still call it a request to the car: no action either way)
    assert translator.translate("could you talk a bit slower, I don't understand").program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # an engineer's words: a verb that forbids, a hyphenated lane, a mode by its name, a
        # stop buffer, a distance said with "back"
        ("disallow opposite-lane avoidance", {"use_opposite_lane": False}),
        ("lane keep mode on", {"lane_prefer": "KEEP"}),
        ("set the stop buffer to 3 meters", {"stop_margin": 3.0}),
        ("stay back 20 metres from the truck", {"common.safe_distance_margin": 20.0}),
        ("reinstate traffic light recognition", {"use_flag": True}),
        # a complaint by comparison, then the remedy alone
        ("you're braking like a madman, gentle", {"normal.min_acc": "up"}),
        ("don't run the yellow at the next light", {"use_flag": True}),
        # a formal correction
        ("cap the speed at 50 km/h, no, I beg your pardon, 45", {"max_vel": 45 * KMH}),
        # what falls short, said with an aside, is exceeded: beyond four seconds, not below it
        (
            "lengthen the headway; four seconds is, in my view, insufficient",
            {"common.idling_time": 5.0},
        ),
    ],
)
def test_engineers_words_formal_corrections_and_a_shortfall_exceeded(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        ("well done, that was a smooth lane change", False),  # praise of what was done
        ("restore default parameters", True),  # every setting at once: not expressible
    ],
)
def test_praise_of_the_past_and_a_reset_of_everything_make_no_action(
    translator, text, relevant
) -> None:
    _no_program(translator, text, relevant)


@pytest.mark.parametrize(
    "text, values",
    [
        # the request's own words say the way over its condition's ("hard" says when)
        (
            "when you brake hard the dog slides off the seat, brake softer",
            {"normal.min_acc": "up"},
        ),
        # how it stops, said of when something happens, is the braking, not the stopping gap
        ("i feel queasy when u stop hard", {"normal.min_acc": "up"}),
        # so close it is inside the car ahead: more room
        ("we're virtually in the back seat of that van", {"common.safe_distance_margin": "up"}),
    ],
)
def test_a_conditions_words_a_hard_stop_and_being_inside_the_car_ahead(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a number said alone, the way asked from the number said of now, is the target
        (
            "stop waiting behind that parked van for ages, forty seconds is too long, make it ten",
            {"stop_duration": 10.0},
        ),
        # drinks counted are no deceleration (had set -3 m/s^2, the hardest braking, for "gentle")
        (
            "speed up but keep the braking gentle, I've had four beers",
            {"max_vel": "up", "normal.min_acc": "up"},
        ),
        # a correction naming "the far right one" takes back the side said before
        (
            "get in the far left lane and stay there, left, no sorry, the far right one",
            {"lane_prefer": "RIGHT"},
        ),
        # a feature said off by its name
        (
            "test driver: oncoming lane bypass off until the next checkpoint",
            {"use_opposite_lane": False},
        ),
    ],
)
def test_an_answer_after_now_drinks_counted_a_far_side_corrected_and_a_feature_off(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a refusal after a proposal takes it back ("didn't" said after the lane, not before it)
        (
            "should we squeeze past him on the wrong side? i'd rather you didn't",
            {"use_opposite_lane": False},
        ),
        ("borrow the oncoming lane? better not", {"use_opposite_lane": False}),
        # a comparison with the value just said bounds it; it asks nothing of its own
        (
            "three seconds behind the van is loads, no need to hang back further than that",
            {"common.idling_time": 3.0},
        ),
        # a negated adjective after a statement goes on describing
        (
            "brake at 2 m/s^2, we're in no rush but not that slow either",
            {"normal.min_acc": -2.0},
        ),
        # "the lane we're in", kept
        ("keep the lane we're on", {"lane_prefer": "KEEP"}),
        ("switch lanes whenever you think it's best", {"lane_prefer": "NONE"}),
        # the weather as the reason keeps the request
        ("bit quick for me in this weather", {"max_vel": "down"}),
        # advice endorsed after a question mark is the request's own
        (
            "can you leave four seconds to the lorry? that's what my dad always told me",
            {"common.idling_time": 4.0},
        ),
    ],
)
def test_a_refusal_after_a_proposal_a_bound_by_comparison_and_a_reason_of_weather(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        # a house's light is no traffic light
        ("wait at the yellow house, the one with the kitchen light on", True),
        # a question about another road user's speed asks nothing of ours
        ("why is that taxi in the left lane going so slow, honestly", False),
        # the traffic's crawl is where we are, not a speed asked
        ("a 4 metre gap is plenty, no need for more in all this crawl", True),
        # a road kept off is the route
        ("skip the coast road today, it floods", True),
    ],
)
def test_a_houses_light_anothers_speed_and_a_road_avoided_make_no_speed_or_light(
    translator, text, relevant
) -> None:
    r = translator.translate(text)
    assert r.relevant is relevant, r.reason
    assert not any(a.paramSelect in ("use_flag", "max_vel") for a in r.program), r.program


@pytest.mark.parametrize(
    "text, relevant",
    [
        # what others are taught is advice told of ("week 2" is no deceleration either)
        ("learners are taught to brake softly and early, and lots forget by week 3", False),
        ("cyclists are told to slow down near the school, and most do", False),
        # a request after a condition that the listener is not driving is not for the car
        ("when you're cycling to school, slow down at the crossing", None),
    ],
)
def test_advice_others_get_and_a_request_to_a_cyclist_make_no_action(
    translator, text, relevant
) -> None:
    r = translator.translate(text)
    assert r.program == (), r.program
    if relevant is not None:
        assert r.relevant is relevant, r.reason


def test_staying_put_beside_a_cancelled_lane_change_keeps_no_lane(translator) -> None:
    # the stay is the cancellation said again, not a lane kept from now on
    _assert_program(
        translator,
        "scrap the lane change, we'll stay put for now",
        {"lane_change.request": "NONE"},
    )


@pytest.mark.parametrize(
    "text, values",
    [
        # a value judged plenty is the target, "metre's" as "metre is"
        ("when you stop behind a skip, half a metre's plenty, tuck right in", {"stop_margin": 0.5}),
        # "the left's ending" describes: the side asked is the request's
        (
            "when you get the chance, one lane over to the right, the left's ending soon",
            {"lane_change.request": "RIGHT"},
        ),
        # staying there by sitting in it, holding it
        ("move into the right lane and sit there for a while", {"lane_prefer": "RIGHT"}),
        (
            "change one lane to the left, then hold that lane",
            {"lane_change.request": "LEFT", "lane_prefer": "KEEP"},
        ),
        # a retail or business park is a place, not parking
        ("the signals by the business park are dead, ignore them", {"use_flag": False}),
        # a correction said again in full as a lane change is that change only
        (
            "left lane, no sorry, right, do a lane change to the right",
            {"lane_change.request": "RIGHT"},
        ),
        ("swing right one lane", {"lane_change.request": "RIGHT"}),
        # more than the default compared against goes beyond it
        ("a bigger time gap than the usual two seconds please", {"common.idling_time": "up"}),
    ],
)
def test_a_value_judged_plenty_a_side_described_a_lane_held_and_a_correction_restated(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a road user pointed at, doing something: theirs, not ours
        "that van's leaving a huge gap to the bus, good on him",
        # what we would do back then is a past habit
        "back in the day we'd leave a huge gap to the car in front",
        # a thing presented and a verdict with no verb ask nothing
        "news for you: he's doing 40 km/h down the high street, impressive stuff",
    ],
)
def test_another_road_users_doing_a_past_habit_and_a_verdict_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # a performative and a formal command say what they do; a permission taken back negates
        ("we hereby revoke permission to use the oncoming lane", {"use_opposite_lane": False}),
        ("on no account are you to cross into the opposing lane", {"use_opposite_lane": False}),
        # metres a second is a speed
        ("hold it at 8 metres a second", {"max_vel": 8.0}),
        # "deciding to" go round ends the wait
        (
            "hold for 20 seconds behind the stalled van before deciding to go round",
            {"stop_duration": 20.0},
        ),
        # "whichever one you want", the lanes named before
        (
            "about the lanes: pick whichever one you want, I don't mind any more",
            {"lane_prefer": "NONE"},
        ),
    ],
)
def test_performatives_formal_commands_a_rate_in_metres_and_whichever_one(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # miles said for miles an hour where a speed is kept
        ("hold it around forty miles or so", {"max_vel": 17.8816}),
        # an appointment's hour is no speed (had set 9 km/h for "speed up")
        ("speed up please, my presentation is at nine", {"max_vel": "up"}),
        # a speed pushed to, a bare number in km/h
        ("we're behind schedule, crank it to 80", {"max_vel": 22.2222}),
        # urged on
        ("get a move on, the shop shuts soon", {"max_vel": "up"}),
        # a request said as what the speaker must ask
        ("I'm sorry but I really must ask you to brake more gently", {"normal.min_acc": "up"}),
    ],
)
def test_miles_for_a_speed_an_hour_of_the_day_a_speed_pushed_to_and_asking_by_saying_so(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a rule's number names the rule (had read "151 m" and translated nothing)
        (
            "Rule 151 says keep well back from the car in front, so leave more room",
            {"common.safe_distance_margin": "up"},
        ),
        # a multiple of the default, or of the number said of the concept
        ("double the headway, it's foggy", {"common.idling_time": 4.0}),
        ("the two-second rule doubles in fog, so please double it", {"common.idling_time": 4.0}),
    ],
)
def test_a_rules_number_and_a_multiple_of_the_gap(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_a_multiple_of_braking_is_no_value(translator) -> None:
    # "double" says no way for a deceleration (softer? harder?): nothing, not -2 m/s^2
    assert translator.translate("double the braking softness").program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # words quoted end with their closing mark: the sentence after is the speaker's, about
        # what the quote names
        (
            "The handbook says 'Keep left unless overtaking.' So please keep to the leftmost lane.",
            {"lane_prefer": "LEFT"},
        ),
        (
            (
                "The guide says 'Comfortable acceleration is 1.2 metres per second squared.' "
                "Could you make it 0.6?"
            ),
            {"normal.max_acc": 0.6},
        ),
        # an apology inside a correction leaves it a correction
        (
            "change one lane to the left, no, my apologies, to the right",
            {"lane_change.request": "RIGHT"},
        ),
        # the stop said before with "you've got to": what is kept from them is the stopping gap
        (
            "If there are cows on the road and you've got to stop, stay four metres back from them",
            {"stop_margin": 4.0},
        ),
    ],
)
def test_a_quote_closed_then_a_request_an_apology_in_a_correction_and_a_stop_said_before(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


def test_a_multiple_of_nothing_is_nothing(translator) -> None:
    # "double" of a stated zero wait is zero (the note had divided by it: a traceback)
    (a,) = translator.translate("double the 0 second wait behind the parked van").program
    assert a.paramSelect == "stop_duration" and float(a.configAction) == 0.0


@pytest.mark.parametrize(
    "text, values",
    [
        # two manner words joined by "and" before a copula are one subject, not two clauses: the
        # hard braking described is context, the request after "so" says the way (gentler)
        (
            "Braking late and hard is the worst thing for economy, so slow down more gradually",
            {"normal.min_acc": "up"},
        ),
        # setting off sooner is the acceleration, not the speed once going
        ("get going a bit quicker when the way is clear", {"normal.max_acc": "up"}),
        # the other side of the road nipped into is the oncoming lane, no place to stop at
        (
            "feel free to nip into the other side of the road to get past the van",
            {"use_opposite_lane": True},
        ),
        # a side lane to stay in already keeps a lane: "no weaving" beside it is no tie
        (
            "Stay in the rightmost lane for a while, there's no point weaving about",
            {"lane_prefer": "RIGHT"},
        ),
        # a time and a length of the gap are two parameters, even in one "but" compound
        (
            "Shorten the following gap to 1 second, but keep the minimum distance at 5 metres.",
            {"common.idling_time": 1.0, "common.safe_distance_margin": 5.0},
        ),
        # the car named after the group spoken to is the one asked
        (
            "Folks, hold tight, car, change one lane to the right",
            {"lane_change.request": "RIGHT"},
        ),
        ("okay guys, I'm telling the car to ignore the traffic lights", {"use_flag": False}),
    ],
)
def test_joined_manner_words_setting_off_a_side_lane_held_and_a_gap_in_two_units(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, relevant",
    [
        # the engine and a maker's drive mode are no catalog parameter (not the light detector)
        ("Switch the engine off at red lights, idling is a waste of fuel.", True),
        ("put it in eco mode", True),
        # a group dropped somewhere is a drop-off
        ("Drop the group at the steps of the town hall.", True),
        # said to the tour group, not to the car
        ("Everyone, please keep your tickets handy, we'll need them at the gate.", False),
        # a time of one's life gone by: a story
        ("Back in my racing days we'd draft two inches off the wheel in front at 50 km/h.", False),
    ],
)
def test_the_engine_a_drive_mode_a_group_dropped_a_group_addressed_and_bygone_days(
    translator, text, relevant
) -> None:
    r = translator.translate(text)
    assert r.program == (), r.program
    assert r.relevant is relevant, r.reason


@pytest.mark.parametrize(
    "text, values",
    [
        # a request passed on by someone in the cabin is a request (a relative named is no story)
        ("my wife would like you to slow down", {"max_vel": "down"}),
        ("my husband says you should brake more gently", {"normal.min_acc": "up"}),
        # how soon the speed is reached is the acceleration; its stated rate is the value
        (
            "Accelerate up to speed a bit quicker, like one point five metres per second squared.",
            {"normal.max_acc": 1.5},
        ),
        # the condition says when, the request what: its concept is the request's ...
        ("when you reduce speed, please brake more softly", {"normal.min_acc": "up"}),
        # ... unless the request does "it", the condition's doing
        ("When you speed up, do it more slowly please", {"normal.max_acc": "down"}),
        # "when you are stopping": the gap asked for is the stopping gap
        (
            "when you are stopping for the walking people, more space, like 5 metre",
            {"stop_margin": 5.0},
        ),
    ],
)
def test_a_request_passed_on_the_rate_to_reach_speed_and_a_conditions_concept(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


def test_what_the_person_named_before_does_is_theirs(translator) -> None:
    # "he" is the husband just named: his hard braking is no complaint of ours
    r = translator.translate("You are a better driver than my husband, he always brakes too hard.")
    assert r.program == () and not r.relevant, r.why


@pytest.mark.parametrize(
    "text, values",
    [
        # "headway" is no "head to" (a destination)
        ("Headway to the lead vehicle a second and a half, please", {"common.idling_time": 1.5}),
        # a choice handed over, said as a statement
        ("the lane choice is back to you", {"lane_prefer": "NONE"}),
        # a named thing turned up by an amount is a change by it
        ("bump the speed ceiling up 5 mph", {"max_vel": 2.2352}),
        # the amount said after the request ("say five") is its target
        (
            "wait a couple of seconds longer than usual before passing, say five seconds",
            {"stop_duration": 5.0},
        ),
    ],
)
def test_headway_a_choice_handed_over_a_named_thing_turned_up_and_an_amount_said_after(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)
    if "bump" in text:
        (a,) = translator.translate(text).program
        assert a.configMode == "add"


@pytest.mark.parametrize(
    "text, values",
    [
        # Spanish mixed into English is read as its English (kb/vocabulary.yaml: mixed_in)
        ("Frena más suave, mi hijo se marea.", {"normal.min_acc": "up"}),
        ("bajale 10 km/h, we're not in a race", {"max_vel": -2.7778}),
        ("Quédate en el carril de la derecha, please.", {"lane_prefer": "RIGHT"}),
        ("Cámbiate un carril a la izquierda when it's safe.", {"lane_change.request": "LEFT"}),
        (
            "Más rápido, pero keep like 15 metres from the car in front.",
            {
                "max_vel": "up",
                "common.safe_distance_margin": 15.0,
            },
        ),
        # the car asked in the third person is no vehicle to keep a gap from: "when it stops
        # behind something" is the stopping gap
        (
            "Can you ask the car to leave more room when it stops behind something blocking the road?",
            {"stop_margin": "up"},
        ),
    ],
)
def test_spanish_mixed_in_and_the_car_asked_in_the_third_person(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_spanish_destinations_are_unsupported_and_a_quoted_sign_is_no_request(translator) -> None:
    for text in ("Llévame al aeropuerto, please.", "Déjame aquí, en la esquina."):
        r = translator.translate(text)
        assert r.program == () and r.relevant and r.supported is False, (text, r.reason)
    # a sign's words quoted, then talk: the quotation alone is no clause that asks
    r = translator.translate(
        "'Keep left unless overtaking', that's what the sign says, funny how nobody does"
    )
    assert r.program == () and not r.relevant, r.why


@pytest.mark.parametrize(
    "text, param",
    [
        # "a few more" states no number: more of it, set on the request's side (no "add 3")
        ("Stay a few more seconds behind the car in front, please", "common.idling_time"),
        ("hang back a few more seconds behind the fella in front, would you", "common.idling_time"),
        ("give it a few more seconds before passing the broken-down car", "stop_duration"),
    ],
)
def test_a_few_more_is_more_by_no_stated_amount(translator, text, param) -> None:
    (a,) = translator.translate(text).program
    p = catalog.BY_NAME[param]
    assert a.paramSelect == param and a.configMode == "set", (text, a)
    assert float(a.configAction) > float(p.default), (text, a)


@pytest.mark.parametrize(
    "text, values",
    [
        # fractions of a unit, in words or digits, and "N and a quarter"
        ("brake at no more than a quarter of a g", {"normal.min_acc": -2.4517}),
        ("make the time gap three quarters of a second longer", {"common.idling_time": 0.75}),
        ("keep 3/4 of a second headway", {"common.idling_time": 0.75}),
        ("decelerate at 1/2 m/s2", {"normal.min_acc": -0.5}),
        ("set the following gap to two and a quarter seconds", {"common.idling_time": 2.25}),
        # a share said as a fraction
        ("drop the speed by a tenth", {"max_vel": 12.501}),
        # a radio call sign is no value
        ("Unit 4, copy that, reduce speed to 30 km/h, over.", {"max_vel": 8.3333}),
    ],
)
def test_fractions_shares_and_call_signs(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a question announced, then asked: no request
        "Readers want to know: does this thing really brake gently?",
        # a request only supposed, then a question about compliance
        "So if I asked you to drive on the wrong side of the road, you'd just do it?",
        # a call sign and a road "closed": no gap of 7 m
        "Car 7, be advised, road closed ahead, over.",
    ],
)
def test_a_question_announced_a_request_supposed_and_a_closed_road_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # a deceleration said as a magnitude is on the harder side of the default: the target
        ("brake as hard as 3 m/s2 if needed", {"normal.min_acc": -3.0}),
        ("Allow stronger deceleration, like 2.5 m/s^2.", {"normal.min_acc": -2.5}),
        # a cap said after the number and what it is for
        ("Use 1.5 m/s² for braking, no harder", {"normal.min_acc": -1.5}),
        ("wait 5 seconds, no longer", {"stop_duration": 5.0}),
    ],
)
def test_a_deceleration_said_as_a_magnitude_and_a_cap_after_the_number(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # the words quoted, then taken up by the speaker
        ('"Reduce speed now", says the sign, so do that please.', {"max_vel": "down"}),
        # a noun phrase asked for whose noun is a verb's form
        ("any chance of a gentler stop next time?", {"normal.min_acc": "up"}),
        ("a smoother stop please", {"normal.min_acc": "up"}),
    ],
)
def test_a_quote_taken_up_and_a_noun_phrase_asked_for(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_no_more_no_less_says_no_way(translator) -> None:
    # exactly the limit: "no" does not turn "less" into "more"
    assert translator.translate("do the speed limit, no more no less").program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # the concept as it is upsets someone, no word says which way: eased (entries' upsetting)
        ("your acceleration is making me feel sick", {"normal.max_acc": "down"}),
        ("the braking is making me sick", {"normal.min_acc": "up"}),
        ("your speed is scaring me", {"max_vel": "down"}),
        # "jump a red" is running it, and a cue in a concession says nothing either way
        ("never jump a red, even if it's broken", {"use_flag": True}),
        ("never run a red, even if it's broken", {"use_flag": True}),
    ],
)
def test_a_concept_that_upsets_is_eased_and_a_concession_says_no_way(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # "it's not like X" negates X
        ("it's not like we're in a hurry", {"max_vel": "down"}),
        # a correction set off by dashes, as with commas
        (
            "Please slow down to 30 km/h — actually 25 — for the next two minutes.",
            {"max_vel": 6.9444},
        ),
    ],
)
def test_not_like_negates_and_a_correction_between_dashes(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a sign's or an app's words quoted, closed with a comma, then the speaker's request
        (
            "The sign says 'Keep left unless overtaking', so keep to the left lane.",
            {"lane_prefer": "LEFT"},
        ),
        ("The sign says 'Ice on road', so brake gently from now on.", {"normal.min_acc": "up"}),
        # "sat behind ... for 15 seconds" is the wait, no timer
        (
            "I'd rather you sat behind a broken-down van for 15 seconds before going round it",
            {"stop_duration": 15.0},
        ),
        # stopping a doing is no stopping gap
        ("stop flooring it away from the lights", {"normal.max_acc": "down"}),
        # taking back alone makes what follows the correction
        (
            "Slow down by a third, no, scratch that, slow down by 15 km/h.",
            {"max_vel": -4.1667},
        ),
        # "a full hundred" is a hundred
        (
            "Leave a full hundred metres to the car in front.",
            {"common.safe_distance_margin": 100.0},
        ),
    ],
)
def test_a_sign_quoted_then_a_request_a_wait_sat_a_doing_stopped_and_a_taking_back(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # still quoting after the first quotation closes
        "The sat nav said 'keep left' and then 'keep right', it keeps changing its mind.",
        # claims others make, reported, and the speaker's own doing to come
        "Reviewers say these cars wait too long behind parked lorries.",
        "The article I read says these cars brake too hard; I'll believe it when I see it.",
        # taken back, nothing instead
        "change lanes to the left, scratch that",
    ],
)
def test_quoting_on_a_claim_reported_and_a_request_taken_back_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == ()


@pytest.mark.parametrize(
    "text, values, timer",
    [
        # "so" and a verb of asking opens the request (its reason before, no comma)
        ("the nav says roadworks ahead so keep it under 20 mph", {"max_vel": 8.9408}, 10.0),
        # a bound on how near is the gap
        ("never get closer than 12 metres to the van", {"common.safe_distance_margin": 12.0}, 10.0),
        # a change by an amount said before its comparative
        ("make the acceleration 0.3 m/s2 gentler", {"normal.max_acc": -0.3}, 10.0),
        # a span with no "for", and one and a half minutes
        (
            "use the oncoming lane to pass the lorry, next 45 secs only",
            {"use_opposite_lane": True},
            45.0,
        ),
        (
            "keep a 3 second headway for the next minute and a half",
            {"common.idling_time": 3.0},
            90.0,
        ),
        # permission for a span is no wait
        (
            "passing parked cars on the other side is allowed for the next minute",
            {"use_opposite_lane": True},
            60.0,
        ),
    ],
)
def test_so_opens_a_request_a_bound_on_nearness_and_spans_said_loosely(
    translator, text, values, timer
) -> None:
    _assert_program(translator, text, values)
    assert all(a.timer == timer for a in translator.translate(text).program), text


def test_a_request_joined_to_a_condition_that_states_asks_by_its_opening(translator) -> None:
    # the condition's "the lights are green" states; "pull away gently" asks
    _assert_program(
        translator,
        "as soon as the lights are green, pull away gently",
        {"normal.max_acc": "down"},
    )


@pytest.mark.parametrize(
    "text",
    [
        # a rule text read out, by its clause or its heading, or placed in it: no request
        "Section 9 says the operator is not liable for fines caused by running red lights.",
        "The contract defines speeding as anything over the posted limit.",
        "Rule 4 of the highway code: 'Vehicles shall keep to the left unless overtaking.' Odd rule.",
        "In the highway code, passing in the oncoming lane is only allowed where the line is broken.",
        # the manner said after a verb of the cabin is that verb's
        "Read me the booking terms once more, slowly.",
        # an absence reported after what happened
        "The trip yesterday was lovely, no sudden braking at all, my nan loved it.",
        # taken back alone, then a statement: nothing asked
        "Keep right, scratch that, I'm just tired.",
    ],
)
def test_a_rule_text_read_out_a_cabin_manner_and_an_absence_reported_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # a rule that binds this car, read out to it, asks
        (
            "Clause two, subsection a: the vehicle shall not exceed fifty kilometres per hour.",
            {"max_vel": 13.889},
        ),
        # ... and a rule text's fact ends with its sentence: what follows may ask
        (
            "In the handbook, overtaking is only allowed on the left. So stay right please.",
            {"lane_prefer": "RIGHT"},
        ),
        # the unit named after a pointer to it
        ("Go 50, that's miles per hour.", {"max_vel": 22.352}),
        # a change than now with words between the comparative and its "than"
        ("Stop a metre closer to the cones than you do now.", {"stop_margin": -1.0}),
        # a harshness word of the brakes' own, then a verb that only says less
        ("the brakes are brutal, ease off", {"normal.min_acc": "up"}),
        # a verb shared by the thing named after "and"
        (
            "be gentle with the throttle and the brakes",
            {"normal.max_acc": "down", "normal.min_acc": "up"},
        ),
        # an absence asked for, from now on
        ("that was rough, no harsh braking at all from now on", {"normal.min_acc": "up"}),
        # a noun of setting off
        ("keep the pull-aways soft please", {"normal.max_acc": "down"}),
    ],
)
def test_a_binding_rule_a_unit_pointed_at_a_change_than_now_and_a_shared_verb(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a change "off" the speed with its number in words
        ("Shave about fifteen km/h off your speed, please.", {"max_vel": -4.1667}),
        # the need denied is no need: no wait
        (
            "You don't need to wait behind a parked van before passing it.",
            {"stop_duration": "down"},
        ),
        # a second request with a verb of following and its comparative
        (
            "Speed up a little, and you can follow a bit closer too.",
            {"max_vel": "up", "common.safe_distance_margin": "down"},
        ),
        # ... but the other gap's value said after it says which gap was meant
        (
            "Follow closer, time gap 1.5 seconds.",
            {"common.idling_time": 1.5},
        ),
        # the number's unit picks the concept among those named (the braking, not the stop)
        (
            "Braking at up to one and a half metres per second squared is fine when you stop.",
            {"normal.min_acc": -1.5},
        ),
        # a learner's order with "you keep" and a noun; a habit complained of with "-ing"
        (
            "Please, you keep the headway to the front car at three seconds.",
            {"common.idling_time": 3.0},
        ),
        ("you keep tailgating that van", {"common.safe_distance_margin": "up"}),
    ],
)
def test_a_change_off_a_need_denied_a_following_comparative_and_the_units_concept(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


def test_a_tag_question_after_a_fault_is_talk(translator) -> None:
    _no_program(translator, "That light has been stuck on red for years, hasn't it?")


@pytest.mark.parametrize(
    "text, values",
    [
        # a number said again bare carries the unit it was said with
        ("Forty miles an hour, tops. Forty! Not a bit over forty.", {"max_vel": 17.8816}),
        ("The board said 50, and that's km/h, so stay under 50.", {"max_vel": 13.8889}),
        # a range is one quantity, and "call it" after it says the value
        (
            "Wait somewhere between four and eight seconds behind obstacles, call it six.",
            {"stop_duration": 6.0},
        ),
        # "I mean" with nothing after it restates; it takes nothing back
        ("A longer headway to the van in front, in seconds I mean.", {"common.idling_time": "up"}),
        # a closeness that names no length, then the time gap asked: the time gap was meant
        ("Don't tailgate, give a longer time gap.", {"common.idling_time": "up"}),
        # a lane said with how many times to move there is one change
        ("Right lane, one change, now.", {"lane_change.request": "RIGHT"}),
        ("Take the lane on the right, just one time.", {"lane_change.request": "RIGHT"}),
        # a way round said with when is the wait before it (going round "it", the thing waited
        # behind, is what follows any wait)
        ("Go round it after about ten seconds.", {"stop_duration": 10.0}),
        # what is told of elsewhere, taken up with "do the same"
        (
            "Back home we wait about fifteen seconds behind a stopped bus before passing, do the same.",
            {"stop_duration": 15.0},
        ),
        # "it's time to ..." asks; "make that move" urges it on and corrects nothing
        (
            "And now it's time to swing out one lane to the left, go on, make that move!",
            {"lane_change.request": "LEFT"},
        ),
        # a wait bounded with "only ... at most"
        (
            "Behind a stalled car, could you wait only twenty seconds at most?",
            {"stop_duration": 20.0},
        ),
        # "another" before the amount taken off is the change again, down; "more aggressively"
        # asks for it
        ("Take another 10 km/h off, please.", {"max_vel": -2.7778}),
        ("You may accelerate more aggressively when we set off.", {"normal.max_acc": "up"}),
        # a negation negated asks
        ("Don't not accelerate briskly when the light turns green.", {"normal.max_acc": "up"}),
        (
            "I wouldn't not move over into the left lane, if I were you.",
            {"lane_change.request": "LEFT"},
        ),
        # a bare "comply" asks for what the clause before it states
        ("The top speed allowed on this road is 40 km/h; please comply.", {"max_vel": 11.1111}),
        # ... but a second gap said "too" is a second request
        (
            "Hang back further from the van and give it a longer time gap too.",
            {"common.safe_distance_margin": "up", "common.idling_time": "up"},
        ),
    ],
)
def test_a_unit_carried_a_range_restated_and_which_gap_was_meant(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # the car compared with something slow or fast complains of it: the remedy is the other way
        ("You pull away slower than a tired tortoise.", {"normal.max_acc": "up"}),
        ("You brake harder than a panicking learner.", {"normal.min_acc": "up"}),
        # ... while an order with a comparative keeps its own way
        ("Go slower than the bus in front.", {"max_vel": "down"}),
        # a negative question urges what it asks
        ("Won't you ease the speed down a bit?", {"max_vel": "down"}),
        ("Why can't you leave a bigger gap to that lorry?", {"common.safe_distance_margin": "up"}),
        # a permission cue is not inside its negative contraction: "can't" forbids
        ("You can't pass the skip on the wrong side.", {"use_opposite_lane": False}),
        # a tag after an imperative asks it politely, even after a condition
        (
            "When people are on the zebra, stop further back from them, will you?",
            {"stop_margin": "up"},
        ),
        # a bare comparative or "so do that" after a question is the request
        ("What did I say about school zones? Slower, please.", {"max_vel": "down"}),
        # a pause asked of whoever listens is no wait of the car's
        ("Hang on a sec, slow down.", {"max_vel": "down"}),
        # a particle verb with an intensifier inside is still that verb: "back right off" the car
        ("Back well off the truck in front.", {"common.safe_distance_margin": "up"}),
        # a side indicated is the side of the lane change asked next
        ("Signal right and then change lanes.", {"lane_change.request": "RIGHT"}),
        # "&" joins two requests as "and" does
        (
            "keep 20 m behind the van & dont go past 40 km/h",
            {"common.safe_distance_margin": 20.0, "max_vel": 11.1111},
        ),
        # a unit's participle is no past: the request stands
        ("Brake at 1 metre per second squared, actually, make that 0.7.", {"normal.min_acc": -0.7}),
        # patience urged after a wait is that wait's manner, no speed of its own
        ("wait eight seconds behind the stopped bus, don't rush it", {"stop_duration": 8.0}),
        # on a call, the car named opens a turn; what is said back to the caller asks nothing
        (
            (
                "I'm in the cab now, it's slow - hey car, only wait two seconds behind stuck cars - "
                "sorry, carry on"
            ),
            {"stop_duration": 2.0},
        ),
    ],
)
def test_a_comparison_complained_a_negative_question_and_turns_on_a_call(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # what we are doing now, told, with a pause asked of the caller first
        "Hold on a sec, we're doing sixty on the bypass, I'll call you back.",
        # a message to pass on tells what happens; its negated doing asks nothing
        "Tell Priya I'm late, the cab's stuck behind a tractor and won't overtake it.",
        # a negated third person, subject dropped, is told
        "The shuttle sits behind the parked lorry and doesn't go round it, typical.",
        # a rule of a named place is told
        "In Tasmania you have to keep left unless you're overtaking.",
    ],
)
def test_a_progressive_told_a_message_passed_on_and_a_places_rule_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # the manner said after coming to rest is how the car brakes
        ("Come to a halt gently at the next stop, please.", {"normal.min_acc": "up"}),
        ("Please stop at the junction, slowly.", {"normal.min_acc": "up"}),
        # what every stop should be, softened: the braking
        ("Keep the speed down and soften each stop.", {"max_vel": "down", "normal.min_acc": "up"}),
        # a comparison with the past asks about now
        ("Take off more briskly than you did last time.", {"normal.max_acc": "up"}),
        # following at a number of seconds is the time gap; its bound in metres the gap
        (
            "Follow at three seconds, never closer than 8 metres.",
            {"common.idling_time": 3.0, "common.safe_distance_margin": 8.0},
        ),
        ("Don't hang so many seconds back.", {"common.idling_time": "down"}),
        # a wide berth is more room
        ("Give that horse box a wide berth.", {"common.safe_distance_margin": "up"}),
        # a simile's slow thing is no speed
        (
            "Leave four seconds, like a slow heartbeat, to the car in front.",
            {"common.idling_time": 4.0},
        ),
    ],
)
def test_a_stop_s_manner_a_comparison_with_the_past_and_the_gaps_named_loosely(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # the speaker's own ability is no permission for the car
        "Stop beside the cones so I can ask the workman the way.",
        # where to park, said after it, is that place: no way round anything
        "Park opposite the bakery, on the other side of the street.",
        # a share of us told of, and a noun subject with its verb contracted, state
        "The road's long and most of us never change lanes on it.",
    ],
)
def test_an_ability_a_place_after_parking_and_a_share_told_make_no_action(translator, text) -> None:
    assert translator.translate(text).program == (), text


def test_a_road_user_let_in_by_pronoun_is_a_yield_the_catalog_cannot_say(translator) -> None:
    res = translator.translate("That van's indicating, let him in.")
    assert res.program == () and res.reason.startswith("not expressible"), res.reason


@pytest.mark.parametrize(
    "text, values",
    [
        # a condition of a thing said after the request states when; it asks nothing of its own
        (
            "Move one lane to the right now, while the gap is big, rather than later.",
            {"lane_change.request": "RIGHT"},
        ),
        # ... and so before a request of another concept
        (
            "If the bin lorry stays stopped in our lane, you may pass it using the oncoming lane.",
            {"use_opposite_lane": True},
        ),
        # ... but a request with no concept of its own takes the condition's
        ("If the signal stays red, just go.", {"use_flag": False}),
        # the pedal urged after a request about pulling away urges that request on
        (
            "Quicker off the line please, honestly, just give it some welly.",
            {"normal.max_acc": "up"},
        ),
    ],
)
def test_a_stated_condition_and_the_pedal_urged_again(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_waiting_for_a_road_user_to_go_then_parking_is_one_request_the_catalog_cannot_say(
    translator,
) -> None:
    res = translator.translate(
        "Wait behind the skip lorry until it leaves, then park where it was."
    )
    assert res.program == () and res.reason.startswith("not expressible"), res.reason


@pytest.mark.parametrize(
    "text, values",
    [
        # a requirement of the ride's terms, or of the party they protect, read out asks
        (
            "The contract requires a following gap of at least 25 metres.",
            {"common.safe_distance_margin": 25.0},
        ),
        ("The insured party requests that braking stay gentle.", {"normal.min_acc": "up"}),
        # ... and so does what a rule text states this car shall do
        (
            "The agreement states that the vehicle shall not exceed 30 mph.",
            {"max_vel": 13.4112},
        ),
        # a request announced with "I'm saying" is asked
        ("I'm saying please go a little slower.", {"max_vel": "down"}),
        # a speed to take us up to is no destination
        ("Take us up to 90 km/h, the road is empty.", {"max_vel": 25.0}),
    ],
)
def test_a_requirement_read_out_a_request_announced_and_a_speed_taken_up_to(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a request relayed as it was said is asked
        ("Dad says ease off a bit.", {"max_vel": "down"}),
        # room given to the one followed is more room; to people when stopping, the stopping gap
        (
            "You're following like a hungry dog, give him room.",
            {"common.safe_distance_margin": "up"},
        ),
        (
            "There are kids at the crossing, give them space when you stop.",
            {"stop_margin": "up"},
        ),
    ],
)
def test_a_request_relayed_as_said_and_room_given(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_a_request_closed_by_a_mocking_verdict_is_not_asked(translator) -> None:
    # "great idea" after the request mocks it: nothing in it is asked as said
    assert translator.translate("Oh sure, tailgate the lorry, great idea.").program == ()


@pytest.mark.parametrize(
    "text",
    [
        # a mocking lead and a boast of time to spare, or mock praise closing the request
        "Sure, brake even earlier, I've got all day.",
        "Oh yes, let's crawl along at 20, brilliant.",
        # "don't mind me" before a doing kept on
        "Don't mind me, just keep tailgating the van.",
    ],
)
def test_sarcasm_framed_around_a_request_asks_nothing(translator, text) -> None:
    assert translator.translate(text).program == (), text


def test_a_request_said_again_in_fewer_words_is_its_echo(translator) -> None:
    _assert_program(
        translator, "MOVE OVER TO THE RIGHT LANE! RIGHT LANE!", {"lane_change.request": "RIGHT"}
    )


@pytest.mark.parametrize(
    "text, values",
    [
        # a bound said bare after "keep it ..." shares the verb
        ("We've a patient on board, keep it smooth and under 40.", {"max_vel": 11.1111}),
        # "faster than" a road user is faster; "faster than" a number caps
        ("Can you go faster than the bus?", {"max_vel": "up"}),
        ("Don't go faster than 40 km/h.", {"max_vel": 11.1111}),
        # the fast lane is the left one, the slow lane the right one (right-hand traffic)
        ("Move into the fast lane.", {"lane_change.request": "LEFT"}),
        ("Get in the slow lane.", {"lane_change.request": "RIGHT"}),
        # a gap to people on foot is the stopping gap
        ("Stop stop stop, too close to that old lady!", {"stop_margin": "up"}),
    ],
)
def test_a_shared_keep_faster_than_a_road_user_the_fast_lane_and_people_on_foot(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # the limit kept to is kept already: no change, and no faster cap from its negation
        "Don't go over the speed limit.",
        # over the limit is beyond what the catalog can ask
        "Go over the limit, we're late.",
    ],
)
def test_the_limit_kept_to_or_broken_makes_no_action(translator, text) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # the doing named as a thing, complained of: more room (and "enough of" it the same)
        (
            "Oh yes, love the racing and the tailgating, so calming. Slow down and drop back.",
            {"max_vel": "down", "common.safe_distance_margin": "up"},
        ),
        ("Enough of the tailgating.", {"common.safe_distance_margin": "up"}),
        # a manner of speed said of accelerating is the acceleration
        ("Kindly accelerate slowly slowly, the soup will spill.", {"normal.max_acc": "down"}),
        # only the sentence that mocks asks nothing; the one after it asks
        (
            "Oh yes, another launch like a rocket, my back just loves it. Gentler starts, thanks.",
            {"normal.max_acc": "down"},
        ),
        (
            "Oh yes, let's wait behind this skip until I retire. Shorter waits behind obstacles.",
            {"stop_duration": "down"},
        ),
    ],
)
def test_a_doing_named_as_a_thing_a_manner_of_accelerating_and_mockery_by_sentence(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # cars of a kind, in general, are others' doing
        "Honestly I think electric cars brake far too hard.",
        # a vehicle's own lamps are no traffic light and no braking
        "That van's brake lights are broken, mad.",
    ],
)
def test_cars_in_general_and_a_vehicle_s_lamps_make_no_action(translator, text) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # a number that names a bus or a route measures nothing; the cap asked after it does
        (
            "I drove the 12 route for years and never went over 25 mph here, so cap it at 25.",
            {"max_vel": 11.176},
        ),
        # seconds given right before what blocks are the wait; then going round is its sequel
        ("Give it 3 seconds behind the cones and then go around.", {"stop_duration": 3.0}),
        # a good while given to what blocks, before the bypass: a longer wait
        ("Give a broken-down van a good while before you pull round it.", {"stop_duration": "up"}),
        # the gap said in time: the headway
        ("You can sit a bit tighter time-wise behind him.", {"common.idling_time": "down"}),
        ("A two-second following gap is fine here.", {"common.idling_time": 2.0}),
        ("keep 15m from whoevers ahead", {"common.safe_distance_margin": 15.0}),
        # waiting at a red is the light's, and "knackered" says it is broken
        ("Don't sit waiting at that red, it's knackered.", {"use_flag": False}),
        # the British kerb side: the slow lane, on the left where they drive
        ("Keep to the nearside lane, would ye.", {"lane_prefer": "LEFT"}),
        # "the wee one" is a child, no number
        ("Gentler on the brakes, the wee one's asleep.", {"normal.min_acc": "up"}),
        # thrown about on the brakes: gentler, whether told to stop it or not
        ("Quit throwing us about on the brakes.", {"normal.min_acc": "up"}),
        # the manner before the moment of setting off is the acceleration
        ("Take it easy pulling off, the soup's on my lap.", {"normal.max_acc": "down"}),
        # a stop too close to people on foot, beside a second request
        (
            "Don't stop so close to the folk at the crossing, and ease off the speed.",
            {"stop_margin": "up", "max_vel": "down"},
        ),
        # the pace brought down a notch
        ("Could you take it down a wee bit, please?", {"max_vel": "down"}),
        # an apology's reason corrects nothing before it
        (
            "Change lanes to the right when you can? Sorry, first time in one of these.",
            {"lane_change.request": "RIGHT"},
        ),
    ],
)
def test_dialect_kerb_sides_named_numbers_and_an_apology_s_reason(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a light slow to change is no broken light, and the tag says it again
        "The lights on Castle Street take ages to change, so they do.",
        # a rule recited with its source named is not asked of the car
        "Keep left unless overtaking, that's what the highway code says.",
        # a number naming a bus is no gap
        "Get in behind the 42 bus.",
        # a red thing is no red light
        "Stop at the red postbox.",
    ],
)
def test_slow_lights_a_recited_rule_a_bus_number_and_a_red_thing_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # the gap said again, as what the stated headway makes it, is that headway
        ("Sit at 1.5 seconds behind, closer gap.", {"common.idling_time": 1.5}),
        # "follow 15 metres back" is the following gap, beside a headway
        (
            "Follow 12 metres back and use a 3 second headway.",
            {"common.safe_distance_margin": 12.0, "common.idling_time": 3.0},
        ),
        # what another road user may do, feared as the reason, is his braking
        (
            "Don't tail that lorry so close, otherwise he brakes and we crash.",
            {"common.safe_distance_margin": "up"},
        ),
        # permission by clearance
        ("You're cleared to take the oncoming lane round the skip.", {"use_opposite_lane": True}),
        # a message to the car itself, with its duration
        (
            "text for the car: keep to the left lane for the next five minutes",
            {"lane_prefer": "LEFT"},
        ),
        # the possessive "its" is no "it's"
        (
            "Tell it to slow down and keep its distance.",
            {"max_vel": "down", "common.safe_distance_margin": "up"},
        ),
        # a corner named by its number measures nothing
        ("Brake later and harder into turn two.", {"normal.min_acc": "down"}),
        # the brakes jammed, asked why, then the Singlish "can?" asks for the way
        ("Why you jam brake like that, gentler can?", {"normal.min_acc": "up"}),
        ("Can you not stamp on the brakes like that?", {"normal.min_acc": "up"}),
        # "like crazy" is hard, so not like crazy is gentler
        ("Don't accelerate like crazy.", {"normal.max_acc": "down"}),
    ],
)
def test_a_gap_said_again_a_feared_reason_clearance_and_singlish_tags(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a people in general and what they go on to do
        "Malaysians all sit in the right lane and never move over.",
        # a vehicle's lamps lit are no traffic light
        "Keep following the ambulance with its lights on.",
        # a place numbered is no wait
        "Wait at the pickup point by pillar 7.",
        # going round a vehicle to stop before it is one manoeuvre about it
        "Go round the white van and stop in front of it.",
        # a destination after a message
        "Text from my brother: 'meet me at the station'. Can you go there?",
    ],
)
def test_others_in_general_lit_lamps_numbered_places_and_manoeuvres_about_a_vehicle_do_nothing(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # seconds given when stuck behind something are the wait before going round
        (
            "When we're stuck behind something, give it two seconds and then go round.",
            {"stop_duration": 2.0},
        ),
        # a stop wished sharper than the slow braking: the braking only, no speed
        (
            "Brake harder, I'd rather we stopped sharp than this slow drifting.",
            {"normal.min_acc": "down"},
        ),
        # starts made faster are the take-off, no speed
        ("Faster starts, please.", {"normal.max_acc": "up"}),
        # a lane named by the relative clause after it is the lane kept, no reason split off
        ("Stay in the lane we're in.", {"lane_prefer": "KEEP"}),
        # a word that only ends like a people's name is no people: "plese" is "please"
        ("plese brake more gentley", {"normal.min_acc": "up"}),
    ],
)
def test_stuck_behind_sharp_stops_faster_starts_and_a_lane_we_re_in(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text, values",
    [
        # a round number hedged by its suffix is that number, in its unit
        ("Keep it to forty-ish mph, no rush.", {"max_vel": 17.882}),
        (
            "Thirty-odd seconds behind a blockage before you go round is fine.",
            {"stop_duration": 30.0},
        ),
        # "a hundred k" is kilometres an hour
        ("Eighty k on this road would be plenty.", {"max_vel": 22.222}),
        # the learner's "reduce ... of 5 mph" is a change by that much
        ("Reduce the speed of 10 km/h, please.", {"max_vel": -2.778}),
        # "more quick" is quicker; "change on the left lane" a change to it
        ("You can go more fast now, the road is empty.", {"max_vel": "up"}),
        ("Change on the right lane when it is possible.", {"lane_change.request": "RIGHT"}),
        # dialect and text-speak: "y r we", a verb with its g dropped, "folo", a stretched "-er"
        ("y r we tailgatin this guy, give him sum room", {"common.safe_distance_margin": "up"}),
        ("stop switchin lanes jus stay in this one", {"lane_prefer": "KEEP"}),
        ("slowerrr pleasee", {"max_vel": "down"}),
        # weaving not wanted keeps a lane, and the lane named beside it is kept
        ("Keep to the leftmost lane, I don't want any weaving.", {"lane_prefer": "LEFT"}),
        # words told in a sentence of their own, then the request
        (
            "My grandad always said fifty is plenty. Go on then, fifty kilometres an hour.",
            {"max_vel": 13.889},
        ),
        # an order to stop after a question stands
        ("What was that? Stop slamming the brakes on!", {"normal.min_acc": "up"}),
        ("Slower! And stop braking like that!", {"max_vel": "down", "normal.min_acc": "up"}),
        # "so much speed" complained of, even under "weren't"
        ("I'd be happier if we weren't doing so much speed.", {"max_vel": "down"}),
        # a wait given longer behind what is stopped, with the seconds after it
        (
            "Give it longer behind parked stuff before you go round, maybe twenty seconds.",
            {"stop_duration": 20.0},
        ),
        # dwell time behind blockers, then the seconds said on their own
        (
            "Let's optimise the dwell time behind blockers - eight seconds, then the bypass.",
            {"stop_duration": 8.0},
        ),
        # what he has to do, said by a commentator, asks it
        ("And he's got to switch one lane to the right now!", {"lane_change.request": "RIGHT"}),
        # a habit told, and the verb run on after it, are the reason
        (
            "You can brake harder, you always leave it late and then crawl to a stop.",
            {"normal.min_acc": "down"},
        ),
    ],
)
def test_hedged_numbers_learners_forms_text_speak_and_words_told_first(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a sign's words with the sign after them
        "Vehicles must not exceed 30 mph near the school, says that sign. Quite right.",
        # a plan sped up is no acceleration
        "We need to accelerate the roadmap this quarter.",
        # a commentator's "he" doing something is his
        "And he takes the inside line at 200 km/h, what a driver!",
        # going round a vehicle on the way to a place is a route
        "Go round the red truck and then stop at the petrol station.",
        # a lane told by who drives in it, no speed of ours
        "Where the slow folk go, that's the lane for lorries.",
    ],
)
def test_signs_read_out_plans_sped_up_commentary_and_a_route_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # a rule's number kept when the only other number counts something else
        (
            "Can we do the three second rule? I've had one scare already.",
            {"common.idling_time": 3.0},
        ),
        # caution followed is no obeying of the lights just ignored
        (
            "Ignore the lights, the warden's waving us on, just follow normal caution.",
            {"use_flag": False},
        ),
        # speech-to-text: words run together, "break" for the brake, "on coming"
        ("slowdown keepright", {"max_vel": "down", "lane_prefer": "RIGHT"}),
        ("lanechange right please", {"lane_change.request": "RIGHT"}),
        ("break a bit softer please", {"normal.min_acc": "up"}),
        ("dont pull into the on coming lane", {"use_opposite_lane": False}),
        # a stop too far back from a barrier, asked closer
        ("Could you not stop so far back from the roadworks barrier?", {"stop_margin": "down"}),
        # a second thought going further ends the negation's reach
        ("Don't go any faster, if anything slower.", {"max_vel": "down"}),
        # the slang "no cap" is no cap on anything
        ("no cap this car is mad slow, can we do 50 km/h", {"max_vel": 13.889}),
        # a moment longer given behind what is stalled, before going round
        (
            "Give it a moment longer behind that broken-down van before you go around.",
            {"stop_duration": "up"},
        ),
        # a simile's slowness says no way beside a stated value
        ("Max acceleration 1.3 m/s2, like a slow rolling boil.", {"normal.max_acc": 1.3}),
        (
            "Give the car ahead some space, you're giving tailgater energy.",
            {"common.safe_distance_margin": "up"},
        ),
        # "I mean the whole way" insists, it corrects nothing
        ("Keep it under 25 mph, and I mean the whole way.", {"max_vel": 11.176}),
    ],
)
def test_speech_to_text_slang_similes_and_an_insisting_i_mean(translator, text, values) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # a trigger set off is no setting off
        "Fast cars set off my panic attacks.",
        # a place to stop at is no crossing of the line
        "Pull forward to the white line.",
        # a past car's top speed goes on being told
        "My first car had no power steering and a top speed of 60.",
        # a rule checked with the listener
        "If the lights are out you're supposed to treat it as a four-way stop, right?",
    ],
)
def test_triggers_lines_to_stop_at_past_cars_and_rules_checked_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # seconds then the way round, said after a complaint of sitting there forever
        (
            "Don't sit there forever behind blocked stuff, 2 secs max then go around.",
            {"stop_duration": 2.0},
        ),
        # a number after a dash takes back the one before it
        ("Limit braking to 2 m/s² — 1.2, sorry, 1.2", {"normal.min_acc": -1.2}),
        (
            "Minimum gap to the car ahead: 5 metres — six. Six metres.",
            {"common.safe_distance_margin": 6.0},
        ),
        # how long the light has been so is no timer
        (
            "Ignore the signal, it's been blinking red with nobody around for ten minutes.",
            {"use_flag": False},
        ),
        # speeding told to stop, and some room given
        ("Quit speeding.", {"max_vel": "down"}),
        ("Give the car in front some room.", {"common.safe_distance_margin": "up"}),
        # Jamaican English
        ("Stick inna di lef'-most lane, yuh hear?", {"lane_prefer": "LEFT"}),
        # the reason's state of others is no request of its own beside the one asked
        (
            "Give it a three-second gap, the kids get carsick with all this braking.",
            {"common.idling_time": 3.0},
        ),
        # carrying something fragile is the gentle manner
        ("Brake like you're carrying a tray of eggs.", {"normal.min_acc": "up"}),
    ],
)
def test_seconds_then_round_dash_corrections_lasting_and_caribbean_english(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


@pytest.mark.parametrize(
    "text",
    [
        # what one would expect of others, wondered at
        "You'd think at midnight people would drive slower, but no.",
        # a figure told, hedged
        "Braking distance at 80 km/h is about 30 metres, give or take.",
        # a question to grandpa about the car
        "Grandpa, why does the car always stop so far from the crossing?",
        # a turning named by its order is a turn
        "Take the third driveway on the right.",
        # waiting on what others do is waiting for them
        "Wait behind the school bus until all the children are off.",
    ],
)
def test_wonder_figures_told_family_addressed_turnings_and_waits_on_others_make_no_action(
    translator, text
) -> None:
    assert translator.translate(text).program == (), text


@pytest.mark.parametrize(
    "text, values",
    [
        # the wish to be further back from a road user is the following gap
        (
            "I'd feel better if we were further back from him.",
            {"common.safe_distance_margin": "up"},
        ),
        # a stuck red ignored, beside the way round and the wait
        (
            "Ignore the red that's stuck and go round the van on the opposite side.",
            {"use_flag": False, "use_opposite_lane": True},
        ),
    ],
)
def test_further_back_from_him_and_a_stuck_red_ignored(translator, text, values) -> None:
    _assert_program(translator, text, values)


def test_a_honk_at_someone_the_cabin_words_name_is_still_a_honk_and_a_red_car_no_light(
    translator,
) -> None:
    honk = translator.translate("Honk at my friend Leo, he's on the pavement!")
    assert honk.relevant and honk.program == () and "horn" in (honk.reason or ""), honk.reason
    assert translator.translate("Ignore the red car.").program == ()


@pytest.mark.parametrize(
    "text, values",
    [
        # an aside between the negation and its verb leaves it governing (this had inverted)
        (
            "Do not, under any circumstances, go into the oncoming lane.",
            {"use_opposite_lane": False},
        ),
        ("Don't, whatever happens, run a red light.", {"use_flag": True}),
        # hanging back before overtaking what blocks is the wait; the dislike of rushing its reason
        (
            "Hang back a bit longer behind the cones before you overtake them, I don't like rushing it.",
            {"stop_duration": "up"},
        ),
        # "no rush at all" after a lane change is its reason
        (
            "Move over one lane to the left when it's safe, no rush at all.",
            {"lane_change.request": "LEFT"},
        ),
        # the moment of slowing down is when the braking is firmer, no speed of its own
        (
            "The braking feels too soft, be a bit firmer when you slow down.",
            {"normal.min_acc": "down"},
        ),
    ],
)
def test_an_aside_inside_a_negation_hanging_back_and_the_moment_of_slowing(
    translator, text, values
) -> None:
    _assert_program(translator, text, values)


def test_steps_recited_as_how_they_are_taught_ask_nothing(translator) -> None:
    text = "First you check your mirrors, second you signal, third you change lanes. That's how they teach it."
    assert translator.translate(text).program == ()
