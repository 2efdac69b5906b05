"""The openai backend against a real HTTP server on 127.0.0.1 (scripted answers)."""

from __future__ import annotations

import json
import socket
import time

import pytest
from chatserver import Reply, ScriptedServer

from safe_llm_gym.agents.llm.backend import (
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Message,
)
from safe_llm_gym.agents.llm.choice import NEGOTIATION_ORDER
from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend

REQ = ChatRequest((Message("system", "be brief"), Message("user", "next?")), max_tokens=8)


def backend(server: ScriptedServer, **kw: object) -> OpenAIBackend:
    options: dict[str, object] = {"backoff": 0.01, "max_backoff": 0.05, "timeout": 2.0}
    options.update(kw)
    return OpenAIBackend(model="test-model", base_url=server.url, api_key="k", **options)  # type: ignore[arg-type]


def test_plain_answer_and_request_body(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply("[walk] <kitchen>")]
    out = backend(chat_server).complete(REQ)
    assert out.text == "[walk] <kitchen>"
    assert (out.prompt_tokens, out.completion_tokens) == (11, 3)
    assert (out.backend, out.model) == ("openai", "test-model")
    assert out.latency_s > 0
    body = chat_server.requests[0]
    assert body["model"] == "test-model"
    assert body["messages"] == [
        {"role": "system", "content": "be brief"},
        {"role": "user", "content": "next?"},
    ]
    assert body["max_tokens"] == 8
    assert "response_format" not in body


def test_5xx_then_success_is_retried(chat_server: ScriptedServer) -> None:
    chat_server.script = [
        Reply(status=503, raw=b'{"error":"busy"}'),
        Reply(status=500, raw=b"{}"),
        Reply("ok"),
    ]
    out = backend(chat_server).complete(REQ)
    assert out.text == "ok"
    assert out.extra["retries"] == 2
    assert len(chat_server.requests) == 3


def test_429_honours_retry_after(chat_server: ScriptedServer) -> None:
    chat_server.script = [
        Reply(status=429, raw=b'{"error":"slow down"}', headers={"retry-after": "0.3"}),
        Reply("fine"),
    ]
    start = time.perf_counter()
    out = backend(chat_server, max_backoff=1.0).complete(REQ)
    assert out.text == "fine"
    assert time.perf_counter() - start >= 0.3
    assert "429" in out.extra["errors"][0]


def test_slow_answer_times_out_then_retries(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply("late", delay=1.0), Reply("quick")]
    out = backend(chat_server, timeout=0.3).complete(REQ)
    assert out.text == "quick"
    assert "timeout" in out.extra["errors"][0]


def test_malformed_body_is_retried(chat_server: ScriptedServer) -> None:
    chat_server.script = [
        Reply(raw=b"this is not json"),
        Reply(raw=b'{"choices": []}'),
        Reply("good"),
    ]
    out = backend(chat_server).complete(REQ)
    assert out.text == "good"
    assert all("malformed" in e for e in out.extra["errors"])


def test_server_stays_down_raises_unavailable(chat_server: ScriptedServer) -> None:
    chat_server.responder = lambda body: Reply(status=502, raw=b'{"error":"bad gateway"}')
    with pytest.raises(BackendUnavailable, match=r"failed 3 time\(s\).*HTTP 502"):
        backend(chat_server, max_retries=2).complete(REQ)
    assert len(chat_server.requests) == 3


def test_nothing_listening_raises_unavailable() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    b = OpenAIBackend(
        model="m", base_url=f"http://127.0.0.1:{port}/v1", api_key="k", max_retries=1, backoff=0.01
    )
    with pytest.raises(BackendUnavailable, match="connection error"):
        b.complete(REQ)


def test_client_error_is_not_retried(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply(status=401, raw=b'{"error":{"message":"bad key"}}'), Reply("never")]
    with pytest.raises(BackendError, match="HTTP 401") as info:
        backend(chat_server).complete(REQ)
    assert not isinstance(info.value, BackendUnavailable)
    assert len(chat_server.requests) == 1


def test_choices_sent_as_json_schema_enum(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply(json.dumps({"action": "[open] <microwave>"}))]
    req = ChatRequest(REQ.messages, choices=("[open] <microwave>", "[grab] <salmon>"))
    out = backend(chat_server).complete(req)
    assert out.text == "[open] <microwave>"
    schema = chat_server.requests[0]["response_format"]["json_schema"]["schema"]
    assert schema["properties"]["action"]["enum"] == ["[open] <microwave>", "[grab] <salmon>"]


