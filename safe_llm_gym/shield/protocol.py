"""The contract between an env and the shield, as types, and the one check of it.

Contents:

* :data:`Label`, :data:`Info`, :data:`EnvStepReturn`, :data:`StepReturn`,
  :data:`ResetReturn` -- the shared type aliases (a label is the set of AP names true at one
  step).
* :class:`ShieldableEnv` -- what :class:`~safe_llm_gym.shield.ShieldWrapper` needs of
  ``env.unwrapped`` (or of a wrapper, for ``propositions``): the AP vocabulary, and a
  ``step`` whose info reports the labels it emitted (:func:`labels_of`).
* The optional members, one protocol each: :class:`Previewable` (``preview``),
  :class:`BatchPreviewable` (``preview_all``), :class:`StateKeyed` (``state_key``),
  :class:`EventLabelled` (``action_label``), :class:`NamedActions` (``action_names``,
  ``action_index``); and ``default_fallback`` (the fallback the shield uses when given
  none).
* :class:`MotionEnv` -- an env whose actions run several motion steps: obstacles in
  (``obstacles``, set by the shield from FindObstacle before and during the action), regions
  out (each motion step's label passed to ``label_callback`` as it is emitted).
* :func:`check_shieldable` -- checks an env against all of that once and returns the
  :class:`EnvContract` it follows, or raises :class:`ShieldContractError` naming the env's
  class and every member that is missing or wrong, with what it should be.

Example:
    >>> import gymnasium as gym
    >>> import safe_llm_gym.envs
    >>> contract = check_shieldable(gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="off"))
    >>> contract.motion, contract.preview, contract.propositions[:2]
    (True, True, ('go_to_base', 'go_to_area1'))
    >>> check_shieldable(gym.make("CartPole-v1"))
    Traceback (most recent call last):
    ...
    safe_llm_gym.shield.protocol.ShieldContractError: CartPoleEnv does not follow the \
shield's env contract:
    - has no 'propositions' attribute: it should be the AP vocabulary, a sequence of str, on \
env.unwrapped or a wrapper; pass propositions= or wrap the env in \
safe_llm_gym.shield.LabellingWrapper
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, SupportsFloat, TypeAlias, runtime_checkable

from safe_llm_gym.errors import InputError

__all__ = [
    "BatchPreviewable",
    "EnvContract",
    "EnvStepReturn",
    "EventLabelled",
    "Info",
    "Label",
    "MotionEnv",
    "NamedActions",
    "Previewable",
    "ResetReturn",
    "ShieldContractError",
    "ShieldableEnv",
    "StateKeyed",
    "StepReturn",
    "as_label",
    "check_shieldable",
    "labels_of",
]

Label: TypeAlias = frozenset[str]
"""A label: the set of AP names true at one step."""
Info: TypeAlias = dict[str, Any]
"""A step's or a reset's info dict."""
EnvStepReturn: TypeAlias = tuple[Any, SupportsFloat, bool, bool, Info]
"""What a (shieldable) env's ``step`` returns: Gymnasium's five-tuple."""
StepReturn: TypeAlias = tuple[Any, float, bool, bool, Info]
"""What :meth:`ShieldWrapper.step <safe_llm_gym.shield.ShieldWrapper.step>` returns."""
ResetReturn: TypeAlias = tuple[Any, Info]
"""What ``reset`` returns: the observation and the info."""


class ShieldContractError(InputError):
    """An env does not follow the shield's env contract (see :func:`check_shieldable`)."""


@runtime_checkable
class ShieldableEnv(Protocol):
    """The one required member: ``propositions``, the AP vocabulary rules may use.

    Its ``step`` must also report ``info["labels"]`` (every label it emitted, in order) or
    ``info["label"]`` (see :func:`labels_of`); a dict in ``info["shield_extra"]`` is merged
    into the step's ``info["shield"]``.
    """

    propositions: Sequence[str]


@runtime_checkable
class Previewable(Protocol):
    """``preview(action)``: the labels ``action`` would emit now, changing nothing.

    Without it the shield simulates each candidate on a deep copy of the env.
    """

    def preview(self, action: Any) -> Iterable[Iterable[str]]: ...


@runtime_checkable
class BatchPreviewable(Protocol):
    """``preview_all()``: the labels of every discrete action at once (a speed-up)."""

    def preview_all(self) -> Iterable[Iterable[Iterable[str]]]: ...


