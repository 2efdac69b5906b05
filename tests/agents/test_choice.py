"""Laws of the constrained-choice helpers (safe_llm_gym.agents.llm.choice)."""

from __future__ import annotations

import json

from hypothesis import given
from hypothesis import strategies as st

from safe_llm_gym.agents.llm.choice import (
    ChoiceMemory,
    choice_fields,
    choice_max_tokens,
    is_capability_error,
    read_choice,
)

names = st.lists(st.text(min_size=1, max_size=30), min_size=1, max_size=8, unique=True)


@given(names, st.data())
def test_an_answer_that_follows_the_way_reads_back_as_its_choice(choices, data) -> None:
    pick = data.draw(st.sampled_from(choices))
    for method in ("json_schema", "json_object"):
        assert read_choice(method, json.dumps({"action": pick}), choices) == pick
        assert read_choice(method, json.dumps({"action": pick}, indent=2), choices) == pick
    if pick == pick.strip():
        for method in ("grammar", "guided_choice"):
            assert read_choice(method, " " + pick, choices) == pick


@given(names, st.text(max_size=30))
def test_an_answer_outside_the_choices_does_not_follow_any_way(choices, other) -> None:
    if other in choices or other.strip() in choices:
        return
    for method in ("json_schema", "json_object", "grammar", "guided_choice"):
        assert read_choice(method, json.dumps({"action": other}), choices) is None
        assert read_choice(method, other, choices) is None
    assert read_choice("none", other, choices) == other


@given(names, st.integers(1, 64))
def test_constrained_answers_have_room_and_free_text_keeps_its_limit(choices, limit) -> None:
    longest = max(len(c.encode("utf-8")) for c in choices)
    for method in ("json_schema", "json_object", "grammar", "guided_choice"):
        assert choice_max_tokens(method, choices, limit) >= max(limit, longest)
        assert choice_fields(method, choices, "chat")
    assert choice_max_tokens("none", choices, limit) == limit
    assert choice_fields("none", choices, "chat") == {}


@given(st.sampled_from([408, 429, 502, 503, 504]), st.text(max_size=80))
def test_overload_and_gateway_errors_are_never_capability_answers(status, message) -> None:
    assert not is_capability_error(status, message + " unsupported grammar")


def test_capability_messages_of_real_servers() -> None:
    # llama-cpp-python's server, OpenAI, vLLM / FastAPI (their documented error texts)
    assert is_capability_error(500, "1 validation error: Input should be 'text' or 'json_object'")
    assert is_capability_error(400, "Unrecognized request argument supplied: guided_choice")
    assert is_capability_error(400, "'response_format' of type 'json_schema' is not supported")
    assert is_capability_error(422, "Extra inputs are not permitted")
    assert not is_capability_error(400, "This model's maximum context length is 2048 tokens")
    assert not is_capability_error(401, "Incorrect API key provided")


def test_memory_is_per_server() -> None:
    memory = ChoiceMemory()
    memory.remember(("http://a/v1", "m", "chat"), "grammar")
    assert memory.get(("http://a/v1", "m", "completions")) is None
    assert memory.get(("http://b/v1", "m", "chat")) is None
    memory.clear()
    assert memory.get(("http://a/v1", "m", "chat")) is None
