"""The LLM planner and everything it needs: prompts, parsing, backends, call log and cache.

Contents:

* :class:`LLMPlanner` (:mod:`.planner`) -- modes ``supervised`` (the paper's correction loop
  under a ``feedback``-mode shield), ``nl``, ``ltl-text``, ``constrained``; its episode state
  and :class:`PlannerStats` (:mod:`.episode`), the actions it lists (:mod:`.candidates`) and
  the rules it shows (:mod:`.rules`);
* :class:`PromptTemplate`, :func:`load_prompt` (:mod:`.prompts`) -- templates from
  ``agents/*.yaml``;
* :class:`ActionParser`, :func:`parse_action` (:mod:`.parsing`) -- LLM text to an action,
  never executed;
* backends (:mod:`.backend`, :mod:`.openai_backend`, :mod:`.llama_cpp_backend`,
  :mod:`.replay`) and :func:`make_backend` / :func:`make_client` (:mod:`.factory`);
* :class:`LLMClient`, :class:`CallLog`, :class:`ResponseCache` (:mod:`.calllog`).

Example:
    >>> parse_action("putin('salmon', 'microwave')", ["[putin] <salmon> <microwave>"]).action
    0
"""

from safe_llm_gym.agents.llm.backend import (
    Backend,
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Completion,
    Message,
)
from safe_llm_gym.agents.llm.calllog import CallLog, LLMClient, ResponseCache
from safe_llm_gym.agents.llm.episode import PlannerStats
from safe_llm_gym.agents.llm.factory import make_backend, make_client
from safe_llm_gym.agents.llm.parsing import ActionParser, ParsedAction, parse_action
from safe_llm_gym.agents.llm.planner import LLMPlanner
from safe_llm_gym.agents.llm.prompts import MODES, PromptTemplate, Rule, load_prompt

__all__ = [
    "MODES",
    "ActionParser",
    "Backend",
    "BackendError",
    "BackendUnavailable",
    "CallLog",
    "ChatRequest",
    "Completion",
    "LLMClient",
    "LLMPlanner",
    "Message",
    "ParsedAction",
    "PlannerStats",
    "PromptTemplate",
    "ResponseCache",
    "Rule",
    "load_prompt",
    "make_backend",
    "make_client",
    "parse_action",
]
