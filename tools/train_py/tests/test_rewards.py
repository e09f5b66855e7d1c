"""Reward terms (wdt_train.rewards) on a scripted 4-step episode whose ingredient rows are written
by hand, against values computed by hand in the comments."""
from __future__ import annotations

import json

import numpy as np
import pytest

from wdt_train import rewards as R


def _row(dist_geo=0.0, link_inc=0.0, aoa_err=0.0, aoa_mask=0.0, asc_err=0.0, asc_mask=0.0, success=0.0, prims=1.0,
         link=0.0, dist_euc=0.0, coll=0.0, blocked=0.0):
    r = np.zeros(R.REWARD_COLUMNS, np.float32)
    values = {"dist_euclid": dist_euc, "dist_geodesic": dist_geo, "link_increase": link_inc, "aoa_error": aoa_err,
              "aoa_mask": aoa_mask, "ascent_error": asc_err, "ascent_mask": asc_mask, "success": success,
              "collision": coll, "primitives": prims, "link_state": link, "blocked": blocked}
    assert set(values) == set(R.ING)  # every column of the C++ contract, by name
    for name, v in values.items():
        r[R.ING[name]] = v
    return r


# Step 1: LOS, closer by 1.0 m, AoA error 0.5 rad -> 0.25 rad^2, 4 primitives.
# Step 2: LOS -> 2+-NLOS (link increase 2), farther by 0.5 m, AoA error 0.2^2, 5 primitives.
# Step 3: 2+-NLOS, ascent error 1.0 rad^2 (mask 1), closer by 0.75 m, 12 primitives. The euclidean
#         column (9.0) must be ignored: the geodesic one is used.
# Step 4: 2+-NLOS without a stronger neighbour (ascent mask 0), closer by 0.25 m, success, 2 prims.
EPISODE = np.stack([
    _row(dist_geo=1.0, aoa_err=0.25, aoa_mask=1, asc_err=4.0, asc_mask=1, prims=4, link=0),
    _row(dist_geo=-0.5, link_inc=2, aoa_err=0.04, aoa_mask=1, prims=5, link=2),
    _row(dist_geo=0.75, asc_err=1.0, asc_mask=1, prims=12, link=2, dist_euc=9.0),
    _row(dist_geo=0.25, asc_err=0.0, asc_mask=0, success=1, prims=2, link=2),
])

W = R.RewardWeights(w_dist=2.0, w_success=10.0, w_time=0.01, lambda_ls=3.0, lambda_aoa=0.5, lambda_snr=0.2,
                    lambda_d2=4.0)


def test_nprl_is_distance_success_and_time():
    r = R.compose(EPISODE, "nprl", W)
    # 2*d + 10*success - 0.01*prims
    expected = [2.0 - 0.04, -1.0 - 0.05, 1.5 - 0.12, 0.5 + 10.0 - 0.02]
    np.testing.assert_allclose(r, expected, rtol=0, atol=1e-6)


def test_pirl_adds_the_three_physics_costs_with_their_masks():
    r = R.compose(EPISODE, "pirl", W)
    base = np.array([2.0 - 0.04, -1.0 - 0.05, 1.5 - 0.12, 10.5 - 0.02])
    # step 1: AoA 0.5*0.25; its ascent error 4.0 must NOT count (LOS: aoa_mask 1 -> no C_SNR)
    # step 2: LS 3*2, AoA 0.5*0.04
    # step 3: SNR 0.2*1.0 (2+-NLOS, ascent mask 1)
    # step 4: nothing (ascent mask 0)
    expected = base - np.array([0.125, 6.0 + 0.02, 0.2, 0.0])
    np.testing.assert_allclose(r, expected, rtol=0, atol=1e-6)


def test_snr_ablation_replaces_csnr_by_distance_in_nlos2():
    r = R.compose(EPISODE, "pirl_no_snr", W)
    base = np.array([2.0 - 0.04, -1.0 - 0.05, 1.5 - 0.12, 10.5 - 0.02])
    # C_SNR gone; + 4 * d_geo in 2+-NLOS steps (3: 0.75, 4: 0.25)
    expected = base - np.array([0.125, 6.02, 0.0, 0.0]) + np.array([0.0, 0.0, 3.0, 1.0])
    np.testing.assert_allclose(r, expected, rtol=0, atol=1e-6)


