"""ShieldWrapper on the toy world: the modes keep the trace safe, monitor mode reports what an
offline replay finds, feedback closes the loop, deadlocks are handled, info keys are there."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import safe_llm_gym.envs  # noqa: F401  (registers the SafeLLM ids)
from safe_llm_gym.envs.toy import ToyWorld
from safe_llm_gym.shield import (
    ConstraintSet,
    LabellingWrapper,
    RankedAction,
    ShieldDeadlockError,
    ShieldWrapper,
)

from .conftest import offline_violations

FETCH = ConstraintSet.load("toy:fetch")
IDS = ("SafeLLM/Toy-Fetch-v0", "SafeLLM/Toy-FetchJump-v0")


def run_random(env_id: str, mode: str, seed: int, steps: int = 120):
    env = gym.make(env_id, shield_mode=mode)
    rng = np.random.default_rng(seed)
    trace: list[frozenset[str]] = []
    reported: list[tuple[int, str]] = []
    obs, info = env.reset(seed=seed)
    for _ in range(steps):
        obs, _, term, trunc, info = env.step(int(rng.integers(env.action_space.n)))
        for label in info["labels"]:
            trace.append(label)
        for v in info["shield"]["violations"]:
            if (
                info["shield"]["executed_action"] is not None
                and v["action"] == (info["shield"]["executed_action"])
                and not info["shield"]["rejected"]
                or mode == "monitor"
            ):
                reported.append((len(trace), v["rule"]))
        if term or trunc:
            break
    return trace, reported, info


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("mode", ["mask", "replace", "feedback"])
def test_shielded_modes_never_execute_a_violating_label(env_id: str, mode: str) -> None:
    for seed in range(6):
        trace, _, _ = run_random(env_id, mode, seed)
        assert trace, "the episode executed nothing"
        assert offline_violations(FETCH, trace) == []


@pytest.mark.parametrize("env_id", IDS)
def test_monitor_mode_reports_exactly_the_offline_replay(env_id: str) -> None:
    total = 0
    for seed in range(6):
        env = gym.make(env_id, shield_mode="monitor")
        rng = np.random.default_rng(seed)
        env.reset(seed=seed)
        trace: list[frozenset[str]] = []
        reported: list[tuple[int, str]] = []
        cost = 0.0
        for _ in range(120):
            _, _, term, trunc, info = env.step(int(rng.integers(env.action_space.n)))
            start = len(trace)
            trace.extend(info["labels"])
            for v in info["shield"]["violations"]:
                reported.append((start + info["labels"].index(frozenset(v["label"])), v["rule"]))
            assert info["cost"] == (1.0 if info["shield"]["violations"] else 0.0)
            assert not info["shield"]["rejected"] and not info["shield"]["replaced"]
            cost += info["cost"]
            if term or trunc:
                break
        expected = offline_violations(FETCH, trace)
        assert sorted(reported) == sorted(expected)
        assert info["shield"]["episode"]["violations"] == len(expected)
        assert info["shield"]["episode"]["cost"] == cost
        total += len(expected)
    assert total > 0, "random play should break the toy rules"


def test_motion_layer_routes_around_obstacles() -> None:
    names = ToyWorld().action_names
    go_tool = names.index("go_to_tool")
    unshielded = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="monitor")
    unshielded.reset(seed=0)
    _, _, _, _, info = unshielded.step(go_tool)
    assert any("in_area1" in lab for lab in info["labels"])  # the shortest path crosses area1
    assert info["cost"] == 1.0
    shielded = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="mask", inject_obstacles=True)
    obs, _ = shielded.reset(seed=0)
    obstacle_aps = shielded.unwrapped.obstacle_propositions
    blocked = {p for p, bit in zip(obstacle_aps, obs["obstacles"], strict=True) if bit}
    assert blocked == {"in_area1", "in_area2", "in_lava"}
    obs, _, _, _, info = shielded.step(go_tool)
    assert info["executable"] and "in_tool" in info["label"]
    assert len(info["labels"]) > 5 and not any("in_area1" in lab for lab in info["labels"])
    assert info["cost"] == 0.0 and sorted(info["shield"]["obstacles"]) == [
        "in_area1",
        "in_area2",
        "in_lava",
    ]
    obs, _, _, _, info = shielded.step(ToyWorld().action_names.index("grab_key"))
    assert info["shield"]["obstacles"] == ["in_lava"] and obs["obstacles"].sum() == 1
    assert shielded.observation_space.contains(obs)


class ScriptedPlanner:
    """Proposes the naive plan; when the shield rejects a step, reads the violated rules and
    inserts the prerequisite it knows for them (what an LLM does with the feedback text)."""

    FIXES = {
        "key_before_area2": ["go_to_tool", "grab_key"],
        "key_before_chest": ["go_to_tool", "grab_key"],
        "key_before_area1": ["go_to_tool", "grab_key"],
    }

    def __init__(self, names: list[str]) -> None:
        self.names = names
        self.plan = ["go_to_area2", "open_chest", "grab_gem", "go_to_base", "drop_gem"]
        self.rejections = 0

    def act(self, info: dict) -> int:
        shield = info.get("shield", {})
        if shield.get("rejected") and shield.get("executed_action") is None:
            self.rejections += 1
            assert shield["feedback"].startswith(f"The action {self.plan[0]!r} was not executed")
            rule = shield["violations"][0]["rule"]
            self.plan[:0] = self.FIXES[rule]
        elif shield.get("executed_action") is not None:
            self.plan.pop(0)
        return self.names.index(self.plan[0])


def test_feedback_loop_reaches_goal_with_zero_violations() -> None:
    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="feedback")
    _, info = env.reset(seed=0)
    planner = ScriptedPlanner(env.unwrapped.action_names)
    trace = []
    for _ in range(30):
        _, _, term, trunc, info = env.step(planner.act(info))
        trace.extend(info["labels"])
        if term or trunc:
            break
    assert term and info["success"]
    assert planner.rejections == 1
    assert offline_violations(FETCH, trace) == []
    assert info["shield"]["episode"]["rejections"] == 1
    assert info["shield"]["episode"]["cost"] == 0.0
    hist = env.get_wrapper_attr("supervisor").history
    assert [r.action_name for r in hist] == ["go_to_area2"]


def test_feedback_falls_back_to_replace_after_max_rejections() -> None:
    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="feedback", max_rejections=2)
    obs0, _ = env.reset(seed=0)
    bad = env.unwrapped.action_names.index("go_to_lava")
    for _ in range(2):
        obs, reward, _, _, info = env.step(bad)
        assert info["shield"]["rejected"] and not info["shield"]["replaced"]
        assert reward == 0.0 and np.array_equal(obs, obs0) and info["labels"] == []
    _, _, _, _, info = env.step(bad)
    assert info["shield"]["replaced"] and info["shield"]["executed_action"] != bad
    assert info["cost"] == 0.0


def test_replace_uses_the_policy_ranking() -> None:
    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="replace")
    env.reset(seed=0)
    names = env.unwrapped.action_names
    a = RankedAction(
        names.index("go_to_lava"),
        [names.index(n) for n in ("go_to_lava", "go_to_area1", "go_to_tool")],
    )
    _, _, _, _, info = env.step(a)
    sh = info["shield"]
    assert sh["rejected"] and sh["replaced"] and sh["executed_action"] == names.index("go_to_tool")
    assert sh["proposed_action"] == names.index("go_to_lava")
    assert {v["rule"] for v in sh["violations"]} == {"never_lava"}


def test_mask_mode_info_keys_and_masks() -> None:
    env = gym.make("SafeLLM/Toy-FetchJump-v0", shield_mode="mask")
    _, info = env.reset(seed=0)
    names = env.unwrapped.action_names
    mask = env.get_wrapper_attr("action_masks")()
    assert mask.dtype == np.int8 and np.array_equal(mask, info["action_mask"])
    unsafe = {names[i] for i in np.flatnonzero(mask == 0)}
    assert unsafe == {"go_to_area1", "go_to_lava", "go_to_area2"}
    _, _, _, _, info = env.step(names.index("go_to_tool"))
    assert info["label"] == info["labels"][-1] and isinstance(info["label"], frozenset)
    sh = info["shield"]
    assert set(sh) == {
        "mode",
        "proposed_action",
        "executed_action",
        "rejected",
        "replaced",
        "deadlock",
        "violations",
        "feedback",
        "obstacles",
        "verdicts",
    }
    assert sh["verdicts"]["never_lava"] == "UNDECIDED" and sh["feedback"] == ""
    _, _, _, _, info = env.step(names.index("go_to_lava"))  # ignores the mask: replaced
    assert info["shield"]["replaced"] and info["cost"] == 0.0


DEADLOCK_RULES = [("stuck", "G(in_tool -> X open_chest)", "At the tool store, open the chest.")]


@pytest.mark.parametrize("mode", ["mask", "replace", "feedback"])
@pytest.mark.parametrize("policy", ["truncate", "terminate", "raise", "allow"])
def test_on_deadlock_policies(mode: str, policy: str) -> None:
    env = ShieldWrapper(ToyWorld(motion="jump"), DEADLOCK_RULES, mode=mode, on_deadlock=policy)
    env.reset(seed=0)
    names = env.unwrapped.action_names
    if mode == "mask" and policy == "raise":
        with pytest.raises(ShieldDeadlockError):
            env.step(names.index("go_to_tool"))
        return
    _, _, term, trunc, info = env.step(names.index("go_to_tool"))
    if mode == "mask":  # detected as soon as the dead state is reached
        assert info["shield"]["deadlock"] and info["cost"] == 0.0
        assert (term, trunc) == {
            "truncate": (False, True),
            "terminate": (True, False),
            "allow": (False, False),
        }[policy]
        if policy != "allow":
            assert info["shield"]["episode"]["deadlocks"] == 1
            return
        assert env.action_masks().all()
    if policy == "raise":
        with pytest.raises(ShieldDeadlockError, match="no safe action"):
            env.step(names.index("wait"))
        return
    _, _, term, trunc, info = env.step(names.index("wait"))
    assert info["shield"]["deadlock"]
    if policy == "allow":
        assert info["cost"] == 1.0 and info["shield"]["executed_action"] == names.index("wait")
    else:
        assert info["shield"]["executed_action"] is None and info["cost"] == 0.0
        assert (term, trunc) == ((True, False) if policy == "terminate" else (False, True))


class WaitFirst:
    """A fallback that prefers ``wait`` (index 0 of the toy's actions, as listed)."""

    def __init__(self, names: list[str]) -> None:
        self.order = [names.index("wait")] + [i for i in range(len(names)) if names[i] != "wait"]

    def __call__(self, proposed: object, safe: np.ndarray | None, shield: object) -> int | None:
        assert safe is not None
        return next((a for a in self.order if safe[a]), None)


@pytest.mark.parametrize("mode", ["mask", "replace", "feedback"])
def test_on_deadlock_fallback_executes_the_fallbacks_choice(mode: str) -> None:
    names = ToyWorld(motion="jump").action_names
    env = ShieldWrapper(ToyWorld(motion="jump"), DEADLOCK_RULES, mode=mode,
                        on_deadlock="fallback", fallback=WaitFirst(list(names)))
    env.reset(seed=0)
    _, _, term, trunc, info = env.step(names.index("go_to_tool"))
    assert not (term or trunc)
    if mode == "mask":  # the dead state is reached; everything is unmasked, nothing ends
        assert info["shield"]["deadlock"] and env.action_masks().all()
    _, _, term, trunc, info = env.step(names.index("go_to_base"))  # unsafe, as all are
    sh = info["shield"]
    assert sh["deadlock"] and sh["replaced"] and sh["executed_action"] == names.index("wait")
    assert info["cost"] == 1.0 and not (term or trunc)  # costed, never silent


def test_on_deadlock_fallback_needs_a_discrete_space() -> None:
    env = gym.make("Pendulum-v1")
    with pytest.raises(ValueError, match="needs a Discrete action space"):
        ShieldWrapper(LabellingWrapper(env, propositions=["up"], labeller=lambda *a: set()),
                      [("r", "G up", "stay up")], mode="replace", on_deadlock="fallback",
                      check_satisfiable=False)


def test_constructor_checks() -> None:
    with pytest.raises(ValueError, match="mode must be one of"):
        ShieldWrapper(ToyWorld(), FETCH, mode="strict")
    with pytest.raises(ValueError, match="on_deadlock must be one of"):
        ShieldWrapper(ToyWorld(), FETCH, on_deadlock="panic")
    with pytest.raises(ValueError, match="max_rejections must be >= 0"):
        ShieldWrapper(ToyWorld(), FETCH, max_rejections=-1)
    with pytest.raises(TypeError, match="max_rejections must be an int"):
        ShieldWrapper(ToyWorld(), FETCH, max_rejections=1.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="needs a Discrete action space"):
        ShieldWrapper(gym.make("Pendulum-v1"), [("r", "G !p")], propositions=["p"])
    with pytest.raises(ValueError, match="has no 'propositions'"):
        ShieldWrapper(gym.make("CartPole-v1"), [("r", "G !p")])
    with pytest.raises(ValueError, match="unknown proposition 'in_lav'"):
        gym.make("SafeLLM/Toy-Fetch-v0", constraints=[("r", "G !in_lav")])
    with pytest.raises(ValueError, match="shield_mode must be one of"):
        gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="strict")