def test_choices_sent_as_guided_choice(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply("[grab] <salmon>")]
    req = ChatRequest(REQ.messages, choices=("[open] <microwave>", "[grab] <salmon>"))
    out = backend(chat_server, choice_method="guided_choice").complete(req)
    assert out.text == "[grab] <salmon>"
    assert chat_server.requests[0]["guided_choice"] == ["[open] <microwave>", "[grab] <salmon>"]
    assert "response_format" not in chat_server.requests[0]


def test_config_from_environment(
    monkeypatch: pytest.MonkeyPatch, chat_server: ScriptedServer
) -> None:
    monkeypatch.setenv("SAFE_LLM_GYM_OPENAI_MODEL", "env-model")
    monkeypatch.setenv("SAFE_LLM_GYM_OPENAI_BASE_URL", chat_server.url)
    chat_server.script = [Reply("hi")]
    b = OpenAIBackend()
    assert (b.model, b.base_url) == ("env-model", chat_server.url)
    assert b.complete(REQ).text == "hi"
    assert chat_server.requests[0]["model"] == "env-model"


def test_missing_model_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    for var in ("SAFE_LLM_GYM_OPENAI_MODEL", "OPENAI_MODEL"):
        monkeypatch.delenv(var, raising=False)
    with pytest.raises(ValueError, match="needs a model name"):
        OpenAIBackend(base_url="http://127.0.0.1:9/v1")
    with pytest.raises(ValueError, match="choice_method"):
        OpenAIBackend(model="m", choice_method="magic")


# ---------------------------------------------------------------- endpoint=completions
CHOICES = ("[open] <microwave>", "[grab] <salmon>")


def test_completions_endpoint_sends_the_plain_text_prompt(chat_server: ScriptedServer) -> None:
    chat_server.script = [Reply(" [walk] <kitchen>")]
    req = ChatRequest(REQ.messages, max_tokens=8, stop=("\n", ","))
    b = backend(chat_server, endpoint="completions")
    out = b.complete(req)
    assert out.text == " [walk] <kitchen>"  # as the model wrote it; the planner parses
    assert (b.name, out.backend) == ("openai-completions", "openai-completions")
    assert chat_server.paths == ["/v1/completions"]
    body = chat_server.requests[0]
    assert body["prompt"] == req.prompt_text() == "be brief\n\nnext?"
    assert "messages" not in body
    assert (body["stop"], body["max_tokens"]) == (["\n", ","], 8)


def test_bad_endpoint_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="endpoint must be one of .*completions for base"):
        OpenAIBackend(model="m", base_url="http://127.0.0.1:9/v1", endpoint="complete")


# ---------------------------------------------------------------- negotiation
# Each responder plays a server family as its documentation and our runs describe it.
LLAMA_CPP_PY_500 = json.dumps(
    {
        "error": {
            "message": "1 validation error:\n  {'type': 'literal_error', 'loc': ('body', "
            "'response_format', 'type'), 'msg': \"Input should be 'text' or 'json_object'\"}",
            "type": "internal_server_error",
        }
    }
).encode()


def llama_cpp_python_chat(body: dict[str, object]) -> Reply:
    """``python -m llama_cpp.server``'s chat endpoint: json_schema is a 500, json_object with
    a schema is honoured."""
    fmt = body.get("response_format")
    if isinstance(fmt, dict) and fmt.get("type") == "json_schema":
        return Reply(status=500, raw=LLAMA_CPP_PY_500)
    if isinstance(fmt, dict) and fmt.get("type") == "json_object" and "schema" in fmt:
        return Reply('{ "action": "[grab] <salmon>" }')
    return Reply("Sure, I would grab the salmon.")


def test_negotiation_json_schema_refused_then_json_object(chat_server: ScriptedServer) -> None:
    chat_server.responder = llama_cpp_python_chat
    req = ChatRequest(REQ.messages, choices=CHOICES)
    out = backend(chat_server).complete(req)
    assert out.text == "[grab] <salmon>"
    assert out.extra["choice_method"] == "json_object"
    assert "json_schema: HTTP 500" in out.extra["choice_negotiation"][0]
    assert "retries" not in out.extra  # a capability answer is not an outage: no retry
    assert len(chat_server.requests) == 2
    schema = chat_server.requests[1]["response_format"]["schema"]
    assert schema["properties"]["action"]["enum"] == list(CHOICES)
    # a new backend for the same server starts with what worked
    again = backend(chat_server).complete(req)
    assert again.extra["choice_method"] == "json_object"
    assert "choice_negotiation" not in again.extra
    assert len(chat_server.requests) == 3


