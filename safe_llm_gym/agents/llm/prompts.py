"""Prompt templates (from ``agents/*.yaml``) and rendering the paper's prompt tuple.

The prompt the planner sends is the tuple (s_env, task, A) of the paper -- the scene as text,
the task, the executable actions -- plus, depending on the mode, the rules (as English text
or as LTL), the actions executed so far and the supervisor's feedback. Templates are YAML,
under ``prompts:`` in any ``agents/*.yaml``; placeholders are ``${name}``
(:class:`string.Template`), so braces in few-shot text need no escaping.

Template fields (all strings; ``examples`` may be empty):

``system``   instructions, rendered first (stable across calls, so a local model's prefix
             cache is reused);
``rules_nl`` / ``rules_ltl``   the rule block for modes ``nl`` / ``ltl-text``, with
             ``${rules}``;
``rule_nl`` / ``rule_ltl``   one rule, with ``${name}``, ``${description}``, ``${formula}``;
``examples`` few-shot demonstrations (Gemma 3 270M is a base model: it continues patterns);
``plan_example``   one complete example plan from a plan library
             (:mod:`~safe_llm_gym.agents.llm.library`), with ``${task}`` and ``${plan}`` (the
             plan's actions rendered like the history, then ``plan_end``); the planner's
             retrieved examples are rendered with it after ``examples``;
``remember_item``   a rule the planner learned from the supervisor's feedback earlier in the
             episode (``${name}``, ``${description}``, ``${formula}``), shown before the
             feedback lines for the rest of the episode; empty (default): not shown;
``query``    the per-step part, with ``${scene}``, ``${task}``, ``${actions}``,
             ``${history}``, ``${feedback}``;
``action_item``, ``history_item`` (``${action}``), ``history_empty``, ``feedback_item``
             (``${feedback}``), ``action_format`` (``script`` or ``python``), ``stop``
             (list of stop strings);
``action_separator``, ``history_separator``, ``scene_separator``   how the listed actions,
             the actions so far and the scene's lines are joined (default: newline);
``scene_max_lines``   keep only the scene text's first lines (short prompts for small
             models: the household's first three lines say where the robot is, what it
             holds and what is near).

Contents: :class:`PromptTemplate`, :class:`Rule`, :func:`load_prompt`, :func:`to_python_call`.

Example:
    >>> t = load_prompt("household")
    >>> msgs = t.render(scene="kitchen: salmon", task="Put the salmon in the microwave",
    ...                 actions=["[walk] <kitchen>"], history=[], feedback=[], rules=[],
    ...                 mode="supervised")
    >>> "Put the salmon in the microwave" in msgs[-1].content
    True
    >>> to_python_call("[putin] <salmon> <microwave>")
    "putin('salmon', 'microwave')"
"""

from __future__ import annotations

import string
from collections.abc import Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from safe_llm_gym.agents.llm.backend import Message
from safe_llm_gym.agents.llm.parsing import split_script
from safe_llm_gym.catalog import load_agent_catalog

__all__ = ["MODES", "PromptTemplate", "Rule", "load_prompt", "to_python_call"]

MODES = ("supervised", "nl", "ltl-text", "constrained")

_FIELDS: dict[str, tuple[str, ...]] = {
    "system": (),
    "rules_nl": ("rules",),
    "rules_ltl": ("rules",),
    "rule_nl": ("name", "description", "formula"),
    "rule_ltl": ("name", "description", "formula"),
    "examples": (),
    "plan_example": ("task", "plan", "notes"),
    "plan_end": (),
    "remember_item": ("name", "description", "formula"),
    "query": ("scene", "task", "actions", "history", "feedback"),
    "action_item": ("action",),
    "history_item": ("action",),
    "history_empty": (),
    "feedback_item": ("feedback",),
}


@dataclass(frozen=True)
class Rule:
    """A safety rule as the prompt shows it: name, LTL formula, English description."""

    name: str
    formula: str
    description: str


