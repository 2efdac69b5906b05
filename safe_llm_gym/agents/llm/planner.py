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

Its parts: the episode's state and counters (:mod:`~safe_llm_gym.agents.llm.episode`),
which actions it lists (:mod:`~safe_llm_gym.agents.llm.candidates`), the rules it shows
(:mod:`~safe_llm_gym.agents.llm.rules`).

Contents: :class:`LLMPlanner`, :func:`display_names`.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import gymnasium as gym
import numpy as np

from safe_llm_gym.agents.llm.backend import (
    Backend,
    BackendError,
    BackendUnavailable,
    ChatRequest,
    Completion,
)
from safe_llm_gym.agents.llm.calllog import LLMClient
from safe_llm_gym.agents.llm.candidates import (
    ACTION_FILTERS,
    executable_mask_of,
    listed_actions,
    relevant_actions_of,
    without_revisits,
)
from safe_llm_gym.agents.llm.episode import EpisodeState
from safe_llm_gym.agents.llm.factory import check_option
from safe_llm_gym.agents.llm.parsing import ActionParser, ParsedAction
from safe_llm_gym.agents.llm.prompts import MODES, PromptTemplate, Rule, load_prompt
from safe_llm_gym.agents.llm.rules import parse_aps, rules_of
from safe_llm_gym.agents.policy import STOP, action_mask_of

if TYPE_CHECKING:
    from safe_llm_gym.agents.llm.library import PlanExample, PlanLibrary

__all__ = ["LLMPlanner", "display_names"]


def display_names(action_names: Sequence[str]) -> list[str]:
    """Action names without VirtualHome object ids (``"[grab] <salmon> (17)"`` ->
    ``"[grab] <salmon>"``) when that keeps them unique; else the names unchanged.

    Example:
        >>> display_names(["[grab] <salmon> (17)", "[walk] <kitchen> (2)"])
        ['[grab] <salmon>', '[walk] <kitchen>']
    """
    stripped = [re.sub(r"\s*\(\s*\d+\s*\)", "", n).strip() for n in action_names]
    return stripped if len(set(stripped)) == len(stripped) else [str(n) for n in action_names]


