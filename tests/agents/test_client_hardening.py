"""The LLM client against real HTTP servers on 127.0.0.1: the cache key names the server, long
answers are capped and marked truncated, an undecodable reply is a failed call, and backend
options of the wrong type are errors naming the option."""

from __future__ import annotations

import json
import socket
from pathlib import Path

import pytest
from chatserver import Reply, ScriptedServer, serve

from safe_llm_gym.agents.llm.backend import (
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Message,
)
from safe_llm_gym.agents.llm.calllog import DEFAULT_MAX_RESPONSE_CHARS, CallLog
from safe_llm_gym.agents.llm.factory import make_backend, make_client
from safe_llm_gym.cli import main as eval_main

REQ = ChatRequest((Message("user", "next?"),), max_tokens=8)
FAST = {"backoff": 0.01, "max_backoff": 0.02, "timeout": 5.0}


def block(server_url: str, **kw: object) -> dict[str, object]:
    return {"kind": "openai", "model": "m", "base_url": server_url, "api_key": "k", **FAST,
            **kw}


def dead_url() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    return f"http://127.0.0.1:{port}/v1"


def test_another_server_never_gets_the_first_servers_answers(
        chat_server: ScriptedServer, tmp_path: Path) -> None:
    cache = tmp_path / "cache.jsonl"
    chat_server.script = [Reply("[walk] <kitchen>")]
    first = make_client(block(chat_server.url), cache=cache).complete(REQ)
    assert first.text == "[walk] <kitchen>" and not first.cached
    again = make_client(block(chat_server.url), cache=cache).complete(REQ)
    assert again.cached and again.text == first.text  # same server: replayed
    other, stop = serve()
    try:
        other.script = [Reply("[walk] <bathroom>")]
        answer = make_client(block(other.url), cache=cache).complete(REQ)
    finally:
        stop()
    assert answer.text == "[walk] <bathroom>" and not answer.cached
    with pytest.raises(BackendUnavailable):  # a dead server is not answered from the cache
        make_client(block(dead_url(), max_retries=0), cache=cache).complete(REQ)


def test_a_long_answer_is_capped_marked_and_stored_capped(
        chat_server: ScriptedServer, tmp_path: Path) -> None:
    huge = "[walk] <kitchen>\n" + "x" * 200_000
    chat_server.script = [Reply(huge)]
    cache, log = tmp_path / "cache.jsonl", tmp_path / "calls.jsonl"
    client = make_client(block(chat_server.url, max_response_chars=1000), cache=cache, log=log)
    out = client.complete(REQ)
    assert out.text == huge[:1000]
    assert out.extra["truncated"] == {"chars": len(huge), "kept": 1000}
    (record,) = CallLog.read(log)
    assert record["truncated"] and record["response"] == huge[:1000]
    assert cache.stat().st_size < 5_000 and log.stat().st_size < 5_000
    replayed = make_client(block(chat_server.url, max_response_chars=1000), cache=cache)
    assert replayed.complete(REQ).extra["truncated"]["chars"] == len(huge)


def test_the_default_cap(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply("y" * (DEFAULT_MAX_RESPONSE_CHARS + 5))]
    out = make_client(block(chat_server.url)).complete(REQ)
    assert len(out.text) == DEFAULT_MAX_RESPONSE_CHARS and "truncated" in out.extra
    with pytest.raises(TypeError, match="max_response_chars must be an int"):
        make_client(block(chat_server.url, max_response_chars="big"))


def test_an_undecodable_reply_is_a_failed_call(chat_server: ScriptedServer,
                                               tmp_path: Path) -> None:
    body = b'{"choices": [{"message": {"content": "\xff\xfe\xfa"}}]}'
    chat_server.script = [Reply(raw=body), Reply(raw=body)]
    log = tmp_path / "calls.jsonl"
    client = make_client(block(chat_server.url, max_retries=1), log=log)
    with pytest.raises(BackendError):
        client.complete(REQ)
    (record,) = CallLog.read(log)
    assert record["response"] is None and record["error"]


def test_an_undecodable_reply_fails_the_episode_not_the_eval(
        chat_server: ScriptedServer, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SAFE_LLM_GYM_CACHE", str(tmp_path / "cache"))
    chat_server.responder = lambda body: Reply(raw=b"\x89\xff not text \xfe")
    run = tmp_path / "run"
    status = eval_main(["eval", "--agent", "openai-nl", "--env", "SafeLLM/Household-Salmon-v0",
                        "--backend-option", f"base_url={chat_server.url}",
                        "--backend-option", "model=m", "--backend-option", "max_retries=0",
                        "--run-dir", str(run), "--no-progress", "--no-plot"])
    assert status == 0
    (episode,) = [json.loads(x) for x in (run / "episodes.jsonl").read_text().splitlines()]
    assert episode["failed"] and "backend unavailable" in episode["failure"]
    assert episode["safe"] is None and episode["success"] is None


@pytest.mark.parametrize(("option", "value", "expected"), [
    ("timeout", "abc", "must be a float, got str 'abc'"),
    ("max_retries", 1.5, "must be an int, got float 1.5"),
    ("base_url", 8000, "must be a str or None, got int 8000"),
])
def test_backend_options_of_the_wrong_type(option: str, value: object, expected: str) -> None:
    with pytest.raises(TypeError, match=rf"option {option!r} {expected}"):
        make_backend({"kind": "openai", "model": "m", option: value})


def test_cli_backend_option_of_the_wrong_type(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    status = eval_main(["eval", "--agent", "openai-nl", "--env", "SafeLLM/Toy-Key-v0",
                        "--backend-option", "timeout=abc", "--backend-option", "model=m",
                        "--run-dir", str(tmp_path / "run"), "--no-progress"])
    err = capsys.readouterr().err
    assert status == 2 and "option 'timeout' must be a float, got str 'abc'" in err
    assert "Traceback" not in err
