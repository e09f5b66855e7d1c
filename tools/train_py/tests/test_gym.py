"""wdt.gym: the registered single env passes gymnasium's checker; the vector env hands out
zero-copy views inside its batched spaces, autoresets in the same step with the finished
episode's final observation, reseeds on reset(seed), and maps heading bins through the C++
contract."""
import math
import pathlib

import numpy as np
import pytest

wdt = pytest.importorskip("wdt")
gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import wdt.gym as wgym  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROOM = ROOT / "tests" / "data" / "scene" / "room.yaml"
CHEAP = {"rays": 20000, "max_depth": 2}


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    plan = wdt.load_floor_plan(str(ROOM))
    cache = str(tmp_path_factory.mktemp("fields"))  # the traced field goes here, not into the cwd
    field = wdt.load_or_trace_field(plan, 0, cache, **CHEAP, threads=1)
    return plan, field


def test_registered_env_passes_the_checker(tmp_path):
    for action in wgym.ACTION_MODES:
        env = gymnasium.make("wdt/Nav-v0", map=str(ROOM), target=1, field_cache=str(tmp_path), action=action,
                             render_mode="rgb_array", **CHEAP)
        check_env(env.unwrapped)
        obs, info = env.reset(seed=3)
        assert env.observation_space.contains(obs) and info["category"] == "los"
        assert env.render().shape == (72, 96, 3)
        env.close()


def test_the_benchmark_map_p_target_7(tmp_path):
    """The call of the docs, on a shipped test map (its field traced into tmp_path)."""
    env = gymnasium.make("wdt/Nav-v0", map="P", target=7, maps_dir=str(ROOT / "maps"), field_cache=str(tmp_path),
                         threads=2)
    assert env.unwrapped.category == "nlos2"
    check_env(env.unwrapped)


def test_make_by_map_name_and_bad_names(tmp_path):
    maps = ROOT / "maps"
    env = gymnasium.make("wdt/Nav-v0", map="room", target=2, maps_dir=str(ROOM.parent), field_cache=str(tmp_path),
                         **CHEAP)
    obs, _ = env.reset(seed=0)
    assert set(obs) == set(wdt.OBS_GROUPS) | {"map"}  # mapping is on by default (docs/simulator.md)
    with pytest.raises(FileNotFoundError, match="nowhere.yaml"):
        gymnasium.make("wdt/Nav-v0", map="nowhere", maps_dir=str(maps), field_cache=str(tmp_path))
    with pytest.raises(ValueError, match="no target with id 9"):
        gymnasium.make("wdt/Nav-v0", map=str(ROOM), target=9, field_cache=str(tmp_path), **CHEAP)


def test_single_env_same_seed_same_episode(tmp_path):
    env = gymnasium.make("wdt/Nav-v0", map=str(ROOM), target=1, field_cache=str(tmp_path), **CHEAP)
    runs = []
    for seed in (7, 7, 8):
        obs, _ = env.reset(seed=seed)
        trace = [obs["wireless"].copy()]
        for a in (0, 0, 1, 0):
            obs, r, term, trunc, info = env.step(a)
            trace.append(obs["wireless"].copy())
            assert info["ingredients"].shape == (len(wdt.ING),)
            assert r == pytest.approx(info["ingredients"][wdt.ING["dist_geodesic"]] + info["ingredients"][wdt.ING["success"]])
        runs.append(np.stack(trace))
    np.testing.assert_array_equal(runs[0], runs[1])
    assert not np.array_equal(runs[0], runs[2])  # another seed, other noise draws


def test_vector_env_views_spaces_and_same_step_autoreset(room):
    plan, field = room
    cfg = wdt.SimConfig()
    cfg.horizon = 3
    env = wgym.WdtVectorEnv([wdt.Task(plan, field, 0)], 4, cfg, seed=1)
    assert isinstance(env, gymnasium.vector.VectorEnv)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert np.shares_memory(obs["pose"], env.env.pose) and np.shares_memory(obs["total_snr"], env.env.total_snr)
    assert obs["total_snr"].shape == (4, 1)
    actions = np.array([2, 2, 1, 0])
    for t in range(3):
        obs, rew, term, trunc, info = env.step(actions)
        assert env.observation_space.contains(obs) and rew.shape == (4,) and rew.dtype == np.float32
    # The horizon (3 primitives) ended every episode in this step: the rows already show the next
    # episode's start, info["final_obs"] the finished episode's last observation.
    assert trunc.all() and not term.any() and info["_final_obs"].all()
    prev_action = wdt.OBS_LAYOUT["last_action"][1]
    np.testing.assert_array_equal(obs["prev"][:, prev_action][:, 0], wdt.NO_ACTION)
    np.testing.assert_array_equal(info["final_obs"]["prev"][:, prev_action][:, 0], actions.astype(np.float32))
    phi = wdt.OBS_LAYOUT["phi"][1]
    assert info["final_obs"]["pose"][0, phi][0] == pytest.approx(-3 * cfg.turn_step, abs=0.2)  # three right turns
    np.testing.assert_array_equal(info["episode_steps"], 3)


def test_vector_env_bins_use_the_cpp_heading_and_reseed(room):
    plan, field = room
    env = wgym.WdtVectorEnv([wdt.Task(plan, field, 0)], 2, wdt.SimConfig(), seed=1, action="bins", heading_bins=24)
    assert env.single_action_space == gymnasium.spaces.Discrete(24)
    first, _ = env.reset(seed=5)
    first = {k: v.copy() for k, v in first.items()}
    obs, *_ = env.step(np.array([12, 6]))
    last_heading = wdt.OBS_LAYOUT["last_heading"][1]
    np.testing.assert_array_equal(obs["prev"][:, last_heading][:, 0], wdt.heading_of_bin(np.array([12, 6]), 24))
    assert obs["prev"][0, last_heading][0] == np.float32(math.pi)
    again, _ = env.reset(seed=5)
    for k in first:
        np.testing.assert_array_equal(again[k], first[k])
    other, _ = env.reset(seed=6)
    assert not np.array_equal(other["wireless"], first["wireless"])
    with pytest.raises(ValueError, match="action 'walk'"):
        wgym.WdtVectorEnv([wdt.Task(plan, field, 0)], 1, action="walk")
