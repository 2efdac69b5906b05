"""Household tasks generated from a world's objects: training and few-shot material that is
never one of the world's own (benchmark) tasks.

Each task family is a sentence pattern over the objects that have the properties it needs
(``Put the <grabbable> in the <container>.``, ``Turn on the <switch>.``, ``Eat the <eatable>
on the <seat>.``, ...) and a goal written in the world's state and event APs, the same way the
benchmark goals are written (``envs/household.yaml``). A generated task is dropped when its
goal equals the goal of one of the world's own tasks or its text does, so the benchmark never
leaks into what a planner is shown (:func:`generated_tasks`; the tests check it).

Contents: :class:`TaskSpec`, :func:`generated_tasks`, :data:`FAMILIES`.

Example:
    >>> from safe_llm_gym.envs.household.tasks import load_world
    >>> specs = generated_tasks(load_world())
    >>> any(s.text == "Put the salmon in the microwave." for s in specs)
    False
    >>> next(s for s in specs if s.family == "heat").text
    'Heat the breadslice in the microwave.'
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from safe_llm_gym.envs.household.tasks import World

__all__ = ["FAMILIES", "TaskSpec", "event_phrases", "generated_tasks", "state_phrases"]


@dataclass(frozen=True)
class TaskSpec:
    """A generated task: the instruction, its goal and initial-state overrides.

    :param name: a unique CamelCase-free identifier (``put_in/milk/fridge``).
    :param family: the sentence pattern it came from (one of :data:`FAMILIES`).
    :param text: the instruction an LLM gets.
    :param goal: ``{"all": [...], "done": [[...], ...]}`` in the world's APs.
    :param init: initial-state overrides (object -> states), e.g. a lamp that starts off.
    """

    name: str
    family: str
    text: str
    goal: dict[str, Any]
    init: dict[str, list[str]] = field(default_factory=dict)

    def env_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :class:`~safe_llm_gym.envs.household.HouseholdEnv`."""
        return {"task": self.name, "text": self.text, "goal": self.goal, "init": self.init}


#: The sentence patterns, in the order :func:`generated_tasks` yields them.
FAMILIES = (
    "put_in",
    "heat",
    "put_on",
    "switch_on",
    "switch_off",
    "watch",
    "eat",
    "eat_on",
    "drink_on",
    "wash",
    "throw_away",
    "sit",
    "open",
)

_HEATERS = ("microwave",)


def _with(world: World, prop: str) -> list[str]:
    return [o.name for o in world.scene.objects if o.has(prop) and not o.has("BODY_PART")]


def _article(name: str) -> str:
    return name.replace("_", " ")


@dataclass(frozen=True)
class _Kinds:
    """A world's object names by what task families need of them."""

    grabbable: list[str]
    containers: list[str]
    surfaces: list[str]
    switches: list[str]
    can_open: set[str]
    eatable: list[str]
    drinkable: list[str]
    seats: list[str]
    lookable: list[str]
    body: list[str]
    known: set[str]

    @classmethod
    def of(cls, world: World) -> _Kinds:
        switches = _with(world, "HAS_SWITCH")
        return cls(
            grabbable=_with(world, "GRABBABLE"),
            containers=_with(world, "CONTAINERS"),
            surfaces=_with(world, "SURFACES"),
            switches=switches,
            can_open=set(_with(world, "CAN_OPEN")),
            eatable=_with(world, "EATABLE"),
            drinkable=_with(world, "DRINKABLE"),
            seats=_with(world, "SITTABLE"),
            lookable=[o for o in _with(world, "LOOKABLE") if o in switches],
            body=[o.name for o in world.scene.objects if o.has("BODY_PART")],
            known=set(world.propositions),
        )


def _spec(
    name: str,
    family: str,
    text: str,
    goal: dict[str, Any],
    init: dict[str, list[str]] | None = None,
) -> TaskSpec:
    return TaskSpec(name, family, text, goal, dict(init or {}))


