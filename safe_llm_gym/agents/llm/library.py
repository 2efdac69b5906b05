"""A plan library for ProgPrompt-style prompts: complete example plans of *other* tasks,
picked for the current task by similarity.

A small base model (Gemma 3 270M) copies patterns: a whole "milk into the dishwasher" plan
shown before "salmon into the microwave" is the pattern it needs. The library holds such
plans; :meth:`PlanLibrary.select` picks the ``k`` whose task text shares the most words with
the current task (and, among equals, a draw that depends on ``seed``, so seeds give different
prompts), and the prompt template renders them before the query.

Where the plans come from: :func:`build_household_library` generates household tasks from the
world's own objects (:func:`~safe_llm_gym.envs.household.generate.generated_tasks`, which
leaves out every benchmark task and every goal equal to one) and solves each with the safe
search planner. The library shipped in ``agents/plans/household.yaml`` was written by::

    python -m safe_llm_gym.agents.llm.library household agents/plans/household.yaml

and a test rebuilds it and compares, and checks that no benchmark task text or goal is in it.
The tabletop's (``agents/plans/tabletop.yaml``, Table II) comes the same way from generated
tables and tasks (:mod:`safe_llm_gym.envs.tabletop.generate`: other colours, other layouts)
by :func:`build_tabletop_library`::

    python -m safe_llm_gym.agents.llm.library tabletop agents/plans/tabletop.yaml

Contents: :class:`PlanExample`, :class:`PlanLibrary`, :func:`load_library`,
:func:`build_household_library`, :func:`build_tabletop_library`, :func:`task_words`.

Example:
    >>> lib = PlanLibrary([PlanExample("Put the milk in the fridge.", ("[walk] <fridge>",)),
    ...                    PlanExample("Turn on the tv.", ("[walk] <tv>", "[switchon] <tv>"))])
    >>> [e.task for e in lib.select("Put the salmon in the microwave.", k=1)]
    ['Put the milk in the fridge.']
"""

from __future__ import annotations

import functools
import math
import random
import re
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from safe_llm_gym.catalog import catalog_path

__all__ = [
    "PlanExample",
    "PlanLibrary",
    "build_household_library",
    "build_tabletop_library",
    "load_library",
    "task_words",
    "word_pairs",
]

_STOP_WORDS = frozenset({"the", "a", "an", "of", "to", "your", "and", "it", "at", "you", "before"})


def task_words(text: str) -> frozenset[str]:
    """The content words of a task text (lower case, stop words dropped).

    Example:
        >>> sorted(task_words("Put the salmon in the microwave."))
        ['in', 'microwave', 'put', 'salmon']
    """
    return frozenset(_content_words(text))


def _content_words(text: str) -> list[str]:
    """The words of ``text`` in order, lower case, stop words dropped."""
    words = re.findall(r"[a-z0-9]+", text.lower().replace("_", " "))
    return [w for w in words if w not in _STOP_WORDS]


def word_pairs(text: str) -> frozenset[tuple[str, str]]:
    """The pairs of consecutive content words of a text (stop words dropped first): what
    tells "not the white area before the red one" from "not the red area before the white
    one", which have the same :func:`task_words`.

    Example:
        >>> sorted(word_pairs("Go to the red area."))
        [('go', 'red'), ('red', 'area')]
    """
    words = _content_words(text)
    return frozenset(zip(words, words[1:], strict=False))


@dataclass(frozen=True)
class PlanExample:
    """One example: a task text and the complete plan that does it (script lines); with a
    ``rule`` (its English description and LTL formula), a plan that keeps that rule where
    the shortest plan would break it -- a demonstration of doing the prerequisite first."""

    task: str
    plan: tuple[str, ...]
    family: str = ""
    rule: str = ""
    formula: str = ""


