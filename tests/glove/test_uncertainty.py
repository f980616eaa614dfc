"""Joint-angle uncertainty: the full layout's propagation against Monte Carlo, the threshold, the bench."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from glove import quaternion as quat
from glove.datasets.shared_data import shared_data_dir
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import FINGERS, JOINT_NAMES, SEGMENT_INDEX, indices
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.solver import FullLayoutSolver, SynergySolver
from glove.solver.geometry import digit_geometry
from glove.solver.uncertainty import (
    ESTIMATED_SD_RAD,
    ImuErrorModel,
    full_layout_design,
    full_layout_sd,
    imu_class,
    is_estimated,
)  # fmt: skip
from glove.synergy.dip import DIP_COUPLING_SD_RAD

FULL = layout_segments("full")
REDUCED = layout_segments("reduced")
DIP = indices(f"{f}_dip_flex" for f in FINGERS)
MEASURED = [j for j in range(20) if j not in DIP]
# Different errors per class and axis, so that a wrong axis or class in the propagation shows.
MODEL = ImuErrorModel({"palm": (1.0, 0.6, 1.4), "thumb": (2.5, 1.2, 0.8), "proximal": (3.0, 1.0, 1.5),
                       "middle": (0.7, 2.0, 1.1)})  # fmt: skip


def _perturbed(rot: np.ndarray, segments, model: ImuErrorModel, rng) -> np.ndarray:
    """Palm-relative rotations (M, S, 3, 3) of one posture's ``rot`` (S, 3, 3) with each IMU's error drawn from
    ``model``: right perturbations exp([eps]) in the segment's frame, the palm's included."""
    m = 4000
    sd = {c: np.radians(model.sd_deg[c]) for c in model.sd_deg}
    out = np.empty((m, len(segments), 3, 3))
    eps_palm = rng.normal(size=(m, 3)) * sd["palm"]
    r_palm_err = quat.to_matrix(quat.from_rotation_vector(eps_palm))  # palm's own error
    for i, s in enumerate(segments):
        if s == "palm":
            out[:, i] = np.eye(3)
            continue
        eps = rng.normal(size=(m, 3)) * sd[imu_class(s)]
        r_err = quat.to_matrix(quat.from_rotation_vector(eps))
        out[:, i] = np.swapaxes(r_palm_err, -1, -2) @ (rot[i] @ r_err)  # (R_p exp(eps_p))^T R_s exp(eps_s)
    return out


@pytest.mark.parametrize("posture", ["flat", "flexed"])
def test_full_layout_sd_matches_monte_carlo(posture):
    hand = hand_from_size(180.0)
    theta = np.zeros(20)
    if posture == "flexed":  # flexion turns the proximal IMU's roll error into an abduction error
        theta = np.radians(np.array([20, 25, 30, 20] + [60, 8, 70, 45] * 4, dtype=float))
    rot = forward(hand, theta).segment_rotation[0, [SEGMENT_INDEX[s] for s in FULL]]
    rng = np.random.default_rng(3)
    solver = FullLayoutSolver(hand, FULL, clip=False, imu_error=MODEL)
    est = solver.solve(_perturbed(rot, FULL, MODEL, rng))
    mc_sd = np.std(est - theta, axis=0)
    _, sd = solver.step_with_sd(rot)
    # 4000 draws: the SD of an SD estimate is about 1.1 %; first-order propagation adds a little.
    np.testing.assert_allclose(sd[MEASURED], mc_sd[MEASURED], rtol=0.06)
    # A DIP: the coupling's spread and 2/3 of PIP's error.
    pip = indices(f"{f}_pip_flex" for f in FINGERS)
    np.testing.assert_allclose(sd[DIP], np.sqrt(DIP_COUPLING_SD_RAD**2 + (2 / 3) ** 2 * sd[pip] ** 2))
    if posture == "flexed":
        flat_sd = solver.step_with_sd(forward(hand,
                                              np.zeros(20)).segment_rotation[0, [SEGMENT_INDEX[s] for s in FULL]])[1]
        abd = indices(f"{f}_mcp_abd" for f in FINGERS)
        assert np.all(sd[abd] > 1.3 * flat_sd[abd])


def test_design_is_linear_in_the_variances_and_adds_joint_residuals():
    hand = hand_from_size(180.0)
    g = digit_geometry(hand)
    theta = np.radians(np.random.default_rng(0).uniform(0, 60, (5, 20)))
    with_joint = ImuErrorModel(MODEL.sd_deg, {"index_pip_flex": 2.0})
    a = full_layout_sd(g, FULL, theta, MODEL)
    b = full_layout_sd(g, FULL, theta, with_joint)
    j = JOINT_NAMES.index("index_pip_flex")
    np.testing.assert_allclose(b[:, j] ** 2, a[:, j] ** 2 + np.radians(2.0) ** 2)
    others = [k for k in range(20) if k not in (j, JOINT_NAMES.index("index_dip_flex"))]
    np.testing.assert_allclose(b[:, others], a[:, others])
    c = full_layout_design(g, FULL, theta)
    assert c.shape == (5, 20, 32) and np.all(c[:, DIP] == 0)
    round_trip = ImuErrorModel.from_variances(with_joint.variances_rad2())
    np.testing.assert_allclose(round_trip.variances_rad2(), with_joint.variances_rad2(), rtol=1e-4)


def test_estimated_threshold():
    sd = np.radians([1.0, 4.99, 5.01, 20.0, np.nan])
    assert is_estimated(sd).tolist() == [False, False, True, True, True]
    assert np.isclose(np.degrees(ESTIMATED_SD_RAD), 5.0)


def test_reduced_layout_sd_is_large_where_no_imu_looks():
    hand = hand_from_size(180.0)
    solver = SynergySolver(hand, REDUCED)
    theta = np.radians(np.array([10, 20, 30, 20] + [40, 5, 50, 30] * 4, dtype=float))
    rot = forward(hand, theta).segment_rotation[0, [SEGMENT_INDEX[s] for s in REDUCED]]
    angles, sd = solver.step_with_sd(rot)
    np.testing.assert_array_equal(angles, SynergySolver(hand, REDUCED).step(rot))  # same angles as step
    little = indices(["little_mcp_flex", "little_pip_flex"])  # the shipped layout has no little-finger IMU
    assert np.all(is_estimated(sd[little]))
    assert np.degrees(sd[JOINT_NAMES.index("thumb_tmc_abd")]) < 3.0  # seen directly by the thumb's IMU
    assert np.all(np.isfinite(sd)) and np.all(sd > 0)




@pytest.mark.shared_data
def test_bench_uncertainty_on_a_small_case(capsys):
    from glove.benchmarks import uncertainty

    p = argparse.ArgumentParser()
    uncertainty.add_arguments(p)
    args = p.parse_args(["--motion-data", str(shared_data_dir() / "cyberglove"), "--subjects", "s4",
                         "--repetitions-per-subject", "1", "--patients", "2", "--gestures", "fist_clench",
                         "--gloves", "1", "--json"])  # fmt: skip
    assert uncertainty.run(args) == 0
    r = json.loads(capsys.readouterr().out)
    assert set(r["layouts"]) == {"full", "reduced"} and r["subjects"] == ["s4"]
    assert set(r["layouts"]["reduced"]["as_shipped"]["real"]) >= {"thumb", "undetermined", "determined", "dip"}
    from glove.solver.uncertainty import FULL_LAYOUT_FIT_DATA

    for lay, res in r["layouts"].items():
        for which in ("as_shipped", "cross_validated"):
            # "as shipped" scores the full layout's error model only on subjects it was not fitted on
            fitted_on_s4 = lay == "full" and which == "as_shipped" and "s4" in FULL_LAYOUT_FIT_DATA["subjects"]
            assert set(res[which]) == ({"patients"} if fitted_on_s4 else {"real", "patients"})
            for rep in res[which].values():
                for g, c in rep.items():
                    assert 0.0 <= c["within_1sd"] <= c["within_2sd"] <= 1.0 and c["samples"] > 0, (lay, g)
    full = r["layouts"]["full"]["as_shipped"]["patients"]
    assert full["all_measured"]["median_sd_deg"] < 5.0 < full["dip"]["median_sd_deg"]  # measured vs estimated
    assert full["all_measured"]["rmse_deg"] < 3.0
    assert uncertainty.run(p.parse_args(["--motion-data", str(shared_data_dir()), "--subjects", "s9"])) == 2


def test_fit_group_scale_recovers_a_known_factor():
    from glove.benchmarks.uncertainty import fit_group_scale

    rng = np.random.default_rng(4)
    for k in (0.5, 1.0, 1.8):
        z = np.abs(rng.normal(size=20000)) * k  # |error| / SD of an SD k times too small: factor k
        assert abs(fit_group_scale([z, z[:500]]) / k - 1.0) < 0.03


def test_group_factors_scale_the_reduced_layouts_sd_per_group():
    from glove.solver import solver_for_layout
    from glove.solver.mixture import GROUP_SD_SCALES, sd_groups

    hand = hand_from_size(180.0)
    theta = np.radians(np.array([10, 20, 30, 20] + [40, 5, 50, 30] * 4, dtype=float))
    rot = forward(hand, theta).segment_rotation[:, [SEGMENT_INDEX[s] for s in REDUCED]]
    a0, sd0 = solver_for_layout(hand, REDUCED, group_sd_scales={}).solve_with_sd(rot)
    a1, sd1 = solver_for_layout(hand, REDUCED).solve_with_sd(rot)
    np.testing.assert_array_equal(a0, a1)  # the factors change SDs, never angles
    groups = sd_groups(hand, REDUCED)
    for j, g in enumerate(groups):
        expected = 1.0 if g is None else GROUP_SD_SCALES[g]
        assert np.isclose(sd1[0, j] / sd0[0, j], expected), JOINT_NAMES[j]
    assert [JOINT_NAMES[j] for j, g in enumerate(groups) if g is None] == [JOINT_NAMES[j] for j in DIP]
    assert {JOINT_NAMES[j] for j, g in enumerate(groups) if g == "thumb"} == {"thumb_tmc_flex", "thumb_tmc_abd"}


def test_each_group_of_determined_joints_keeps_its_own_power_of_the_components_factors():
    from glove.solver import solver_for_layout
    from glove.solver.mixture import DETERMINED_SCALE_POWER, determined_powers, sd_groups

    hand = hand_from_size(180.0)
    groups = sd_groups(hand, REDUCED)
    powers = determined_powers(groups, DETERMINED_SCALE_POWER)
    for j, g in enumerate(groups):
        assert powers[j] == (DETERMINED_SCALE_POWER[g] if g in DETERMINED_SCALE_POWER else 1.0), JOINT_NAMES[j]
    one = determined_powers(groups, 0.5)  # one number: every determined joint, the others keep 1
    assert [JOINT_NAMES[j] for j in np.flatnonzero(one == 0.5)] == [
        JOINT_NAMES[j] for j, g in enumerate(groups) if g not in (None, "undetermined")]
    assert np.all(one[[j for j, g in enumerate(groups) if g in (None, "undetermined")]] == 1.0)
    with pytest.raises(ValueError, match="unknown groups"):
        determined_powers(groups, {"undetermined": 0.5})
    theta = np.radians(np.array([10, 20, 30, 20] + [40, 5, 50, 30] * 4, dtype=float))
    rot = forward(hand, theta).segment_rotation[:, [SEGMENT_INDEX[s] for s in REDUCED]]
    a0, sd0 = solver_for_layout(hand, REDUCED, group_sd_scales={}, determined_scale_power=1.0).solve_with_sd(rot)
    a1, sd1 = solver_for_layout(hand, REDUCED, group_sd_scales={}).solve_with_sd(rot)
    np.testing.assert_array_equal(a0, a1)  # a power changes SDs, never angles
    moved = np.flatnonzero(~np.isclose(sd0[0], sd1[0], rtol=1e-12, atol=0.0))
    assert set(moved.tolist()) <= {j for j, p in enumerate(powers) if p != 1.0}
    ring_mcp = JOINT_NAMES.index("ring_mcp_flex")
    assert ring_mcp in moved.tolist()  # its group's power is 0: no component factor left


@pytest.mark.slow
def test_reduced_layout_sd_is_calibrated_on_held_out_simulated_patients(tmp_path):
    """Protocol gestures of 20 simulated patients the factors were not fitted on (seeds 600-619; fitted on
    100-111), through the whole pipeline: the joints the IMUs determine are covered within the targets, and
    the undetermined ones are never under-covered (their floor is the real-hand prior's: wide on simulated
    hands by design)."""
    from glove.benchmarks import uncertainty

    p = argparse.ArgumentParser()
    uncertainty.add_arguments(p)
    args = p.parse_args(["--motion-data", str(tmp_path), "--patients", "20", "--patient-seed", "600", "--gloves", "1"])
    _, jobs, samples = uncertainty.collect(args, layouts=("reduced",))
    assert {k for k, _, _ in jobs} == {"patients"}
    err, sd, _, _ = samples[("reduced", "patients")].arrays()
    from glove.solver.mixture import GROUP_SD_SCALES, group_sd_factors, sd_groups

    groups = sd_groups(hand_from_size(180.0), REDUCED)
    z = np.abs(err) / (sd * group_sd_factors(groups, GROUP_SD_SCALES))
    det = [j for j, g in enumerate(groups) if g not in (None, "undetermined")]
    und = [j for j, g in enumerate(groups) if g == "undetermined"]
    c1, c2 = np.mean(z[:, det] < 1.0), np.mean(z[:, det] < 2.0)
    assert abs(c1 - uncertainty.TARGET_1SD[0]) <= uncertainty.TARGET_1SD[1], c1
    assert abs(c2 - uncertainty.TARGET_2SD[0]) <= uncertainty.TARGET_2SD[1], c2
    assert np.mean(z[:, und] < 2.0) >= uncertainty.TARGET_2SD[0] - uncertainty.TARGET_2SD[1]


def _share_within(z: np.ndarray) -> tuple[float, float]:
    return float(np.mean(z < 1.0)), float(np.mean(z < 2.0))


def test_sds_cover_the_errors_of_a_small_held_out_case_and_would_not_at_twice_or_half(tmp_path):
    """Two simulated patients the SDs were not fitted on (seeds 600-601, impairment 0 and 0.85) x three
    protocol gestures, both layouts, from raw IMU counts: the measured joints of the full layout and the joints
    the reduced layout's IMUs determine are covered near the targets (a loose band: 6 sessions; measured 62 / 92
    and 59 / 91), and the same band rejects the SDs doubled or halved, so the test fails if the SD's scale
    drifts by a factor of two."""
    from glove.benchmarks import uncertainty
    from glove.solver.mixture import GROUP_SD_SCALES, group_sd_factors, sd_groups

    p = argparse.ArgumentParser()
    uncertainty.add_arguments(p)
    args = p.parse_args(["--motion-data", str(tmp_path), "--patients", "2", "--patient-seed", "600", "--gloves", "1",
                         "--gestures", "fist_clench,open_hand,thumbs_up"])
    _, _, samples = uncertainty.collect(args)
    groups = sd_groups(hand_from_size(180.0), REDUCED)
    det = [j for j, g in enumerate(groups) if g not in (None, "undetermined")]
    err_f, sd_f, _, _ = samples[("full", "patients")].arrays()
    err_r, sd_r, _, _ = samples[("reduced", "patients")].arrays()
    sd_r = sd_r * group_sd_factors(groups, GROUP_SD_SCALES)  # collected before the group factors
    for name, z in (("full", np.abs(err_f[:, MEASURED]) / sd_f[:, MEASURED]),
                    ("reduced", np.abs(err_r[:, det]) / sd_r[:, det])):
        c1, c2 = _share_within(z)
        assert 0.50 <= c1 <= 0.80 and 0.85 <= c2 <= 0.985, (name, c1, c2)
        half1, _ = _share_within(2.0 * z)  # the SD halved
        twice1, twice2 = _share_within(0.5 * z)  # the SD doubled
        assert half1 < 0.50 and (twice1 > 0.80 or twice2 > 0.985), (name, half1, twice1, twice2)


def test_floor_report_compares_floored_and_bare_sds_per_component():
    from glove.benchmarks.uncertainty import floor_report

    rng = np.random.default_rng(0)
    err = np.radians(rng.normal(0.0, 2.0, (400, 20)))
    comp = np.repeat([0, 1], 200)
    floored, bare = np.full((400, 20), np.radians(20.0)), np.full((400, 20), np.radians(2.0))
    r = floor_report(err, floored, comp, bare, [0, 1])
    assert r["grasp"]["share"] == r["rehabilitation"]["share"] == 0.5
    assert r["rehabilitation"]["floored"]["within_1sd"] == 1.0  # a floor ten times the error over-covers
    assert 0.6 < r["rehabilitation"]["without_floor"]["within_1sd"] < 0.76


def test_a_scaled_error_model_scales_every_measured_joints_sd():
    hand = hand_from_size(180.0)
    theta = np.radians(np.array([10, 20, 30, 20] + [40, 5, 50, 30] * 4, dtype=float))[None]
    g = digit_geometry(hand)
    sd, sd2 = full_layout_sd(g, FULL, theta, MODEL), full_layout_sd(g, FULL, theta, MODEL.scaled(0.9))
    np.testing.assert_allclose(sd2[:, MEASURED], 0.9 * sd[:, MEASURED], rtol=2e-3)  # SDs rounded to 0.001 deg
    assert np.all(sd2[:, DIP] < sd[:, DIP])  # the DIPs' coupling spread is not scaled, their PIP part is