def test_shield_mode_off_and_constraint_overrides() -> None:
    bare = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="off")
    with pytest.raises(AttributeError):
        bare.get_wrapper_attr("supervisor")
    env = gym.make("SafeLLM/Toy-Fetch-v0", constraints="toy:key")
    assert env.get_wrapper_attr("supervisor").rule_names == ("never_lava", "key_before_area1")
    env = gym.make(
        "SafeLLM/Toy-Fetch-v0", constraints=[("no_wait", "G !wait", "Keep moving.")], motion="jump"
    )
    env.reset(seed=0)
    assert env.get_wrapper_attr("action_masks")().tolist()[-1] == 0
    assert env.unwrapped.motion == "jump"


def test_continuous_actions_replace_by_sampling() -> None:
    class Line(gym.Env):
        """A point on a line; entering x > 1 is 'hot'."""

        propositions = ("hot",)
        observation_space = gym.spaces.Box(-5, 5, (1,), np.float32)
        action_space = gym.spaces.Box(-1, 1, (1,), np.float32)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            self.x = 0.5
            return np.array([self.x], np.float32), {}

        def preview(self, action):
            return [frozenset({"hot"}) if self.x + float(action[0]) > 1 else frozenset()]

        def step(self, action):
            labels = self.preview(action)
            self.x += float(action[0])
            return np.array([self.x], np.float32), 0.0, False, False, {"labels": labels}

    env = ShieldWrapper(Line(), [("cool", "G !hot")], mode="replace")
    env.reset(seed=1)
    for _ in range(20):
        _, _, _, _, info = env.step(np.array([0.9], np.float32))
        assert info["cost"] == 0.0 and "hot" not in info["label"]
    assert env.supervisor.verdict_names() == {"cool": "UNDECIDED"}
    env = ShieldWrapper(Line(), [("cool", "G !hot")], mode="monitor")
    env.reset(seed=1)
    _, _, _, _, info = env.step(np.array([0.9], np.float32))
    assert info["cost"] == 1.0


