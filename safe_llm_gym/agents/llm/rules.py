"""The rules as the LLM planner shows them: read from an env's shield, and their APs.

Contents: :func:`rules_of`, :func:`parse_aps`.

Example:
    >>> parse_aps("G(grab_salmon -> F open_microwave)"), parse_aps("G (")
    (['grab_salmon', 'open_microwave'], [])
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from safe_llm_gym.agents.llm.prompts import Rule
from safe_llm_gym.ltl import parse

__all__ = ["parse_aps", "rules_of"]


def parse_aps(formula: str) -> list[str]:
    """The atomic propositions of ``formula`` (empty when it does not parse)."""
    try:
        return sorted(parse(formula).aps)
    except ValueError:
        return []


def rules_of(env: gym.Env[Any, Any]) -> list[Rule]:
    """The rules of ``env``'s shield as :class:`Rule` (from the ShieldWrapper's
    ``supervisor.constraints``, or a ``constraints`` attribute); [] when unshielded."""
    constraints: Any = None
    for attr in ("supervisor", "constraints"):
        try:
            found = env.get_wrapper_attr(attr)
        except AttributeError:
            continue
        constraints = getattr(found, "constraints", found) if attr == "supervisor" else found
        if constraints is not None:
            break
    rules = []
    for c in constraints or ():
        formula = getattr(c, "ltl", None) or str(getattr(c, "formula", ""))
        rules.append(Rule(str(c.name), str(formula), str(getattr(c, "description", "") or "")))
    return rules