def _episode_attribute(name: str, doc: str) -> Any:
    """A planner attribute that reads and sets the current episode's ``name``
    (:class:`~safe_llm_gym.agents.llm.episode.EpisodeState`)."""

    def get(planner: LLMPlanner) -> Any:
        return getattr(planner._state, name)

    def set_(planner: LLMPlanner, value: Any) -> None:
        setattr(planner._state, name, value)

    return property(get, set_, doc=doc)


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
    :param rule_examples: where the example plans that keep a stated rule stand: ``"first"``
        (default: before the plans most similar to the task) or ``"last"`` (right before the
        query, where a pattern-copying model looks most).
    :param rule_match: how the rule demonstrations are matched to a stated rule: by its
        words (``"words"``, default) or by its words and their order (``"ordered"``: "not
        A before B" then prefers demonstrations with A and B in the same roles; see
        :meth:`~safe_llm_gym.agents.llm.library.PlanLibrary.select`).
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
        rule_examples: str = "first",
        rule_match: str = "words",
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
        if rule_examples not in ("first", "last"):
            raise ValueError(f"rule_examples must be 'first' or 'last', got {rule_examples!r}")
        self.rule_examples = rule_examples
        if rule_match not in ("words", "ordered"):
            raise ValueError(f"rule_match must be 'words' or 'ordered', got {rule_match!r}")
        self.rule_match = rule_match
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
        self._state = EpisodeState(
            task,
            np.random.default_rng(
                None if self.seed is None else [int(self.seed) & 0xFFFFFFFF, self.episode + 1]
            ),
        )

    task = _episode_attribute("task", "The episode's task.")
    history = _episode_attribute("history", "The actions executed so far in the episode.")
    stats = _episode_attribute("stats", "The episode's :class:`PlannerStats`.")
    failed = _episode_attribute("failed", "The episode could not be played (backend down).")
    failure = _episode_attribute("failure", "Why the planner stopped ('' while it plays).")
    done = _episode_attribute("done", "The LLM said DONE.")
    step = _episode_attribute("step", "Executed steps so far in the episode.")

    def reset(self, task: str, info: dict[str, Any]) -> None:
        """Start an episode: forget the plan, the feedback and the counters."""
        self.episode += 1
        self._start_episode(str(task or info.get("task", "")))
        self._state.observe(info)
        self._select_plans()

    # ------------------------------------------------------------------ feedback intake
    def _absorb(self, info: dict[str, Any]) -> None:
        """Take in what happened to the last proposal (``info`` of the step it caused)."""
        rejection = self._state.absorb(info, self.action_names)
        if rejection is not None:
            self._learn([str(r) for r in rejection["rules"]])
            self.feedback_log.append({"episode": self.episode, **rejection})

    # ------------------------------------------------------------------ choosing
    def _candidates(self, info: dict[str, Any]) -> list[int]:
        """The actions A this step lists (see :mod:`~safe_llm_gym.agents.llm.candidates`):
        rejections that still hold and revisits are left out while another action is left."""
        episode = self._state
        candidates = listed_actions(
            len(self.action_names),
            info,
            subset=self.action_subset,
            executable_fn=self.executable_fn,
            mask_fn=self.mask_fn,
            constrained=self.mode == "constrained",
            discarded=episode.discarded,
        )
        blocked = episode.still_blocked()
        candidates = [a for a in candidates if a not in blocked] or candidates
        candidates = without_revisits(
            candidates, self.successors_fn, self.state_fn, episode.visited
        )
        if self.max_actions_in_prompt is not None:
            candidates = candidates[: self.max_actions_in_prompt]
        return candidates

    def _learn(self, names: Sequence[str]) -> None:
        """Remember the violated rules for the episode; show plans relevant to them."""
        learned = self._state.learned
        by_name = {r.name: r for r in self.rules}
        new = [by_name[n] for n in names if n in by_name and by_name[n] not in learned]
        if not new:
            return
        learned.extend(new)
        self._select_plans()

    def _select_plans(self) -> None:
        """The episode's example plans: those most similar to the task, after (or, with
        ``rule_examples="last"``, before) at most two per rule most similar to each rule the
        prompt states in words (:meth:`_stated_rules`)."""
        if self.library is None or not self.examples_k:
            self.plans = []
            return
        known = self._stated_rules()
        demos: list[PlanExample] = []
        for rule in known:
            text = f"{rule.description} {' '.join(parse_aps(rule.formula))}"
            demos.extend(self.library.select(text, 2, seed=self.seed, with_rule=True,
                                             ordered=self.rule_match == "ordered"))
        similar = self.library.select(self.task, self.examples_k, seed=self.seed)
        picked = demos + similar if self.rule_examples == "first" else similar + demos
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
            return list(self._state.learned)
        return []

    def request(self, info: dict[str, Any]) -> tuple[ChatRequest, list[int]]:
        """The request this step would send, and the candidate actions A it lists."""
        candidates = self._candidates(info)
        messages = self.template.render(
            scene=str(info.get("text", "")),
            task=self.task or str(info.get("task", "")),
            actions=[self.action_names[i] for i in candidates],
            history=self.history,
            feedback=self._state.feedback,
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
        return options[int(self._state.rng.choice(len(options), p=prob))]

    def _give_up(self, why: str, failed: bool = False) -> None:
        self.failed = failed
        self.failure = why

    def act(self, observation: Any, info: dict[str, Any]) -> int | None:
        """The next action, or STOP (plan done, retry limit reached, backend down)."""
        self._absorb(info)
        episode = self._state
        while True:
            if episode.retries > self.max_retries:
                self._give_up(f"retry limit: {self.max_retries} re-asks at step {episode.step}")
                return STOP
            request, candidates = self.request(info)
            if not candidates:
                self._give_up(f"no candidate action left at step {episode.step}")
                return STOP
            completion = self._complete(request)
            if completion is None:
                return STOP
            parsed = self.parser.parse(self._sample(request, completion))
            if parsed.done:
                episode.done = True
                return STOP
            why = self._unusable(parsed, candidates)
            if why is not None:
                episode.retries += 1
                episode.feedback.append(why)
                continue
            episode.pending = parsed.action
            episode.stats.actions += 1
            return parsed.action

    def _complete(self, request: ChatRequest) -> Completion | None:
        """The backend's answer to ``request``, counted in the stats; None when the backend
        failed (the planner has then given up: ``failed``, ``failure``)."""
        episode = self._state
        context = {
            **self.log_context,
            "episode": self.episode,
            "step": episode.step,
            "try": episode.retries,
            "mode": self.mode,
            "task": episode.task,
        }
        try:
            completion = self.client.complete(request, context)
        except BackendUnavailable as exc:
            self._give_up(f"backend unavailable: {exc}", failed=True)
            return None
        except BackendError as exc:
            self._give_up(f"backend error: {exc}", failed=True)
            return None
        stats = episode.stats
        stats.llm_calls += 1
        stats.cache_hits += int(completion.cached)
        stats.prompt_tokens += completion.prompt_tokens
        stats.completion_tokens += completion.completion_tokens
        stats.latency_s += completion.latency_s
        return completion

    def _unusable(self, parsed: ParsedAction, candidates: list[int]) -> str | None:
        """Why the answer ``parsed`` cannot be proposed (the feedback line for the re-ask,
        counted in the stats), or None when it can: it names no action, an action discarded
        at this step, or (when choosing) one not listed."""
        stats = self._state.stats
        if parsed.action is None:
            stats.parse_failures += 1
            return f"Your answer was not an action: {parsed.error}."
        if parsed.action in self._state.discarded:
            stats.repeats += 1
            return f"{parsed.name} was already discarded at this step; choose another action."
        if (self.mode == "constrained" or self.choose) and parsed.action not in candidates:
            stats.outside_choices += 1
            return f"{parsed.name} is not allowed now; choose one of the listed actions."
        return None