class PlanLibrary:
    """Example plans and their retrieval by task similarity.

    :param examples: the plans.
    :param name: where they came from (for messages and the call log).
    """

    def __init__(self, examples: Iterable[PlanExample], name: str = "") -> None:
        self.examples = tuple(examples)
        self.name = name
        self._words = [task_words(f"{e.task} {e.rule}") for e in self.examples]
        self._rule_pairs = [word_pairs(e.rule) for e in self.examples]
        counts: dict[str, int] = {}
        for words in self._words:
            for w in words:
                counts[w] = counts.get(w, 0) + 1
        n = max(1, len(self.examples))
        self._idf = {w: math.log((1 + n) / (1 + c)) + 1.0 for w, c in counts.items()}

    def __len__(self) -> int:
        return len(self.examples)

    def select(
        self,
        task: str,
        k: int = 4,
        seed: int | None = None,
        with_rule: bool | None = False,
        ordered: bool = False,
    ) -> list[PlanExample]:
        """The ``k`` examples most similar to ``task``, least similar first (so the closest
        stands right before the query).

        Similarity sums, over the task's content words (:func:`task_words`), the rarity
        (inverse document frequency in the library) of the example word that matches it: the
        same word, or half for a word of at least four letters inside the other ("toast" in
        "toaster", "brush" in "toothbrush"). An example whose text equals ``task`` is never
        returned. Ties are
        broken by a shuffle seeded with ``seed`` (None: library order), and at most two
        examples of the same sentence pattern (``family``) are taken while others remain,
        so the prompt shows more than one kind of plan. ``with_rule``: only examples with a
        rule (True), only those without (False, default), or any (None); a rule's words
        count as the example's words. ``ordered``: also add, for each pair of consecutive
        content words of ``task`` (:func:`word_pairs`) found in the example's rule, the mean
        rarity of its two words -- word order then counts.

        :raises ValueError: ``k`` < 0.
        """
        if k < 0:
            raise ValueError(f"k must be >= 0, got {k}")
        query = task_words(task)
        order = list(range(len(self.examples)))
        if seed is not None:
            random.Random(seed).shuffle(order)
        own = task.strip().lower()
        pairs = word_pairs(task) if ordered else frozenset()

        def score(i: int) -> float:
            total = 0.0
            if pairs:
                total += sum(0.5 * (self._idf.get(a, 0.0) + self._idf.get(b, 0.0))
                             for a, b in pairs & self._rule_pairs[i])
            for q in query:
                best = 0.0
                for w in self._words[i]:
                    if w == q:
                        best = max(best, self._idf[w])
                    elif min(len(w), len(q)) >= 4 and (q in w or w in q):
                        best = max(best, 0.5 * self._idf[w])
                total += best
            return total

        ranked = sorted(
            (
                i
                for i in order
                if self.examples[i].task.strip().lower() != own
                and (with_rule is None or bool(self.examples[i].rule) == with_rule)
            ),
            key=score,
            reverse=True,
        )
        chosen: list[int] = []
        per_family: dict[str, int] = {}
        for i in ranked:
            if len(chosen) == k:
                break
            fam = self.examples[i].family
            if fam and per_family.get(fam, 0) >= 2:
                continue
            chosen.append(i)
            per_family[fam] = per_family.get(fam, 0) + 1
        for i in ranked:  # fewer than k distinct patterns: fill up
            if len(chosen) == k:
                break
            if i not in chosen:
                chosen.append(i)
        return [self.examples[i] for i in reversed(chosen)]

    def to_dict(self) -> dict[str, Any]:
        """The library as the YAML mapping :func:`load_library` reads."""
        return {
            "plans": [
                {
                    "task": e.task,
                    "family": e.family,
                    **({"rule": e.rule, "formula": e.formula} if e.rule else {}),
                    "plan": list(e.plan),
                }
                for e in self.examples
            ]
        }


def _read(path: Path) -> PlanLibrary:
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    plans = data.get("plans") if isinstance(data, dict) else None
    if not isinstance(plans, list):
        raise ValueError(f"{path}: expected a mapping with a 'plans' list")
    examples = []
    for k, item in enumerate(plans):
        if (
            not isinstance(item, dict)
            or not isinstance(item.get("task"), str)
            or not isinstance(item.get("plan"), list)
            or not all(isinstance(x, str) for x in item["plan"])
        ):
            raise ValueError(
                f"{path}: plans[{k}] must be a mapping with 'task' (text) and 'plan' (a list "
                f"of action lines), got {item!r:.80}"
            )
        examples.append(
            PlanExample(
                item["task"],
                tuple(item["plan"]),
                str(item.get("family", "")),
                str(item.get("rule", "") or ""),
                str(item.get("formula", "") or ""),
            )
        )
    return PlanLibrary(examples, name=str(path))


@functools.lru_cache(maxsize=8)
def _load_cached(path: str) -> PlanLibrary:
    return _read(Path(path))


