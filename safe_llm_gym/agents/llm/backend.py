"""The backend contract every LLM backend implements, and the request/answer types.

Contents:

* :class:`Message` -- one chat message (role, content).
* :class:`ChatRequest` -- what the planner asks: messages, sampling settings and, for
  constrained choice, the exact strings the answer must be one of. ``request.key(...)`` is
  the stable hash the cache and the replay backend use; :func:`backend_identity` is what,
  besides the request, goes into a cache key (server URL, answer-changing settings).
* :class:`Completion` -- what a backend answers: text, token counts, latency, backend and
  model names, and whether it came from a cache.
* :class:`Backend` -- the protocol (``name``, ``model``, ``complete(request)``; optionally
  ``cache_identity()``).
* :class:`BackendError` (a bad answer or a bad configuration) and
  :class:`BackendUnavailable` (the server stayed down after all retries): the planner marks
  the episode failed on the latter.

Example:
    >>> req = ChatRequest(messages=(Message("user", "Say hi"),), max_tokens=8)
    >>> req.prompt_text()
    'Say hi'
    >>> len(req.key("openai", "m"))
    64
    >>> req.key("openai", "m") == ChatRequest((Message("user", "Say hi"),), 8).key("openai", "m")
    True
    >>> req.key("openai", "m", {"base_url": "http://a/v1"}) == req.key("openai", "m")
    False
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from safe_llm_gym.errors import RunError

__all__ = [
    "Backend",
    "backend_identity",
    "BackendError",
    "BackendUnavailable",
    "ChatRequest",
    "Completion",
    "Message",
]

_ROLES = ("system", "user", "assistant")


class BackendError(RunError):
    """A backend could not produce an answer (bad configuration, malformed reply, ...); a
    :class:`~safe_llm_gym.errors.RunError`, so also a :class:`RuntimeError`."""


class BackendUnavailable(BackendError):
    """The backend's server stayed unreachable (or kept failing) after every retry."""


@dataclass(frozen=True)
class Message:
    """One chat message.

    :param role: ``"system"``, ``"user"`` or ``"assistant"``.
    :param content: the message text.
    """

    role: str
    content: str

    def __post_init__(self) -> None:
        if self.role not in _ROLES:
            raise ValueError(f"Message role must be one of {_ROLES}, got {self.role!r}")
        if not isinstance(self.content, str):
            raise TypeError(f"Message content must be str, got {type(self.content).__name__}")