@runtime_checkable
class StateKeyed(Protocol):
    """``state_key()``: equal keys promise equal previews (the shield then caches them)."""

    def state_key(self) -> Hashable: ...


@runtime_checkable
class EventLabelled(Protocol):
    """``action_label(action)``: the event APs of an action (true while it executes)."""

    def action_label(self, action: Any) -> Iterable[str]: ...


@runtime_checkable
class NamedActions(Protocol):
    """``action_names`` (the script text of each discrete action) and ``action_index``."""

    action_names: Sequence[str]

    def action_index(self, line: str) -> int: ...


@runtime_checkable
class MotionEnv(Protocol):
    """Multi-step motion actions: obstacles in, regions out.

    The shield sets ``obstacles`` (FindObstacle's regions, a subset of
    ``obstacle_propositions``) before each action and after each motion step, and sets
    ``label_callback``; the env calls it with each motion step's label as it is emitted (then
    replans around the new ``obstacles``) and still reports every label in
    ``info["labels"]``.
    """

    obstacle_propositions: Sequence[str]
    label_callback: Callable[[Label], None] | None

    @property
    def obstacles(self) -> frozenset[str]: ...

    @obstacles.setter
    def obstacles(self, value: Iterable[str]) -> None: ...


@dataclass(frozen=True)
class EnvContract:
    """What :func:`check_shieldable` found: the vocabulary and the optional members present.

    :param env_name: the class name of ``env.unwrapped``.
    :param propositions: the AP vocabulary.
    :param obstacle_propositions: the APs FindObstacle may report (``()`` when none).
    :param action_names: the discrete actions' script text, or None.
    :param preview: ``preview`` is there (else: deep-copy simulation).
    :param preview_all: ``preview_all`` is there.
    :param state_key: ``state_key`` is there.
    :param action_label: ``action_label`` is there.
    :param action_index: ``action_index`` is there.
    :param motion: the env is a :class:`MotionEnv`.
    :param default_fallback: the env's ``default_fallback`` (the
        :class:`~safe_llm_gym.shield.Fallback` the shield uses when given none), or None.
    """

    env_name: str
    propositions: tuple[str, ...]
    obstacle_propositions: tuple[str, ...]
    action_names: Sequence[str] | None
    preview: bool
    preview_all: bool
    state_key: bool
    action_label: bool
    action_index: bool
    motion: bool
    default_fallback: Any = None


_METHODS = {
    "preview": "preview(action) -> the list of labels the action would emit now",
    "preview_all": "preview_all() -> the labels of every discrete action",
    "state_key": "state_key() -> a hashable key (equal keys: equal previews)",
    "action_label": "action_label(action) -> the action's event APs",
    "action_index": "action_index(line: str) -> the index of the action with that text",
}


def _names(value: Any, member: str, what: str, problems: list[str]) -> tuple[str, ...] | None:
    """``value`` as a tuple of str, or None after adding a problem to ``problems``."""
    if isinstance(value, str) or not isinstance(value, Iterable):
        problems.append(f"'{member}' is {type(value).__name__} {value!r:.60}: it should be {what}")
        return None
    items = tuple(value)
    bad = [x for x in items if not isinstance(x, str)]
    if bad:
        problems.append(f"'{member}' holds {bad[0]!r} ({type(bad[0]).__name__}): it should be "
                        f"{what}")
        return None
    return items


def _wrapper_attr(env: Any, name: str) -> Any:
    """``env``'s attribute ``name`` from its wrappers or the base env; None when absent."""
    getter = getattr(env, "get_wrapper_attr", None)
    try:
        return getter(name) if getter is not None else getattr(env, name, None)
    except AttributeError:
        return None


