"""The ``openai`` backend: any OpenAI-compatible chat-completions server.

Works with OpenAI, vLLM, Ollama's ``/v1``, llama.cpp's ``llama-server`` and anything else that
speaks ``POST {base_url}/chat/completions``. It uses the ``openai`` client with the client's
own retries switched off and retries itself, with exponential backoff, on timeouts,
connection errors, HTTP 429 (honouring ``Retry-After``), HTTP 5xx and malformed replies.
When every retry fails it raises :class:`~safe_llm_gym.agents.llm.backend.BackendUnavailable`
(the planner then records the episode as failed).

Constrained choice (``request.choices``) is sent as a JSON-schema ``enum``
(``choice_method="json_schema"``, OpenAI / vLLM / llama.cpp server), as vLLM's
``guided_choice`` (``"guided_choice"``), or not at all (``"none"``: the planner's parser maps
free text onto the choices).

Contents: :class:`OpenAIBackend`.

Example:
    >>> b = OpenAIBackend(model="m", base_url="http://127.0.0.1:9/v1", api_key="x")
    >>> (b.name, b.model, b.base_url)
    ('openai', 'm', 'http://127.0.0.1:9/v1')
"""

from __future__ import annotations

import json
import os
import time
from typing import Any

from safe_llm_gym.agents.llm.backend import (
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Completion,
)

__all__ = ["CHOICE_METHODS", "OpenAIBackend"]

CHOICE_METHODS = ("json_schema", "guided_choice", "none")


class OpenAIBackend:
    """Chat completions from an OpenAI-compatible server.

    :param model: model name; default ``$SAFE_LLM_GYM_OPENAI_MODEL``, then ``$OPENAI_MODEL``.
    :param base_url: server URL ending in ``/v1``; default ``$SAFE_LLM_GYM_OPENAI_BASE_URL``,
        then ``$OPENAI_BASE_URL``, then ``https://api.openai.com/v1``.
    :param api_key: key; default ``$SAFE_LLM_GYM_OPENAI_API_KEY``, then ``$OPENAI_API_KEY``,
        then ``"EMPTY"`` (local servers ignore it).
    :param timeout: seconds one HTTP attempt may take.
    :param max_retries: retries after the first attempt (0 = try once).
    :param backoff: seconds before the first retry; doubles every retry.
    :param max_backoff: cap on one wait (also caps a server's ``Retry-After``).
    :param choice_method: how ``request.choices`` reach the server (:data:`CHOICE_METHODS`).
    :param extra_body: extra JSON fields sent with every request.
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
        choice_method: str = "json_schema",
        extra_body: dict[str, Any] | None = None,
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

    def _body(self, request: ChatRequest) -> tuple[dict[str, Any], dict[str, Any]]:
        kwargs: dict[str, Any] = {
            "model": self.model,
            "messages": [{"role": m.role, "content": m.content} for m in request.messages],
            "max_tokens": request.max_tokens,
            "temperature": request.temperature,
        }
        if request.stop:
            kwargs["stop"] = list(request.stop)
        if request.seed is not None:
            kwargs["seed"] = request.seed
        extra = dict(self.extra_body)
        if request.choices is not None and self.choice_method == "json_schema":
            kwargs["response_format"] = {
                "type": "json_schema",
                "json_schema": {
                    "name": "action_choice",
                    "strict": True,
                    "schema": {
                        "type": "object",
                        "properties": {"action": {"type": "string", "enum": list(request.choices)}},
                        "required": ["action"],
                        "additionalProperties": False,
                    },
                },
            }
        elif request.choices is not None and self.choice_method == "guided_choice":
            extra["guided_choice"] = list(request.choices)
        return kwargs, extra

    def _wait(self, attempt: int, retry_after: float | None) -> float:
        delay = float(min(self.max_backoff, self.backoff * (2**attempt)))
        if retry_after is not None:
            delay = min(self.max_backoff, max(delay, retry_after))
        return delay

    def complete(self, request: ChatRequest) -> Completion:
        """Send ``request``; retry transient failures; return the answer.

        :raises BackendUnavailable: every attempt failed with a transient error.
        :raises BackendError: a non-transient HTTP error (400, 401, 404, ...).
        """
        import openai

        client = self._get_client()
        kwargs, extra = self._body(request)
        errors: list[str] = []
        start = time.perf_counter()
        for attempt in range(self.max_retries + 1):
            retry_after: float | None = None
            try:
                response = client.chat.completions.create(**kwargs, extra_body=extra or None)
                text = _answer_text(response, request)
            except openai.RateLimitError as exc:
                errors.append(f"HTTP 429 rate limited: {_short(exc)}")
                retry_after = _retry_after(exc)
            except openai.APIStatusError as exc:
                if exc.status_code < 500 and exc.status_code not in (408, 409):
                    raise BackendError(
                        f"{self.base_url} answered HTTP {exc.status_code} for model "
                        f"{self.model!r}: {_short(exc)}"
                    ) from exc
                errors.append(f"HTTP {exc.status_code}: {_short(exc)}")
                retry_after = _retry_after(exc)
            except openai.APITimeoutError:
                errors.append(f"timeout after {self.timeout:g} s")
            except openai.APIConnectionError as exc:
                errors.append(f"connection error: {_short(exc)}")
            except (
                openai.APIResponseValidationError,
                json.JSONDecodeError,
                UnicodeDecodeError,
                _MalformedReply,
            ) as exc:
                errors.append(f"malformed reply: {_short(exc)}")
            else:
                usage = getattr(response, "usage", None)
                return Completion(
                    text=text,
                    prompt_tokens=int(getattr(usage, "prompt_tokens", 0) or 0),
                    completion_tokens=int(getattr(usage, "completion_tokens", 0) or 0),
                    latency_s=time.perf_counter() - start,
                    backend=self.name,
                    model=self.model,
                    extra={"retries": attempt, "errors": errors} if errors else {},
                )
            if attempt < self.max_retries:
                time.sleep(self._wait(attempt, retry_after))
        raise BackendUnavailable(
            f"{self.base_url} (model {self.model!r}) failed {len(errors)} time(s); last errors: "
            + "; ".join(errors[-3:])
            + ". Check that the server is running and the URL ends in /v1."
        )


class _MalformedReply(ValueError):
    """The server answered 200 but not with a chat completion we can read."""


def _answer_text(response: Any, request: ChatRequest) -> str:
    if isinstance(response, str) or not hasattr(response, "choices"):
        raise _MalformedReply(f"not a chat completion: {str(response)[:120]!r}")
    choices = response.choices
    if not choices:
        raise _MalformedReply("reply has no choices")
    message = getattr(choices[0], "message", None)
    content = getattr(message, "content", None)
    if not isinstance(content, str):
        raise _MalformedReply("reply's first choice has no message content")
    if request.choices is not None:
        return _unwrap_choice(content)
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


def _short(exc: BaseException) -> str:
    text = str(exc).strip().replace("\n", " ")
    return text[:200] or type(exc).__name__
