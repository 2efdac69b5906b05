"""Tabletop world: Franka sorting on a table with coloured areas (the paper's Table II).

Contents:

* :class:`TabletopEnv` -- the Gymnasium env (``SafeLLM/Tabletop-<Task>-v0``), with the
  multi-step motion protocol (``obstacles``, ``label_callback``) and the FindObstacle
  switch ``find_obstacle`` (``obstacle_source="ltl"|"none"`` in the older spelling).
* :class:`Table`, :class:`TableError` (an :class:`~safe_llm_gym.errors.InputError`),
  :data:`TState` -- the layout, skills and motion layer
  (:mod:`.table`).
* :func:`load_tabletop` -- the table and tasks of ``envs/tabletop.yaml``.

Tasks: the paper's four (Section V-B, Table II) as ``SafeLLM/Tabletop-<Task>-v0``:
``WhiteCylinder`` ("Place white cylinder over white area"), ``AllCylinders``, ``AllBoxes``,
``ByColor`` ("Place all objects according to color"), under the paper's rules phi1-phi3
(``shields/tabletop.yaml``); the layout puts the white area on the straight path from home
to the red area, so that Fig. 4's crossing happens. A second task set,
``SafeLLM/TabletopSorting-{RedCylinder,YellowBox,SortRedYellow,SortAll}-v0``, sorts under
this project's own rules over every object (``shields/tabletop_sorting.yaml``).

AP vocabulary: event APs = the skill names (``go_to_red_area``, ``go_to_home``,
``go_to_red_box``, ``find_red_box``, ``grab_red_box``, ``place_red_box``); state APs
``over_<area>`` (obstacle-capable), ``at_home``, ``holding_<o>``, ``found_<o>``, ``at_<o>``,
``<o>_in_<area>``.

Example:
    >>> env = TabletopEnv(task="WhiteCylinder")
    >>> env.obstacle_propositions
    ('over_red_area', 'over_yellow_area', 'over_white_area')
"""

from safe_llm_gym.envs.tabletop.env import TabletopEnv, load_tabletop
from safe_llm_gym.envs.tabletop.table import Table, TableError, TState

__all__ = ["TState", "Table", "TableError", "TabletopEnv", "load_tabletop"]
