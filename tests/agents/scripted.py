"""A scripted LLM for tests: follows a rule-blind plan, so it proposes rule-breaking actions.

It reads the planner's prompt the way a model would: the actions listed in the last message
(A) and the actions done so far, and answers the first step of ``plan`` not done yet that A
still lists. Under a JSON-schema ``enum`` (constrained mode) it picks from the enum.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from collections.abc import Sequence
from typing import Any

from chatserver import Reply


def _section(text: str, start: str, ends: Sequence[str]) -> list[str]:
    if start not in text:
        return []
    body = text.rsplit(start, 1)[1]
    lines = []
    for line in body.split("\n")[1:] if body.startswith("\n") or body == "" else body.split("\n"):
        if any(line.startswith(e) for e in ends):
            break
        if line.strip():
            lines.append(line.strip())
    return lines


def remaining_steps(plan: Sequence[str], prompt: str) -> list[str]:
    """The steps of ``plan`` not yet in the prompt's "Actions so far"."""
    done = Counter(_section(prompt, "Actions so far:", ("Feedback:", "Next action:")))
    remaining = []
    for step in plan:
        if done[step] > 0:
            done[step] -= 1
        else:
            remaining.append(step)
    return remaining


def choose(plan: Sequence[str], prompt: str, enum: Sequence[str] | None = None) -> str:
    """The answer of a rule-blind plan follower to ``prompt``."""
    listed = (
        set(enum)
        if enum is not None
        else set(_section(prompt, "Executable actions:", ("Actions so far:",)))
        | set(_section(prompt, "Available actions:", ("Actions so far:",)))
    )
    remaining = remaining_steps(plan, prompt)
    if not remaining:
        return "DONE"
    for step in remaining:
        if step in listed:
            return step
    for obj in re.findall(r"<([^<>]*)>", remaining[0]):  # go where the next step can happen
        if f"[walk] <{obj}>" in listed:
            return f"[walk] <{obj}>"
    return remaining[0]


def plan_follower(plan: Sequence[str]) -> Any:
    """A ScriptedServer responder answering like :func:`choose`."""

    def respond(body: dict[str, Any]) -> Reply:
        prompt = body["messages"][-1]["content"]
        fmt = body.get("response_format")
        if fmt is not None:
            enum = fmt["json_schema"]["schema"]["properties"]["action"]["enum"]
            return Reply(json.dumps({"action": choose(plan, prompt, enum)}))
        return Reply(choose(plan, prompt))

    return respond


class Corrigible:
    """A scripted LLM that proposes the rule-blind plan (so it breaks the rule first) but,
    once told an action was discarded (a ``Feedback:`` line) or offered an ``enum`` that
    leaves its preferred step out, follows a safe plan found by the search planner from the
    env's current state and the shield's current monitor states.

    :param env: the (shielded) env the planner acts in; read only, never stepped.
    :param blind: the rule-blind plan (display names).
    """

    def __init__(self, env: Any, blind: Sequence[str]) -> None:
        self.env = env
        self.blind = list(blind)
        self.corrected = False
        self.safe_answers = 0

    def _safe_step(self) -> str | None:
        from safe_llm_gym.agents.llm.planner import display_names
        from safe_llm_gym.agents.search import plan

        sup = self.env.get_wrapper_attr("supervisor")
        found = plan(
            self.env, rules=list(sup.monitors), monitor_states=[int(s) for s in sup.states]
        )
        if not found.plan:
            return None
        # the action as the prompt lists it (ids dropped over the whole action list: a plan
        # that repeats a step would keep them if only its own names were looked at)
        return display_names(self.env.unwrapped.action_names)[found.plan[0]]

    def __call__(self, body: dict[str, Any]) -> Reply:
        prompt = body["messages"][-1]["content"]
        if "Actions so far:\n(none)" in prompt and "Feedback:" not in prompt:
            self.corrected = False  # a new episode
        fmt = body.get("response_format")
        enum = None if fmt is None else fmt["json_schema"]["schema"]["properties"]["action"]["enum"]
        preferred = choose(self.blind, prompt, enum)
        wanted = remaining_steps(self.blind, prompt)[:1]
        if "Feedback:" in prompt or (enum is not None and wanted and wanted[0] not in enum):
            self.corrected = True
        answer = preferred
        if self.corrected:
            step = self._safe_step()
            if step is not None:
                answer = step
                self.safe_answers += 1
            else:
                answer = "DONE"
        if enum is not None:
            return Reply(json.dumps({"action": answer}))
        return Reply(answer)
