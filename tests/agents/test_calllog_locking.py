"""Many writers on one call log / response cache file: whole lines only, nothing lost.

Real processes (``spawn``) append large records at once; every record must come back whole
and exactly once. A writer killed mid-line leaves a torn tail: readers skip it and the next
writer cuts it off, so the file stays readable.
"""

from __future__ import annotations

import multiprocessing
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from safe_llm_gym.agents.llm.backend import Completion
from safe_llm_gym.agents.llm.calllog import CallLog, ResponseCache

WRITERS, RECORDS, PAYLOAD = 4, 40, 40_000  # 40 kB lines: far above one atomic pipe write


def _write_many(path: str, writer: int) -> None:
    log = CallLog(path)
    for i in range(RECORDS):
        log.write({"writer": writer, "i": i, "text": chr(ord("a") + writer) * PAYLOAD})


@pytest.mark.slow
def test_concurrent_writers_never_interleave_lines(tmp_path: Path) -> None:
    path = tmp_path / "calls.jsonl"
    context = multiprocessing.get_context("spawn")
    procs = [context.Process(target=_write_many, args=(str(path), w)) for w in range(WRITERS)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
        assert p.exitcode == 0
    records = CallLog.read(path)  # raises on any line that is not one whole JSON object
    assert sorted((r["writer"], r["i"]) for r in records) == [
        (w, i) for w in range(WRITERS) for i in range(RECORDS)]
    assert all(r["text"] == chr(ord("a") + r["writer"]) * PAYLOAD for r in records)


@settings(max_examples=20, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(cut=st.integers(1, 60))
def test_a_torn_tail_is_skipped_by_readers_and_cut_by_the_next_writer(
        tmp_path_factory: pytest.TempPathFactory, cut: int) -> None:
    folder = tmp_path_factory.mktemp("log")
    path = folder / "cache.jsonl"
    cache = ResponseCache(path)
    cache.put("k1", Completion("first", backend="b", model="m"))
    whole = path.read_bytes()
    torn = b'{"key": "k2", "completion": {"text": "second", "backend": "b", "model": "m"}}'
    path.write_bytes(whole + torn[:cut])  # a writer killed before its newline
    assert len(ResponseCache(path)) == 1  # the torn line is not a record
    reopened = ResponseCache(path)
    reopened.put("k3", Completion("third", backend="b", model="m"))
    assert path.read_bytes().startswith(whole) and path.read_bytes().endswith(b"}\n")
    again = ResponseCache(path)
    assert len(again) == 2
    first, third = again.get("k1"), again.get("k3")
    assert first is not None and first.text == "first"
    assert third is not None and third.text == "third"
