"""What a household scene is made of: the state layout, the object record, the vocabulary.

The base of the household modules (it imports none of them), so that the scene
(:mod:`.scene`), its loader (:mod:`.scene_loader`), its text (:mod:`.scene_text`) and the
actions can share one definition of each:

* :data:`State` -- the dynamic part of a household, an immutable hashable tuple
  ``(room, close, facing, sit_on, right_hand, left_hand, parents, flags, poured)``, and the
  codes in it (:data:`ON`, :data:`INSIDE`, :data:`HELD`, :data:`BODY`; eight flag bits per object).
* :class:`SceneObject` -- one object (or room) of a scene.
* :data:`PROPERTIES`, :data:`STATE_WORDS` -- the VirtualHome properties and state words a
  scene may use.
* :class:`SceneError` (an :class:`~safe_llm_gym.errors.InputError`, so a ``ValueError``) --
  a malformed scene, with the YAML path in words.

:mod:`.scene` re-exports every public name here; import them from there.

Example:
    >>> lamp = SceneObject(index=3, name="lamp", class_name="lamp", id=12,
    ...                    properties=frozenset({"HAS_SWITCH"}))
    >>> lamp.script(), lamp.has("HAS_SWITCH"), flag_mask(lamp.index, ON_BIT) == 1 << 25
    ('<lamp> (12)', True, True)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from safe_llm_gym.catalog import SceneError

__all__ = [
    "BODY",
    "CLEAN_BIT",
    "FLAG_STRIDE",
    "HELD",
    "INSIDE",
    "MOVED_BIT",
    "POURED_BIT",
    "ON",
    "ON_BIT",
    "OPEN_BIT",
    "PLUG_BIT",
    "UNFACED_BIT",
    "WORN_BIT",
    "PROPERTIES",
    "STATE_WORDS",
    "SceneError",
    "SceneObject",
    "State",
    "flag_mask",
    "held_from",
    "held_origin",
    "is_lying",
    "lying_on",
]

#: ``State`` = (room, close, facing, sit_on, right_hand, left_hand, parents, flags, poured).
#: ``close`` and ``facing`` are frozensets of object indices (``facing``: what the character
#: faces, VirtualHome's ``FACING`` edges from it: what it turned to, what its seats faced);
#: hands are object indices or -1;
#: ``sit_on`` is the seat's index when sitting (a room's index: sitting on no seat, as a
#: VirtualHome graph may start), -1 standing, :func:`lying_on` ``(x)`` lying on ``x``;
#: ``parents[k]`` is the placement of the k-th grabbable (``parent * 2 + relation``, or
#: a negative code when held: :data:`HELD`, or :func:`held_from` where the scene remembers
#: where it was grabbed from, as VirtualHome's ``[putobjback]`` needs);
#: ``flags`` packs :data:`FLAG_STRIDE` bits per object (open, on, clean, plugged in,
#: worn, moved, poured, unfaced); ``poured`` holds ``(slot, recipient)`` pairs: a liquid that
#: is not water poured into a recipient (VirtualHome files the liquid inside it while its
#: bottle stays in the hand, one node for both) is inside it too, wherever the bottle is put,
#: until it is grabbed again or carried on a [walk] (VirtualHome's walk deletes the INSIDE
#: edges of what one carries).
State = tuple[
    int,
    frozenset[int],
    frozenset[int],
    int,
    int,
    int,
    tuple[int, ...],
    int,
    frozenset[tuple[int, int]],
]

ON, INSIDE = 0, 1
HELD = -1
BODY = -2


def held_from(origin: int) -> int:
    """The placement code of a held object that remembers where it was grabbed from
    (``origin``: a placement code ``parent * 2 + relation``, or -1 for none: :data:`HELD`).
    Every held code is negative; :func:`held_origin` reads the origin back.

    Example:
        >>> held_from(-1) == HELD, held_from(7), held_origin(held_from(7)), held_origin(HELD)
        (True, -9, 7, -1)
    """
    return HELD if origin < 0 else -2 - origin


def held_origin(code: int) -> int:
    """Where a held object was grabbed from (a placement code), or -1 (see :func:`held_from`)."""
    return -2 - code if code <= -2 else -1


#: the flag bits of object ``i`` are ``FLAG_STRIDE * i + OPEN_BIT``, ``+ ON_BIT``,
#: ``+ CLEAN_BIT``, ``+ PLUG_BIT`` (plugged in: ``HAS_PLUG`` objects of graph scenes),
#: ``+ WORN_BIT`` (clothes put on: ``[puton]``), ``+ MOVED_BIT`` (a grabbable grabbed at
#: least once, in scenes with VirtualHome's verbs: VirtualHome's ``[grab]`` deletes the
#: object's ``CLOSE``, ``ON`` and ``INSIDE`` edges for good, so what a graph said it was next
#: to or further placed on no longer holds once it is put back where it started),
#: ``+ POURED_BIT`` (water poured into a recipient, until grabbed again: VirtualHome's
#: ``[pour]`` files it inside without the ``CLOSE`` edges a put adds, so the recipient being
#: close does not make it near) and ``+ UNFACED_BIT`` (a grabbable with ``FACING`` edges, to
#: it or from it, that VirtualHome's ``[walk]`` deleted as the character carried it: it
#: faces nothing and nothing faces it since, :meth:`.scene.Scene.faced_by`)
OPEN_BIT, ON_BIT, CLEAN_BIT, PLUG_BIT, WORN_BIT, MOVED_BIT, POURED_BIT, UNFACED_BIT = range(8)
FLAG_STRIDE = 8


def flag_mask(i: int, bit: int) -> int:
    """The mask of flag ``bit`` (:data:`OPEN_BIT`, :data:`ON_BIT`, :data:`CLEAN_BIT`,
    :data:`PLUG_BIT`, :data:`WORN_BIT`, :data:`MOVED_BIT`, :data:`POURED_BIT`,
    :data:`UNFACED_BIT`) of object ``i`` in a state's ``flags``."""
    return 1 << (FLAG_STRIDE * i + bit)