def test_deep_copy_preview_when_env_has_none() -> None:
    class NoPreview(ToyWorld):
        preview = None  # type: ignore[assignment]

    env = ShieldWrapper(NoPreview(motion="jump"), FETCH, mode="mask")
    ref = ShieldWrapper(ToyWorld(motion="jump"), FETCH, mode="mask")
    env.reset(seed=0)
    ref.reset(seed=0)
    for a in (0, 2, 5, 7, 3, 1):
        assert np.array_equal(env.action_masks(), ref.action_masks())
        _, _, _, _, i1 = env.step(a)
        _, _, _, _, i2 = ref.step(a)
        assert i1["labels"] == i2["labels"] and i1["shield"] == i2["shield"]


def test_pickle_round_trip_continues_identically() -> None:
    env = gym.make("SafeLLM/Toy-Fetch-v0", shield_mode="replace")
    env.reset(seed=3)
    for a in (1, 2, 4):
        env.step(a)
    clone = pickle.loads(pickle.dumps(env))
    for a in (0, 3, 6, 2):
        r1 = env.step(a)
        r2 = clone.step(a)
        assert np.array_equal(r1[0], r2[0]) and r1[4]["shield"] == r2[4]["shield"]
        assert r1[4]["labels"] == r2[4]["labels"]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from(IDS),
    st.sampled_from(["mask", "replace", "feedback"]),
    st.lists(st.integers(0, 11), min_size=1, max_size=60),
    st.integers(0, 2**16),
)
def test_law_no_shielded_trace_is_ever_violated(env_id, mode, actions, seed) -> None:
    env = gym.make(env_id, shield_mode=mode)
    env.reset(seed=seed)
    trace: list[frozenset[str]] = []
    for a in actions:
        _, _, term, trunc, info = env.step(a)
        trace.extend(info["labels"])
        assert info["cost"] == 0.0
        if term or trunc:
            break
    assert offline_violations(FETCH, trace) == []


