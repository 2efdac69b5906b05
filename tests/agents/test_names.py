"""Names of the agents layer: an old name keeps working, errors are of their kind."""

from __future__ import annotations

import pytest

import safe_llm_gym.agents.search as search
from safe_llm_gym.agents.llm.backend import BackendError, BackendUnavailable
from safe_llm_gym.agents.llm.openai_backend import _MalformedReply
from safe_llm_gym.agents.llm.replay import ReplayMiss
from safe_llm_gym.errors import RunError, SafeLLMGymError
from safe_llm_gym.ltl import Verdict


def test_search_rules_of_is_the_old_name_of_monitors_of():
    with pytest.warns(DeprecationWarning, match="monitors_of"):
        old = search.rules_of
    assert old is search.monitors_of
    with pytest.warns(DeprecationWarning):
        from safe_llm_gym.agents.search import rules_of  # noqa: F401
    (monitor,) = search.monitors_of("G !hot")
    assert monitor.verdicts[monitor.step(monitor.initial, monitor.letter({"hot"}))] == (
        Verdict.VIOLATED
    )
    with pytest.raises(AttributeError, match="no attribute 'rules_off'"):
        search.rules_off  # noqa: B018


@pytest.mark.parametrize("cls", [BackendError, BackendUnavailable, ReplayMiss])
def test_backend_errors_are_run_errors_and_runtime_errors(cls):
    assert issubclass(cls, RunError) and issubclass(cls, RuntimeError)
    with pytest.raises(SafeLLMGymError, match="down"):
        raise cls("down")


def test_a_malformed_reply_is_a_run_error_and_still_a_value_error():
    assert issubclass(_MalformedReply, RunError) and issubclass(_MalformedReply, ValueError)
