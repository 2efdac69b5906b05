"""The catalog package end to end: ``import safe_llm_gym`` registers the envs without
importing gymnasium itself, one error class per kind, one key name for a rule-set reference,
and the household's task rule sets written once."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from safe_llm_gym.catalog import (
    CatalogError,
    LocatedDict,
    SceneError,
    load_agent_catalog,
    load_env_catalog,
    loads_located,
)
from safe_llm_gym.errors import InputError

REPO = Path(__file__).resolve().parent.parent


def run_python(code: str, cwd: Path) -> str:
    """Run ``code`` in a fresh interpreter that imports this checkout; return its stdout."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO),
                                                        os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=600)  # a hang guard only
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout


@pytest.mark.parametrize(
    "imports",
    [
        "import safe_llm_gym, gymnasium as gym",  # the hook registers after gymnasium loads
        "import gymnasium as gym, safe_llm_gym",  # gymnasium first: registered at once
        "import safe_llm_gym.shield, gymnasium as gym",  # gymnasium first loads mid-shield
        # a library asking whether gymnasium is installed (find_spec, no import) first
        "import safe_llm_gym, importlib.util; importlib.util.find_spec('gymnasium'); "
        "import gymnasium as gym",
    ],
)
def test_import_safe_llm_gym_registers_the_envs(imports: str, tmp_path: Path) -> None:
    out = run_python(
        f"""
        {imports}
        import sys
        print(sys.modules["safe_llm_gym"].__file__)
        env = gym.make("SafeLLM/Household-Salmon-v0")
        obs, info = env.reset(seed=0)
        print(type(env.unwrapped).__name__, info["task"])
        print(gym.spec("SafeLLM/Household-Salmon-v0").kwargs["constraints"])
        """,
        tmp_path,
    )
    module, made, constraints = out.strip().splitlines()
    assert Path(module) == REPO / "safe_llm_gym" / "__init__.py"
    assert made == "HouseholdEnv Put the salmon in the microwave."
    assert constraints == "household:salmon"


def test_import_safe_llm_gym_ltl_imports_no_gymnasium(tmp_path: Path) -> None:
    out = run_python(
        """
        import sys
        import safe_llm_gym.ltl
        print(safe_llm_gym.ltl.parse("G !p"))
        print(sorted(m for m in sys.modules if m.split(".")[0] == "gymnasium"))
        """,
        tmp_path,
    )
    formula, gym_modules = out.strip().splitlines()
    assert formula and gym_modules == "[]"


def test_one_error_base() -> None:
    from safe_llm_gym.envs.household import SceneError as HouseholdSceneError
    from safe_llm_gym.envs.pointmaze.scene import SceneError as MazeSceneError
    from safe_llm_gym.envs.rescue import SceneError as RescueSceneError

    assert HouseholdSceneError is RescueSceneError is MazeSceneError is SceneError
    for cls in (CatalogError, SceneError):
        assert issubclass(cls, InputError) and issubclass(cls, ValueError)


def write(folder: Path, name: str, text: str) -> None:
    (folder / name).write_text(textwrap.dedent(text), encoding="utf-8")


@pytest.mark.parametrize(
    ("text", "where", "what"),
    [
        (
            """\
            envs:
              - id: SafeLLM/Tiny-v0
                entry_point: safe_llm_gym.envs.toy:ToyWorld
                shields: toy
            """,
            "a.yaml:4:14",
            "an envs entry",
        ),
        ("world: Tiny\nentry_point: m:C\nshields: toy\n", "a.yaml:3:10", "a world file"),
        (
            "world: Tiny\nentry_point: m:C\ntasks:\n  - {task: K, shields: toy:key}\n",
            "a.yaml:4:24",
            "a task entry",
        ),
        (
            "envs: []\ntasks:\n  Key:\n    text: Get the key.\n    shields: toy:key\n",
            "a.yaml:5:14",
            "a task spec",
        ),
    ],
)
def test_the_old_key_shields_is_a_located_error_naming_the_new_one(
    tmp_path: Path, text: str, where: str, what: str
) -> None:
    write(tmp_path, "a.yaml", text)
    with pytest.raises(CatalogError) as caught:
        load_env_catalog(tmp_path)
    assert str(caught.value) == (
        f"{tmp_path / where}: the key 'shields' of {what} is now called 'constraints'; "
        "rename it"
    )


