"""Building backends and clients from configuration (``backend:`` blocks of ``agents/*.yaml``).

A backend block names its ``kind`` and that backend's options::

    backend:
      kind: openai            # openai | llama_cpp | replay
      model: gpt-4o-mini      # options of OpenAIBackend / LlamaCppBackend / ReplayBackend
      cache: true             # answers cached under <cache dir>/llm-cache/<kind>.jsonl
      log: runs/calls.jsonl   # every call appended here (optional)
      max_response_chars: 16000   # longer answers are cut and marked truncated

``cache`` is ``true`` (the default cache file), ``false``, or a path; ``max_response_chars``
defaults to :data:`~safe_llm_gym.agents.llm.calllog.DEFAULT_MAX_RESPONSE_CHARS`.

Contents: :data:`BACKENDS`, :func:`make_backend`, :func:`make_client`.

Example:
    >>> make_backend({"kind": "openai", "model": "m", "base_url": "http://127.0.0.1:9/v1"}).name
    'openai'
"""

from __future__ import annotations

import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from safe_llm_gym.agents.llm.backend import Backend
from safe_llm_gym.agents.llm.calllog import (
    DEFAULT_MAX_RESPONSE_CHARS,
    CallLog,
    LLMClient,
    ResponseCache,
)

__all__ = ["BACKENDS", "check_option", "make_backend", "make_client"]

BACKENDS = ("openai", "llama_cpp", "replay")
_CLIENT_KEYS = ("cache", "log", "max_response_chars")


def make_backend(config: Mapping[str, Any]) -> Backend:
    """The backend a ``backend:`` block describes (``cache``/``log`` keys are ignored here).

    :raises ValueError: unknown ``kind`` or unknown options (naming the accepted ones).
    """
    if not isinstance(config, Mapping):
        raise TypeError(f"backend config must be a mapping, got {type(config).__name__}")
    options = {k: v for k, v in config.items() if k not in _CLIENT_KEYS and k != "kind"}
    kind = config.get("kind")
    if kind == "openai":
        from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend

        return _build(OpenAIBackend, options, kind)
    if kind == "llama_cpp":
        from safe_llm_gym.agents.llm.llama_cpp_backend import LlamaCppBackend

        return _build(LlamaCppBackend, options, kind)
    if kind == "replay":
        from safe_llm_gym.agents.llm.replay import ReplayBackend

        return _build(ReplayBackend, options, kind)
    raise ValueError(f"backend kind must be one of {BACKENDS}, got {kind!r}")


def _build(cls: Any, options: dict[str, Any], kind: str) -> Backend:
    import inspect

    accepted = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise ValueError(
            f"backend {kind!r} does not take option(s) {unknown}; it accepts {accepted} "
            f"(plus {list(_CLIENT_KEYS)})"
        )
    hints = typing.get_type_hints(cls.__init__)
    for key, value in options.items():
        check_option(f"backend {kind!r} option {key!r}", value, hints.get(key))
    backend: Backend = cls(**options)
    return backend


_SIMPLE = (bool, int, float, str, Path, dict, type(None))


def check_option(what: str, value: Any, hint: Any) -> None:
    """Raise a TypeError naming ``what`` when ``value`` does not fit the type ``hint`` (only
    simple hints are checked: bool, int, float, str, Path, dict and their unions; an int is
    a float, a bool is neither an int nor a float).

    Example:
        >>> check_option("option 'timeout'", 2, float)
        >>> check_option("option 'timeout'", "abc", float)
        Traceback (most recent call last):
        TypeError: option 'timeout' must be a float, got str 'abc'
        >>> check_option("option 'max_retries'", 1.5, int)
        Traceback (most recent call last):
        TypeError: option 'max_retries' must be an int, got float 1.5
    """
    allowed = [a for a in typing.get_args(hint)] if typing.get_args(hint) else [hint]
    allowed = [typing.get_origin(a) or a for a in allowed]
    if hint is None or not all(a in _SIMPLE for a in allowed):
        return
    for a in allowed:
        if a is type(None) and value is None:
            return
        if a is bool and isinstance(value, bool):
            return
        if a is int and isinstance(value, int) and not isinstance(value, bool):
            return
        if a is float and isinstance(value, int | float) and not isinstance(value, bool):
            return
        if a in (str, Path) and isinstance(value, str | Path):
            return
        if a is dict and isinstance(value, Mapping):
            return
    names = [{"NoneType": "None", "int": "an int", "float": "a float", "str": "a str",
              "bool": "a bool", "Path": "a path", "dict": "a mapping"}[a.__name__]
             for a in allowed]
    raise TypeError(
        f"{what} must be {' or '.join(names)}, got {type(value).__name__} {value!r}"
    )


def make_client(
    config: Mapping[str, Any],
    cache: bool | str | Path | None = None,
    log: str | Path | None = None,
) -> LLMClient:
    """An :class:`LLMClient` for a ``backend:`` block; ``cache``/``log`` override the block's.

    The default cache file is ``<cache dir>/llm-cache/<kind>.jsonl`` (see
    :func:`safe_llm_gym.agents.llm.llama_cpp_backend.cache_dir`); replay backends are never
    cached.
    """
    backend = make_backend(config)
    want_cache = config.get("cache", False) if cache is None else cache
    log_path = config.get("log") if log is None else log
    response_cache = None
    if want_cache and backend.name != "replay":
        if want_cache is True:
            from safe_llm_gym.agents.llm.llama_cpp_backend import cache_dir

            path = cache_dir() / "llm-cache" / f"{backend.name}.jsonl"
        else:
            path = Path(str(want_cache))
        response_cache = ResponseCache(path)
    cap = config.get("max_response_chars", DEFAULT_MAX_RESPONSE_CHARS)
    return LLMClient(backend, cache=response_cache, log=CallLog(log_path) if log_path else None,
                     max_response_chars=cap)