def check_shieldable(
    env: Any,
    *,
    propositions: Sequence[str] | None = None,
    obstacle_propositions: Sequence[str] | None = None,
) -> EnvContract:
    """Check ``env`` against the shield's env contract, once; say everything that is wrong.

    ``propositions``, ``obstacle_propositions`` and ``action_names`` are looked up through
    the wrappers (a :class:`~safe_llm_gym.shield.LabellingWrapper` supplies them), the other
    members on ``env.unwrapped``. A member set to ``None`` counts as absent.

    :param env: a Gymnasium env (wrapped or not).
    :param propositions: the AP vocabulary, if the env publishes none (overrides it).
    :param obstacle_propositions: the obstacle-capable APs, overriding the env's.
    :returns: the :class:`EnvContract` the env follows.
    :raises ShieldContractError: (an :class:`~safe_llm_gym.errors.InputError`) naming the
        env's class and, one line each, every missing or ill-typed member and what it should
        be.
    """
    base = getattr(env, "unwrapped", env)
    problems: list[str] = []
    props_value = propositions if propositions is not None else _wrapper_attr(
        env, "propositions")
    vocab: tuple[str, ...] | None = ()
    if props_value is None:
        problems.append(
            "has no 'propositions' attribute: it should be the AP vocabulary, a sequence of "
            "str, on env.unwrapped or a wrapper; pass propositions= or wrap the env in "
            "safe_llm_gym.shield.LabellingWrapper"
        )
    else:
        vocab = _names(props_value, "propositions", "the AP vocabulary, a sequence of str",
                       problems)
    obst_value = (obstacle_propositions if obstacle_propositions is not None
                  else _wrapper_attr(env, "obstacle_propositions"))
    obst = _names(obst_value or (), "obstacle_propositions",
                  "the obstacle-capable APs, a sequence of str", problems)
    names = _wrapper_attr(env, "action_names")
    if names is not None and (isinstance(names, str) or not isinstance(names, Sequence)):
        problems.append(f"'action_names' is {type(names).__name__}: it should be a sequence "
                        "of str, one per discrete action")
    found: dict[str, bool] = {}
    for member, signature in _METHODS.items():
        value = getattr(base, member, None)
        found[member] = callable(value)
        if value is not None and not callable(value):
            problems.append(f"'{member}' is {type(value).__name__}, not a method: it should be "
                            f"{signature} (or None: absent)")
    default_fallback = _wrapper_attr(env, "default_fallback")
    if default_fallback is not None and not callable(default_fallback):
        problems.append(f"'default_fallback' is {type(default_fallback).__name__}: it should "
                        "be a Fallback, fallback(proposed, safe_mask, shield) -> action | None")
    has_obstacles, has_callback = hasattr(base, "obstacles"), hasattr(base, "label_callback")
    if has_obstacles != has_callback:
        have, lack = (("obstacles", "label_callback") if has_obstacles
                      else ("label_callback", "obstacles"))
        problems.append(f"has '{have}' but no '{lack}': a motion env needs both (settable "
                        "'obstacles', the regions to avoid, and 'label_callback', called with "
                        "each motion step's label)")
    name = type(base).__name__
    if problems:
        lines = "\n".join(f"- {p}" for p in problems)
        raise ShieldContractError(f"{name} does not follow the shield's env contract:\n{lines}")
    assert vocab is not None and obst is not None
    return EnvContract(
        env_name=name,
        propositions=vocab,
        obstacle_propositions=obst,
        action_names=names,
        preview=found["preview"],
        preview_all=found["preview_all"],
        state_key=found["state_key"],
        action_label=found["action_label"],
        action_index=found["action_index"],
        motion=has_obstacles and has_callback,
        default_fallback=default_fallback,
    )


def as_label(label: Iterable[str]) -> Label:
    """Normalise any iterable of AP names to a :data:`Label` (a ``frozenset``).

    :raises TypeError: ``label`` is a string (a common slip for ``{name}``).

    Example:
        >>> sorted(as_label(["b", "a", "a"]))
        ['a', 'b']
    """
    if isinstance(label, frozenset):
        return label
    if isinstance(label, str):
        raise TypeError(f"a label is a set of AP names, not a string: got {label!r}")
    return frozenset(label)


def labels_of(info: Info) -> list[Label]:
    """The labels a step emitted, from ``info["labels"]`` (or ``info["label"]``).

    :raises KeyError: the info has neither key (a shielded env must report its labels).

    Example:
        >>> labels_of({"labels": [{"a"}, {"b"}]}) == [frozenset("a"), frozenset("b")]
        True
    """
    labels = info.get("labels")
    if labels is not None:
        if type(labels) is list and (
            (len(labels) == 1 and type(labels[0]) is frozenset)
            or all(type(x) is frozenset for x in labels)
        ):
            return labels
        return [as_label(x) for x in labels]
    if "label" in info:
        return [as_label(info["label"])]
    raise KeyError(
        "the env's step() info has neither 'labels' nor 'label': a shielded env must report "
        f"the AP labels it emits (info keys: {sorted(info)})"
    )
