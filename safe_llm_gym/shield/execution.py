"""Execution under the shield: run an action, commit every label it emits, in order.

Contents:

* :class:`Executor` -- steps the env with the action the shield let through and commits each
  label to the :class:`~safe_llm_gym.shield.Supervisor` as it is emitted: for a multi-step
  motion env (:class:`~safe_llm_gym.shield.MotionEnv`) through ``label_callback``, after
  which the obstacles of the running action are recomputed and set on
  ``env.unwrapped.obstacles`` so that its motion replans; the labels it did not pass there
  are committed from ``info["labels"]`` afterwards. The rules the labels break are kept,
  tagged with the action, in :attr:`Executor.violations`.

Example:
    >>> from safe_llm_gym.envs.toy import ToyWorld
    >>> from safe_llm_gym.shield import Supervisor, check_shieldable
    >>> from safe_llm_gym.shield.preview import Predictor
    >>> env = ToyWorld(motion="jump")
    >>> _ = env.reset(seed=0)
    >>> rules = Supervisor([("no_tool", "G !in_tool")], env.propositions)
    >>> predictor = Predictor(env, check_shieldable(env), rules, find_obstacle=True)
    >>> run = Executor(predictor, lambda a: (a, str(a)))
    >>> labels = run.execute(env.action_names.index("go_to_tool"))[-1]
    >>> [v.rule for v in run.violations], "in_tool" in labels[-1]
    (['no_tool'], True)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

from safe_llm_gym.shield.preview import Predictor
from safe_llm_gym.shield.protocol import Info, Label, as_label, labels_of
from safe_llm_gym.shield.supervisor import Violation

__all__ = ["Executor"]


class Executor:
    """Runs actions in the env and commits the labels they emit (see the module docstring).

    :param predictor: the shield's predictor: its env is stepped, its supervisor committed
        to; it is told the last label and gives the obstacles.
    :param describe: ``action -> (plain action, its name)``, recorded in the violations.
    """

    def __init__(self, predictor: Predictor, describe: Callable[[Any], tuple[Any, str]]) -> None:
        self.env = predictor.env
        self.base: Any = predictor.base
        self.supervisor = predictor.supervisor
        self.predictor = predictor
        self.describe = describe
        self.motion = predictor.motion
        self.violations: list[Violation] = []
        """The rules the labels of the last :meth:`execute` broke, in order."""
        self._executing: Any = None
        self._committed = 0
        if self.motion:
            self.base.label_callback = self.on_label

    def execute(self, action: Any) -> tuple[Any, Any, bool, bool, Info, list[Label]]:
        """Step the env with ``action``, commit its labels: the step's five values and the
        labels (``info["labels"]``)."""
        self.violations = []
        self._committed = 0
        if self.motion:
            self._executing = action
            self.base.obstacles = self.predictor.obstacles_for(action)
            try:
                obs, reward, terminated, truncated, info = self.env.step(action)
            finally:
                self._executing = None
        else:
            obs, reward, terminated, truncated, info = self.env.step(action)
        labels = labels_of(info)
        if labels:
            commit = self.supervisor.commit
            for label in labels[self._committed :] if self._committed else labels:
                viols = commit(label)
                if viols:
                    self._record(viols, action)
            self.predictor.last_label = labels[-1]
        return obs, reward, terminated, truncated, info, labels

    def _record(self, viols: list[Violation], action: Any) -> None:
        plain, name = self.describe(action)
        for v in viols:
            self.violations.append(replace(v, action=plain, action_name=name))

    def on_label(self, label: Any) -> None:
        """``label_callback`` of multi-step envs: commit each motion-step label as emitted,
        then set the running action's obstacles again (ignored outside :meth:`execute`)."""
        if self._executing is None:
            return
        lab = as_label(label)
        viols = self.supervisor.commit(lab)
        if viols:
            self._record(viols, self._executing)
        self.predictor.last_label = lab
        self._committed += 1
        self.base.obstacles = self.predictor.obstacles_for(self._executing)
