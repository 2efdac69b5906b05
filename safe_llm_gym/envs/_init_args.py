"""Recording an env's constructor arguments for Gymnasium, without listing them twice.

Contents:

* :func:`record_init_args` -- what ``gym.utils.RecordConstructorArgs.__init__(self, a=a,
  b=b, ...)`` does, from ``locals()`` taken first thing in ``__init__``.

Gymnasium keeps the arguments an env or wrapper was made with (``_saved_kwargs``, read when
it rebuilds the object from its spec); spelling each one out again in every ``__init__`` is
the same dozen lines in every world.

Example:
    >>> import gymnasium as gym
    >>> class Env(gym.Env, gym.utils.RecordConstructorArgs):
    ...     def __init__(self, size: int = 3, name: str = "grid") -> None:
    ...         record_init_args(self, locals())
    >>> Env(size=5)._saved_kwargs
    {'size': 5, 'name': 'grid'}
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import gymnasium as gym

__all__ = ["record_init_args"]


def record_init_args(env: gym.utils.RecordConstructorArgs, arguments: Mapping[str, Any]) -> None:
    """Record ``arguments`` (``locals()`` of ``env.__init__``) as its constructor arguments.

    Call it first thing in ``__init__``, before any other local variable is bound:
    ``locals()`` then holds exactly ``self`` (and ``__class__`` where ``__init__`` uses
    ``super()``), which are left out, and the parameters.

    :param env: the object being constructed (a ``gym.utils.RecordConstructorArgs``).
    :param arguments: ``locals()`` at the start of its ``__init__``.
    """
    kwargs = {k: v for k, v in arguments.items() if k not in ("self", "__class__")}
    gym.utils.RecordConstructorArgs.__init__(env, **kwargs)
