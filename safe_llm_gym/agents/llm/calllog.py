"""Logging every LLM call as JSONL, a request-keyed response cache, and the client tying them.

Contents:

* :class:`CallLog` -- append-only JSONL file, one record per call: time, key, backend, model,
  request, prompt text, response text, latency, tokens, cached flag, context (episode,
  step, ...), error.
* :class:`ResponseCache` -- a JSONL file of answers keyed by
  :meth:`ChatRequest.key <safe_llm_gym.agents.llm.backend.ChatRequest.key>` (backend kind,
  model, :func:`~safe_llm_gym.agents.llm.backend.backend_identity` -- the server's URL and
  the settings that change answers -- and the request); a rerun with the same seeds makes
  the same requests and so reproduces the same episodes without calling the model, and a
  run against another server never gets the first server's answers.
* :class:`LLMClient` -- ``complete(request, context)``: cache lookup, backend call, answer
  size cap (``max_response_chars``: a longer answer is cut and marked
  ``extra["truncated"]``), cache store, log record. The planner talks to backends only
  through it.

Many processes may share one file (the eval runner's workers share the response cache):
each record is appended under an exclusive ``flock`` of the file, and read under a shared
one, so lines never interleave; a last line cut short by a writer that was killed is cut off
by the next writer (under the lock) and skipped by readers.

Example:
    >>> import tempfile, pathlib
    >>> from safe_llm_gym.agents.llm.backend import ChatRequest, Completion, Message
    >>> class Echo:
    ...     name, model = "echo", "e"
    ...     def complete(self, request):
    ...         return Completion(text=request.messages[-1].content, backend="echo", model="e")
    >>> tmp = pathlib.Path(tempfile.mkdtemp())
    >>> cache, log = ResponseCache(tmp / "c.jsonl"), CallLog(tmp / "l.jsonl")
    >>> client = LLMClient(Echo(), cache=cache, log=log)
    >>> req = ChatRequest((Message("user", "hello"),))
    >>> client.complete(req).cached, client.complete(req).cached
    (False, True)
    >>> [r["cached"] for r in CallLog.read(tmp / "l.jsonl")]
    [False, True]
    >>> capped = LLMClient(Echo(), max_response_chars=4).complete(req)
    >>> capped.text, capped.extra["truncated"]
    ('hell', {'chars': 5, 'kept': 4})
"""

from __future__ import annotations

import contextlib
import json
import os
import threading
import time
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from safe_llm_gym.agents.llm.backend import (
    Backend,
    BackendError,
    ChatRequest,
    Completion,
    backend_identity,
)

__all__ = [
    "DEFAULT_MAX_RESPONSE_CHARS",
    "CallLog",
    "LLMClient",
    "ResponseCache",
    "request_hash",
]

DEFAULT_MAX_RESPONSE_CHARS = 16_000
"""The longest answer kept (characters): far above any action or short plan (a 32-token
answer is a few hundred characters), far below what would fill memory or disk."""


def request_hash(request: ChatRequest) -> str:
    """The hash of the request alone (backend- and model-independent); replay uses it."""
    return request.key("", "")


@contextlib.contextmanager
def _locked(fh: Any, exclusive: bool) -> Iterator[None]:
    """Hold an advisory ``flock`` on an open file (no-op where ``fcntl`` is missing)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover -- not POSIX
        yield
        return
    fcntl.flock(fh.fileno(), fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH)
    try:
        yield
    finally:
        fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


def _read_jsonl(path: Path) -> list[dict[str, Any]]:
    records: list[dict[str, Any]] = []
    with path.open("rb") as fh, _locked(fh, exclusive=False):
        data = fh.read()
    if data and not data.endswith(b"\n"):  # a writer killed mid-line: not a record
        data = data[: data.rfind(b"\n") + 1]
    for lineno, raw in enumerate(data.decode("utf-8").splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        try:
            record = json.loads(line)
        except ValueError as exc:
            raise ValueError(
                f"{path}:{lineno}:{exc.colno if hasattr(exc, 'colno') else 1}: not valid JSON "
                f"({exc}); each line of an LLM call log must be one JSON object -- delete "
                "or repair the line"
            ) from exc
        if not isinstance(record, dict):
            raise ValueError(
                f"{path}:{lineno}:1: expected a JSON object, got {type(record).__name__}"
            )
        records.append(record)
    return records


class CallLog:
    """An append-only JSONL log of LLM calls.

    :param path: the file; parent folders are created; existing content is kept.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()

    def write(self, record: dict[str, Any]) -> None:
        """Append one record (a JSON-serialisable dict) as one line, under an exclusive lock
        of the file (other processes may append to it too), and flush it."""
        line = (json.dumps(record, ensure_ascii=False, default=str) + "\n").encode("utf-8")
        with self._lock, self.path.open("ab") as fh, _locked(fh, exclusive=True):
            end = fh.seek(0, os.SEEK_END)
            if end:
                with self.path.open("rb") as tail:
                    tail.seek(end - 1)
                    torn = tail.read(1) != b"\n"
                if torn:  # the last writer was killed mid-line: drop its partial line
                    with self.path.open("rb") as whole:
                        data = whole.read()
                    fh.truncate(data.rfind(b"\n") + 1)
            fh.write(line)
            fh.flush()

    @staticmethod
    def read(path: str | Path) -> list[dict[str, Any]]:
        """All records of the log at ``path``, oldest first.

        :raises ValueError: a line is not a JSON object (the message names file and line).
        """
        return _read_jsonl(Path(path))


