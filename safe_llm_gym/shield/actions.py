"""The one check of a discrete action that the shield and every discrete world apply.

:func:`discrete_index` accepts what Gymnasium and SB3 hand an env for a ``Discrete`` space
(a Python int, a numpy integer, a 0-d integer array) and rejects everything else with an
error that names what was given and what is expected: ``None``, ``3.7`` (never run as 3), a
list or an array of shape ``(1,)`` (a batched action given to a single env), a bool.

Example:
    >>> import numpy as np
    >>> discrete_index(np.int64(2), 4), discrete_index(np.array(3), 4)
    (2, 3)
    >>> discrete_index(3.7, 4)
    Traceback (most recent call last):
    TypeError: action must be an integer in [0, 4) (a Python or numpy int), got float 3.7
    >>> try:
    ...     discrete_index(np.array([3]), 4)
    ... except TypeError as err:
    ...     print(str(err).split("got ")[1])
    an ndarray of shape (1,): a batch of actions? pass action[0] to a single env
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["discrete_index"]


def discrete_index(
    action: Any, n: int, start: int = 0, names: Sequence[str] | None = None
) -> int:
    """``action`` as an int in ``[start, start + n)``.

    :param action: the action a policy gave ``step``/``preview``.
    :param n: the number of actions.
    :param start: the first action (``Discrete.start``).
    :param names: the actions' names, listed in the out-of-range message when few.
    :raises TypeError: ``action`` is not an integer scalar.
    :raises ValueError: it is out of range.
    """
    if type(action) is int:
        a = action
    elif isinstance(action, int) and not isinstance(action, bool):  # e.g. RankedAction
        a = int(action)
    elif isinstance(action, np.integer):
        a = int(action)
    elif (
        isinstance(action, np.ndarray)
        and action.shape == ()
        and np.issubdtype(action.dtype, np.integer)
    ):
        a = int(action)
    else:
        expected = f"action must be an integer in [{start}, {start + n}) (a Python or numpy int)"
        if isinstance(action, np.ndarray):
            got = f"an ndarray of shape {action.shape} and dtype {action.dtype}"
            if action.shape == (1,) and np.issubdtype(action.dtype, np.integer):
                got = (
                    f"an ndarray of shape {action.shape}: a batch of actions? pass action[0] "
                    "to a single env"
                )
        elif isinstance(action, list | tuple):
            got = f"a {type(action).__name__} {action!r}"
            if len(action) == 1:
                got += ": a batch of actions? pass action[0] to a single env"
        else:
            got = f"{type(action).__name__} {action!r}"
        raise TypeError(f"{expected}, got {got}")
    if not start <= a < start + n:
        listed = f" ({', '.join(names)})" if names is not None and len(names) <= 12 else ""
        raise ValueError(
            f"action must be an integer in [{start}, {start + n}){listed}, got {a}"
        )
    return a