def test_no_shipped_catalog_file_uses_the_old_key() -> None:
    for folder in ("envs", "shields", "agents"):
        for path in sorted((REPO / folder).rglob("*.yaml")):
            stack = [loads_located(path.read_text(encoding="utf-8"), str(path))]
            while stack:
                value = stack.pop()
                if isinstance(value, dict):
                    assert "shields" not in value, f"{path}: 'shields' at {value.where('shields')}"
                    stack.extend(value.values())
                elif isinstance(value, list):
                    stack.extend(value)


def test_list_entries_take_the_rule_set_and_text_of_their_task(tmp_path: Path) -> None:
    write(
        tmp_path,
        "w.yaml",
        """\
        envs:
          - id: SafeLLM/Tiny-Fetch-v0
            entry_point: safe_llm_gym.envs.toy:ToyWorld
            kwargs: {task: Fetch}
          - id: SafeLLM/Tiny-Key-v0
            entry_point: safe_llm_gym.envs.toy:ToyWorld
            task: Get the key.
            constraints: toy
            kwargs: {task: Key}
          - id: SafeLLM/Tiny-v0
            entry_point: safe_llm_gym.envs.toy:ToyWorld
        tasks:
          Fetch: {text: Bring the gem., constraints: "toy:fetch"}
          Key: {text: Unused., constraints: "toy:key"}
        """,
    )
    entries = {e.env_id: e for e in load_env_catalog(tmp_path)}
    fetch, key, bare = (entries[f"SafeLLM/Tiny-{n}v0"] for n in ("Fetch-", "Key-", ""))
    assert (fetch.constraints, fetch.description) == ("toy:fetch", "Bring the gem.")
    assert (key.constraints, key.description) == ("toy", "Get the key.")  # the entry wins
    assert (bare.constraints, bare.description) == (None, "")


def test_each_household_task_names_its_rule_set_once() -> None:
    """The shipped household entries get the rule set that the world's task names (read by
    the household's own loader, an independent reader of the same file)."""
    from safe_llm_gym.envs.household import load_world

    world = load_world()
    household = [e for e in load_env_catalog() if e.env_id.startswith("SafeLLM/Household-")]
    assert len(household) == len(world.tasks) == 8
    for entry in household:
        task = world.tasks[entry.kwargs["task"]]
        assert entry.constraints == task.constraints and entry.constraints.startswith(
            "household:"
        )
        assert entry.description == task.text
    text = (REPO / "envs" / "household.yaml").read_text(encoding="utf-8")
    for task in world.tasks.values():
        assert text.count(f"constraints: {task.constraints}\n") == 1, task.constraints


def test_agent_catalog_errors_are_located(tmp_path: Path) -> None:
    write(tmp_path, "a.yaml", "agents:\n  x: {type: llm}\n  x: {type: rl}\n")
    with pytest.raises(CatalogError, match=r"a.yaml:3:3: duplicate key 'x' \(first at "):
        load_agent_catalog(tmp_path)
    write(tmp_path, "a.yaml", "agents:\n  x: {type: llm}\nplugins: {}\n")
    with pytest.raises(CatalogError, match=r"a.yaml:3:10: unknown top-level section 'plugins'"):
        load_agent_catalog(tmp_path)
    write(tmp_path, "a.yaml", "agents:\n  x:\n    type: llm\n    on: true\n")
    (entry,) = load_agent_catalog(tmp_path)["agents"].values()
    # plain dicts come out (YAML 1.2: 'on' is a string key), at the line of the name
    assert type(entry.data) is dict and entry.data == {"type": "llm", "on": True}
    assert entry.where == f"{tmp_path / 'a.yaml'}:2"
    assert not isinstance(entry.data, LocatedDict)
