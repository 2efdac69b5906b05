"""The household scene as text for an LLM (what :meth:`.scene.Scene.describe` returns).

Contents:

* :class:`SceneText` -- every text variant of every object of one scene, worked out once,
  and :meth:`SceneText.describe`, which then only looks them up (memoised per state, and per
  room and the few flag bits its fixed objects show).

Example:
    >>> from safe_llm_gym.envs.household.scene import Scene
    >>> scene = Scene.from_dict({"rooms": ["kitchen"], "objects": [
    ...     {"name": "fridge", "room": "kitchen", "properties": ["CAN_OPEN", "CONTAINERS"]},
    ...     {"name": "apple", "inside": "fridge", "properties": ["GRABBABLE"]}]})
    >>> print(SceneText(scene).describe(scene.initial_state()))
    You are in the kitchen.
    You hold: nothing.
    Near you: nothing.
    kitchen: fridge (closed); apple inside fridge.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from safe_llm_gym.envs.household.model import (
    CLEAN_BIT,
    FLAG_STRIDE,
    INSIDE,
    ON,
    ON_BIT,
    OPEN_BIT,
    State,
)

if TYPE_CHECKING:
    from safe_llm_gym.envs.household.scene import Scene

__all__ = ["SceneText"]

#: how many states (and rooms' fixed parts) each memo keeps before it starts again
_MEMO = 4096

#: per room: (the flag bits an object's text shows, its text for every combination of them)
_Variants = list[tuple[tuple[int, ...], tuple[str, ...]]]


class SceneText:
    """The text of one scene's states.

    :param scene: the scene (its objects, rooms and placement must not change afterwards).
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        #: state -> text, the last few thousand states (benchmarks clear it to time the rest)
        self.cache: dict[State, str] = {}
        self._room_cache: dict[tuple[int, int], tuple[str, ...]] = {}
        self._prepare_static()
        self._prepare_grabbables()

    def describe(self, state: State) -> str:
        """Where the character is, what is near, every object (see :meth:`.Scene.describe`)."""
        text = self.cache.get(state)
        if text is not None:
            return text
        scene = self.scene
        objs = scene.objects
        room, _close, facing, sit_on, rh, lh, _parents, flags, poured = state
        near = sorted(scene.near_set(state) - scene.body_parts)
        lines = [f"You are in the {objs[room].name}."]
        if sit_on >= 0:
            on = "" if objs[sit_on].is_room else f" on the {objs[sit_on].name}"
            lines.append(f"You are sitting{on}.")
        elif sit_on <= -2:  # lying (model.lying_on)
            lines.append(f"You are lying on the {objs[-2 - sit_on].name}.")
        hands = [objs[h].name for h in (rh, lh) if h >= 0]
        lines.append("You hold: " + (", ".join(hands) if hands else "nothing") + ".")
        if facing:
            lines.append(f"You face the {', '.join(objs[f].name for f in sorted(facing))}.")
        body = [
            f"your {objs[b].name} are "
            + ("clean" if flags >> (FLAG_STRIDE * b + CLEAN_BIT) & 1 else "dirty")
            for b in sorted(scene.body_parts)
            if scene.has_clean[b]
        ]
        if body:
            lines.append(("; ".join(body) + ".").capitalize())
        lines.append("Near you: " + (", ".join(objs[i].name for i in near) or "nothing") + ".")
        for slot, dest in sorted(poured):  # milk poured from the bottle one holds
            g = objs[scene.grabbables[slot]].name
            lines.append(f"The {g} you poured is in the {objs[dest].name}.")
        per_room = self._grabbables_by_room(state)
        for r in scene.rooms:
            fixed = self._fixed(r, flags)
            lines.append(f"{objs[r].name}: " + "; ".join(fixed + tuple(per_room[r])) + ".")
        text = "\n".join(lines)
        if len(self.cache) >= _MEMO:
            self.cache.clear()
        self.cache[state] = text
        return text

    def _grabbables_by_room(self, state: State) -> dict[int, list[str]]:
        """The text of every grabbable, per room it is in."""
        scene = self.scene
        objs = scene.objects
        room, flags = state[0], state[7]
        per_room: dict[int, list[str]] = {r: [] for r in scene.rooms}
        for slot, code in enumerate(state[6]):
            texts, clean_bit = self._grab_text[slot]
            clean = flags >> clean_bit & 1 if clean_bit >= 0 else 0
            if code < 0:
                per_room[room].append(texts[clean][-1])
                continue
            p = code >> 1
            text = texts[clean].get(code)
            if text is None:  # on/in something that is no surface/container (graph scenes)
                where = "on" if code & 1 == ON else "inside"
                text = texts[clean][-1].replace(" in your hand", f" {where} {objs[p].name}")
            per_room[scene.room_of(state, p)].append(text)
        return per_room

    def _fixed(self, r: int, flags: int) -> tuple[str, ...]:
        """The text of room ``r``'s fixed objects, memoised on the flag bits they show."""
        key = (r, flags & self._room_mask[r])
        fixed = self._room_cache.get(key)
        if fixed is None:
            parts = list(self._room_prefix[r])
            for bits, variants in self._static_by_room[r]:
                k = 0
                for j, bit in enumerate(bits):
                    k |= (flags >> bit & 1) << j
                parts.append(variants[k])
            fixed = tuple(parts)
            if len(self._room_cache) >= _MEMO:
                self._room_cache.clear()
            self._room_cache[key] = fixed
        return fixed

    def _prepare_static(self) -> None:
        """Every text variant of every fixed object (furniture, appliances), per room."""
        scene = self.scene
        objs = scene.objects
        static = []
        for o in objs:
            if o.is_room or o.has("BODY_PART") or o.has("GRABBABLE"):
                continue
            words = []
            if o.has("CAN_OPEN"):
                words.append((FLAG_STRIDE * o.index + OPEN_BIT, "open", "closed"))
            if o.has("HAS_SWITCH"):
                words.append((FLAG_STRIDE * o.index + ON_BIT, "on", "off"))
            if scene.has_clean[o.index]:
                words.append((FLAG_STRIDE * o.index + CLEAN_BIT, "clean", "dirty"))
            p = scene.static_parent[o.index]
            where = f" on {objs[p].name}" if p >= 0 and not objs[p].is_room else ""
            variants = []
            for k in range(1 << len(words)):
                parts = [w[1] if k >> j & 1 else w[2] for j, w in enumerate(words)]
                variants.append(o.name + (f" ({', '.join(parts)})" if parts else "") + where)
            bits = tuple(w[0] for w in words)
            static.append((scene.static_room[o.index], bits, tuple(variants)))
        # objects without state words never change their text: one prefix string per room
        stateless: dict[int, list[str]] = {r: [] for r in scene.rooms}
        for r, bits, variant_texts in static:
            if not bits:
                stateless[r].append(variant_texts[0])
        self._room_prefix: dict[int, tuple[str, ...]] = {
            r: ("; ".join(v),) if v else () for r, v in stateless.items()
        }
        self._static_by_room: dict[int, _Variants] = {r: [] for r in scene.rooms}
        self._room_mask: dict[int, int] = {r: 0 for r in scene.rooms}
        for r, bits, variant_texts in static:
            if bits:
                self._static_by_room[r].append((bits, variant_texts))
                for bit in bits:
                    self._room_mask[r] |= 1 << bit

    def _prepare_grabbables(self) -> None:
        """Every text of every grabbable: per clean bit, per placement code (-1: held)."""
        scene = self.scene
        objs = scene.objects
        grab = []
        for g in scene.grabbables:
            o = objs[g]
            clean_bit = FLAG_STRIDE * g + CLEAN_BIT if scene.has_clean[g] else -1
            per_clean = []
            for clean in (0, 1):
                name = o.name
                if clean_bit >= 0:
                    name += " (clean)" if clean else " (dirty)"
                texts: dict[int, str] = {-1: name + " in your hand"}
                for r in scene.rooms:
                    texts[r * 2 + INSIDE] = name + " on the floor"
                for c in scene.containers:
                    texts[c * 2 + INSIDE] = f"{name} inside {objs[c].name}"
                for sf in scene.surfaces:
                    texts[sf * 2 + ON] = f"{name} on {objs[sf].name}"
                per_clean.append(texts)
            grab.append((tuple(per_clean), clean_bit))
        self._grab_text = tuple(grab)
