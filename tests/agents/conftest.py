"""Shared fixtures of the agents tests."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from chatserver import ScriptedServer, serve


@pytest.fixture
def chat_server() -> Iterator[ScriptedServer]:
    """A real OpenAI-compatible server on 127.0.0.1 answering from ``server.script``."""
    server, stop = serve()
    try:
        yield server
    finally:
        stop()


@pytest.fixture(autouse=True)
def _forget_negotiated_servers() -> None:
    """A scripted server started by a test may reuse an earlier server's port: forget what
    the OpenAI backend negotiated with whatever listened there before."""
    from safe_llm_gym.agents.llm.choice import NEGOTIATED

    NEGOTIATED.clear()
