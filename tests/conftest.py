"""Fixtures shared by every test package."""

from __future__ import annotations

import pytest

from safe_llm_gym.agents.llm.choice import NEGOTIATED


@pytest.fixture(autouse=True)
def _forget_negotiated_servers() -> None:
    """A scripted server started by a test may reuse an earlier server's port: forget what
    the OpenAI backend negotiated with whatever listened there before."""
    NEGOTIATED.clear()
