"""The ``openai`` backend: any OpenAI-compatible server, chat or text completions.

Works with OpenAI, vLLM, Ollama's ``/v1``, llama.cpp's ``llama-server``,
``python -m llama_cpp.server`` and anything else that speaks ``POST
{base_url}/chat/completions`` (``endpoint="chat"``, for instruction-tuned models) or ``POST
{base_url}/completions`` (``endpoint="completions"``, for base models: the prompt is sent as
the same plain text, with the same stop strings, as the local ``llama_cpp`` backend sends
it). It uses the ``openai`` client with the client's own retries switched off and retries
itself, with exponential backoff, on timeouts, connection errors, HTTP 429 (honouring
``Retry-After``), HTTP 5xx and malformed replies. When every retry fails it raises
:class:`~safe_llm_gym.agents.llm.backend.BackendUnavailable` (the planner then records the
episode as failed). A refusal that says a request field is not supported
(:func:`~safe_llm_gym.agents.llm.choice.is_capability_error`) is not retried: it is a
:class:`~safe_llm_gym.agents.llm.backend.BackendError`, or, during constrained choice, the
cue to try the next way.

Constrained choice (``request.choices``): with ``choice_method="auto"`` (the default) the
backend negotiates with the server (:mod:`~safe_llm_gym.agents.llm.choice`: ``json_schema``,
``json_object`` + schema, a GBNF ``grammar``, vLLM's ``guided_choice``, then free text
parsed by the planner), remembers per server what worked, and records the way it used in
``Completion.extra["choice_method"]`` (and so in the call log); the ways the server did not
take, and why, are in ``extra["choice_negotiation"]``. Naming one way pins it.

Contents: :class:`OpenAIBackend`.

Example:
    >>> b = OpenAIBackend(model="m", base_url="http://127.0.0.1:9/v1", api_key="x")
    >>> (b.name, b.model, b.base_url, b.endpoint)
    ('openai', 'm', 'http://127.0.0.1:9/v1', 'chat')
    >>> OpenAIBackend(model="m", base_url="http://127.0.0.1:9/v1", endpoint="completions").name
    'openai-completions'
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from typing import Any

from safe_llm_gym.agents.llm.backend import (
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Completion,
)
from safe_llm_gym.agents.llm.choice import (
    CHOICE_METHODS,
    ENDPOINTS,
    NEGOTIATED,
    NEGOTIATION_ORDER,
    choice_fields,
    choice_max_tokens,
    is_capability_error,
    read_choice,
)
from safe_llm_gym.errors import RunError

__all__ = ["CHOICE_METHODS", "ENDPOINTS", "OpenAIBackend"]


class OpenAIBackend:
    """Chat or text completions from an OpenAI-compatible server.

    :param model: model name; default ``$SAFE_LLM_GYM_OPENAI_MODEL``, then ``$OPENAI_MODEL``.
    :param base_url: server URL ending in ``/v1``; default ``$SAFE_LLM_GYM_OPENAI_BASE_URL``,
        then ``$OPENAI_BASE_URL``, then ``https://api.openai.com/v1``.
    :param api_key: key; default ``$SAFE_LLM_GYM_OPENAI_API_KEY``, then ``$OPENAI_API_KEY``,
        then ``"EMPTY"`` (local servers ignore it).
    :param timeout: seconds one HTTP attempt may take.
    :param max_retries: retries after the first attempt (0 = try once).
    :param backoff: seconds before the first retry; doubles every retry.
    :param max_backoff: cap on one wait (also caps a server's ``Retry-After``).
    :param choice_method: how ``request.choices`` reach the server: ``"auto"`` negotiates
        (see the module docstring); one of
        :data:`~safe_llm_gym.agents.llm.choice.NEGOTIATION_ORDER` pins that way.
    :param extra_body: extra JSON fields sent with every request (e.g. ``{"repeat_penalty":
        1.0}``: ``python -m llama_cpp.server`` defaults to 1.1, the local backend to 1.0).
    :param endpoint: ``"chat"`` (``/chat/completions``, messages through the server's chat
        template: instruction-tuned models) or ``"completions"`` (``/completions``, the
        messages joined into one plain-text prompt: base models). The backend's ``name`` is
        ``"openai"`` or ``"openai-completions"`` (so the two never share cached answers).
    :raises ValueError: no model name was given or found in the environment, or a bad option.
    """

    name = "openai"

    def __init__(
        self,
        model: str | None = None,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout: float = 60.0,
        max_retries: int = 4,
        backoff: float = 1.0,
        max_backoff: float = 30.0,
        choice_method: str = "auto",
        extra_body: dict[str, Any] | None = None,
        endpoint: str = "chat",
    ) -> None:
        env = os.environ
        model = model or env.get("SAFE_LLM_GYM_OPENAI_MODEL") or env.get("OPENAI_MODEL")
        if not model:
            raise ValueError(
                "OpenAIBackend needs a model name: pass model=... (or `model:` in the agent "
                "YAML) or set SAFE_LLM_GYM_OPENAI_MODEL / OPENAI_MODEL"
            )
        if choice_method not in CHOICE_METHODS:
            raise ValueError(
                f"choice_method must be one of {CHOICE_METHODS}, got {choice_method!r}"
            )
        if endpoint not in ENDPOINTS:
            raise ValueError(
                f"endpoint must be one of {ENDPOINTS} (chat for instruction-tuned models, "
                f"completions for base models), got {endpoint!r}"
            )
        if timeout <= 0:
            raise ValueError(f"timeout must be > 0 seconds, got {timeout}")
        if max_retries < 0:
            raise ValueError(f"max_retries must be >= 0, got {max_retries}")
        self.model: str = model
        self.base_url: str = (
            base_url
            or env.get("SAFE_LLM_GYM_OPENAI_BASE_URL")
            or env.get("OPENAI_BASE_URL")
            or "https://api.openai.com/v1"
        )
        self._api_key = (
            api_key
            or env.get("SAFE_LLM_GYM_OPENAI_API_KEY")
            or env.get("OPENAI_API_KEY")
            or "EMPTY"
        )
        self.timeout = float(timeout)
        self.max_retries = int(max_retries)
        self.backoff = float(backoff)
        self.max_backoff = float(max_backoff)
        self.choice_method = choice_method
        self.extra_body = dict(extra_body or {})
        self.endpoint = endpoint
        if endpoint == "completions":
            self.name = "openai-completions"
        self._client: Any = None

    def cache_identity(self) -> dict[str, Any]:
        """What besides the model and the request decides the answer (part of cache keys):
        the server and how choices and extra fields reach it."""
        return {
            "base_url": self.base_url.rstrip("/"),
            "choice_method": self.choice_method,
            "extra_body": self.extra_body,
        }

    def _get_client(self) -> Any:
        if self._client is None:
            try:
                import openai
            except ImportError as exc:  # pragma: no cover - openai is a declared extra
                raise BackendError(
                    "the openai backend needs the `openai` package: pip install 'safe-llm-gym[llm]'"
                ) from exc
            self._client = openai.OpenAI(
                base_url=self.base_url,
                api_key=self._api_key,
                timeout=self.timeout,
                max_retries=0,
            )
        return self._client

    def _body(
        self, request: ChatRequest, method: str
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        kwargs: dict[str, Any] = {"model": self.model}
        if self.endpoint == "chat":
            kwargs["messages"] = [{"role": m.role, "content": m.content} for m in request.messages]
        else:
            kwargs["prompt"] = request.prompt_text()
        kwargs["max_tokens"] = request.max_tokens
        kwargs["temperature"] = request.temperature
        extra = dict(self.extra_body)
        if request.choices is not None and method != "none":
            # a constrained answer ends where the constraint ends: no stop strings (a JSON
            # answer may hold one), and room for the longest choice
            extra.update(choice_fields(method, request.choices, self.endpoint))
            kwargs["max_tokens"] = choice_max_tokens(method, request.choices, request.max_tokens)
        elif request.stop:
            kwargs["stop"] = list(request.stop)
        if request.seed is not None:
            kwargs["seed"] = request.seed
        return kwargs, extra

    def _methods(self, request: ChatRequest) -> tuple[str, ...]:
        """The choice methods to try for ``request``, in order."""
        if request.choices is None:
            return ("none",)
        if self.choice_method != "auto":
            return (self.choice_method,)
        known = NEGOTIATED.get(self.server_key)
        return NEGOTIATION_ORDER[NEGOTIATION_ORDER.index(known) if known else 0 :]

    @property
    def server_key(self) -> tuple[str, str, str]:
        """What the negotiated choice method is remembered under: (URL, model, endpoint)."""
        return (self.base_url, self.model, self.endpoint)

    def _create(self, client: Any, request: ChatRequest, method: str) -> Any:
        kwargs, extra = self._body(request, method)
        api = client.chat.completions if self.endpoint == "chat" else client.completions
        return api.create(**kwargs, extra_body=extra or None)

    def _wait(self, attempt: int, retry_after: float | None) -> float:
        delay = float(min(self.max_backoff, self.backoff * (2**attempt)))
        if retry_after is not None:
            delay = min(self.max_backoff, max(delay, retry_after))
        return delay

    def complete(self, request: ChatRequest) -> Completion:
        """Send ``request``; retry transient failures; negotiate constrained choice; return
        the answer (for ``request.choices``: the chosen string when the server constrained
        it, else the free text for the planner to parse).

        :raises BackendUnavailable: every attempt failed with a transient error.
        :raises BackendError: a non-transient HTTP error (400, 401, 404, a field the server
            does not take, ...).
        """
        import openai

        client = self._get_client()
        tries = _Tries(self._methods(request))
        start = time.perf_counter()
        while True:
            retry_after: float | None = None
            try:
                response = self._create(client, request, tries.method)
                text = _answer_text(response, self.endpoint)
            except openai.RateLimitError as exc:
                tries.errors.append(f"HTTP 429 rate limited: {_short(exc)}")
                retry_after = _retry_after(exc)
            except openai.APIStatusError as exc:
                if self._refused(exc, request, tries):
                    continue
                tries.errors.append(f"HTTP {exc.status_code}: {_short(exc)}")
                retry_after = _retry_after(exc)
            except openai.APITimeoutError:
                tries.errors.append(f"timeout after {self.timeout:g} s")
            except openai.APIConnectionError as exc:
                tries.errors.append(f"connection error: {_short(exc)}")
            except (
                openai.APIResponseValidationError,
                json.JSONDecodeError,
                UnicodeDecodeError,
                _MalformedReply,
            ) as exc:
                tries.errors.append(f"malformed reply: {_short(exc)}")
            else:
                answer = self._answer(request, response, text, tries, start)
                if answer is None:
                    continue
                return answer
            if len(tries.errors) > self.max_retries:
                break
            time.sleep(self._wait(len(tries.errors) - 1, retry_after))
        raise BackendUnavailable(
            f"{self.base_url} (model {self.model!r}) failed {len(tries.errors)} time(s); last "
            "errors: " + "; ".join(tries.errors[-3:])
            + ". Check that the server is running and the URL ends in /v1."
        )

    def _refused(self, exc: Any, request: ChatRequest, tries: _Tries) -> bool:
        """Whether an HTTP error refused the way of choosing and the next way is to be tried
        (False: the error is transient, retry).

        :raises BackendError: the server refused a field and no way is left, or the error
            is not transient (a 4xx other than 408 and 409).
        """
        said = _status_text(exc)
        if is_capability_error(exc.status_code, said):
            tries.refused.append(f"{tries.method}: HTTP {exc.status_code}: {said[:200]}")
            if tries.next_method():
                return True
            raise BackendError(
                f"{self.base_url} refused a request field (model {self.model!r}, "
                f"endpoint {self.endpoint!r}): " + "; ".join(tries.refused[-2:])
                + _refusal_hint(self.choice_method, request)
            ) from exc
        if exc.status_code < 500 and exc.status_code not in (408, 409):
            raise BackendError(
                f"{self.base_url} answered HTTP {exc.status_code} for model "
                f"{self.model!r}: {_short(exc)}"
            ) from exc
        return False

    def _answer(
        self, request: ChatRequest, response: Any, text: str, tries: _Tries, start: float
    ) -> Completion | None:
        """The completion of a readable reply, or None when its answer is none of
        ``request.choices`` and the next way of choosing is to be tried."""
        chosen = text
        extra: dict[str, Any] = (
            {"retries": len(tries.errors), "errors": tries.errors} if tries.errors else {}
        )
        if request.choices is not None:
            method = tries.method
            found = read_choice(method, text, request.choices)
            if found is None and tries.has_next():
                tries.refused.append(f"{method}: answer {text[:80]!r} is none of the choices")
                tries.next_method()
                return None
            chosen = _unwrap_choice(text) if found is None else found
            if self.choice_method == "auto":
                NEGOTIATED.remember(self.server_key, method)
            extra["choice_method"] = method
            if tries.refused:
                extra["choice_negotiation"] = tries.refused
        usage = getattr(response, "usage", None)
        return Completion(
            text=chosen,
            prompt_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
            completion_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
            latency_s=time.perf_counter() - start,
            backend=self.name,
            model=self.model,
            extra=extra,
        )


@dataclass
class _Tries:
    """Where one :meth:`OpenAIBackend.complete` call stands: the ways of choosing to try
    (``methods``, the current one at ``index``), the transient errors so far and the ways
    the server refused."""

    methods: tuple[str, ...]
    index: int = 0
    errors: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)

    @property
    def method(self) -> str:
        """The way of choosing tried now."""
        return self.methods[self.index]

    def has_next(self) -> bool:
        """Whether a way is left after the current one."""
        return self.index + 1 < len(self.methods)

    def next_method(self) -> bool:
        """Move on to the next way; False (staying put) when none is left."""
        if not self.has_next():
            return False
        self.index += 1
        return True


def _refusal_hint(choice_method: str, request: ChatRequest) -> str:
    if request.choices is not None and choice_method != "auto":
        return (
            f". The server does not take choice_method={choice_method!r}; use "
            "choice_method=auto to negotiate one it takes"
        )
    return ". Remove the field from extra_body, or use a server that takes it"


class _MalformedReply(RunError, ValueError):
    """The server answered 200 but not with a chat completion we can read (a run failure,
    retried; still a :class:`ValueError`, as it always was)."""


def _answer_text(response: Any, endpoint: str) -> str:
    what = "chat completion" if endpoint == "chat" else "text completion"
    if isinstance(response, str) or not hasattr(response, "choices"):
        raise _MalformedReply(f"not a {what}: {str(response)[:120]!r}")
    choices = response.choices
    if not choices:
        raise _MalformedReply("reply has no choices")
    if endpoint == "chat":
        message = getattr(choices[0], "message", None)
        content = getattr(message, "content", None)
        if not isinstance(content, str):
            raise _MalformedReply("reply's first choice has no message content")
    else:
        content = getattr(choices[0], "text", None)
        if not isinstance(content, str):
            raise _MalformedReply("reply's first choice has no text")
    return content


def _unwrap_choice(content: str) -> str:
    """Take ``{"action": ...}`` apart when the server honoured the schema; else keep text."""
    try:
        data = json.loads(content)
    except ValueError:
        return content
    if isinstance(data, dict) and isinstance(data.get("action"), str):
        return str(data["action"])
    return content


def _retry_after(exc: Any) -> float | None:
    response = getattr(exc, "response", None)
    headers = getattr(response, "headers", None)
    if headers is None:
        return None
    value = headers.get("retry-after")
    try:
        return None if value is None else float(value)
    except ValueError:
        return None


def _status_text(exc: Any) -> str:
    """An HTTP error's message with its body (the client's message omits a body whose
    ``error`` is a bare string)."""
    text = str(exc).strip()
    body = getattr(exc, "body", None)
    if body is not None and str(body) not in text:
        text += f" {body}"
    return text.replace("\n", " ")


def _short(exc: BaseException) -> str:
    text = str(exc).strip().replace("\n", " ")
    return text[:200] or type(exc).__name__