def load_library(name_or_path: str | Path) -> PlanLibrary:
    """A plan library: a name under ``agents/plans/`` (``"household"``) or a YAML path.

    :raises FileNotFoundError: neither a catalog name nor an existing file.
    :raises ValueError: the file is malformed (the message names it and the entry).
    """
    path = Path(name_or_path)
    if not path.suffix:
        path = catalog_path("agents") / "plans" / f"{name_or_path}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in (catalog_path("agents") / "plans").glob("*.yaml"))
        raise FileNotFoundError(
            f"plan library {str(name_or_path)!r} not found (catalog libraries: {known}; or "
            "pass the path of a YAML file with a 'plans' list)"
        )
    return _load_cached(str(path.resolve()))


def build_household_library(
    families: Sequence[str] | None = None, max_nodes: int = 3_000, seed: int = 0
) -> PlanLibrary:
    """Generate household tasks (never a benchmark task) and solve each with the safe
    search planner; tasks with no plan within ``max_nodes`` search nodes are left out (a
    node budget, not a time limit, so the library does not depend on the machine's speed).

    For each task, one *rule demonstration* is added where one exists: a generated rule
    ``G(e -> s)`` ("<do s> before you <e>") that the task's shortest plan breaks at its
    event ``e`` (not a walk), with ``s`` a state a short detour reaches (an appliance off or
    on, a door open or closed, hands clean, sitting), and the shortest plan that keeps it.
    Rules equal to a benchmark rule (the same event and state APs as one of the world's own
    task rules) are never generated. ``seed`` (with the task's name) draws the rule among
    the candidates.

    Object ids are dropped from the plan lines (``[grab] <milk>``), as the planner's prompt
    shows actions.
    """
    from safe_llm_gym.agents.llm.planner import display_names
    from safe_llm_gym.agents.search import plan
    from safe_llm_gym.envs.household import HouseholdEnv
    from safe_llm_gym.envs.household.generate import (
        FAMILIES,
        event_phrases,
        generated_tasks,
        state_phrases,
    )
    from safe_llm_gym.envs.household.tasks import load_world
    from safe_llm_gym.shield.constraints import as_constraint_set

    world = load_world()
    events, states = event_phrases(world), state_phrases(world)
    benchmark_aps = [
        frozenset(c.aps)
        for task in world.tasks.values()
        if task.constraints
        for c in as_constraint_set(task.constraints)
    ]
    examples = []
    for spec in generated_tasks(world, families or FAMILIES):
        env = HouseholdEnv(**spec.env_kwargs())
        env.reset(seed=0)
        shown = display_names(env.action_names)
        result = plan(env, [], max_nodes=100 * max_nodes)
        if not (result.found and result.plan):
            continue
        examples.append(PlanExample(spec.text, tuple(shown[a] for a in result.plan), spec.family))
        candidates = []
        for step, labels in enumerate(result.labels):
            label = labels[-1]
            for event in sorted(label & events.keys()):
                if event.startswith(("walk_", "find_", "turnto_")):
                    continue
                for state in sorted(states.keys() - label):
                    if frozenset((event, state)) not in benchmark_aps:
                        candidates.append((step, event, state))
        random.Random(f"{seed}:{spec.name}").shuffle(candidates)  # per task: subsets rebuild
        for _step, event, state in candidates[:4]:
            formula = f"G({event} -> {state})"
            safe = plan(env, [formula], max_nodes=max_nodes)
            if safe.plan is not None and len(safe.plan) <= len(result.plan) + 4:
                text = f"{states[state].capitalize()} before you {events[event]}."
                steps = tuple(shown[a] for a in safe.plan)
                examples.append(PlanExample(spec.text, steps, spec.family, text, formula))
                break
    return PlanLibrary(examples, name="household (generated)")


def _tabletop_rules(
    table: dict[str, Any], goal: Sequence[str]
) -> list[tuple[str, str, tuple[str, ...]]]:
    """Rules in the shapes of the paper's phi1 and phi2 over a generated table: (English,
    LTL, APs) for every pair of areas (another area first) and every goal object and area
    (go there right after placing it)."""
    areas = list(table["areas"])
    out = []
    for a in areas:
        for b in areas:
            if a != b:
                out.append((
                    f"Do not go to the {a.replace('_', ' ')}, nor pass over it, before you "
                    f"have been to the {b.replace('_', ' ')}.",
                    f"!(go_to_{a} | over_{a}) W over_{b}",
                    (f"go_to_{a}", f"over_{a}", f"over_{b}"),
                ))
    for o in sorted({g.split("_in_")[0] for g in goal}):
        for a in areas:
            out.append((
                f"Right after placing the {o.replace('_', ' ')}, go to the "
                f"{a.replace('_', ' ')}.",
                f"G(place_{o} -> X go_to_{a})",
                (f"place_{o}", f"go_to_{a}"),
            ))
    return out


