"""Registration of the envs/*.yaml catalog: both file forms, located errors, overrides."""

from __future__ import annotations

import textwrap
from pathlib import Path

import gymnasium as gym
import pytest

import safe_llm_gym.envs  # noqa: F401
from safe_llm_gym.catalog import CatalogError, load_env_catalog
from safe_llm_gym.envs.registration import make_env, register_all


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_every_catalog_entry_is_registered() -> None:
    ids = [e.env_id for e in load_env_catalog()]
    assert len(ids) == len(set(ids)) and ids
    for env_id in ids:
        assert env_id in gym.registry, env_id
        spec = gym.spec(env_id)
        assert spec.entry_point == "safe_llm_gym.envs.registration:make_env"


def test_world_form_and_list_form(tmp_path: Path) -> None:
    write(
        tmp_path,
        "a.yaml",
        """\
        world: Tiny
        entry_point: safe_llm_gym.envs.toy:ToyWorld
        kwargs: {motion: jump}
        constraints: toy:key
        shield: {mode: replace}
        max_episode_steps: 7
        tasks:
          - task: Key
            kwargs: {goal: [holding_key]}
          - task: Fetch
            version: 2
            constraints: toy:fetch
            shield: {mode: monitor}
        """,
    )
    write(
        tmp_path,
        "b.yaml",
        """\
        scenes: {ignored: true}
        envs:
          - id: SafeLLM/Tiny-v0
            entry_point: safe_llm_gym.envs.toy:ToyWorld
            constraints: toy
        """,
    )
    write(tmp_path, "c.yaml", "notes: a data file without envs registers nothing\n")
    entries = {e.env_id: e for e in load_env_catalog(tmp_path)}
    assert set(entries) == {"SafeLLM/Tiny-Key-v0", "SafeLLM/Tiny-Fetch-v2", "SafeLLM/Tiny-v0"}
    key = entries["SafeLLM/Tiny-Key-v0"]
    assert key.kwargs == {"motion": "jump", "goal": ["holding_key"]}
    assert key.constraints == "toy:key" and key.shield == {"mode": "replace"}
    assert entries["SafeLLM/Tiny-Fetch-v2"].shield == {"mode": "monitor"}
    ids = register_all(tmp_path)
    env = gym.make("SafeLLM/Tiny-Key-v0")
    assert env.get_wrapper_attr("mode") == "replace"
    env.reset(seed=0)
    for _ in range(7):
        _, _, term, trunc, info = env.step(11)  # wait: the inner time limit ends it
    assert trunc and info["shield"]["episode"]["steps"] == 7
    for env_id in ids:
        gym.registry.pop(env_id)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("world: Tiny\nentry_point: m:C\ntask: [x]\n", r"a.yaml:3:7: unknown key\(s\) task"),
        ("envs:\n  - id: Tiny-v0\n    entry_point: m:C\n", r"a.yaml:2:9: id 'Tiny-v0' must"),
        (
            "world: Tiny\nentry_point: m:C\ntasks:\n  - {task: K, shield: {mod: mask}}\n",
            r"a.yaml:4:23: unknown shield setting\(s\) mod",
        ),
        (
            "world: Tiny\nentry_point: m:C\ntasks:\n  - {task: K}\n  - {task: K}\n",
            r"a.yaml:5:5: SafeLLM/Tiny-K-v0 is already defined at .*a.yaml:4:5",
        ),
        ("world: Tiny\nentry_point: m:C\nmax_episode_steps: -1\n", "must be a positive int"),
        ("world: 'Bad-Name'\nentry_point: m:C\n", "must be an identifier"),
        ("world: Tiny\nentry_point: m:C\nkwargs: {a: 1\n", r"a.yaml:4:1: invalid YAML"),
    ],
)
def test_catalog_errors_are_located(tmp_path: Path, text: str, message: str) -> None:
    (tmp_path / "a.yaml").write_text(text, encoding="utf-8")
    with pytest.raises((CatalogError, ValueError), match=message):
        load_env_catalog(tmp_path)


def test_make_env_overrides() -> None:
    env = make_env(
        entry_point="safe_llm_gym.envs.toy:ToyWorld",
        world_kwargs={"motion": "jump"},
        constraints="toy:fetch",
        shield={"mode": "feedback", "max_rejections": 5},
        max_episode_steps=3,
        on_deadlock="terminate",
        motion="steps",
    )
    assert env.mode == "feedback" and env.max_rejections == 5 and env.on_deadlock == "terminate"
    assert env.unwrapped.motion == "steps"
    bare = make_env(entry_point="safe_llm_gym.envs.toy:ToyWorld", shield_mode="off")
    assert isinstance(bare, gym.Env) and not hasattr(bare, "supervisor")
    with pytest.raises(ValueError, match="module:attribute"):
        make_env(entry_point="safe_llm_gym.envs.toy.ToyWorld")