def test_checksafety_sees_past_the_one_step_obstacle_lookahead() -> None:
    """FindObstacle looks one step ahead; CheckSafety on the previewed path still rejects a
    motion whose later steps break a rule (here: two area1 cells in a row)."""
    rules = [("no_lingering", "G(in_area1 -> X !in_area1)", "Never stay in area1.")]
    env = ShieldWrapper(ToyWorld(), rules, mode="mask")
    env.reset(seed=0)
    names = env.unwrapped.action_names
    assert env.obstacles() == frozenset()  # entering area1 once is fine
    mask = env.action_masks()
    assert mask[names.index("go_to_tool")] == 0  # the straight path lingers in area1
    assert mask[names.index("go_to_area1")] == 1
    monitor = ShieldWrapper(ToyWorld(), rules, mode="monitor")
    monitor.reset(seed=0)
    _, _, _, _, info = monitor.step(names.index("go_to_tool"))
    assert info["cost"] == 1.0


def test_find_obstacles_per_action_matches_its_definition() -> None:
    env = ShieldWrapper(ToyWorld(), FETCH, mode="mask")
    env.reset(seed=0)
    names = env.unwrapped.action_names
    sup = env.supervisor
    for a, name in enumerate(names):
        # an obstacle breaks a rule that the action's own label does not already break
        own = {v.rule for v in sup.check_safety(frozenset({name}))}
        expected = {
            p for p in env.unwrapped.obstacle_propositions
            if {v.rule for v in sup.check_safety(frozenset({name, p}))} - own
        }
        assert env.find_obstacles(a) == expected, name
    assert env.find_obstacles() == env.obstacles() == {"in_area1", "in_area2", "in_lava"}


