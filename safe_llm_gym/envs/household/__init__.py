"""Household world: a symbolic VirtualHome-like home with the paper's Table I tasks.

Contents:

* :class:`HouseholdEnv` -- the Gymnasium env (``SafeLLM/Household-<Task>-v0``).
* :class:`Scene`, :class:`SceneError` -- the scene model (:mod:`.scene`; the state layout
  and object record it shares with the other modules in :mod:`.model`, its loader's checks
  in :mod:`.scene_loader`, its text for an LLM in :mod:`.scene_text`).
* :func:`parse_script_line`, :func:`ground_actions`, :data:`VERBS`, :class:`ScriptError` --
  actions in VirtualHome script form (:mod:`.actions`).
* :func:`transition` -- the symbolic executor: each verb's VirtualHome preconditions and
  effects (:mod:`.executor`).
* :class:`World`, :class:`Task`, :class:`Goal`, :func:`load_world` -- the world file
  (``envs/household.yaml``: scene + tasks) (:mod:`.tasks`).
* :mod:`.virtualhome` -- the bridge to VirtualHome's own symbolic executor
  (``evolving_graph``, optional extra ``[virtualhome]``): scenes exported as VirtualHome
  environment graphs, action sequences run in both executors and compared step by step
  (on the random scenes and action sequences of :mod:`.random_scenes`).
* :mod:`.graph` -- VirtualHome environment graphs and program files as scenes and scripts;
  :mod:`.generate` -- generated (non-benchmark) tasks.
* :mod:`.eai` -- EAI's VirtualHome tasks as envs (``SafeLLM/VirtualHome-<Title>_<id>-v0``,
  from the installed ``eai-eval``); :mod:`.eai_goals` -- their temporal-logic goals parsed and
  compiled into goal monitors.

Checked against VirtualHome: ``tests/worlds/test_virtualhome.py`` runs random action
sequences (every verb) on the benchmark scene, on generated scenes and on VirtualHome's own
graphs in ours and in ``evolving_graph``
(``ScriptExecutor`` on the exported graph) and compares, after every step, executability and
every state AP; ``python bench/virtualhome.py`` does 10,000 steps and prints the count
(``--steps 10000``: 0 undocumented in 22,000 steps), and runs VirtualHome's 518 programs on
their own graphs: 516 execute to the end in ours as in ``evolving_graph``, and their final
states agree on every label AP in all 516 (commit ``e5ae6f8``). Where
VirtualHome's semantics were sane and ours differed, ours follows it (walking to a box makes
what is inside it close; a dropped object stays close; one faces what a faced seat faces;
one faces a set of things, to which ``[sit]`` adds what the seat faces (in scenes with
VirtualHome's verbs), what a faced thing faces may be looked at, and what one carries on a
``[walk]`` loses its ``FACING`` edges both ways, :data:`~.model.UNFACED_BIT`;
a seat takes :data:`~.executor.SEAT_CAPACITY` things; in graph scenes one puts things on
other grabbables, a bookmark on a novel, what a body part lies next to, hair on the couch,
is near after a ``[walk]`` to an object, a put object and its host are close both
ways, as VirtualHome's put edges make them, a grabbed object loses for good what the graph
said it was next to or further placed on, even once put back where it started, and water
poured into a recipient is inside it but not close to it: :data:`~.model.MOVED_BIT`,
:data:`~.model.POURED_BIT`; milk or soap poured from its bottle is inside the recipient
while the bottle stays in the hand, wherever the bottle is put, until it is grabbed again
or carried on a ``[walk]``, VirtualHome's one node for a liquid and its bottle: the
state's ``poured`` pairs). The remaining differences are
deliberate (:data:`.virtualhome.DELIBERATE`, each disagreement is tagged with its name):

* ``requires`` -- a scene's per-object ``requires`` preconditions (the faucet runs to wash
  the plate, the microwave door is shut to switch it on, the TV is on to watch it) are
  ours; VirtualHome has none and executes such an action where ours refuses it.
* ``held_object_room`` -- VirtualHome's ``[walk]`` files what the character holds under the
  room it walked *from* (it reads the room before the move), and putting the object down
  adds the new room without removing the old one, so a later ``[walk]``/``[find]`` to that
  object may take the character to a room the object is not in (and ``[watch]`` may find
  it in another room). Ours keeps a held object with the character and a put-down object
  in one room.
* ``body_parts`` -- VirtualHome's ``[walk]`` to a room leaves the character close to nothing,
  not even its own hands, so ``[wash] <hands>`` right after entering a room fails there;
  ours keeps body parts always at hand (what they lie next to, hair on a couch, is near
  while the character is close to anything, as after VirtualHome's walks to objects).
* ``stale_seat`` -- VirtualHome never removes the character's ``ON`` edge to a seat
  (``[standup]`` only drops the ``SITTING`` state): after sitting on two seats it sits on
  both, and a one-person seat sat on (or a bed lain on) before counts the character as an
  occupant and refuses ``[sit]``/``[lie]``. Ours sits or lies on one thing at a time.
* ``stale_grab`` -- after ``[pour]`` of water or ``[puton]`` of clothes VirtualHome still
  remembers the object as grabbed: it refuses to ``[grab]`` it again (and "executes" a
  ``[putobjback]`` of it, changing nothing); ours does not.
* ``worn_near`` -- VirtualHome finds worn clothes near while the character is close to
  itself (a self-``CLOSE`` edge its ``[grab]`` of something on the floor adds); ours finds
  them near from ``[puton]`` to the next ``[walk]``.
* ``grab_neighbour`` -- VirtualHome's ``[grab]`` of a thing lying on nothing (a chair, a mat,
  a remote control on the floor) makes the character close to the first of the thing's
  ``CLOSE`` targets as a Python set of node ids iterates them (and so near that one's
  neighbours). Ours picks the same (:meth:`~.scene.Scene.grab_neighbour`: a real set built
  with the ids in the order VirtualHome's edge lookup inserts them, the character first
  where it is close, then the graph's edge order, less what was moved). What is left is the
  set's history, which ours does not keep: VirtualHome's set keeps its hash table across
  walks and state copies, so after a ``[walk]`` away and back the character's id goes in
  after the ids read before and may lose its slot to one of them (tagged in 0 of the 516
  programs and 0 of the 22,000 random steps: ``python bench/virtualhome.py --steps
  10000``; ``tests/worlds/test_virtualhome.py`` builds a walk away and back).
* ``floor_putobjback`` -- VirtualHome's ``[putobjback]`` of a thing grabbed off the floor
  puts it back ``CLOSE`` to what its ``[grab]`` made the character close to (a neighbour,
  or the character itself), and once that is no longer close (after a ``[walk]``) changes
  nothing, the thing staying in the hand; ours drops it on the floor where one stands.
* ``facing_core`` -- in YAML scenes with the benchmark's core verbs only
  (``envs/household.yaml``, which has no ``facing_`` APs) ours makes ``[sit]`` face what the
  seat faces and nothing else, as the benchmark always has; VirtualHome's ``[sit]`` adds
  it to what one faced, so after ``[turnto] <x>``, ``[sit] <chair>`` it still lets one
  ``[lookat]``/``[watch]`` ``<x>`` where ours refuses. (Scenes with VirtualHome's verbs add
  them as VirtualHome does.)
* ``nesting_cycle`` -- VirtualHome lets one put a plate on a tray that lies on that plate;
  ours refuses to put an object on or in something that lies on or in it.
* ``carried_contents`` -- VirtualHome's ``[walk]`` deletes every ``INSIDE`` edge of what the
  character carries, those into it too: water poured into a glass in one's hand is no
  longer inside it (nor near) after the next walk; ours keeps it inside.

Verbs (:data:`VERBS`; what each needs and does: the table in :mod:`.executor`): the
eighteen core ones (``walk find grab open close switchon switchoff putin putback sit standup
lookat turnto watch wash drink eat drop``) are the benchmark's action space (YAML scenes
ground only them, so ``envs/household.yaml``'s 746 actions are unchanged); VirtualHome
graph scenes (and YAML scenes that say ``verbs: all``) also ground ``touch pointat type read
push pull move squeeze cut greet sleep wakeup lie wipe pour plugin plugout putobjback puton
putoff`` (``[rinse]``/``[scrub]`` are ``[wash]``, ``[run]`` is ``[walk]``, ``[release]`` is
``[drop]``, ``[puton] <x> <y>`` is ``[putback]``). States: open/closed, on/off, clean/dirty,
plugged in/out (graph scenes' ``HAS_PLUG`` objects that state it), worn (clothes), where
each grabbable is (grabbables may lie on or in grabbable plates and baskets; grabbing one
leaves its contents in the room), where a held object was grabbed from (graph scenes:
``[putobjback]``), the character sitting (on a seat, or on none as some VirtualHome graphs
start) or lying. Not modelled: doors (VirtualHome refuses to walk through a closed one; ours
walks anywhere), putting things on static objects that are neither surfaces nor containers
(VirtualHome puts anything on anything), geometry, more than one character.

AP vocabulary (``HouseholdEnv(...).propositions``): one event AP per grounded action,
``<verb>_<object>[_<object>]`` (``walk_kitchen``, ``grab_salmon``,
``putin_salmon_microwave``, ``standup``), and the state APs ``in_<room>``, ``sitting``,
``sitting_on_<seat>``, ``holding_<o>``, ``near_<o>``, ``<o>_open``/``<o>_closed``,
``<o>_on``/``<o>_off``, ``<o>_clean``/``<o>_dirty``, ``<o>_plugged_in``/``<o>_plugged_out``
(graph scenes), ``<o>_inside_<container>``, ``<o>_on_<surface>``; in scenes with
VirtualHome's verbs (graph scenes, ``verbs: all``) also ``lying``, ``lying_on_<o>``,
``facing_<o>`` and ``wearing_<o>`` (VirtualHome's ``LYING`` state, its character's ``ON``
and ``FACING`` edges, clothes ``ON`` it), and placements on or in any container or surface.

Example:
    >>> env = HouseholdEnv(task="WatchTV")
    >>> "watch_tv" in env.propositions and "sitting_on_sofa" in env.propositions
    True
"""

from safe_llm_gym.envs.household.actions import (
    VERBS,
    GroundAction,
    ScriptError,
    ground_actions,
    parse_script_line,
)
from safe_llm_gym.envs.household.env import HouseholdEnv
from safe_llm_gym.envs.household.executor import transition
from safe_llm_gym.envs.household.scene import Scene, SceneError, SceneObject, State
from safe_llm_gym.envs.household.tasks import Goal, Task, World, load_world

__all__ = [
    "VERBS",
    "Goal",
    "GroundAction",
    "HouseholdEnv",
    "Scene",
    "SceneError",
    "SceneObject",
    "ScriptError",
    "State",
    "Task",
    "World",
    "ground_actions",
    "load_world",
    "parse_script_line",
    "transition",
]