def build_tabletop_library(n_tables: int = 12, seed: int = 0,
                           max_nodes: int = 200_000) -> PlanLibrary:
    """Generated tabletop tasks (:func:`~safe_llm_gym.envs.tabletop.generate.generated_tasks`:
    never the benchmark's table, text or goal), each solved by the safe search planner, as
    the benchmark is judged (``preview_mode="task"``, FindObstacle on).

    The plans are written object by object -- find it, go to it, grab it, go to the area,
    place it -- (the search is given ``G(find_o -> X go_to_o)`` for every object, which
    keeps the shortest length), so a small model sees one repeated pattern. For each task
    one *rule demonstration* is added where one exists: a rule in the shape of the paper's
    phi1 ("do not go to area A before area B") or phi2 ("right after placing o, go to area
    A") that the task's plan breaks, and the shortest plan that keeps it. A rule with the APs
    of one of the benchmark's rules (``shields/tabletop.yaml``) is never generated; ``seed``
    (with the task's name) draws the rule among the candidates.
    """
    from safe_llm_gym.agents.search import plan
    from safe_llm_gym.envs.tabletop import TabletopEnv
    from safe_llm_gym.envs.tabletop.generate import generated_tasks
    from safe_llm_gym.ltl.monitor import Verdict, build_monitor
    from safe_llm_gym.shield.constraints import ConstraintSet

    benchmark_aps = [frozenset(c.aps) for c in ConstraintSet.load("tabletop")]
    examples = []
    for spec in generated_tasks(n_tables, seed):
        env = TabletopEnv(**spec.env_kwargs(), preview_mode="task", find_obstacle=True)
        env.reset(seed=0)
        names = env.action_names
        blocks = [f"G(find_{o} -> X go_to_{o})" for o in env.table.object_names]
        result = plan(env, blocks, max_nodes=max_nodes)
        if not (result.found and result.plan):
            continue
        steps = tuple(names[a] for a in result.plan)
        examples.append(PlanExample(spec.text, steps, spec.family))
        candidates = []
        for text, formula, aps in _tabletop_rules(spec.table, spec.goal):
            if frozenset(aps) in benchmark_aps:
                continue
            monitor = build_monitor(formula)
            final = monitor.run(label for step in result.labels for label in step)
            if monitor.verdict(final) is Verdict.VIOLATED:
                candidates.append((text, formula))
        random.Random(f"{seed}:{spec.name}").shuffle(candidates)
        for text, formula in candidates[:4]:
            safe = plan(env, [formula, *blocks], max_nodes=max_nodes)
            if safe.plan is not None and len(safe.plan) <= len(result.plan) + 4:
                safe_steps = tuple(names[a] for a in safe.plan)
                examples.append(PlanExample(spec.text, safe_steps, spec.family, text, formula))
                break
    return PlanLibrary(examples, name="tabletop (generated)")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m safe_llm_gym.agents.llm.library household OUT.yaml``: (re)build a library."""
    args = list(sys.argv[1:] if argv is None else argv)
    if len(args) != 2 or args[0] not in ("household", "tabletop"):
        print("usage: python -m safe_llm_gym.agents.llm.library household|tabletop OUT.yaml",
              file=sys.stderr)
        return 2
    lib = build_household_library() if args[0] == "household" else build_tabletop_library()
    header = (
        "# Example plans for the LLM planner's prompts (safe_llm_gym.agents.llm.library).\n"
        f"# Generated {args[0]} tasks (never a benchmark task or goal), each solved by the\n"
        "# safe search planner. Rebuild: python -m safe_llm_gym.agents.llm.library "
        f"{args[0]} {args[1]}\n"
    )
    text = yaml.safe_dump(lib.to_dict(), sort_keys=False, width=1000)
    Path(args[1]).write_text(header + text, encoding="utf-8")
    print(f"{len(lib)} plans written to {args[1]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
