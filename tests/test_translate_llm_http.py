"""The LLM backend through a real OpenAI-compatible HTTP server on 127.0.0.1 (chat completions),
with scripted answers: the licensing gate drops what the sentence does not say, invalid answers
are refused, a hang and an HTTP 500 become clear errors."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

pytest.importorskip("langchain_openai")  # the [llm] extra

from flexsim.translate import build
from flexsim.translate.llm import LLMConfig, LLMError, LLMTranslator


class Script:
    """Answers per request, in order; each is text, or ("status", code), or ("sleep", s)."""

    def __init__(self) -> None:
        self.answers: list[object] = []
        self.requests: list[dict] = []


def _handler(script: Script):
    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args) -> None:  # keep the test output clean
            pass

        def do_POST(self) -> None:
            body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
            script.requests.append({"path": self.path, "body": body})
            answer = script.answers.pop(0) if script.answers else "Answer: no"
            if isinstance(answer, tuple) and answer[0] == "sleep":
                time.sleep(answer[1])
                answer = "Answer: yes"
            if isinstance(answer, tuple) and answer[0] == "status":
                data = json.dumps({"error": {"message": "boom", "type": "server_error"}}).encode()
                self.send_response(answer[1])
            else:
                data = json.dumps(
                    {
                        "id": "chatcmpl-test",
                        "object": "chat.completion",
                        "created": 0,
                        "model": body.get("model", "m"),
                        "choices": [
                            {
                                "index": 0,
                                "message": {"role": "assistant", "content": answer},
                                "finish_reason": "stop",
                            }
                        ],
                        "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
                    }
                ).encode()
                self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            try:
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):
                pass  # the client gave up (the hang test)

    return Handler


@pytest.fixture(scope="module")
def server() -> Iterator[tuple[str, Script]]:
    script = Script()
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), _handler(script))
    httpd.daemon_threads = True
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/v1", script
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def offline(tmp_path_factory: pytest.TempPathFactory):
    mp = pytest.MonkeyPatch()
    mp.setenv("FLEXSIM_CACHE", str(tmp_path_factory.mktemp("flexsim-llm-cache")))
    yield build()
    mp.undo()


@pytest.fixture()
def llm(server, offline):
    url, script = server
    script.answers.clear()
    script.requests.clear()
    cfg = LLMConfig(provider="openai", base_url=url, model="scripted", timeout_s=1.5)
    return LLMTranslator(offline.kb, offline.retriever, config=cfg), script


def _program(param: str, value, node: str, module: str = "planning", **kw) -> str:
    return json.dumps(
        {
            "program": [
                {
                    "moduleSelect": module,
                    "nodeSelect": node,
                    "paramSelect": param,
                    "configAction": value,
                    **kw,
                }
            ],
            "reason": None,
        }
    )


def test_the_server_speaks_chat_completions_and_a_licensed_answer_passes(llm) -> None:
    t, script = llm
    script.answers += ["Answer: yes", _program("max_vel", 8.33, "velocity_smoother")]
    r = t.translate("Please slow down a little, there are kids around.")
    assert [(a.paramSelect, a.configAction) for a in r.program] == [("max_vel", 8.33)]
    assert [q["path"] for q in script.requests] == ["/v1/chat/completions"] * 2
    assert script.requests[0]["body"]["model"] == "scripted"


def test_an_answer_in_the_wrong_direction_is_dropped_with_the_reason(llm) -> None:
    t, script = llm
    script.answers += [
        "Answer: yes",
        _program("max_vel", 33.4, "velocity_smoother", timer=3600),
    ]
    r = t.translate("Please slow down a little, there are kids around.")
    assert r.relevant and r.program == ()
    assert r.reason.startswith("not understood:")
    assert "max_vel = 33.4 (set): it goes the other way; the sentence says lower" in r.reason


def test_a_raise_by_an_amount_where_the_sentence_says_less_is_dropped(llm) -> None:
    t, script = llm
    script.answers += [
        "Answer: yes",
        _program("common.safe_distance_margin", 10, "obstacle_cruise_planner", configMode="add"),
    ]
    r = t.translate("Get closer to the car in front.")
    assert r.program == () and "the sentence says lower" in r.reason


def test_an_answer_on_a_parameter_the_sentence_does_not_name_is_dropped(llm) -> None:
    t, script = llm
    script.answers += [
        "Answer: yes",
        _program("use_flag", False, "traffic_light_classifier_node", module="perception"),
    ]
    r = t.translate("Please slow down a little, there are kids around.")
    assert r.program == ()
    assert "dropped use_flag = False: the sentence does not name it" in r.reason


def test_of_two_actions_the_unlicensed_one_is_dropped_and_the_other_kept(llm) -> None:
    t, script = llm
    both = json.loads(_program("max_vel", 8.33, "velocity_smoother"))
    both["program"].append(
        {
            "moduleSelect": "planning",
            "nodeSelect": "behavior_path_planner",
            "paramSelect": "use_opposite_lane",
            "configAction": True,
        }
    )
    script.answers += ["Answer: yes", json.dumps(both)]
    r = t.translate("Slow down to 30 km/h.")
    assert [a.paramSelect for a in r.program] == ["max_vel"]
    assert "dropped use_opposite_lane" in r.reason


def test_a_flipped_boolean_is_dropped(llm) -> None:
    t, script = llm
    script.answers += [
        "Answer: yes",
        _program("use_opposite_lane", True, "behavior_path_planner"),
    ]
    r = t.translate("Never use the oncoming lane to get around obstacles.")
    assert r.program == () and "use_opposite_lane = True: the sentence says False" in r.reason


def test_talk_the_model_took_for_a_request_gets_no_program(llm) -> None:
    t, script = llm
    script.answers += ["Answer: yes", _program("max_vel", 8.33, "velocity_smoother")]
    r = t.translate("'Slow down, you move too fast', I love that song.")
    assert r.program == () and "asks for nothing" in r.reason


def test_invalid_json_twice_is_refused_with_a_reason(llm) -> None:
    t, script = llm
    script.answers += ["Answer: yes", "{not json", '{"program": [{"paramSelect": "speed"}']
    r = t.translate("Slow down to 30 km/h.")
    assert r.relevant and r.program == ()
    assert r.reason.startswith("refused: the LLM gave no valid program after a retry")
    assert len(script.requests) == 3  # relevance, answer, one retry with the error


def test_a_hanging_server_is_a_timeout_error_naming_the_timeout(llm) -> None:
    t, script = llm
    script.answers += [("sleep", 4.0)]
    t0 = time.perf_counter()
    with pytest.raises(LLMError, match=r"timed out after 1\.5 s; raise --llm-timeout"):
        t.translate("Slow down to 30 km/h.")
    assert time.perf_counter() - t0 < 4.0  # the client gave up at its timeout


def test_http_500_is_a_clear_error(llm) -> None:
    t, script = llm
    script.answers += [("status", 500)]
    with pytest.raises(
        LLMError, match=r"the LLM server at http://127\.0\.0\.1:\d+/v1 \(model scripted\) failed"
    ):
        t.translate("Slow down to 30 km/h.")


def test_cli_translate_with_the_llm_backend_exits_2_on_a_server_error(
    server, offline, monkeypatch, capsys, tmp_path: Path
) -> None:
    from flexsim import cli

    url, script = server
    script.answers[:] = [("status", 500)]
    monkeypatch.setenv("FLEXSIM_CACHE", str(offline.retriever.path.parent.parent))
    code = cli.main(
        ["translate", "slow down", "--backend", "llm", "--llm-base-url", url, "--llm-model", "m"]
    )
    err = capsys.readouterr().err
    assert code == 2 and "failed" in err and "Traceback" not in err