@dataclass(frozen=True)
class ChatRequest:
    """A request to an LLM.

    :param messages: the conversation, oldest first.
    :param max_tokens: the most tokens the answer may have.
    :param temperature: sampling temperature (0 = greedy).
    :param stop: strings that end the answer.
    :param choices: when given, the answer must be exactly one of these strings (constrained
        choice: a JSON-schema ``enum`` on servers, a grammar or likelihood scoring locally).
    :param seed: sampling seed passed to backends that accept one.
    """

    messages: tuple[Message, ...]
    max_tokens: int = 32
    temperature: float = 0.0
    stop: tuple[str, ...] = ()
    choices: tuple[str, ...] | None = None
    seed: int | None = None

    def __post_init__(self) -> None:
        if not self.messages:
            raise ValueError("ChatRequest needs at least one message, got none")
        if self.max_tokens < 1:
            raise ValueError(f"max_tokens must be >= 1, got {self.max_tokens}")
        if self.choices is not None and not self.choices:
            raise ValueError("choices, when given, must hold at least one string, got ()")

    def prompt_text(self) -> str:
        """The messages as one plain-text prompt (for completion-style, base models)."""
        return "\n\n".join(m.content for m in self.messages)

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict of the request (the form the call log stores)."""
        return {
            "messages": [{"role": m.role, "content": m.content} for m in self.messages],
            "max_tokens": self.max_tokens,
            "temperature": self.temperature,
            "stop": list(self.stop),
            "choices": None if self.choices is None else list(self.choices),
            "seed": self.seed,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ChatRequest:
        """Inverse of :meth:`to_json`."""
        choices = data.get("choices")
        return cls(
            messages=tuple(Message(m["role"], m["content"]) for m in data["messages"]),
            max_tokens=int(data.get("max_tokens", 32)),
            temperature=float(data.get("temperature", 0.0)),
            stop=tuple(data.get("stop", ())),
            choices=None if choices is None else tuple(choices),
            seed=data.get("seed"),
        )

    def key(self, backend: str, model: str, settings: Mapping[str, Any] | None = None) -> str:
        """A stable sha256 of (backend kind, model, ``settings``, request): equal requests to
        the same server and model share a key.

        :param settings: what else changes the answer (:func:`backend_identity`: the server's
            URL, ...); left out of the hash when empty, so keys without settings are stable.
        """
        data: dict[str, Any] = {"backend": backend, "model": model, "request": self.to_json()}
        if settings:
            data["settings"] = dict(settings)
        payload = json.dumps(
            data,
            sort_keys=True,
            ensure_ascii=False,
            separators=(",", ":"),
        )
        return hashlib.sha256(payload.encode("utf-8")).hexdigest()


@dataclass
class Completion:
    """A backend's answer.

    :param text: the answer text (for constrained choice: the chosen string).
    :param prompt_tokens: tokens in the prompt (0 when the backend does not say).
    :param completion_tokens: tokens in the answer.
    :param latency_s: wall-clock seconds the call took (0 for a cache hit).
    :param backend: the backend's name (``"openai"``, ``"llama_cpp"``, ``"replay"``, ...).
    :param model: the model's name.
    :param cached: True when the answer came from a cache or a replay log.
    :param extra: backend-specific details (retries, finish reason, choice scores, ...).
    """

    text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    backend: str = ""
    model: str = ""
    cached: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict of the answer."""
        return {
            "text": self.text,
            "prompt_tokens": self.prompt_tokens,
            "completion_tokens": self.completion_tokens,
            "latency_s": self.latency_s,
            "backend": self.backend,
            "model": self.model,
            "cached": self.cached,
            "extra": self.extra,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Completion:
        """Inverse of :meth:`to_json`."""
        return cls(
            text=str(data["text"]),
            prompt_tokens=int(data.get("prompt_tokens", 0)),
            completion_tokens=int(data.get("completion_tokens", 0)),
            latency_s=float(data.get("latency_s", 0.0)),
            backend=str(data.get("backend", "")),
            model=str(data.get("model", "")),
            cached=bool(data.get("cached", False)),
            extra=dict(data.get("extra") or {}),
        )


@runtime_checkable
class Backend(Protocol):
    """What the planner needs from an LLM backend.

    ``name`` and ``model`` identify it in logs and cache keys; ``complete`` answers one
    request or raises :class:`BackendError` / :class:`BackendUnavailable`. A backend whose
    answers depend on more than its kind and model (a server URL, a decoding setting) also
    defines ``cache_identity() -> dict`` (see :func:`backend_identity`).
    """

    name: str
    model: str

    def complete(self, request: ChatRequest) -> Completion:
        """Answer ``request``."""
        ...


def backend_identity(backend: Any) -> dict[str, Any]:
    """What, besides its kind, model and the request, decides a backend's answer: the
    ``cache_identity()`` of a backend that defines one, else its ``base_url`` when it has one
    (trailing ``/`` dropped), else nothing. Cache keys include it, so a run against another
    server never replays the first server's answers.

    Example:
        >>> class Server:
        ...     name, model, base_url = "openai", "m", "http://127.0.0.1:8000/v1/"
        >>> backend_identity(Server())
        {'base_url': 'http://127.0.0.1:8000/v1'}
        >>> backend_identity(object())
        {}
    """
    identity = getattr(backend, "cache_identity", None)
    if callable(identity):
        out = identity()
        if not isinstance(out, Mapping):
            raise TypeError(
                f"{type(backend).__name__}.cache_identity() must return a mapping, got "
                f"{type(out).__name__}"
            )
        return dict(out)
    base_url = getattr(backend, "base_url", None)
    if isinstance(base_url, str) and base_url:
        return {"base_url": base_url.rstrip("/")}
    return {}