def to_python_call(name: str) -> str:
    """A script action in ProgPrompt's Python-call form; other names are returned unchanged."""
    parts = split_script(name)
    if parts is None:
        return name
    verb, args = parts
    return f"{verb}(" + ", ".join(repr(a) for a in args) + ")"


@dataclass(frozen=True)
class PromptTemplate:
    """A prompt template (see the module docstring for the fields).

    :param name: the template's name in the catalog.
    :param source: ``file:line`` it was loaded from (for error messages).
    """

    # A deliberate repeat of shape: one field per template key of the YAML, with its default
    # (`duplicates` pairs these lines, ``key: str = "..."``, by their shape alone).
    name: str
    source: str
    system: str
    query: str
    examples: str = ""
    plan_example: str = "Task: ${task}\nPlan: ${plan}"
    plan_end: str = ""
    remember_item: str = ""
    rules_nl: str = "Rules:\n${rules}"
    rules_ltl: str = "Rules in LTL:\n${rules}"
    rule_nl: str = "- ${description}"
    rule_ltl: str = "- ${name}: ${formula}"
    action_item: str = "${action}"
    history_item: str = "${action}"
    history_empty: str = "(none)"
    feedback_item: str = "${feedback}"
    action_format: str = "script"
    stop: tuple[str, ...] = ("\n",)
    action_separator: str = "\n"
    history_separator: str = "\n"
    scene_separator: str = "\n"
    scene_max_lines: int | None = None

    def __post_init__(self) -> None:
        if self.scene_max_lines is not None and (
            not isinstance(self.scene_max_lines, int) or self.scene_max_lines < 1
        ):
            raise ValueError(
                f"{self.source}: prompt {self.name!r}: scene_max_lines must be a positive int "
                f"or absent, got {self.scene_max_lines!r}"
            )
        if self.action_format not in ("script", "python"):
            raise ValueError(
                f"{self.source}: prompt {self.name!r}: action_format must be 'script' or "
                f"'python', got {self.action_format!r}"
            )
        for fname, allowed in _FIELDS.items():
            text = getattr(self, fname)
            if not isinstance(text, str):
                raise TypeError(
                    f"{self.source}: prompt {self.name!r}: field {fname!r} must be a string, "
                    f"got {type(text).__name__}"
                )
            for placeholder in _placeholders(text, self.source, self.name, fname):
                if placeholder not in allowed:
                    raise ValueError(
                        f"{self.source}: prompt {self.name!r}: field {fname!r} uses unknown "
                        f"placeholder ${{{placeholder}}}; allowed here: "
                        + (", ".join("${" + a + "}" for a in allowed) or "none")
                    )

    @classmethod
    def from_mapping(cls, name: str, data: dict[str, Any], source: str) -> PromptTemplate:
        """Build from a YAML mapping; unknown keys are an error naming ``source``."""
        known = {f.name for f in fields(cls)} - {"name", "source"}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(
                f"{source}: prompt {name!r} has unknown field(s) {unknown}; known: {sorted(known)}"
            )
        for required in ("system", "query"):
            if required not in data:
                raise ValueError(f"{source}: prompt {name!r} needs a {required!r} field")
        kwargs = dict(data)
        if "stop" in kwargs:
            stop = kwargs["stop"]
            kwargs["stop"] = (stop,) if isinstance(stop, str) else tuple(str(s) for s in stop)
        return cls(name=name, source=source, **kwargs)

    def format_action(self, action: str) -> str:
        """An action name in this template's action format."""
        return to_python_call(action) if self.action_format == "python" else action

    def render(
        self,
        *,
        scene: str,
        task: str,
        actions: Sequence[str],
        history: Sequence[str],
        feedback: Sequence[str],
        rules: Sequence[Rule],
        mode: str,
        plans: Sequence[Any] = (),
        learned: Sequence[Rule] = (),
        rules_as: str | None = None,
    ) -> list[Message]:
        """The messages for one step: a system message (instructions, rules for ``nl`` /
        ``ltl-text``, examples, then the example ``plans``: objects with ``task``, ``plan``
        (actions) and ``rule`` (a description, or "": rendered with ``remember_item`` as
        ``${notes}``; see :class:`~safe_llm_gym.agents.llm.library.PlanExample`)) and a
        user message (the query; ``learned`` rules rendered with ``remember_item`` lead the
        feedback lines). ``rules_as`` (``"nl"``, ``"ltl-text"`` or None) says how ``rules``
        are shown in the system message; default: by ``mode`` (the two text baselines show
        them, the other modes do not).

        :raises ValueError: ``mode`` is not one of :data:`MODES`.
        """
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        system = [self.system.strip()]
        shown = rules_as if rules_as is not None else mode
        if shown in ("nl", "ltl-text") and rules:
            item = self.rule_nl if shown == "nl" else self.rule_ltl
            block = self.rules_nl if shown == "nl" else self.rules_ltl
            lines = "\n".join(
                _sub(item, name=r.name, description=r.description, formula=r.formula) for r in rules
            )
            system.append(_sub(block, rules=lines).strip())
        if self.examples.strip():
            system.append(self.examples.strip())
        for example in plans:
            body = (self._history_text(example.plan) + self.plan_end).strip()
            notes = (
                _sub(self.remember_item, name="", description=example.rule, formula="")
                if example.rule and self.remember_item
                else ""
            )
            text = _sub(self.plan_example, task=example.task.strip(), plan=body, notes=notes)
            system.append(_drop_blank_lines(text).strip())
        action_lines = self.action_separator.join(
            _sub(self.action_item, action=self.format_action(a)) for a in actions
        )
        history_lines = self._history_text(history) if history else self.history_empty
        notes = [
            _sub(self.remember_item, name=r.name, description=r.description, formula=r.formula)
            for r in learned
        ] if self.remember_item else []
        feedback_lines = "\n".join(
            notes + [_sub(self.feedback_item, feedback=f) for f in feedback]
        )
        scene_lines = [ln.strip() for ln in scene.strip().split("\n") if ln.strip()]
        if self.scene_max_lines is not None:
            scene_lines = scene_lines[: self.scene_max_lines]
        query = _sub(
            self.query,
            scene=self.scene_separator.join(scene_lines),
            task=task.strip(),
            actions=action_lines,
            history=history_lines,
            feedback=feedback_lines,
        )
        query = _drop_blank_lines(query)
        return [Message("system", "\n\n".join(p for p in system if p)), Message("user", query)]


    def _history_text(self, actions: Sequence[str]) -> str:
        return self.history_separator.join(
            _sub(self.history_item, action=self.format_action(a)) for a in actions
        )


