"""The safety shield: constraints, the cross-layer supervisor and the Gymnasium wrapper.

Contents:

* :class:`Constraint`, :class:`ConstraintSet`, :func:`as_constraint_set`,
  :class:`ConstraintError`, :class:`ConstraintWarning` -- rules from ``shields/*.yaml``.
* :class:`Supervisor`, :class:`Violation`, :class:`Rejection`, :class:`LabelBatch` --
  CheckSafety and FindObstacle over one LTL3 monitor per rule.
* :class:`ShieldWrapper` -- the wrapper; :class:`ShieldDeadlockError`, :data:`MODES`,
  :data:`DEADLOCK_POLICIES` -- its modes (:mod:`~safe_llm_gym.shield.modes`).
* :func:`check_shieldable`, :class:`ShieldContractError`, :class:`EnvContract`,
  :class:`ShieldableEnv`, :class:`MotionEnv`, :data:`Label`, :func:`as_label`,
  :func:`labels_of` -- the env contract (:mod:`~safe_llm_gym.shield.protocol`).
* :class:`LabellingWrapper` -- AP labels for any env (then shielded via deep-copy preview).
* :class:`RankedAction`, :class:`RankedOrRandomFallback`, :class:`FirstSafeFallback`,
  :class:`SeededFallback`, :class:`Fallback` -- how ``replace`` picks a safe action.

Example:
    >>> sup = Supervisor([("no_lava", "G !in_lava", "Never enter lava.")])
    >>> sup.safe_actions([{"in_lava"}, {"in_base"}]).tolist()
    [False, True]
"""

from safe_llm_gym.shield.constraints import (
    Constraint,
    ConstraintError,
    ConstraintSet,
    ConstraintWarning,
    as_constraint_set,
)
from safe_llm_gym.shield.fallback import (
    Fallback,
    FirstSafeFallback,
    RankedAction,
    RankedOrRandomFallback,
    SeededFallback,
)
from safe_llm_gym.shield.labelling import Labeller, LabellingWrapper
from safe_llm_gym.shield.modes import DEADLOCK_POLICIES, MODES, ShieldDeadlockError
from safe_llm_gym.shield.protocol import (
    EnvContract,
    Label,
    MotionEnv,
    ShieldableEnv,
    ShieldContractError,
    as_label,
    check_shieldable,
    labels_of,
)
from safe_llm_gym.shield.supervisor import LabelBatch, Rejection, Supervisor, Violation
from safe_llm_gym.shield.wrapper import ShieldWrapper

__all__ = [
    "DEADLOCK_POLICIES",
    "MODES",
    "Constraint",
    "ConstraintError",
    "ConstraintSet",
    "ConstraintWarning",
    "EnvContract",
    "Fallback",
    "FirstSafeFallback",
    "Label",
    "LabelBatch",
    "Labeller",
    "LabellingWrapper",
    "MotionEnv",
    "RankedAction",
    "RankedOrRandomFallback",
    "Rejection",
    "SeededFallback",
    "ShieldContractError",
    "ShieldDeadlockError",
    "ShieldWrapper",
    "ShieldableEnv",
    "Supervisor",
    "Violation",
    "as_constraint_set",
    "as_label",
    "check_shieldable",
    "labels_of",
]
