"""PPO pieces without the simulator: GAE against a hand-computed example, hidden-state reset at
episode ends, truncated BPTT reproducing the acting pass, heading bins, and one PPO update."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from wdt_train.policy import HEADING_BINS, OBS_GROUPS, GruActorCritic, heading_of_bin, obs_to_torch
from wdt_train.gru_sequence import gru_sequence
from wdt_train.ppo import Actor, PpoConfig, Rollout, gae, ppo_update


def test_gae_hand_computed():
    # gamma 0.9, lambda 0.8; the episode ends with step 1 (no bootstrap across it).
    # t2: delta = 3 + 0.9*2.0 - 1.5 = 3.3                -> A2 = 3.3
    # t1: delta = 2 - 1.0 = 1.0 (done)                    -> A1 = 1.0
    # t0: delta = 1 + 0.9*1.0 - 0.5 = 1.4                 -> A0 = 1.4 + 0.72*1.0 = 2.12
    r = np.array([[1.0], [2.0], [3.0]])
    v = np.array([[0.5], [1.0], [1.5]])
    d = np.array([[0.0], [1.0], [0.0]])
    adv, ret = gae(r, v, d, np.array([2.0]), gamma=0.9, lam=0.8)
    np.testing.assert_allclose(adv[:, 0], [2.12, 1.0, 3.3], atol=1e-12)
    np.testing.assert_allclose(ret[:, 0], [2.62, 2.0, 4.8], atol=1e-12)


def test_gae_lambda_one_no_done_is_discounted_return_minus_value():
    r = np.array([[1.0, 0.0], [1.0, 2.0]])
    v = np.array([[0.3, 0.1], [0.2, 0.4]])
    adv, ret = gae(r, v, np.zeros((2, 2)), np.array([5.0, -1.0]), gamma=0.5, lam=1.0)
    # env 0: G0 = 1 + 0.5*1 + 0.25*5 = 2.75 ; env 1: G0 = 0 + 0.5*2 + 0.25*(-1) = 0.75
    np.testing.assert_allclose(ret[0], [2.75, 0.75], atol=1e-12)
    np.testing.assert_allclose(adv[0], [2.75 - 0.3, 0.75 - 0.1], atol=1e-12)


def test_heading_bins():
    assert HEADING_BINS == 24
    h = heading_of_bin(np.arange(24))
    assert h[0] == 0.0
    assert h[6] == pytest.approx(np.pi / 2, abs=1e-6)      # 90 deg CCW = left
    assert h[12] == np.float32(np.pi)                      # wrapped to (-pi, pi]: +pi, as in C++
    assert h[18] == pytest.approx(-np.pi / 2, abs=1e-6)    # 270 deg = -90 deg = right
    assert h.dtype == np.float32 and np.all((h > -np.pi) & (h <= np.float32(np.pi)))


def _obs(rng, n):
    return {
        "wireless": rng.normal(0, 1, (n, 15)).astype(np.float32) * 20,
        "mask": (rng.random((n, 5)) > 0.3).astype(np.float32),
        "total_snr": rng.normal(30, 10, (n, 1)).astype(np.float32),
        "pose": rng.normal(0, 3, (n, 3)).astype(np.float32),
        "prev": rng.normal(0, 1, (n, 2)).astype(np.float32),
        "local_map": _maps(rng, n),
    }


def _maps(rng, n):
    """Random egocentric maps: each cell unknown, occupied or free (the channels exclusive)."""
    k = rng.integers(0, 3, (n, 32 * 32))
    return np.concatenate([(k == 1), (k == 2)], 1).astype(np.float32)


def _net(seed=3, hidden=8):
    torch.manual_seed(seed)
    net = GruActorCritic(mlp=(16,), hidden=hidden)
    with torch.no_grad():  # larger actor weights than the near-uniform init, so logits differ
        net.actor.weight.normal_(0, 0.5)
    return net


def test_hidden_state_is_zeroed_exactly_for_finished_envs():
    net = _net()
    actor = Actor(net, 3, torch.device("cpu"))
    rng = np.random.default_rng(0)
    for _ in range(3):
        actor.act(obs_to_torch(_obs(rng, 3)), torch.Generator().manual_seed(1))
    h_before = actor.h.clone()
    assert torch.all(h_before.abs().sum(1) > 0)
    actor.episode_done(np.array([False, True, False]))
    assert torch.equal(actor.h[1], torch.zeros(8))
    assert torch.equal(actor.h[0], h_before[0]) and torch.equal(actor.h[2], h_before[2])
    np.testing.assert_array_equal(actor.start, [0, 1, 0])
    # The reset env now acts exactly as a fresh agent on the same observation.
    o = _obs(rng, 3)
    logits_actor, _, _ = net(obs_to_torch(o), actor.h)
    fresh, _, _ = net({g: t[1:2] for g, t in obs_to_torch(o).items()}, torch.zeros(1, 8))
    torch.testing.assert_close(logits_actor[1:2], fresh, rtol=0, atol=1e-6)


def test_bptt_over_chunk_reproduces_acting_pass_with_resets():
    net = _net()
    N, T = 4, 7
    actor = Actor(net, N, torch.device("cpu"))
    rng = np.random.default_rng(5)
    gen = torch.Generator().manual_seed(2)
    for _ in range(2):  # the chunk starts mid-episode: h0 is not zero
        actor.act(obs_to_torch(_obs(rng, N)), gen)
    ro = Rollout(T, N, 8, groups=net.groups)
    ro.h0 = actor.h.numpy().copy()
    acted_logp, acted_v = [], []
    for t in range(T):
        o = _obs(rng, N)
        start = actor.start.copy()
        a, lp, v = actor.act(obs_to_torch(o), gen)
        done = rng.random(N) < 0.3
        ro.add(o, start, a, lp, v, np.zeros(N), done)
        actor.episode_done(done)
        acted_logp.append(lp)
        acted_v.append(v)
    assert ro.starts[1:].sum() > 0  # the test exercises resets inside the chunk
    logits, values = net.forward_sequence({g: torch.as_tensor(x) for g, x in ro.obs.items()},
                                          torch.as_tensor(ro.h0), torch.as_tensor(ro.starts))
    logp = torch.log_softmax(logits, -1).gather(-1, torch.as_tensor(ro.actions).unsqueeze(-1)).squeeze(-1)
    np.testing.assert_allclose(logp.detach().numpy(), np.stack(acted_logp), atol=1e-5)
    np.testing.assert_allclose(values.detach().numpy(), np.stack(acted_v), atol=1e-5)


def test_ppo_update_raises_the_probability_of_advantaged_actions():
    # One-step episodes; action 5 gets reward 1, every other 0. After updates, p(5) must rise.
    net = _net(hidden=8)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    cfg = PpoConfig(rollout=16, epochs=4, minibatches=2, entropy_coef=0.0, reward_scale=1.0)
    rng = np.random.default_rng(1)
    gen = torch.Generator().manual_seed(0)
    o = _obs(rng, 8)

    def p5():
        logits, _, _ = net(obs_to_torch(o), torch.zeros(8, 8))
        return float(torch.softmax(logits, -1)[:, 5].mean())

    before = p5()
    for _ in range(15):
        actor = Actor(net, 8, torch.device("cpu"))
        ro = Rollout(cfg.rollout, 8, 8, groups=net.groups)
        for _ in range(cfg.rollout):
            a, lp, v = actor.act(obs_to_torch(o), gen)
            ro.add(o, actor.start.copy(), a, lp, v, (a == 5).astype(np.float32), np.ones(8))
            actor.episode_done(np.ones(8, bool))
        ppo_update(net, opt, ro, np.zeros(8), cfg, gen, torch.device("cpu"))
    assert p5() > before + 0.2, (before, p5())


def test_obs_groups_order_is_the_contract():
    assert list(OBS_GROUPS) == ["wireless", "mask", "total_snr", "pose", "prev", "local_map", "bearings"]
    assert list(OBS_GROUPS.values()) == [15, 5, 1, 3, 2, 2 * 32 * 32, 24]


def _gru_cell_loop(cell, x, h0, starts):
    """The reference recurrence: nn.GRUCell step by step, the state zeroed where starts[t] = 1."""
    h, outs = h0, []
    for t in range(x.shape[0]):
        h = cell(x[t], h * (1.0 - starts[t]).unsqueeze(-1))
        outs.append(h)
    return torch.stack(outs)


def test_gru_sequence_equals_the_gru_cell_loop_values_and_gradients():
    # The fused recurrence of the update (one autograd node, hand-written backward) against the
    # GRUCell loop it replaces, with resets at the first step, mid-chunk and the last step.
    torch.manual_seed(4)
    cell = torch.nn.GRUCell(6, 5).double()
    x = torch.randn(7, 3, 6, dtype=torch.double, requires_grad=True)
    h0 = torch.randn(3, 5, dtype=torch.double, requires_grad=True)
    starts = torch.zeros(7, 3, dtype=torch.double)
    starts[0, 1] = starts[3, 0] = starts[3, 2] = starts[6, 1] = 1.0
    ref = _gru_cell_loop(cell, x, h0, starts)
    got = gru_sequence(cell, x, h0, starts)
    torch.testing.assert_close(got, ref, rtol=0, atol=1e-12)
    w = torch.randn_like(ref)  # a loss that weighs every step and unit differently
    params = [x, h0, *cell.parameters()]
    g_ref = torch.autograd.grad((ref * w).sum(), params)
    g_got = torch.autograd.grad((got * w).sum(), params)
    for name, a, b in zip(["x", "h0", "w_ih", "w_hh", "b_ih", "b_hh"], g_got, g_ref):
        torch.testing.assert_close(a, b, rtol=0, atol=1e-12, msg=f"gradient of {name}")
    # ... and the numerical Jacobian (finite differences) of every input.
    assert torch.autograd.gradcheck(lambda x, h, *p: gru_sequence(cell, x, h, starts), (x, h0))


def test_gru_sequence_float32_matches_the_loop_to_rounding():
    torch.manual_seed(5)
    cell = torch.nn.GRUCell(64, 64)
    x = torch.randn(32, 8, 64)
    starts = (torch.rand(32, 8) < 0.1).float()
    h0 = torch.randn(8, 64)
    torch.testing.assert_close(gru_sequence(cell, x, h0, starts), _gru_cell_loop(cell, x, h0, starts),
                               rtol=0, atol=1e-5)


def test_primitive_discount_is_gamma_to_the_primitives_of_each_decision():
    from wdt_train.ppo import PpoConfig, gae, step_discounts

    cfg = PpoConfig(gamma=0.9, discount="primitive")
    prims = np.array([[2.0], [0.0], [3.0]])
    g = step_discounts(cfg, prims)
    np.testing.assert_allclose(g[:, 0], [0.81, 0.9, 0.729])  # a decision that could not act counts 1
    # Hand-computed GAE (lambda 1, no dones): A_t = r_t + g_t V_{t+1} - V_t + g_t A_{t+1}.
    r = np.array([[1.0], [0.0], [2.0]])
    v = np.array([[0.5], [0.2], [0.1]])
    last = np.array([1.0])
    adv, ret = gae(r, v, np.zeros_like(r), last, g, 1.0)
    a2 = 2.0 + 0.729 * 1.0 - 0.1
    a1 = 0.0 + 0.9 * 0.1 - 0.2 + 0.9 * a2
    a0 = 1.0 + 0.81 * 0.2 - 0.5 + 0.81 * a1
    np.testing.assert_allclose(adv[:, 0], [a0, a1, a2])
    # Per decision, the same call is the scalar gamma.
    d = PpoConfig(gamma=0.9)
    assert step_discounts(d, prims) == 0.9
    with pytest.raises(ValueError, match="discount: 'step'"):
        step_discounts(PpoConfig(discount="step"), prims)