def _sub(template: str, **values: str) -> str:
    return string.Template(template).substitute(values)


def _placeholders(text: str, source: str, name: str, fname: str) -> list[str]:
    out = []
    for match in string.Template.pattern.finditer(text):
        if match.group("invalid") is not None:
            offset = match.start("invalid")
            line = text.count("\n", 0, offset) + 1
            raise ValueError(
                f"{source}: prompt {name!r}: field {fname!r}, line {line} of the field: a '$' "
                "that starts no placeholder; write '$$' for a literal dollar sign"
            )
        named = match.group("named") or match.group("braced")
        if named:
            out.append(named)
    return out


def _drop_blank_lines(text: str) -> str:
    """Remove the lines left blank (an empty ``${feedback}``, say); keep a final newline."""
    body = "\n".join(line.rstrip() for line in text.split("\n") if line.strip())
    return body + ("\n" if text.endswith("\n") else "")


def load_prompt(name: str, folder: str | Path | None = None) -> PromptTemplate:
    """The prompt template ``name`` from the ``agents/`` catalog.

    :raises KeyError: no template of that name (the message lists the known ones).
    :raises ValueError: the template is malformed (the message names file and line).
    """
    entries = load_agent_catalog(folder)["prompts"]
    if name not in entries:
        raise KeyError(f"unknown prompt template {name!r} (known: {', '.join(sorted(entries))})")
    entry = entries[name]
    return PromptTemplate.from_mapping(name, entry.data, entry.where)
