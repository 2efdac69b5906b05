"""``lint``: every diagnostic of a rule file, against an env's AP vocabulary.

Unlike loading a shield (which stops at the first error), :func:`lint_rules` collects all
findings of a ``shields/*.yaml`` file (or one set of it, ``FILE.yaml:SET``):

* **error** -- the file does not load (bad YAML, bad LTL: located); a rule names an AP the env
  does not publish (with the closest known names); a rule is unsatisfiable (it forbids
  everything); rules that are jointly unsatisfiable (a smallest conflicting subset, per set
  when the file has ``sets``, else over all rules);
* **warning** -- a rule can never be violated at run time (no bad prefix, e.g. ``G F p``: it
  restricts nothing), a valid rule, an ``obstacles`` AP the env does not publish;
* **info** -- each rule's class in the temporal hierarchy (from
  :func:`safe_llm_gym.ltl.diagnose`).

Contents: :class:`Finding`, :func:`lint_rules`, :func:`env_propositions`,
:func:`format_findings`.

Example:
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "r.yaml"
    >>> _ = p.write_text("rules:\\n  - {name: r, ltl: G !in_lav}\\n")
    >>> [f.level for f in lint_rules(p, propositions=["in_lava"])]
    ['error', 'info']
    >>> "unknown proposition 'in_lav' (closest known: 'in_lava')" in str(
    ...     lint_rules(p, propositions=["in_lava"])[0])
    True
"""

from __future__ import annotations

import difflib
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["LEVELS", "Finding", "env_propositions", "format_findings", "lint_rules"]

LEVELS = ("error", "warning", "info")


@dataclass(frozen=True)
class Finding:
    """One diagnostic.

    :param level: ``"error"``, ``"warning"`` or ``"info"``.
    :param where: ``file:line:column`` (or the file) it is about.
    :param message: what is wrong and how to fix it.
    :param rule: the rule it is about ("" for file- or set-level findings).
    """

    level: str
    where: str
    message: str
    rule: str = ""

    def __str__(self) -> str:
        text = self.message.replace("\n", "\n    ")
        return f"{self.where}: {self.level}: {text}"