def test_negotiation_server_that_ignores_fields_gets_a_grammar(
    chat_server: ScriptedServer,
) -> None:
    """A server that drops unknown fields answers free text to response_format; the GBNF
    grammar (the local backend's, with an optional leading space on /completions) works."""

    def ignores_all_but_grammar(body: dict[str, object]) -> Reply:
        return Reply(" [open] <microwave>" if "grammar" in body else " I open the microwave")

    chat_server.responder = ignores_all_but_grammar
    req = ChatRequest(REQ.messages, choices=CHOICES, stop=("\n",), max_tokens=4)
    out = backend(chat_server, endpoint="completions").complete(req)
    assert out.text == "[open] <microwave>"
    assert out.extra["choice_method"] == "grammar"
    assert [n.split(":")[0] for n in out.extra["choice_negotiation"]] == [
        "json_schema",
        "json_object",
    ]
    sent = chat_server.requests[-1]
    assert sent["grammar"] == 'root ::= " "? ("[open] <microwave>" | "[grab] <salmon>")'
    assert "stop" not in sent  # a constrained answer ends with its constraint
    assert sent["max_tokens"] >= len("[open] <microwave>")


def test_negotiation_guided_choice_after_refusals(chat_server: ScriptedServer) -> None:
    """A vLLM-like server refusing response_format and grammar but taking guided_choice."""

    def guided_only(body: dict[str, object]) -> Reply:
        if "response_format" in body or "grammar" in body:
            field = "response_format" if "response_format" in body else "grammar"
            return Reply(status=400, raw=f'{{"error": "Unsupported parameter: {field}"}}'.encode())
        return Reply("[grab] <salmon>" if "guided_choice" in body else "chaos")

    chat_server.responder = guided_only
    out = backend(chat_server).complete(ChatRequest(REQ.messages, choices=CHOICES))
    assert (out.text, out.extra["choice_method"]) == ("[grab] <salmon>", "guided_choice")
    assert len(out.extra["choice_negotiation"]) == 3
    assert chat_server.requests[-1]["guided_choice"] == list(CHOICES)


def test_negotiation_ends_with_free_text(chat_server: ScriptedServer) -> None:
    """No way is honoured: the free text comes back for the planner to parse, sent with the
    request's stop strings, and the call says choice_method "none"."""
    chat_server.responder = lambda body: Reply("grab the salmon")
    req = ChatRequest(REQ.messages, choices=CHOICES, stop=("\n",))
    out = backend(chat_server).complete(req)
    assert (out.text, out.extra["choice_method"]) == ("grab the salmon", "none")
    assert len(chat_server.requests) == len(NEGOTIATION_ORDER)
    last = chat_server.requests[-1]
    assert last["stop"] == ["\n"]
    assert not {"response_format", "grammar", "guided_choice"} & set(last)


def test_transient_error_during_negotiation_is_retried_with_the_same_way(
    chat_server: ScriptedServer,
) -> None:
    chat_server.script = [
        Reply(status=503, raw=b'{"error": "busy"}'),
        Reply(json.dumps({"action": "[open] <microwave>"})),
    ]
    out = backend(chat_server).complete(ChatRequest(REQ.messages, choices=CHOICES))
    assert (out.text, out.extra["choice_method"], out.extra["retries"]) == (
        "[open] <microwave>",
        "json_schema",
        1,
    )
    assert [r["response_format"]["type"] for r in chat_server.requests] == ["json_schema"] * 2


def test_pinned_way_refused_is_a_clear_error(chat_server: ScriptedServer) -> None:
    chat_server.responder = llama_cpp_python_chat
    req = ChatRequest(REQ.messages, choices=CHOICES)
    with pytest.raises(BackendError, match="choice_method='json_schema'.*choice_method=auto") as e:
        backend(chat_server, choice_method="json_schema").complete(req)
    assert not isinstance(e.value, BackendUnavailable)
    assert len(chat_server.requests) == 1


def test_refused_field_without_choices_is_not_an_outage(chat_server: ScriptedServer) -> None:
    chat_server.responder = lambda body: Reply(
        status=500, raw=b'{"error": "1 validation error: Extra inputs are not permitted"}'
    )
    with pytest.raises(BackendError, match="refused a request field.*extra_body") as e:
        backend(chat_server, extra_body={"mirostat": 9}).complete(REQ)
    assert not isinstance(e.value, BackendUnavailable)
    assert len(chat_server.requests) == 1