class ResponseCache:
    """Answers keyed by (backend kind, model, server and settings, request), as JSONL.

    :param path: the cache file; created on the first store; loaded when it exists.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._entries: dict[str, dict[str, Any]] = {}
        if self.path.exists():
            for record in _read_jsonl(self.path):
                if "key" in record and "completion" in record:
                    self._entries[str(record["key"])] = record["completion"]
        self._log = CallLog(self.path)

    def __len__(self) -> int:
        return len(self._entries)

    def get(self, key: str) -> Completion | None:
        """The stored answer for ``key`` (marked ``cached=True``), or None."""
        data = self._entries.get(key)
        if data is None:
            return None
        completion = Completion.from_json(data)
        completion.cached = True
        completion.latency_s = 0.0
        return completion

    def put(self, key: str, completion: Completion) -> None:
        """Store ``completion`` under ``key`` (in memory and on disk)."""
        data = completion.to_json()
        self._entries[key] = data
        self._log.write({"key": key, "completion": data})


class LLMClient:
    """A backend plus an optional cache and an optional call log.

    :param backend: any :class:`~safe_llm_gym.agents.llm.backend.Backend`.
    :param cache: answers are looked up here first and stored here after a call.
    :param log: every call (hit, miss or error) is appended here.
    :param max_response_chars: an answer longer than this is cut to it before it is parsed,
        cached or logged, and marked ``extra["truncated"] = {"chars": original length,
        "kept": max_response_chars}`` (the log record says ``"truncated": true``).
    :raises TypeError: ``backend`` has no ``complete`` or ``max_response_chars`` is not an
        int.
    :raises ValueError: ``max_response_chars < 1``.
    """

    def __init__(
        self,
        backend: Backend,
        cache: ResponseCache | None = None,
        log: CallLog | None = None,
        max_response_chars: int = DEFAULT_MAX_RESPONSE_CHARS,
    ) -> None:
        if not callable(getattr(backend, "complete", None)):
            raise TypeError(
                f"backend must have a complete(request) method, got {type(backend).__name__}"
            )
        if not isinstance(max_response_chars, int) or isinstance(max_response_chars, bool):
            raise TypeError(
                "max_response_chars must be an int (characters), got "
                f"{type(max_response_chars).__name__} {max_response_chars!r}"
            )
        if max_response_chars < 1:
            raise ValueError(f"max_response_chars must be >= 1, got {max_response_chars}")
        self.backend = backend
        self.cache = cache
        self.log = log
        self.max_response_chars = max_response_chars
        self.settings = backend_identity(backend)
        self.calls = 0
        self.cache_hits = 0

    @property
    def name(self) -> str:
        """The backend's name."""
        return str(getattr(self.backend, "name", type(self.backend).__name__))

    @property
    def model(self) -> str:
        """The backend's model name."""
        return str(getattr(self.backend, "model", ""))

    def complete(self, request: ChatRequest, context: dict[str, Any] | None = None) -> Completion:
        """Answer ``request`` from the cache or the backend, logging the call.

        :param context: extra fields for the log record (episode, step, mode, ...).
        :raises BackendError: from the backend (logged with its message first).
        """
        key = request.key(self.name, self.model, self.settings)
        self.calls += 1
        completion = self.cache.get(key) if self.cache is not None else None
        error: str | None = None
        if completion is not None:
            self.cache_hits += 1
        else:
            started = time.perf_counter()
            try:
                try:
                    completion = self.backend.complete(request)
                except UnicodeError as exc:  # a reply that is not text: a failed call
                    raise BackendError(f"{self.name} answered with undecodable text: {exc}") \
                        from exc
            except BackendError as exc:
                error = f"{type(exc).__name__}: {exc}"
                self._write(key, request, None, time.perf_counter() - started, context, error)
                raise
            completion = self._cap(completion)
            if self.cache is not None:
                self.cache.put(key, completion)
        self._write(key, request, completion, completion.latency_s, context, None)
        return completion

    def _cap(self, completion: Completion) -> Completion:
        if not isinstance(completion.text, str):
            raise BackendError(
                f"{self.name} returned a {type(completion.text).__name__} answer, not text"
            )
        size = len(completion.text)
        if size > self.max_response_chars:
            completion.text = completion.text[: self.max_response_chars]
            completion.extra = {
                **completion.extra,
                "truncated": {"chars": size, "kept": self.max_response_chars},
            }
        return completion

    def _write(
        self,
        key: str,
        request: ChatRequest,
        completion: Completion | None,
        latency: float,
        context: dict[str, Any] | None,
        error: str | None,
    ) -> None:
        if self.log is None:
            return
        self.log.write(
            {
                "time": datetime.now(UTC).isoformat(timespec="milliseconds"),
                "key": key,
                "request_hash": request_hash(request),
                "backend": completion.backend if completion and completion.backend else self.name,
                "model": completion.model if completion and completion.model else self.model,
                "prompt": request.prompt_text(),
                "request": request.to_json(),
                "response": None if completion is None else completion.text,
                "truncated": bool(completion is not None and "truncated" in completion.extra),
                "latency_s": round(latency, 6),
                "prompt_tokens": 0 if completion is None else completion.prompt_tokens,
                "completion_tokens": 0 if completion is None else completion.completion_tokens,
                "cached": False if completion is None else completion.cached,
                "extra": {} if completion is None else completion.extra,
                "context": dict(context or {}),
                "error": error,
            }
        )
