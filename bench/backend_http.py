"""Benchmark of the HTTP path: the ``openai`` backend on ``python -m llama_cpp.server``
against the local ``llama_cpp`` backend, same model, same requests, in one process.

1. **Planner steps**: the requests of the first ``--steps`` steps of the supervised planner
   (the Gemma agents' settings: prompt ``household-compact``, the task's relevant actions,
   temperature 0) on ``--tasks`` household tasks, recorded once with the local backend. Each
   round sends every request to both backends in turn (which goes first alternates by
   round); each side keeps its own llama.cpp prompt cache, so both see the same sequence.
   Reported: the median wall time of one call on each side, their ratio (HTTP / local) and
   the median of the per-request differences (the overhead of one step). The server gets
   ``repeat_penalty=1.0`` and the completions endpoint, so both decode the same tokens
   (checked: the answers must be equal).
2. **Fixed cost**: a one-token request with a short prompt, the same way; its difference
   is what HTTP, JSON and the server framework add to a call.

Both sides run llama.cpp on ``--threads`` CPU threads (default 1), one call at a time.
Prints a Markdown table and writes JSON to ``bench/backend_http.json`` (git-ignored) or
``--json PATH``. Exit status 0 whatever the results (1 when the answers differ).

Usage::

    python bench/backend_http.py [--steps 4] [--tasks Salmon WatchTV] [--rounds 3]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_JSON = REPO / "bench" / "backend_http.json"

try:
    import safe_llm_gym  # noqa: F401
except ImportError:  # a checkout that is not installed
    sys.path.insert(0, str(REPO))

import gymnasium as gym  # noqa: E402

import safe_llm_gym.envs  # noqa: E402, F401
from safe_llm_gym.agents import make_agent  # noqa: E402
from safe_llm_gym.agents.llm.backend import ChatRequest, Message  # noqa: E402
from safe_llm_gym.agents.llm.calllog import CallLog  # noqa: E402
from safe_llm_gym.agents.llm.llama_cpp_backend import (  # noqa: E402
    LlamaCppBackend,
    default_model_path,
)
from safe_llm_gym.agents.llm.llama_server import LlamaServer  # noqa: E402
from safe_llm_gym.agents.llm.openai_backend import OpenAIBackend  # noqa: E402

N_CTX = 2048


def record_requests(tasks: list[str], steps: int, threads: int) -> list[ChatRequest]:
    """The planner's requests of ``steps`` steps on each task, read back from its call log
    (the local backend answers them)."""
    requests: list[ChatRequest] = []
    with tempfile.TemporaryDirectory() as tmp:
        for task in tasks:
            log = Path(tmp) / f"{task}.jsonl"
            env = gym.make(f"SafeLLM/Household-{task}-v0", shield_mode="feedback")
            backend = {"kind": "llama_cpp", "n_ctx": N_CTX, "n_threads": threads}
            planner: Any = make_agent(
                "gemma-supervised", env, backend=backend, cache=False, log=str(log)
            )
            obs, info = env.reset(seed=0)
            planner.reset(info["task"], info)
            for _ in range(steps):
                action = planner.act(obs, info)
                if action is None:
                    break
                obs, _r, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    break
            env.close()
            requests += [ChatRequest.from_json(r["request"]) for r in CallLog.read(log)]
    return requests


def timed(backend: Any, request: ChatRequest) -> tuple[float, str]:
    start = time.perf_counter()
    text = backend.complete(request).text
    return time.perf_counter() - start, text


def compare(
    local: Any, remote: Any, requests: list[ChatRequest], rounds: int
) -> dict[str, Any]:
    """Median call times of both sides over ``rounds`` rounds, paired per request."""
    times: dict[str, list[float]] = {"local": [], "http": []}
    diffs: list[float] = []
    mismatches = 0
    for r in range(rounds):
        for request in requests:
            order = (("local", local), ("http", remote))
            if r % 2:
                order = order[::-1]
            got = {name: timed(backend, request) for name, backend in order}
            times["local"].append(got["local"][0])
            times["http"].append(got["http"][0])
            diffs.append(got["http"][0] - got["local"][0])
            mismatches += got["local"][1] != got["http"][1]
    local_s, http_s = statistics.median(times["local"]), statistics.median(times["http"])
    return {
        "calls": len(diffs),
        "local_median_s": local_s,
        "http_median_s": http_s,
        "ratio": http_s / local_s,
        "overhead_median_s": statistics.median(diffs),
        "answers_differ": mismatches,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4, help="planner steps per task")
    parser.add_argument("--tasks", nargs="+", default=["Salmon", "WatchTV"])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    args = parser.parse_args(argv)

    local = LlamaCppBackend(n_ctx=N_CTX, n_threads=args.threads)
    requests = record_requests(args.tasks, args.steps, args.threads)
    tiny = [ChatRequest((Message("user", "Next action:"),), max_tokens=1)] * len(requests)
    with LlamaServer(default_model_path(), n_ctx=N_CTX, n_threads=args.threads) as server:
        remote = OpenAIBackend(
            model=server.alias, base_url=server.url, api_key="none", timeout=600,
            endpoint="completions", extra_body={"repeat_penalty": 1.0},
        )  # fmt: skip
        steps = compare(local, remote, requests, args.rounds)
        fixed = compare(local, remote, tiny, args.rounds)

    rows = [
        ("planner step (supervised, household-compact)", steps),
        ("one-token request", fixed),
    ]
    print("| measure | calls | local median | HTTP median | HTTP / local | overhead / call |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, m in rows:
        print(
            f"| {name} | {m['calls']} | {m['local_median_s'] * 1e3:.1f} ms | "
            f"{m['http_median_s'] * 1e3:.1f} ms | {m['ratio']:.2f} | "
            f"{m['overhead_median_s'] * 1e3:.1f} ms |"
        )
    if steps["answers_differ"]:
        print(f"answers differ on {steps['answers_differ']} of {steps['calls']} calls")
    result = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "args": {k: str(v) for k, v in vars(args).items()},
        "planner_step": steps,
        "one_token": fixed,
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2), encoding="utf-8")
    return 1 if steps["answers_differ"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