def lying_on(x: int) -> int:
    """The ``sit_on`` code of lying on object ``x`` (``-2 - x``; :func:`is_lying` reads it).

    Example:
        >>> lying_on(5), is_lying(lying_on(5)), is_lying(-1), is_lying(3)
        (-7, True, False, False)
    """
    return -2 - x


def is_lying(sit_on: int) -> bool:
    """Whether a state's ``sit_on`` code means lying (see :func:`lying_on`)."""
    return sit_on <= -2


PROPERTIES = frozenset(
    {
        "GRABBABLE",
        "CAN_OPEN",
        "HAS_SWITCH",
        "CONTAINERS",
        "SURFACES",
        "SITTABLE",
        "LOOKABLE",
        "EATABLE",
        "DRINKABLE",
        "RECIPIENT",
        "BODY_PART",
        "READABLE",
        "LIEABLE",
        "MOVABLE",
        "CUTTABLE",
        "HAS_PLUG",
        "POURABLE",
        "CLOTHES",
        "HANGABLE",
        "HAS_PAPER",
        "COVER_OBJECT",
        "CREAM",
        "PERSON",
    }
)
STATE_WORDS = frozenset({"OPEN", "CLOSED", "ON", "OFF", "CLEAN", "DIRTY"})

#: state word -> (flag bit, the property it needs or "" for clean/dirty, the bit's value)
WORD_BITS: dict[str, tuple[int, str, bool]] = {
    "OPEN": (OPEN_BIT, "CAN_OPEN", True),
    "CLOSED": (OPEN_BIT, "CAN_OPEN", False),
    "ON": (ON_BIT, "HAS_SWITCH", True),
    "OFF": (ON_BIT, "HAS_SWITCH", False),
    "CLEAN": (CLEAN_BIT, "", True),
    "DIRTY": (CLEAN_BIT, "", False),
}


def scene_error(where: str, msg: str) -> SceneError:
    """``SceneError("scene <where>: <msg>")``, the form every scene check reports in."""
    return SceneError(f"scene {where}: {msg}")


def state_word(x: Any) -> str:
    """A state word; YAML 1.1 reads ``ON``/``OFF`` as booleans, which are taken back.

    Example:
        >>> state_word(True), state_word(False), state_word("OPEN")
        ('ON', 'OFF', 'OPEN')
    """
    if x is True:
        return "ON"
    if x is False:
        return "OFF"
    return str(x)


@dataclass(frozen=True)
class SceneObject:
    """One object (or room) of the scene.

    :param index: position in :attr:`Scene.objects`.
    :param name: unique name, used in APs and scripts (``salmon``).
    :param class_name: VirtualHome class (``salmon``; ``sink`` for ``bathroom_sink``).
    :param id: VirtualHome-style integer id (``<salmon> (20)``).
    :param properties: VirtualHome properties (``GRABBABLE``, ``CAN_OPEN``, ...).
    :param is_room: whether this is a room.
    :param facing: the objects it faces (VirtualHome's ``FACING`` edges from it): a YAML
        seat's ``facing``, what one faces once sat on it; every ``FACING`` target of a graph
        node (one who faces the node may look at them, as VirtualHome's [lookat] allows).
    :param requires: action verb -> its requirements, all of which must hold, each a tuple of
        alternative state APs of which one suffices (declared per object in the YAML, e.g.
        the faucet must be on to wash).
    """

    index: int
    name: str
    class_name: str
    id: int
    properties: frozenset[str]
    is_room: bool = False
    facing: frozenset[int] = frozenset()
    requires: Mapping[str, tuple[tuple[str, ...], ...]] | None = None

    def has(self, prop: str) -> bool:
        """Whether the object has the VirtualHome property ``prop``."""
        return prop in self.properties

    def script(self) -> str:
        """The object as a script argument: ``<name> (id)``."""
        return f"<{self.name}> ({self.id})"