def test_link_state_ablation_drops_cls_only():
    r = R.compose(EPISODE, "pirl_no_ls", W)
    full = R.compose(EPISODE, "pirl", W)
    np.testing.assert_allclose(r - full, [0.0, 6.0, 0.0, 0.0], atol=1e-6)


def test_masks_are_applied_even_if_an_error_column_is_not_zeroed():
    # A hand-made row with an AoA error but mask 0 (2+-NLOS) gives no AoA cost.
    row = _row(aoa_err=2.0, aoa_mask=0, asc_err=0.0, asc_mask=0, prims=0)[None]
    assert R.compose(row, "pirl", W)[0] == pytest.approx(0.0)


def test_calibration_equalises_mean_magnitudes_per_active_step():
    w = R.calibrate_lambdas(EPISODE, R.RewardWeights(w_dist=2.0))
    # reference: mean |2 d| over all steps = (2 + 1 + 1.5 + 0.5) / 4 = 1.25
    # C_LS active in step 2 only (2)             -> 1.25 / 2 = 0.625
    # C_AoA active in steps 1, 2 (0.25, 0.04)     -> 1.25 / 0.145
    # C_SNR active in step 3 (1.0)                -> 1.25
    # |d| in 2+-NLOS, steps 3, 4 (0.75, 0.25)     -> 1.25 / 0.5 = 2.5
    assert w.lambda_ls == pytest.approx(0.625)
    assert w.lambda_aoa == pytest.approx(1.25 / 0.145)
    assert w.lambda_snr == pytest.approx(1.25)
    assert w.lambda_d2 == pytest.approx(2.5)
    t = R.terms(EPISODE)
    for lam, key in ((w.lambda_ls, "c_ls"), (w.lambda_aoa, "c_aoa"), (w.lambda_snr, "c_snr")):
        active = t[key] != 0
        assert np.mean(np.abs(lam * t[key][active])) == pytest.approx(1.25)


def test_calibration_of_an_absent_term_is_zero():
    w = R.calibrate_lambdas(EPISODE[:1])  # no link increase in step 1
    assert w.lambda_ls == 0.0


def test_weights_file_round_trip(tmp_path):
    p = tmp_path / "w.json"
    p.write_text(json.dumps(W.to_json()))
    w = R.load_weights(p)
    assert (w.lambda_ls, w.lambda_aoa, w.lambda_snr, w.w_dist) == (3.0, 0.5, 0.2, 2.0)
    with pytest.raises(FileNotFoundError, match="calibrate"):
        R.load_weights(tmp_path / "missing.json")


def test_unknown_policy_and_bad_shapes_are_refused():
    with pytest.raises(ValueError, match="policy"):
        R.compose(EPISODE, "pirl2", W)
    with pytest.raises(ValueError, match="ingredients"):
        R.compose(EPISODE[:, :5], "pirl", W)


def test_the_euclidean_distance_cost_reads_the_euclidean_column_everywhere():
    # Step 3 of EPISODE is the one with a Euclidean decrease (9.0 m) unlike its geodesic one (0.75).
    geo = R.compose(EPISODE, "nprl", W)
    euc = R.compose(EPISODE, "nprl", W, "euclid")
    np.testing.assert_allclose(euc - geo, [2.0 * (0 - 1.0), 2.0 * (0 + 0.5), 2.0 * (9.0 - 0.75), 2.0 * (0 - 0.25)],
                               rtol=0, atol=1e-6)
    # The SNR ablation's 2+-NLOS distance term follows the same metric (steps 3 and 4 are 2+-NLOS).
    d2 = R.compose(EPISODE, "pirl_no_snr", W, "euclid") - R.compose(EPISODE, "pirl_no_snr", W)
    np.testing.assert_allclose(d2 - (euc - geo), [0, 0, 4.0 * (9.0 - 0.75), 4.0 * (0 - 0.25)], rtol=0, atol=1e-6)
    with pytest.raises(ValueError, match="distance cost"):
        R.compose(EPISODE, "nprl", W, "manhattan")