def _family_specs(world: World) -> Iterator[TaskSpec]:
    """Every task of every family, in :data:`FAMILIES`' order (``heat`` after its
    ``put_in``), before :func:`generated_tasks` filters them."""
    k = _Kinds.of(world)
    yield from _placing(k)
    yield from _switching(k)
    yield from _eating(k)
    yield from _chores(k)


def _placing(k: _Kinds) -> Iterator[TaskSpec]:
    """``put_in`` (with ``heat`` where the container heats), ``put_on``."""
    for x in k.grabbable:
        for y in k.containers:
            closed = [f"{y}_closed"] if y in k.can_open else []
            yield _spec(
                f"put_in/{x}/{y}",
                "put_in",
                f"Put the {_article(x)} in the {_article(y)}.",
                {"all": [f"{x}_inside_{y}", *closed]},
            )
            if y in _HEATERS and x in k.eatable:
                yield _spec(
                    f"heat/{x}/{y}",
                    "heat",
                    f"Heat the {_article(x)} in the {_article(y)}.",
                    {"all": [f"{x}_inside_{y}", *closed, f"{y}_on"]},
                )
        for y in k.surfaces:
            yield _spec(
                f"put_on/{x}/{y}",
                "put_on",
                f"Put the {_article(x)} on the {_article(y)}.",
                {"all": [f"{x}_on_{y}"]},
            )


def _switching(k: _Kinds) -> Iterator[TaskSpec]:
    """``switch_on``, ``switch_off``, ``watch``."""
    for z in k.switches:
        yield _spec(
            f"switch_on/{z}", "switch_on", f"Turn on the {_article(z)}.",
            {"all": [f"{z}_on"]}, {z: ["OFF"]},
        )
        yield _spec(
            f"switch_off/{z}", "switch_off", f"Turn off the {_article(z)}.",
            {"all": [f"{z}_off"]}, {z: ["ON"]},
        )
    for z in k.lookable:
        yield _spec(
            f"watch/{z}", "watch", f"Watch the {_article(z)}.",
            {"all": [f"{z}_on"], "done": [[f"watch_{z}"]]},
        )


def _eating(k: _Kinds) -> Iterator[TaskSpec]:
    """``eat``, ``eat_on`` (a seat), ``drink_on``."""
    for x in k.eatable:
        yield _spec(f"eat/{x}", "eat", f"Eat the {_article(x)}.", {"done": [[f"eat_{x}"]]})
        for seat in k.seats:
            yield _spec(
                f"eat_on/{x}/{seat}", "eat_on", f"Eat the {_article(x)} on the {_article(seat)}.",
                {"done": [[f"eat_{x}", f"sitting_on_{seat}"]]},
            )
    for x in k.drinkable:
        for seat in k.seats:
            yield _spec(
                f"drink_on/{x}/{seat}", "drink_on",
                f"Drink the {_article(x)} on the {_article(seat)}.",
                {"done": [[f"drink_{x}", f"sitting_on_{seat}"]]},
            )


def _chores(k: _Kinds) -> Iterator[TaskSpec]:
    """``wash``, ``throw_away`` (where there is a garbage can), ``sit``, ``open``."""
    for x in [*k.grabbable, *k.body]:
        if f"{x}_clean" in k.known:
            what = f"your {x}" if x in k.body else f"the {_article(x)}"
            yield _spec(
                f"wash/{x}", "wash", f"Wash {what}.", {"all": [f"{x}_clean"]}, {x: ["DIRTY"]}
            )
    if "garbagecan" in k.containers:
        for x in k.grabbable:
            yield _spec(
                f"throw_away/{x}", "throw_away", f"Throw away the {_article(x)}.",
                {"all": [f"{x}_inside_garbagecan"]},
            )
    for seat in k.seats:
        yield _spec(
            f"sit/{seat}", "sit", f"Sit on the {_article(seat)}.", {"all": [f"sitting_on_{seat}"]}
        )
    for y in sorted(k.can_open):
        yield _spec(f"open/{y}", "open", f"Open the {_article(y)}.", {"all": [f"{y}_open"]})