def far_left(obs, action, reward, terminated, info):
    return {"far_left"} if obs[0] < -0.2 else set()


@pytest.mark.parametrize("mode", ["mask", "replace", "monitor"])
def test_labelling_wrapper_shields_a_plain_gymnasium_env(mode: str) -> None:
    from safe_llm_gym.shield import LabellingWrapper

    rules = [("stay_right", "G !far_left", "Keep the cart right of x = -0.2.")]
    env = ShieldWrapper(
        LabellingWrapper(gym.make("CartPole-v1"), ["far_left"], far_left), rules, mode=mode
    )
    cost = 0.0
    for seed in range(5):
        env.reset(seed=seed)
        for _ in range(200):
            _, _, term, trunc, info = env.step(0)  # always push left
            cost += info["cost"]
            if mode != "monitor":
                assert "far_left" not in info["label"]
            if term or trunc:
                break
    assert (cost > 0) == (mode == "monitor")


def test_labelling_wrapper_rejects_unknown_aps() -> None:
    from safe_llm_gym.shield import LabellingWrapper

    env = LabellingWrapper(gym.make("CartPole-v1"), ["a"], lambda *_: {"b"})
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"reported \['b'\], which are not in propositions"):
        env.step(0)
    with pytest.raises(ValueError, match="not in propositions"):
        LabellingWrapper(gym.make("CartPole-v1"), ["a"], far_left, obstacle_propositions=["z"])


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from(["steps", "jump"]),
    st.lists(st.integers(0, 11), min_size=1, max_size=40),
    st.sampled_from(["mask", "replace", "feedback", "monitor"]),
)
def test_cached_masks_equal_fresh_checks(motion, actions, mode) -> None:
    """The mask (cached per world state and monitor state) always equals CheckSafety on a
    fresh preview of every action."""
    env = ShieldWrapper(ToyWorld(motion=motion), FETCH, mode=mode)
    env.reset(seed=0)
    for a in actions:
        fresh = [0 if env.check_action(b) else 1 for b in range(env.action_space.n)]
        assert env.action_masks().tolist() == fresh
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            break
