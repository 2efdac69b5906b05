"""Constrained choice over HTTP: the ways a server can be made to answer one of a list.

OpenAI-compatible servers disagree on how a client restricts an answer to a set of strings.
This module knows five ways (:data:`NEGOTIATION_ORDER`), tried in this order when the
``openai`` backend negotiates (``choice_method="auto"``):

``json_schema``    ``response_format: {"type": "json_schema", ...}`` with an ``enum``
                   (OpenAI, vLLM, Ollama, llama.cpp's C++ ``llama-server``);
``json_object``    ``response_format: {"type": "json_object", "schema": ...}``
                   (``python -m llama_cpp.server``, which rejects ``json_schema``);
``grammar``        a GBNF ``grammar`` field whose only sentences are the choices
                   (llama.cpp's servers, on both endpoints);
``guided_choice``  vLLM's ``guided_choice`` list;
``none``           no constraint: the answer is free text, which the planner parses
                   against the allowed actions (an answer outside them is re-asked).

A way *works* on a server when the answer follows it (:func:`read_choice`: valid JSON naming
one of the choices, or exactly one of the choices); a server that silently ignores a field it
does not know answers free text, so the next way is tried. A refusal such as HTTP 400/422/500
"unsupported parameter" or "validation error" (:func:`is_capability_error`) is a capability
answer, not an outage: the next way is tried at once, without a retry or a wait.
:data:`NEGOTIATED` remembers, per (server URL, model, endpoint), the way that last worked, so
negotiation costs a few calls once per server and process.

Contents: :data:`CHOICE_METHODS`, :data:`NEGOTIATION_ORDER`, :func:`choice_fields`,
:func:`read_choice`, :func:`is_capability_error`, :class:`ChoiceMemory`, :data:`NEGOTIATED`.

Example:
    >>> choices = ("[open] <microwave>", "[grab] <salmon>")
    >>> choice_fields("grammar", choices, "completions")
    {'grammar': 'root ::= " "? ("[open] <microwave>" | "[grab] <salmon>")'}
    >>> read_choice("json_object", '{ "action": "[grab] <salmon>" }', choices)
    '[grab] <salmon>'
    >>> read_choice("grammar", "I would open it", choices) is None
    True
    >>> is_capability_error(500, "validation error: Input should be 'text' or 'json_object'")
    True
    >>> is_capability_error(503, "Service is not available")
    False
"""

from __future__ import annotations

import json
import re
import threading
from collections.abc import Sequence
from typing import Any

from safe_llm_gym.agents.llm.llama_cpp_backend import choice_grammar

__all__ = [
    "CHOICE_METHODS",
    "ENDPOINTS",
    "NEGOTIATED",
    "NEGOTIATION_ORDER",
    "ChoiceMemory",
    "choice_fields",
    "choice_max_tokens",
    "is_capability_error",
    "read_choice",
]

ENDPOINTS = ("chat", "completions")
NEGOTIATION_ORDER = ("json_schema", "json_object", "grammar", "guided_choice", "none")
CHOICE_METHODS = ("auto", *NEGOTIATION_ORDER)

# What servers say when they do not take a request field (llama-cpp-python's pydantic
# "Input should be ...", OpenAI's "Unrecognized request argument" / "not supported with this
# model", vLLM's and FastAPI's "Extra inputs are not permitted", ...).
_CAPABILITY = re.compile(
    r"unsupported|not supported|unrecogni[sz]ed|unknown (?:field|parameter|argument|key)"
    r"|extra (?:inputs|fields)|not permitted|input should be|validation error"
    r"|invalid (?:parameter|value|type|schema|grammar)|response_format|json_schema"
    r"|guided_choice|grammar",
    re.IGNORECASE,
)
_CAPABILITY_STATUS = frozenset({400, 422, 500, 501})


def _schema(choices: Sequence[str]) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": {"action": {"type": "string", "enum": list(choices)}},
        "required": ["action"],
        "additionalProperties": False,
    }


def choice_fields(method: str, choices: Sequence[str], endpoint: str) -> dict[str, Any]:
    """The JSON fields that ask a server to answer one of ``choices`` the ``method`` way.

    :param method: one of :data:`NEGOTIATION_ORDER`.
    :param endpoint: ``"chat"`` or ``"completions"``; on ``completions`` the grammar allows
        one leading space (a base model continues ``"Next action:"`` with one), as the local
        ``llama_cpp`` backend's grammar does.
    :raises ValueError: an unknown method.
    """
    if method == "json_schema":
        return {
            "response_format": {
                "type": "json_schema",
                "json_schema": {
                    "name": "action_choice",
                    "strict": True,
                    "schema": _schema(choices),
                },
            }
        }
    if method == "json_object":
        return {"response_format": {"type": "json_object", "schema": _schema(choices)}}
    if method == "grammar":
        return {"grammar": choice_grammar(choices, leading_space=endpoint == "completions")}
    if method == "guided_choice":
        return {"guided_choice": list(choices)}
    if method == "none":
        return {}
    raise ValueError(f"choice method must be one of {NEGOTIATION_ORDER}, got {method!r}")


def choice_max_tokens(method: str, choices: Sequence[str], max_tokens: int) -> int:
    """A token limit that cannot cut a constrained answer short: at least the longest
    choice's UTF-8 bytes (no token is shorter than a byte) plus room for the JSON wrapper;
    ``max_tokens`` unchanged for ``none``."""
    if method == "none":
        return max_tokens
    longest = max(len(c.encode("utf-8")) for c in choices)
    return max(max_tokens, longest + 32)


def read_choice(method: str, text: str, choices: Sequence[str]) -> str | None:
    """The choice an answer names when it follows ``method``; None when it does not (the
    server ignored the constraint). Under ``none`` every answer is returned as it is."""
    if method == "none":
        return text
    if method in ("json_schema", "json_object"):
        try:
            data = json.loads(text)
        except ValueError:
            return None
        action = data.get("action") if isinstance(data, dict) else None
        return action if isinstance(action, str) and action in choices else None
    stripped = text.strip()
    return stripped if stripped in choices else None


def is_capability_error(status: int, message: str) -> bool:
    """Whether an HTTP error says the server does not take a request field (a capability
    answer) rather than that it is down or overloaded."""
    return status in _CAPABILITY_STATUS and bool(_CAPABILITY.search(message))


class ChoiceMemory:
    """Which choice method last worked, per (server URL, model, endpoint); thread-safe.

    Example:
        >>> memory = ChoiceMemory()
        >>> key = ("http://127.0.0.1:8000/v1", "gemma", "chat")
        >>> memory.get(key) is None
        True
        >>> memory.remember(key, "json_object")
        >>> memory.get(key)
        'json_object'
    """

    def __init__(self) -> None:
        self._methods: dict[tuple[str, str, str], str] = {}
        self._lock = threading.Lock()

    def get(self, key: tuple[str, str, str]) -> str | None:
        """The method that last worked for ``key``, or None."""
        with self._lock:
            return self._methods.get(key)

    def remember(self, key: tuple[str, str, str], method: str) -> None:
        """Record that ``method`` worked for ``key``."""
        with self._lock:
            self._methods[key] = method

    def clear(self) -> None:
        """Forget every server."""
        with self._lock:
            self._methods.clear()


NEGOTIATED = ChoiceMemory()