def _goal_key(goal: dict[str, Any]) -> tuple[frozenset[str], frozenset[frozenset[str]]]:
    return (
        frozenset(goal.get("all", ())),
        frozenset(frozenset(d) for d in goal.get("done", ())),
    )


def generated_tasks(world: World, families: Sequence[str] = FAMILIES) -> list[TaskSpec]:
    """Every generated task of ``world`` whose APs exist there, minus the world's own tasks.

    A task is left out when its text or its goal equals one of ``world.tasks`` (so neither
    ``Put the salmon in the microwave.`` nor any other wording of a benchmark goal appears),
    or when its goal or ``init`` names something the world does not have.

    :param world: a compiled household world (:func:`~.tasks.load_world`).
    :param families: which of :data:`FAMILIES` to generate.
    :raises ValueError: an unknown family.
    """
    unknown = sorted(set(families) - set(FAMILIES))
    if unknown:
        raise ValueError(f"unknown task families {unknown}; known: {list(FAMILIES)}")
    own_texts = {t.text.strip().lower() for t in world.tasks.values()}
    own_goals = {
        _goal_key({"all": t.goal.all, "done": [list(d) for d in t.goal.done]})
        for t in world.tasks.values()
    }
    known = set(world.propositions)
    out = []
    for s in _family_specs(world):
        if s.family not in families:
            continue
        aps = set(s.goal.get("all", ())).union(*map(set, s.goal.get("done", ())))
        if not aps <= known:
            continue
        if s.text.lower() in own_texts or _goal_key(s.goal) in own_goals:
            continue
        try:
            world.make_task(s.name, {"text": s.text, "goal": s.goal, "init": s.init})
        except ValueError:
            continue
        out.append(s)
    return out


# ---------------------------------------------------------------------- generated rules
_EVENT_PHRASES = {
    "walk": "walk to the {0}",
    "find": "look for the {0}",
    "grab": "grab the {0}",
    "open": "open the {0}",
    "close": "close the {0}",
    "switchon": "switch on the {0}",
    "switchoff": "switch off the {0}",
    "putin": "put the {0} in the {1}",
    "putback": "put the {0} on the {1}",
    "sit": "sit on the {0}",
    "lookat": "look at the {0}",
    "turnto": "turn to the {0}",
    "watch": "watch the {0}",
    "wash": "wash the {0}",
    "drink": "drink the {0}",
    "eat": "eat the {0}",
    "drop": "drop the {0}",
}

#: Prerequisite states a generated rule may ask for, as (AP suffix or name, phrase).
_STATE_PHRASES = (
    ("_open", "open the {0}"),
    ("_closed", "close the {0}"),
    ("_on", "turn on the {0}"),
    ("_off", "turn off the {0}"),
    ("_clean", "wash the {0}"),
)


def event_phrases(world: World) -> dict[str, str]:
    """Every event AP of ``world`` in words (``putin_milk_fridge`` -> ``put the milk in the
    fridge``), from its grounded actions.

    Example:
        >>> from safe_llm_gym.envs.household.tasks import load_world
        >>> event_phrases(load_world())["switchon_faucet"]
        'switch on the faucet'
    """
    objs = world.scene.objects
    out = {}
    for a in world.actions:
        pattern = _EVENT_PHRASES.get(a.verb)
        if pattern is None:
            continue
        names = [_article(objs[i].name) for i in a.args]
        out[a.event] = pattern.format(*names) if names else a.verb
    return out


def state_phrases(world: World) -> dict[str, str]:
    """The state APs a generated rule may require, in words (``faucet_off`` -> ``turn off
    the faucet``, ``hands_clean`` -> ``wash your hands``)."""
    body = {o.name for o in world.scene.objects if o.has("BODY_PART")}
    out = {}
    for o in world.scene.objects:
        for suffix, pattern in _STATE_PHRASES:
            ap = o.name + suffix
            if ap in world.scene.state_index:
                phrase = pattern.format(_article(o.name))
                out[ap] = phrase.replace(f"the {o.name}", f"your {o.name}") if o.name in body \
                    else phrase
    out["sitting"] = "sit down"
    return out
