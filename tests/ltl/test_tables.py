"""MonitorTables: stepping, judging and vetting all monitors at once agrees with each
monitor on its own (the independent oracle: Monitor.step and Monitor.verdict)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from safe_llm_gym.ltl import Verdict, build_monitor
from safe_llm_gym.ltl.tables import MonitorTables

from .strategies import formulas, prefixes


@settings(max_examples=60, deadline=None)
@given(st.lists(formulas(), min_size=1, max_size=4), prefixes(max_size=5))
def test_tables_step_and_judge_like_each_monitor(fs, word) -> None:
    monitors = [build_monitor(f) for f in fs]
    tables = MonitorTables(monitors)
    states = tables.initial.copy()
    alone = [m.initial for m in monitors]
    for label in word:
        letters = np.array([m.letter(label) for m in monitors], dtype=np.int64)
        states = tables.step(states, letters)
        alone = [m.step(s, m.letter(label)) for m, s in zip(monitors, alone, strict=True)]
        assert states.tolist() == alone
        expected = [m.verdict(s) for m, s in zip(monitors, alone, strict=True)]
        assert tables.verdict_names(states) == [v.name for v in expected]
        assert tables.violated(states).tolist() == [v is Verdict.VIOLATED for v in expected]


@settings(max_examples=60, deadline=None)
@given(st.lists(formulas(), min_size=1, max_size=4), prefixes(max_size=3))
def test_bad_letters_are_the_letters_that_newly_violate(fs, word) -> None:
    monitors = [build_monitor(f) for f in fs]
    tables = MonitorTables(monitors)
    assert tables.vectorised
    states = tables.initial.copy()
    for label in word:
        letters = np.array([m.letter(label) for m in monitors], dtype=np.int64)
        states = tables.step(states, letters)
    already = tables.violated(states)
    bad = tables.bad_letters(states, already)
    for i, m in enumerate(monitors):
        for letter in range(1 << len(m.aps)):
            newly = m.verdict(m.step(int(states[i]), letter)) is Verdict.VIOLATED
            flat = tables.flat_letters(np.array([letter if j == i else 0
                                                  for j in range(len(monitors))]))[i]
            assert bool(bad[flat]) == (newly and not already[i])


def test_batches_broadcast_over_candidates() -> None:
    lava, key = build_monitor("G !lava"), build_monitor("!door W key")
    tables = MonitorTables((lava, key))
    labels = [{"lava"}, {"door"}, {"key"}, set()]
    letters = np.array([[lava.letter(x), key.letter(x)] for x in labels], dtype=np.int64)
    nxt = tables.step(np.broadcast_to(tables.initial, letters.shape), letters)
    assert tables.violated(nxt).tolist() == [[True, False], [False, True], [False, False],
                                             [False, False]]


def test_no_monitors() -> None:
    tables = MonitorTables(())
    assert len(tables) == 0 and tables.initial.shape == (0,)
    assert tables.violated(tables.initial).tolist() == []
