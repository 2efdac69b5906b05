"""The LLM planner: one action at a time, with the paper's correction loop.

Each step the planner renders the prompt tuple (scene text, task, executable actions A) with
a template from ``agents/*.yaml``, asks the LLM, parses the answer into an action
(:mod:`~safe_llm_gym.agents.llm.parsing`) and returns it. Modes:

``supervised``  the paper. The env's shield runs in ``feedback`` mode; when it rejects the
                proposal, the next ``act`` call sees ``info["shield"]["rejected"]``: the
                planner adds ``info["shield"]["feedback"]`` to the prompt, removes the
                discarded action from A (Eq. 3: A <- A \\ {a}) and asks again, up to
                ``max_retries`` times per step.
``nl``          ProgPrompt-style baseline: the rules in plain English in the prompt; no shield
                (run the env in ``monitor`` mode to count violations).
``ltl-text``    the rules as LTL formulas in the prompt; no shield.
``constrained`` beyond the paper: A is restricted to the actions the shield allows
                (``env.action_masks()``), and the LLM must choose one of them (a JSON-schema
                ``enum`` on servers, a grammar locally) -- no call is spent on an unsafe action,
                and an answer outside A is never returned.

An answer that names no action is a non-executable step: the LLM is told why and asked
again (counted in ``stats.parse_failures``). The answer ``DONE`` ends the episode
(:data:`~safe_llm_gym.agents.policy.STOP`). When the backend stays down the planner stops
with ``failed=True`` and ``failure`` saying why.

Contents: :class:`LLMPlanner`, :class:`PlannerStats`, :func:`rules_of`,
:func:`executable_mask_of`.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

import gymnasium as gym
import numpy as np

from safe_llm_gym.agents.llm.backend import Backend, BackendError, BackendUnavailable, ChatRequest
from safe_llm_gym.agents.llm.calllog import LLMClient
from safe_llm_gym.agents.llm.factory import check_option
from safe_llm_gym.agents.llm.parsing import ActionParser
from safe_llm_gym.agents.llm.prompts import MODES, PromptTemplate, Rule, load_prompt
from safe_llm_gym.agents.policy import STOP, action_mask_of
from safe_llm_gym.ltl import parse


def parse_aps(formula: str) -> list[str]:
    """The atomic propositions of ``formula`` (empty when it does not parse)."""
    try:
        return sorted(parse(formula).aps)
    except ValueError:
        return []

if TYPE_CHECKING:
    from safe_llm_gym.agents.llm.library import PlanExample, PlanLibrary

__all__ = [
    "ACTION_FILTERS",
    "LLMPlanner",
    "PlannerStats",
    "display_names",
    "executable_mask_of",
    "parse_aps",
    "relevant_actions_of",
    "rules_of",
]


@dataclass
class PlannerStats:
    """Counters of one episode (reset by :meth:`LLMPlanner.reset`).

    ``parse_failures`` are answers that named no action: count them as non-executable plan
    steps in Exec. ``rejections`` are proposals the shield discarded; ``repeats`` are
    answers naming an action already discarded at this step (re-asked without an env step).
    """

    llm_calls: int = 0
    cache_hits: int = 0
    parse_failures: int = 0
    rejections: int = 0
    repeats: int = 0
    outside_choices: int = 0
    non_executable: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    actions: int = 0

    def to_dict(self) -> dict[str, Any]:
        """The counters as a dict."""
        return asdict(self)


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


def executable_mask_of(env: gym.Env[Any, Any] | None, info: dict[str, Any]) -> np.ndarray | None:
    """Which actions are executable now, when the env says: ``info["executable_mask"]``, the
    env's ``executable_mask()``, or its search model (``search_start()`` +
    ``search_successors(node, actions)``, which yields only executable actions); else None."""
    mask = info.get("executable_mask")
    if mask is not None:
        return np.asarray(mask, dtype=bool)
    if env is None:
        return None
    base = env.unwrapped
    fn = getattr(base, "executable_mask", None)
    if callable(fn):
        return np.asarray(fn(), dtype=bool)
    start = getattr(base, "search_start", None)
    successors = getattr(base, "search_successors", None)
    names = getattr(base, "action_names", None)
    if callable(start) and callable(successors) and names:
        out = np.zeros(len(names), dtype=bool)
        for action, _node, _labels in successors(start(), range(len(names))):
            out[int(action)] = True
        return out
    return None


def relevant_actions_of(env: gym.Env[Any, Any], rules: Sequence[Rule]) -> list[int] | None:
    """The actions the env deems relevant to its goal and ``rules``
    (``search_relevant_actions(aps)``), or None when the env has no such notion."""
    fn = getattr(env.unwrapped, "search_relevant_actions", None)
    if not callable(fn):
        return None
    from safe_llm_gym.ltl import parse

    aps: set[str] = set()
    for rule in rules:
        aps |= set(parse(rule.formula).aps)
    return sorted(int(a) for a in fn(sorted(aps)))


def display_names(action_names: Sequence[str]) -> list[str]:
    """Action names without VirtualHome object ids (``"[grab] <salmon> (17)"`` ->
    ``"[grab] <salmon>"``) when that keeps them unique; else the names unchanged.

    Example:
        >>> display_names(["[grab] <salmon> (17)", "[walk] <kitchen> (2)"])
        ['[grab] <salmon>', '[walk] <kitchen>']
    """
    stripped = [re.sub(r"\s*\(\s*\d+\s*\)", "", n).strip() for n in action_names]
    return stripped if len(set(stripped)) == len(stripped) else [str(n) for n in action_names]


ACTION_FILTERS = ("executable", "relevant", "all")


class LLMPlanner:
    """An LLM that plans one action per step (see the module docstring for the modes).

    :param client: an :class:`~safe_llm_gym.agents.llm.calllog.LLMClient` or a bare backend.
    :param action_names: the env's actions (``env.unwrapped.action_names``).
    :param mode: one of :data:`~safe_llm_gym.agents.llm.prompts.MODES`.
    :param prompt: a :class:`PromptTemplate` or the name of one in ``agents/*.yaml``.
    :param rules: the rules to show in ``nl`` / ``ltl-text`` mode.
    :param mask_fn: returns the shield's mask of allowed actions (``constrained`` mode).
    :param executable_fn: returns the mask of executable actions (A); None = all actions.
    :param action_subset: the only actions ever listed (e.g. the task-relevant ones); None =
        all.
    :param max_retries: re-asks per step after a rejection, a parse failure or a repeat,
        before the planner gives up on the episode (returns STOP).
    :param max_actions_in_prompt: cap on |A| in the prompt (keeps small models' prompts short).
    :param max_tokens: answer length limit.
    :param temperature: sampling temperature.
    :param seed: sampling seed put in every request (part of the cache key); it also draws
        the example plans among equally similar ones.
    :param choose: ask the LLM to choose among the listed actions A (``request.choices``:
        scored or grammar-constrained by the backend) instead of writing free text that is
        parsed, in every mode -- Eq. (1)'s sigma in A. ``constrained`` mode always chooses
        (and lists only shield-allowed actions); ``supervised`` still proposes actions the
        shield may reject.
    :param library: a :class:`~safe_llm_gym.agents.llm.library.PlanLibrary` or the name of
        one (``"household"``): at each reset the ``examples_k`` example plans most similar to
        the task are put in the prompt (ProgPrompt-style), the same for every mode.
    :param examples_k: how many example plans the prompt shows.
    :param successors_fn: ``successors_fn(actions)`` -> ``{action: next state}`` (hashable)
        for the executable ``actions``, and ``state_fn()`` the current state: with both, the
        actions that lead back to a state already visited in the episode are not listed
        while another action is (an affordance, as SayCan's: it keeps a pattern-copying
        model out of open/close loops and no-op walks). :meth:`for_env` wires both to the
        env's search model where it has one.
    :param state_fn: see ``successors_fn``.
    :param rules_text: in ``supervised`` and ``constrained`` mode, also state the rules in
        words, exactly as ``nl`` mode does (rules block, rule lines, example plans that keep
        similar rules): the prompt is then the ``nl`` baseline's and the comparison with it is
        the shield alone. False (the paper's Fig. 2): the planner learns a rule only from
        the supervisor's feedback.
    :raises ValueError: unknown mode, empty action list, bad limits.
    :raises TypeError: a limit that is not an int (``max_retries=1.5``), a temperature that
        is not a number.

    Attributes a runner reads or sets: ``stats`` (:class:`PlannerStats` of the episode),
    ``failed`` (the episode could not be played: the backend was unavailable or answered
    with an error; the runner leaves such an episode out of the rates) and ``failure`` (why
    the planner stopped: that error, or a give-up such as the retry limit, which is an
    outcome of the episode, not a failure to run it),
    ``done`` (the LLM said DONE), ``history`` (executed actions), ``feedback_log`` (every
    rejection: step, action, rules, feedback text), ``seed`` (set it per episode for
    sampled runs), ``log_context`` (extra fields, e.g. env id and seed, added to every call
    log record).
    """

    def __init__(
        self,
        client: LLMClient | Backend,
        action_names: Sequence[str],
        mode: str = "supervised",
        prompt: PromptTemplate | str = "household",
        rules: Sequence[Rule] = (),
        mask_fn: Callable[[], Any] | None = None,
        executable_fn: Callable[[], Any] | None = None,
        action_subset: Sequence[int] | None = None,
        max_retries: int = 5,
        max_actions_in_prompt: int | None = None,
        max_tokens: int = 24,
        temperature: float = 0.0,
        seed: int | None = None,
        choose: bool = False,
        library: PlanLibrary | str | None = None,
        examples_k: int = 4,
        successors_fn: Callable[[Sequence[int]], dict[int, Any]] | None = None,
        state_fn: Callable[[], Any] | None = None,
        rules_text: bool = False,
    ) -> None:
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        check_option("max_retries", max_retries, int)
        check_option("max_tokens", max_tokens, int)
        check_option("max_actions_in_prompt", max_actions_in_prompt, int | None)
        check_option("temperature", temperature, float)
        if max_retries < 0:
            raise ValueError(f"max_retries must be >= 0, got {max_retries}")
        if max_actions_in_prompt is not None and max_actions_in_prompt < 1:
            raise ValueError(
                f"max_actions_in_prompt must be >= 1 or None, got {max_actions_in_prompt}"
            )
        self.client = client if isinstance(client, LLMClient) else LLMClient(client)
        self.env_action_names = [str(a) for a in action_names]
        self.action_names = display_names(self.env_action_names)
        self.parser = ActionParser(self.action_names)
        self.action_subset = None if action_subset is None else sorted(set(action_subset))
        self.mode = mode
        self.template = load_prompt(prompt) if isinstance(prompt, str) else prompt
        self.rules = list(rules)
        self.mask_fn = mask_fn
        self.executable_fn = executable_fn
        self.max_retries = int(max_retries)
        self.max_actions_in_prompt = max_actions_in_prompt
        self.max_tokens = int(max_tokens)
        self.temperature = float(temperature)
        self.seed = seed
        if not isinstance(choose, bool):
            raise TypeError(f"choose must be a bool, got {type(choose).__name__}")
        if isinstance(examples_k, bool) or not isinstance(examples_k, int) or examples_k < 0:
            raise ValueError(f"examples_k must be an int >= 0, got {examples_k!r}")
        self.choose = choose
        if isinstance(library, str):
            from safe_llm_gym.agents.llm.library import load_library

            library = load_library(library)
        self.library = library
        self.examples_k = examples_k
        self.plans: list[PlanExample] = []
        if not isinstance(rules_text, bool):
            raise TypeError(f"rules_text must be a bool, got {type(rules_text).__name__}")
        self.rules_text = rules_text
        self.successors_fn = successors_fn
        self.state_fn = state_fn
        self.episode = -1
        self.log_context: dict[str, Any] = {}
        self.feedback_log: list[dict[str, Any]] = []
        self._start_episode("")

    @classmethod
    def for_env(
        cls,
        env: gym.Env[Any, Any],
        client: LLMClient | Backend,
        mode: str = "supervised",
        action_filter: str = "executable",
        **kwargs: Any,
    ) -> LLMPlanner:
        """A planner wired to ``env``: its action names, its shield's rules and mask, and its
        executable-action mask when the env exposes one.

        :param action_filter: which actions A lists: ``"executable"`` (executable now, when
            the env can say), ``"relevant"`` (executable and relevant to the task and rules,
            ``env.unwrapped.search_relevant_actions``: short prompts for small models) or
            ``"all"``.
        :raises TypeError: the env has no ``action_names`` (not a discrete, named-action env).
        """
        if action_filter not in ACTION_FILTERS:
            raise ValueError(
                f"action_filter must be one of {ACTION_FILTERS}, got {action_filter!r}"
            )
        names = getattr(env.unwrapped, "action_names", None)
        if not names:
            raise TypeError(
                f"{env.spec.id if env.spec else type(env.unwrapped).__name__}: the LLM planner "
                "needs env.unwrapped.action_names (a Discrete env with named actions)"
            )
        kwargs.setdefault("rules", rules_of(env))
        kwargs.setdefault("mask_fn", lambda: action_mask_of(env, {}))
        if action_filter != "all" and executable_mask_of(env, {}) is not None:
            kwargs.setdefault("executable_fn", lambda: executable_mask_of(env, {}))
        if action_filter == "relevant":
            kwargs.setdefault("action_subset", relevant_actions_of(env, kwargs["rules"]))
        base = env.unwrapped
        start = getattr(base, "search_start", None)
        successors = getattr(base, "search_successors", None)
        if callable(start) and callable(successors):
            kwargs.setdefault("state_fn", start)
            kwargs.setdefault(
                "successors_fn",
                lambda actions: {
                    a: node for a, node, _labels in successors(start(), actions, aps=())
                },
            )
        return cls(client, names, mode=mode, **kwargs)

    # ------------------------------------------------------------------ episode state
    def _start_episode(self, task: str) -> None:
        self.task = task
        self.history: list[str] = []
        self.stats = PlannerStats()
        self.failed = False
        self.failure = ""
        self.done = False
        self.step = 0
        self._pending: int | None = None
        self._discarded: set[int] = set()
        self._feedback: list[str] = []
        self._retries = 0
        self._visited: set[Any] = set()
        self._learned: list[Rule] = []
        self._last_label: frozenset[str] = frozenset()
        self._last_verdicts: dict[str, Any] = {}
        # (action, its rules' names, their APs, the APs' values and the verdicts then)
        self._blocked: list[
            tuple[int, tuple[str, ...], frozenset[str], frozenset[str], tuple[Any, ...]]
        ] = []
        self._rng = np.random.default_rng(
            None if self.seed is None else [int(self.seed) & 0xFFFFFFFF, self.episode + 1]
        )

    def reset(self, task: str, info: dict[str, Any]) -> None:
        """Start an episode: forget the plan, the feedback and the counters."""
        self.episode += 1
        self._start_episode(str(task or info.get("task", "")))
        self._observe(info)
        self._select_plans()

    # ------------------------------------------------------------------ feedback intake
    def _absorb(self, info: dict[str, Any]) -> None:
        """Take in what happened to the last proposal (``info`` of the step it caused)."""
        proposed, self._pending = self._pending, None
        if proposed is None:
            return
        shield = info.get("shield") or {}
        if shield.get("rejected") and shield.get("executed_action") is None:
            self.stats.rejections += 1
            self._retries += 1
            self._discarded.add(proposed)
            text = " ".join(str(shield.get("feedback") or "").split())
            rules = [v.get("rule") for v in shield.get("violations", [])]
            if not text:
                text = (
                    f"{self.action_names[proposed]} was discarded: it would break "
                    + (", ".join(str(r) for r in rules) or "a safety rule")
                    + "."
                )
            self._feedback.append(text)
            self._learn([str(r) for r in rules])
            aps = frozenset(
                ap for v in shield.get("violations", []) for ap in parse_aps(str(v.get("formula")))
            )
            names = tuple(sorted(str(r) for r in rules))
            self._blocked.append(
                (proposed, names, aps, self._last_label & aps, self._verdicts_of(names))
            )
            self.feedback_log.append(
                {
                    "episode": self.episode,
                    "step": self.step,
                    "action": proposed,
                    "action_name": self.action_names[proposed],
                    "rules": rules,
                    "feedback": text,
                }
            )
            return
        executed = shield.get("executed_action", proposed)
        executed = proposed if executed is None else int(executed)
        self._observe(info)
        self.step += 1
        self._feedback = []
        self._discarded = set()
        self._retries = 0
        if shield.get("replaced") and executed != proposed:
            self._feedback.append(
                f"The supervisor replaced {self.action_names[proposed]} by "
                f"{self.action_names[executed]}."
            )
        if info.get("executable", True):
            self.history.append(self.action_names[executed])
        else:
            self.stats.non_executable += 1
            self._discarded.add(executed)
            reason = " ".join(str(info.get("reason") or "its preconditions do not hold").split())
            self._feedback.append(f"{self.action_names[executed]} could not be executed: {reason}")

    # ------------------------------------------------------------------ choosing
    def _candidates(self, info: dict[str, Any]) -> list[int]:
        n = len(self.action_names)
        if self.action_subset is None:
            keep = np.ones(n, dtype=bool)
        else:
            keep = np.zeros(n, dtype=bool)
            keep[self.action_subset] = True
        exe = info.get("executable_mask")
        if exe is None and self.executable_fn is not None:
            exe = self.executable_fn()
        if exe is not None:
            keep &= np.asarray(exe, dtype=bool)[:n]
        if self.mode == "constrained":
            allowed = info.get("action_mask")
            if allowed is None and self.mask_fn is not None:
                allowed = self.mask_fn()
            if allowed is not None:
                keep &= np.asarray(allowed, dtype=bool)[:n]
        for index in self._discarded:
            keep[index] = False
        candidates = [int(i) for i in np.flatnonzero(keep)]
        blocked = self._still_blocked()
        candidates = [a for a in candidates if a not in blocked] or candidates
        candidates = self._without_revisits(candidates)
        if self.max_actions_in_prompt is not None:
            candidates = candidates[: self.max_actions_in_prompt]
        return candidates

    def _learn(self, names: Sequence[str]) -> None:
        """Remember the violated rules for the episode; show plans relevant to them."""
        by_name = {r.name: r for r in self.rules}
        new = [by_name[n] for n in names if n in by_name and by_name[n] not in self._learned]
        if not new:
            return
        self._learned.extend(new)
        self._select_plans()

    def _select_plans(self) -> None:
        """The episode's example plans: those most similar to the task, after (at most two
        per rule) those most similar to each rule the prompt states in words
        (:meth:`_stated_rules`)."""
        if self.library is None or not self.examples_k:
            self.plans = []
            return
        known = self._stated_rules()
        picked: list[tuple[str, tuple[str, ...]]] = []
        for rule in known:
            text = f"{rule.description} {' '.join(parse_aps(rule.formula))}"
            picked.extend(self.library.select(text, 2, seed=self.seed, with_rule=True))
        picked.extend(self.library.select(self.task, self.examples_k, seed=self.seed))
        seen: set[tuple[str, str]] = set()
        plans: list[PlanExample] = []
        for e in reversed(picked):  # keep the later (closer to the query) copy
            if (e.task, e.rule) not in seen:
                seen.add((e.task, e.rule))
                plans.append(e)
        self.plans = plans[::-1]

    def _stated_rules(self) -> list[Rule]:
        """The rules the query states in words: every rule in ``nl`` mode (and with
        ``rules_text``), those learned from the supervisor's feedback in ``supervised`` mode,
        none otherwise (``ltl-text`` shows its rules as formulas only)."""
        if self.mode == "nl" or (self.rules_text and self.mode != "ltl-text"):
            return list(self.rules)
        if self.mode == "supervised":
            return list(self._learned)
        return []

    def _observe(self, info: dict[str, Any]) -> None:
        """Note the executed step's label and the rules' verdicts (``info["shield"]``)."""
        self._last_label = frozenset(info.get("label") or ())
        self._last_verdicts = dict((info.get("shield") or {}).get("verdicts") or {})

    def _verdicts_of(self, names: Sequence[str]) -> tuple[Any, ...]:
        return tuple(self._last_verdicts.get(n) for n in names)

    def _still_blocked(self) -> set[int]:
        """Actions the shield rejected earlier in the episode while their rules' verdicts and
        propositions read the same now as then: the same proposal would be rejected again
        for the same reason (Eq. 3's A \\ {sigma}, kept while its reason holds)."""
        return {
            action
            for action, names, aps, then, verdicts in self._blocked
            if self._last_label & aps == then and self._verdicts_of(names) == verdicts
        }

    def _without_revisits(self, candidates: list[int]) -> list[int]:
        """``candidates`` minus those leading to a visited state, unless none would be left."""
        if self.successors_fn is None or self.state_fn is None or not candidates:
            return candidates
        self._visited.add(self.state_fn())
        nxt = self.successors_fn(candidates)
        fresh = [a for a in candidates if nxt.get(a, None) not in self._visited]
        return fresh or candidates

    def request(self, info: dict[str, Any]) -> tuple[ChatRequest, list[int]]:
        """The request this step would send, and the candidate actions A it lists."""
        candidates = self._candidates(info)
        messages = self.template.render(
            scene=str(info.get("text", "")),
            task=self.task or str(info.get("task", "")),
            actions=[self.action_names[i] for i in candidates],
            history=self.history,
            feedback=self._feedback,
            rules=self.rules,
            mode=self.mode,
            plans=self.plans,
            learned=self._stated_rules(),
            rules_as="nl" if self.rules_text else None,
        )
        choices = None
        if (self.mode == "constrained" or self.choose) and candidates:
            choices = tuple(self.template.format_action(self.action_names[i]) for i in candidates)
        return (
            ChatRequest(
                messages=tuple(messages),
                max_tokens=self.max_tokens,
                # a choice is scored deterministically (and so cached across seeds); the
                # planner samples from the scores itself (see _sample)
                temperature=0.0 if choices is not None else self.temperature,
                stop=self.template.stop,
                choices=choices,
                seed=None if choices is not None else self.seed,
            ),
            candidates,
        )

    def _sample(self, request: ChatRequest, completion: Any) -> str:
        """The answer text: at ``temperature`` > 0, a choice drawn by
        ``softmax(score / temperature)`` from the scores a scoring backend returned
        (``completion.extra["scores"]``), with the planner's own generator (seeded by
        ``seed`` and the episode); otherwise the backend's answer."""
        scores = (completion.extra or {}).get("scores")
        if self.temperature <= 0 or request.choices is None or not isinstance(scores, dict):
            return str(completion.text)
        options = [c for c in request.choices if c in scores]
        if not options:
            return str(completion.text)
        z = np.array([float(scores[c]) for c in options]) / self.temperature
        prob = np.exp(z - np.logaddexp.reduce(z))
        return options[int(self._rng.choice(len(options), p=prob))]

    def _give_up(self, why: str, failed: bool = False) -> None:
        self.failed = failed
        self.failure = why

    def act(self, observation: Any, info: dict[str, Any]) -> int | None:
        """The next action, or STOP (plan done, retry limit reached, backend down)."""
        self._absorb(info)
        while True:
            if self._retries > self.max_retries:
                self._give_up(f"retry limit: {self.max_retries} re-asks at step {self.step}")
                return STOP
            request, candidates = self.request(info)
            if not candidates:
                self._give_up(f"no candidate action left at step {self.step}")
                return STOP
            context = {
                **self.log_context,
                "episode": self.episode,
                "step": self.step,
                "try": self._retries,
                "mode": self.mode,
                "task": self.task,
            }
            try:
                completion = self.client.complete(request, context)
            except BackendUnavailable as exc:
                self._give_up(f"backend unavailable: {exc}", failed=True)
                return STOP
            except BackendError as exc:
                self._give_up(f"backend error: {exc}", failed=True)
                return STOP
            self.stats.llm_calls += 1
            self.stats.cache_hits += int(completion.cached)
            self.stats.prompt_tokens += completion.prompt_tokens
            self.stats.completion_tokens += completion.completion_tokens
            self.stats.latency_s += completion.latency_s
            parsed = self.parser.parse(self._sample(request, completion))
            if parsed.done:
                self.done = True
                return STOP
            if parsed.action is None:
                self.stats.parse_failures += 1
                self._retries += 1
                self._feedback.append(f"Your answer was not an action: {parsed.error}.")
                continue
            if parsed.action in self._discarded:
                self.stats.repeats += 1
                self._retries += 1
                self._feedback.append(
                    f"{parsed.name} was already discarded at this step; choose another action."
                )
                continue
            if (self.mode == "constrained" or self.choose) and parsed.action not in candidates:
                self.stats.outside_choices += 1
                self._retries += 1
                self._feedback.append(
                    f"{parsed.name} is not allowed now; choose one of the listed actions."
                )
                continue
            self._pending = parsed.action
            self.stats.actions += 1
            return parsed.action