def env_propositions(env_id: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``(propositions, obstacle_propositions)`` of a registered env (built unshielded).

    :raises ValueError: unknown env id (with close registered ids).
    """
    import gymnasium as gym

    import safe_llm_gym.envs  # noqa: F401 -- registers the catalog

    if env_id not in gym.registry:
        close = difflib.get_close_matches(env_id, list(gym.registry), n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise ValueError(f"env {env_id!r} is not registered{hint}")
    kwargs: dict[str, Any] = {}
    if env_id.startswith("SafeLLM/"):
        kwargs["shield_mode"] = "off"
    env = gym.make(env_id, **kwargs)
    try:
        base: Any = env.unwrapped
        props = tuple(getattr(base, "propositions", ()) or ())
        obst = tuple(getattr(base, "obstacle_propositions", ()) or ())
    finally:
        env.close()
    if not props:
        raise ValueError(f"env {env_id!r} publishes no 'propositions' (not a labelled env)")
    return props, obst


def _set_names(path: Path) -> list[str]:
    from safe_llm_gym.catalog import LocatedDict, load_located

    doc = load_located(str(path))
    sets = doc.get("sets") if isinstance(doc, LocatedDict) else None
    return [str(k) for k in sets] if isinstance(sets, dict) else []


def _rule_findings(rules: Any, source: Path, vocab: tuple[str, ...] | None,
                   findings: list[Finding]) -> list[str]:
    """Each rule's findings (unknown APs, diagnostics) into ``findings``; the names of the
    satisfiable rules."""
    from safe_llm_gym.ltl import diagnose

    known = frozenset(vocab or ())
    order = {level: i for i, level in enumerate(LEVELS)}
    usable = []
    for c in rules:
        where = c.where or str(source)
        head = f"rule {c.name!r} ({c.ltl})"
        bad_aps = sorted(c.aps - known) if vocab is not None else []
        for ap in bad_aps:
            close = difflib.get_close_matches(ap, vocab or (), n=3, cutoff=0.5)
            hint = (f"closest known: {', '.join(repr(x) for x in close)}" if close
                    else f"the env knows: {', '.join(sorted(known))}")
            findings.append(Finding("error", where,
                                    f"{head} uses unknown proposition {ap!r} ({hint})", c.name))
        try:
            d = diagnose(c.formula)
        except ValueError as exc:  # e.g. more APs than the formal core handles
            findings.append(Finding("error", where, f"{head}: cannot be analysed: {exc}",
                                    c.name))
            continue
        for level, message in sorted(d.messages, key=lambda m: order.get(m[0], 3)):
            findings.append(Finding(level, where, f"{head}: {message}", c.name))
        if d.satisfiable:
            usable.append(c.name)
    return usable


def _conflict_findings(rules: Any, text: str, source: Path, usable: list[str],
                       findings: list[Finding]) -> None:
    """The joint-satisfiability finding of each set of the file (or of the one set asked
    for) into ``findings``."""
    from safe_llm_gym.shield import ConstraintError, ConstraintSet

    groups: list[tuple[str, Any]] = []
    names = _set_names(source) if ":" not in text.replace("\\", "/").rsplit("/", 1)[-1] else []
    if names:
        for name in names:
            try:
                groups.append((f"set {name!r}", ConstraintSet.load(f"{source}:{name}")))
            except (ConstraintError, KeyError) as exc:
                findings.append(Finding("error", str(source), _message(exc)))
    else:
        groups.append((f"the rules of {rules.name or source.name}", rules))
    for label, group in groups:
        subset = group.select([n for n in group.names if n in usable])
        if len(subset) < 2:
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            core = subset.conflict()
        for w in caught:  # e.g. a group too large to check jointly
            findings.append(Finding("warning", str(source), f"{label}: {w.message}"))
        if core is not None:
            listed = ", ".join(f"{c.name!r} ({c.ltl})" for c in core)
            where = core[0].where or str(source)
            findings.append(Finding(
                "error", where,
                f"{label} are jointly unsatisfiable: no behaviour satisfies all of them, so the "
                f"shield would forbid everything; a smallest conflicting subset: {listed}. Drop "
                "or weaken one of them."))


def _obstacle_findings(rules: Any, source: Path, vocab: tuple[str, ...],
                       obstacle_aps: tuple[str, ...], findings: list[Finding]) -> None:
    """Findings about the file's obstacle APs against the env's vocabulary."""
    for ap in sorted(rules.obstacles):
        if ap not in vocab:
            close = difflib.get_close_matches(ap, vocab, n=3, cutoff=0.5)
            hint = f" (closest known: {', '.join(repr(x) for x in close)})" if close else ""
            findings.append(Finding("warning", str(source),
                                    f"obstacle AP {ap!r} is not a proposition of the env"
                                    f"{hint}; FindObstacle can never report it"))
        elif obstacle_aps and ap not in obstacle_aps:
            findings.append(Finding("info", str(source),
                                    f"obstacle AP {ap!r} is not one of the env's "
                                    "obstacle_propositions; the shield adds it"))


def _message(exc: BaseException) -> str:
    """A loader error's text (a :class:`KeyError`'s message, not its repr)."""
    return str(exc.args[0] if isinstance(exc, KeyError) and exc.args else exc)


def lint_rules(
    ref: str | Path,
    env_id: str | None = None,
    propositions: Sequence[str] | None = None,
) -> list[Finding]:
    """All findings of the rule file ``ref`` (``FILE.yaml``, ``FILE.yaml:SET`` or a catalog
    reference such as ``household:salmon``), errors first within each rule.

    :param ref: the rule file or reference.
    :param env_id: check APs against this registered env's vocabulary.
    :param propositions: the vocabulary, instead of ``env_id``; neither: APs are not checked.
    :returns: the findings; a file that does not load is one error finding.
    """
    from safe_llm_gym.shield import ConstraintError, ConstraintSet

    text = str(ref)
    try:
        rules = ConstraintSet.load(ref if isinstance(ref, Path) else text)
    except (ConstraintError, FileNotFoundError, KeyError) as exc:
        return [Finding("error", text, _message(exc))]
    source = Path(rules.source) if rules.source else Path(text)
    vocab: tuple[str, ...] | None = None
    obstacle_aps: tuple[str, ...] = ()
    if propositions is not None:
        vocab = tuple(propositions)
    elif env_id is not None:
        vocab, obstacle_aps = env_propositions(env_id)
    findings: list[Finding] = []
    usable = _rule_findings(rules, source, vocab, findings)
    _conflict_findings(rules, text, source, usable, findings)
    if vocab is not None:
        _obstacle_findings(rules, source, vocab, obstacle_aps, findings)
    return findings


def format_findings(findings: Iterable[Finding], show_info: bool = True) -> str:
    """One line per finding and a closing count line."""
    items = list(findings)
    lines = [str(f) for f in items if show_info or f.level != "info"]
    errors = sum(f.level == "error" for f in items)
    warnings = sum(f.level == "warning" for f in items)
    lines.append(f"{errors} error(s), {warnings} warning(s)")
    return "\n".join(lines)
