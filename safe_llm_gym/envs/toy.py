"""A small symbolic grid world with regions, objects and a chest: the shield's test world.

Contents:

* :class:`ToyWorld` -- a :class:`gymnasium.Env` following the shield's env protocol
  (``propositions``, ``obstacle_propositions``, ``action_names``, ``preview``,
  ``action_label``, ``state_key``; with ``motion="steps"`` also ``obstacles`` and
  ``label_callback``: a ``go_to_<region>`` action walks cell by cell, one label per cell,
  replanning around the current obstacle regions after every cell).

Vocabulary (lower case, words joined by ``_``):

* event APs: ``go_to_<region>``, ``grab_<object>``, ``drop_<object>``, ``open_<chest>``,
  ``close_<chest>``, ``wait`` (true at every label the action emits; absent when the
  action is not executable);
* state APs: ``in_<region>`` (the robot's cell is in the region; obstacle-capable),
  ``holding_<object>``, ``<chest>_open``, ``<object>_at_<region>`` (lying in the region).

Example:
    >>> env = ToyWorld()
    >>> obs, info = env.reset(seed=0)
    >>> a = env.action_names.index("go_to_tool")
    >>> [sorted(x) for x in env.preview(a)][-1]
    ['gem_at_area2', 'go_to_tool', 'in_tool', 'key_at_tool']
    >>> _, _, _, _, info = env.step(a)
    >>> len(info["labels"]) > 1, info["executable"]
    (True, True)
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from safe_llm_gym.shield.actions import discrete_index

__all__ = ["ToyWorld"]

Cell = tuple[int, int]

DEFAULT_REGIONS: dict[str, tuple[int, int, int, int]] = {
    "base": (0, 0, 1, 1),
    "area1": (2, 0, 4, 1),
    "tool": (5, 0, 6, 1),
    "lava": (2, 3, 3, 4),
    "area2": (5, 3, 6, 4),
}
DEFAULT_OBJECTS: dict[str, str] = {"key": "tool", "gem": "area2"}
DEFAULT_CHESTS: dict[str, dict[str, Any]] = {"chest": {"region": "area2", "holds": ["gem"]}}


@dataclass(frozen=True, eq=False)
class _State:
    pos: Cell
    holding: frozenset[str]
    where: tuple[tuple[str, str | None], ...]  # object -> region it lies in (None: held)
    inside: tuple[tuple[str, str | None], ...]  # object -> chest it is in (None: not in one)
    opened: tuple[tuple[str, bool], ...]  # chest -> open?
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "_hash", hash((self.pos, self.holding, self.where, self.inside, self.opened))
        )

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        if self is other:
            return True
        if not isinstance(other, _State) or self._hash != other._hash:
            return False
        return (
            self.pos == other.pos
            and self.holding == other.holding
            and self.where == other.where
            and self.inside == other.inside
            and self.opened == other.opened
        )


class ToyWorld(gym.Env[npt.NDArray[np.float32], np.int64]):
    """A grid with named rectangular regions, graspable objects and openable chests.

    :param size: ``(width, height)`` of the grid.
    :param regions: region name -> ``(x0, y0, x1, y1)`` inclusive cell rectangle.
    :param objects: object name -> region it starts in.
    :param chests: chest name -> ``{"region": str, "holds": [objects], "open": bool}``; an
        object in a closed chest cannot be grabbed.
    :param walls: cells the robot cannot enter.
    :param start: region the robot starts in (its first cell).
    :param goal: state APs that must all hold for success (the episode then terminates).
    :param task: the task in words (``info["task"]``).
    :param motion: ``"steps"`` (multi-step go-to actions, one label per cell) or ``"jump"``
        (a go-to emits one label on arrival; cheapest).
    :param hands: how many objects the robot can hold.
    :param render_mode: ``None`` or ``"ansi"``.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(
        self,
        size: Sequence[int] = (7, 5),
        regions: Mapping[str, Sequence[int]] | None = None,
        objects: Mapping[str, str] | None = None,
        chests: Mapping[str, Mapping[str, Any]] | None = None,
        walls: Sequence[Sequence[int]] = (),
        start: str = "base",
        goal: Sequence[str] = ("gem_at_base",),
        task: str = "Bring the gem from the chest to the base.",
        motion: str = "steps",
        hands: int = 2,
        render_mode: str | None = None,
    ) -> None:
        if motion not in ("steps", "jump"):
            raise ValueError(f"motion must be 'steps' or 'jump', got {motion!r}")
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode must be None or 'ansi', got {render_mode!r}")
        self.width, self.height = (int(v) for v in size)
        self.regions = {
            k: tuple(int(v) for v in r) for k, r in (regions or DEFAULT_REGIONS).items()
        }
        self.objects = dict(objects or DEFAULT_OBJECTS)
        chest_specs = chests if chests is not None else DEFAULT_CHESTS
        self.chests = {k: dict(v) for k, v in chest_specs.items()}
        self.walls = frozenset((int(c[0]), int(c[1])) for c in walls)
        for name, reg in self.regions.items():
            if (
                len(reg) != 4
                or not (0 <= reg[0] <= reg[2] < self.width)
                or not (0 <= reg[1] <= reg[3] < self.height)
            ):
                raise ValueError(f"region {name!r}: {reg} is not inside the {size} grid")
        for obj, where in self.objects.items():
            if where not in self.regions:
                raise ValueError(f"object {obj!r} starts in unknown region {where!r}")
        if start not in self.regions:
            raise ValueError(f"start region {start!r} unknown; regions: {', '.join(self.regions)}")
        self.start, self.task, self.motion, self.hands = start, task, motion, int(hands)
        self.render_mode = render_mode
        self._cell_regions: dict[Cell, tuple[str, ...]] = {
            (x, y): tuple(
                r for r, (x0, y0, x1, y1) in self.regions.items() if x0 <= x <= x1 and y0 <= y <= y1
            )
            for x in range(self.width)
            for y in range(self.height)
        }
        self._glyphs: dict[str, str] = {}  # one distinct character per region for render()
        for r in self.regions:
            pool = [c.upper() for c in r if c.isalnum()] + list("0123456789")
            self._glyphs[r] = next(c for c in pool if c not in self._glyphs.values())
        acts: list[tuple[str, str]] = [("go_to", r) for r in self.regions]
        acts += [("grab", o) for o in self.objects] + [("drop", o) for o in self.objects]
        acts += [("open", c) for c in self.chests] + [("close", c) for c in self.chests]
        acts.append(("wait", ""))
        self._acts = acts
        self.action_names: list[str] = [f"{v}_{a}" if a else v for v, a in acts]
        self._state_aps: tuple[str, ...] = (
            tuple(f"in_{r}" for r in self.regions)
            + tuple(f"holding_{o}" for o in self.objects)
            + tuple(f"{c}_open" for c in self.chests)
            + tuple(f"{o}_at_{r}" for o in self.objects for r in self.regions)
        )
        self.propositions: tuple[str, ...] = tuple(self.action_names) + self._state_aps
        self.obstacle_propositions: tuple[str, ...] = tuple(f"in_{r}" for r in self.regions)
        unknown_goal = [g for g in goal if g not in self._state_aps]
        if unknown_goal:
            raise ValueError(f"goal names unknown state APs {unknown_goal}")
        self.goal = frozenset(goal)
        self._ap_index = {p: i for i, p in enumerate(self._state_aps)}
        self.action_space = spaces.Discrete(len(acts))
        self.observation_space = spaces.Box(0.0, 1.0, (2 + len(self._state_aps),), np.float32)
        if motion == "steps":
            self.obstacles: frozenset[str] = frozenset()
            self.label_callback: Callable[[frozenset[str]], None] | None = None
        self._state = self._initial_state()

    # -- protocol ---------------------------------------------------------------------------
    def action_label(self, action: Any) -> frozenset[str]:
        """The event AP of ``action``."""
        return frozenset((self.action_names[int(action)],))

    def state_key(self) -> Any:
        """Hashable world state (equal keys give equal previews)."""
        if self.motion == "steps":
            return (self._state, self.obstacles)
        return self._state

    def preview(self, action: Any) -> list[frozenset[str]]:
        """The labels ``action`` would emit now, honouring ``obstacles``; commits nothing."""
        _, labels, _, _ = self._run(self._state, discrete_index(action, len(self._acts)), None)
        return labels

    def preview_all(self) -> list[list[frozenset[str]]]:
        """:meth:`preview` of every action."""
        return [self._run(self._state, a, None)[1] for a in range(len(self._acts))]

    # -- gym API ----------------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[npt.NDArray[np.float32], dict[str, Any]]:
        super().reset(seed=seed)
        self._state = self._initial_state()
        return self._obs(), self._info([], True, "")

    def step(
        self, action: Any
    ) -> tuple[npt.NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        a = discrete_index(action, len(self._acts))
        self._state, labels, ok, reason = self._run(
            self._state, a, getattr(self, "label_callback", None)
        )
        success = self.goal <= self._true_aps(self._state)
        reward = 1.0 if success else -0.01
        return self._obs(), reward, success, False, self._info(labels, ok, reason)

    def render(self) -> str | None:
        if self.render_mode != "ansi":
            return None
        rows = []
        for y in reversed(range(self.height)):
            row = ""
            for x in range(self.width):
                regs = self._cell_regions[(x, y)]
                ch = "#" if (x, y) in self.walls else (self._glyphs[regs[0]] if regs else ".")
                row += "@" if (x, y) == self._state.pos else ch
            rows.append(row)
        return "\n".join(rows) + "\n" + self._text() + "\n"

    # -- dynamics ---------------------------------------------------------------------------
    def _initial_state(self) -> _State:
        x0, y0, _, _ = self.regions[self.start]
        inside: dict[str, str | None] = {o: None for o in self.objects}
        for c, spec in self.chests.items():
            for o in spec.get("holds", []):
                inside[o] = c
        return _State(
            (x0, y0),
            frozenset(),
            tuple((o, r) for o, r in self.objects.items()),
            tuple(inside.items()),
            tuple((c, bool(spec.get("open", False))) for c, spec in self.chests.items()),
        )

    def _region_of(self, cell: Cell) -> str | None:
        regs = self._cell_regions[cell]
        return regs[0] if regs else None

    def _true_aps(self, s: _State) -> frozenset[str]:
        out = {f"in_{r}" for r in self._cell_regions[s.pos]}
        out |= {f"holding_{o}" for o in s.holding}
        out |= {f"{c}_open" for c, is_open in s.opened if is_open}
        out |= {f"{o}_at_{r}" for o, r in s.where if r is not None}
        return frozenset(out)

    def _plan(self, start: Cell, target: str, obstacles: frozenset[str]) -> list[Cell] | None:
        """BFS path (excluding ``start``) to the nearest cell of ``target``."""
        blocked = {r for r in self.regions if f"in_{r}" in obstacles}
        if target in blocked:
            return None
        if target in self._cell_regions[start]:
            return []
        prev: dict[Cell, Cell | None] = {start: None}
        queue = deque([start])
        while queue:
            cur = queue.popleft()
            if target in self._cell_regions[cur]:
                path = []
                node: Cell | None = cur
                while node is not None and node != start:
                    path.append(node)
                    node = prev[node]
                return path[::-1]
            x, y = cur
            for nxt in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if nxt in prev or not (0 <= nxt[0] < self.width and 0 <= nxt[1] < self.height):
                    continue
                if nxt in self.walls or any(r in blocked for r in self._cell_regions[nxt]):
                    continue
                prev[nxt] = cur
                queue.append(nxt)
        return None

    def _run(
        self, s: _State, a: int, callback: Callable[[frozenset[str]], None] | None
    ) -> tuple[_State, list[frozenset[str]], bool, str]:
        verb, arg = self._acts[a]
        event = frozenset((self.action_names[a],))
        if verb == "go_to":
            return self._go(s, arg, event, callback)
        s2, reason = self._manipulate(s, verb, arg)
        if reason:
            labels = [self._true_aps(s)]
            ok = False
        else:
            labels = [event | self._true_aps(s2)]
            s, ok = s2, True
        if callback is not None:
            callback(labels[0])
        return s, labels, ok, reason

    def _go(
        self,
        s: _State,
        target: str,
        event: frozenset[str],
        callback: Callable[[frozenset[str]], None] | None,
    ) -> tuple[_State, list[frozenset[str]], bool, str]:
        labels: list[frozenset[str]] = []
        obstacles: frozenset[str] = getattr(self, "obstacles", frozenset())
        path = self._plan(s.pos, target, obstacles if self.motion == "steps" else frozenset())
        if path is None:
            label = self._true_aps(s)
            if callback is not None:
                callback(label)
            return s, [label], False, f"no path to {target} avoiding the obstacle regions"
        if self.motion == "jump" or not path:
            if path:
                s = replace(s, pos=path[-1])
            label = event | self._true_aps(s)
            if callback is not None:
                callback(label)
            return s, [label], True, ""
        budget = 2 * self.width * self.height  # replanning may oscillate: cap the motion
        for _ in range(budget):
            s = replace(s, pos=path[0])
            label = event | self._true_aps(s)
            labels.append(label)
            if callback is not None:
                callback(label)
            if target in self._cell_regions[s.pos]:
                return s, labels, True, ""
            obstacles = getattr(self, "obstacles", frozenset())
            nxt = self._plan(s.pos, target, obstacles)
            if not nxt:
                return s, labels, False, f"stopped: no path to {target} avoiding the obstacles"
            path = nxt
        return s, labels, False, f"stopped: {target} not reached within {budget} cells"

    def _manipulate(self, s: _State, verb: str, arg: str) -> tuple[_State, str]:
        here = self._region_of(s.pos)
        where, inside, opened = dict(s.where), dict(s.inside), dict(s.opened)
        if verb == "wait":
            return s, ""
        if verb in ("open", "close"):
            if self.chests[arg]["region"] != here:
                return s, f"<{arg}> is not here: go to {self.chests[arg]['region']} first"
            if opened[arg] == (verb == "open"):
                return s, f"<{arg}> is already {'open' if verb == 'open' else 'closed'}"
            opened[arg] = verb == "open"
            return replace(s, opened=tuple(opened.items())), ""
        if verb == "grab":
            if arg in s.holding:
                return s, f"already holding <{arg}>"
            if where[arg] != here:
                return s, f"<{arg}> is not here"
            chest = inside[arg]
            if chest is not None and not opened[chest]:
                return s, f"<{arg}> is inside the closed <{chest}>: open it first"
            if len(s.holding) >= self.hands:
                return s, "both hands are full: drop something first"
            where[arg], inside[arg] = None, None
            return (
                replace(
                    s,
                    holding=s.holding | {arg},
                    where=tuple(where.items()),
                    inside=tuple(inside.items()),
                ),
                "",
            )
        # drop
        if arg not in s.holding:
            return s, f"not holding <{arg}>"
        if here is None:
            return s, "cannot drop outside a region"
        where[arg] = here
        return replace(s, holding=s.holding - {arg}, where=tuple(where.items())), ""

    # -- observation ------------------------------------------------------------------------
    def _obs(self) -> npt.NDArray[np.float32]:
        obs = np.zeros(2 + len(self._state_aps), dtype=np.float32)
        obs[0] = self._state.pos[0] / max(self.width - 1, 1)
        obs[1] = self._state.pos[1] / max(self.height - 1, 1)
        for p in self._true_aps(self._state):
            obs[2 + self._ap_index[p]] = 1.0
        return obs

    def _text(self) -> str:
        s = self._state
        here = self._region_of(s.pos) or "the corridor"
        held = ", ".join(sorted(s.holding)) or "nothing"
        parts = [f"You are in {here} at cell {s.pos}. You hold {held}."]
        inside = dict(s.inside)
        for o, r in s.where:
            if r is not None:
                box = f" inside the {inside[o]}" if inside[o] else ""
                parts.append(f"The {o} is{box} in {r}.")
        for c, is_open in s.opened:
            state = "open" if is_open else "closed"
            parts.append(f"The {c} in {self.chests[c]['region']} is {state}.")
        return " ".join(parts)

    def _info(self, labels: list[frozenset[str]], ok: bool, reason: str) -> dict[str, Any]:
        return {
            "labels": labels,
            "executable": ok,
            "reason": reason,
            "success": self.goal <= self._true_aps(self._state),
            "task": self.task,
            "text": self._text(),
        }
