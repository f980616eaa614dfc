"""The reduced layout's prior on rehabilitation postures (issue 11, point 3) and its posterior SD (point 2).

Orientations are simulated from the truth with 2 deg of slowly varying error per IMU (the whole pipeline runs
in ``bench rehab-postures``); patients are drawn from seeds apart from those the prior was fitted on.
"""

import numpy as np
import pytest

from glove.benchmarks.rehab_postures import DIGIT_FLEXION, peak_errors, summarise
from glove.design.layout_optimisation import noisy_relative_rotations
from glove.hand_model.hand import default_hand, hand_from_size
from glove.hand_model.joints import FINGERS, JOINT_NAMES, SEGMENT_INDEX, indices
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.motion import MotionSpec, scripted_motion
from glove.solver import MixtureSolver, SynergySolver, solver_for_layout
from glove.solver.mixture import undetermined_joints, unobserved_joints
from glove.synergy import load_synergy_model
from glove.synergy.dip import DIP_COUPLING_SD_RAD
from glove.synergy.fit import fit_rehab_model, fit_synergy_arrays
from glove.synergy.model import load_rehab_model
from glove.synergy.rehab import TRAIN_SEED_BASE

REDUCED = layout_segments("reduced")
DIP = indices(f"{f}_dip_flex" for f in FINGERS)


def measured(gesture, seed, impairment, length_mm=180.0, reps=1, noise_deg=2.0):
    m = scripted_motion(MotionSpec(gesture, reps=reps, seed=seed, impairment=impairment))
    rot = forward(hand_from_size(length_mm), m.angles_rad).segment_rotation[:, [SEGMENT_INDEX[s] for s in REDUCED]]
    return m, noisy_relative_rotations(rot, noise_deg, 100.0, np.random.default_rng(seed))


@pytest.fixture(scope="module")
def hand():
    return default_hand()


@pytest.mark.parametrize("kind", ["single", "mixture"])
def test_solve_with_sd_gives_solves_angles_and_live_equals_batch(hand, kind):
    _, rot = measured("fist_clench", seed=7, impairment=0.3)
    rot = rot[::4][:120]
    model = load_synergy_model() if kind == "single" else None
    solver = solver_for_layout(hand, REDUCED, model=model)
    th, sd = solver.solve_with_sd(rot)
    solver.reset()
    np.testing.assert_array_equal(solver.solve(rot), th)
    solver.reset()
    live = [solver.step_with_sd(r) for r in rot]
    np.testing.assert_allclose(np.array([a for a, _ in live]), th, atol=1e-12, rtol=0)
    np.testing.assert_allclose(np.array([s for _, s in live]), sd, atol=1e-12, rtol=0)
    assert sd.shape == th.shape and np.all(np.isfinite(sd)) and np.all(sd > 0)


def test_laplace_sd_covers_the_errors_when_the_model_is_exact(hand):
    # Postures drawn from the prior itself (kept where they lie inside the solver's range) and white
    # orientation noise of the assumed size: the Laplace posterior (sd_scale 1) must cover the errors as a
    # Gaussian does. Measured over all 20 joints: 70.1 % within 1 SD, 95.6 % within 2 SD.
    model = load_synergy_model()
    rng = np.random.default_rng(3)
    theta = model.mean_rad + (rng.standard_normal((3000, 20)) * np.sqrt(model.variances_rad2)) @ model.components.T
    inside = np.all((theta > model.limits_rad[:, 0]) & (theta < model.limits_rad[:, 1]), axis=1)
    theta = theta[inside][:300]
    solver = SynergySolver(hand, REDUCED, model=model, noise_deg=2.0, dip="synergy", sd_scale=1.0)
    rot = forward(hand, theta).segment_rotation[:, [SEGMENT_INDEX[s] for s in REDUCED]]
    from glove import quaternion as quat

    sigma = np.radians(2.0) / np.sqrt(3.0)  # per axis, each IMU (the palm's too)
    meas = quat.to_matrix(quat.from_rotation_vector(rng.normal(0.0, sigma, rot.shape[:2] + (3,)))) @ rot
    meas = np.swapaxes(meas[:, :1], -1, -2) @ meas
    z = []
    for r, t in zip(meas, theta):  # each frame on its own: no unwrapping history
        solver.reset()
        a, s = solver.step_with_sd(r)
        z.append(np.abs(a - t) / s)
    z = np.array(z)
    assert theta.shape[0] >= 200
    assert 0.62 < np.mean(z < 1.0) < 0.76 and 0.91 < np.mean(z < 2.0) < 0.98, (np.mean(z < 1.0), np.mean(z < 2.0))


def test_joints_the_prior_decides_say_they_are_estimated(hand):
    # The shipped layout has no IMU on the little finger and none past the ring's proximal phalanx; DIPs are
    # never measured; one IMU on a middle phalanx shows MCP + PIP, not their split. Measured at a fist: little
    # flexion SD 39-64 deg, ring PIP 25, index MCP 35, middle MCP 14, DIPs >= 11.3; ring MCP 0.9 (its IMU pins it
    # down).
    assert [JOINT_NAMES[j] for j in unobserved_joints(hand, REDUCED)] == [
        "index_dip_flex", "middle_dip_flex", "ring_pip_flex", "ring_dip_flex", "little_mcp_flex",
        "little_mcp_abd", "little_pip_flex", "little_dip_flex"]  # fmt: skip
    assert [JOINT_NAMES[j] for j in undetermined_joints(hand, REDUCED)] == [
        "thumb_mcp_flex", "thumb_ip_flex", "index_mcp_flex", "index_pip_flex", "index_dip_flex", "middle_mcp_flex",
        "middle_pip_flex", "middle_dip_flex", "ring_pip_flex", "ring_dip_flex", "little_mcp_flex",
        "little_mcp_abd", "little_pip_flex", "little_dip_flex"]  # fmt: skip
    m, rot = measured("fist_clench", seed=11, impairment=0.0)
    th, sd = solver_for_layout(hand, REDUCED).solve_with_sd(rot)
    hold = m.phase_labels == "hold"
    sd_deg = np.degrees(np.median(sd[hold], axis=0))
    for name in ("little_mcp_flex", "little_pip_flex", "ring_pip_flex", "index_mcp_flex", "middle_pip_flex"):
        assert sd_deg[JOINT_NAMES.index(name)] > 8.0, name
    assert np.all(sd[:, DIP] >= DIP_COUPLING_SD_RAD - 1e-12)
    for name in ("ring_mcp_flex", "index_mcp_abd", "thumb_tmc_flex"):
        assert sd_deg[JOINT_NAMES.index(name)] < 4.0, name


def _peak_summary(solver, cases):
    errors = {d: [] for d in DIGIT_FLEXION}
    for gesture, seed, imp, length in cases:
        m, rot = measured(gesture, seed, imp, length)
        solver.reset()
        for d, v in peak_errors(gesture, m.angles_rad, solver.solve(rot), m.rep_index).items():
            errors[d] += v
    return summarise(errors)


CASES = [("fist_clench", 21, 0.0, 165.0), ("fist_clench", 22, 0.8, 200.0), ("open_hand", 23, 0.4, 180.0),
         ("index_point", 24, 0.6, 190.0), ("thumbs_up", 25, 0.2, 170.0)]  # fmt: skip


def test_rehab_postures_of_held_out_patients_reach_their_peaks(hand):
    # Issue 11 targets: median <= 10 deg, worst finger <= 20. Measured here: median 5.5, worst finger 16.3
    # (the little finger, 5 repetitions); the grasp prior alone reads the little finger 104 deg short.
    assert all(10 * s < TRAIN_SEED_BASE for _, s, _, _ in CASES)
    shipped = _peak_summary(solver_for_layout(hand, REDUCED), CASES)
    assert shipped["median_deg"] <= 10.0 and shipped["worst_finger_deg"] <= 20.0, shipped
    grasp = _peak_summary(solver_for_layout(hand, REDUCED, model=load_synergy_model()), CASES)
    assert grasp["per_digit"]["little"]["median_abs_deg"] > 40.0, grasp


def test_a_hand_that_closes_half_way_is_read_half_closed(hand):
    # A measure must read what the hand did, not what was cued: a patient cued to make a fist who closes every
    # joint only half as far is read at his own peak (measured: +4 to +7 deg), far below a fist's 250+.
    m = scripted_motion(MotionSpec("fist_clench", reps=1, seed=31, impairment=0.5))
    rest = np.median(m.angles_rad[m.phase_labels == "rest"], axis=0)
    half = rest + 0.5 * (m.angles_rad - rest)
    rot = forward(hand, half).segment_rotation[:, [SEGMENT_INDEX[s] for s in REDUCED]]
    rot = noisy_relative_rotations(rot, 2.0, 100.0, np.random.default_rng(31))
    est = solver_for_layout(hand, REDUCED).solve(rot)
    for f in FINGERS:
        idx = DIGIT_FLEXION[f]
        true_peak, read = np.degrees(half[:, idx].sum(1).max()), np.degrees(est[:, idx].sum(1).max())
        assert abs(read - true_peak) < 15.0 and read < 200.0, (f, true_peak, read)


def test_mixture_fit_weighs_the_extra_postures():
    rng = np.random.default_rng(0)
    a, b = rng.normal(0.0, 0.1, (400, 20)), rng.normal(1.0, 0.2, (300, 20))
    m = fit_synergy_arrays(a, extra_rad=b, extra_weight=0.25)
    np.testing.assert_allclose(m.mean_rad, 0.75 * a.mean(0) + 0.25 * b.mean(0), atol=1e-12)
    pooled = np.cov(np.concatenate([np.repeat(a, 3, axis=0), np.repeat(b, 0, axis=0)]), rowvar=False)
    assert not np.allclose(m.covariance(20), pooled)  # the mixture adds the spread between the two means
    with pytest.raises(ValueError, match="extra_weight"):
        fit_synergy_arrays(a, extra_rad=b, extra_weight=1.0)


def test_shipped_rehab_component_and_its_provenance():
    rehab = load_rehab_model()
    prov = rehab.provenance
    assert 0.0 < prov["mixture_weight"] < 0.5
    assert prov["n_patients"] >= 10 and prov["fitted_by"] == "glove.synergy.fit.fit_rehab_model"
    assert str(TRAIN_SEED_BASE) in prov["patient_seeds"]
    solver = solver_for_layout(default_hand(), REDUCED)
    assert isinstance(solver, MixtureSolver) and len(solver.components) == 2
    np.testing.assert_allclose(solver.weights, [1 - prov["mixture_weight"], prov["mixture_weight"]])


def test_refit_reproduces_the_shipped_rehab_component():
    shipped = load_rehab_model()
    m = fit_rehab_model(shipped.provenance["n_patients"], shipped.provenance["mixture_weight"])
    np.testing.assert_allclose(m.mean_rad, shipped.mean_rad, atol=1e-12)
    np.testing.assert_allclose(m.variances_rad2, shipped.variances_rad2, rtol=1e-9, atol=1e-15)
    assert m.provenance["n_samples"] == shipped.provenance["n_samples"]


def test_peak_errors_take_the_open_hands_extension():
    truth = np.zeros((6, 20))
    truth[:, DIGIT_FLEXION["index"]] = np.radians(np.array([[10, 5, 0], [-10, 0, 0], [0, 0, 0]] * 2))
    est = truth.copy()
    est[1, DIGIT_FLEXION["index"][0]] += np.radians(4.0)
    rep = np.array([0, 0, 0, 1, 1, 1])
    e = peak_errors("open_hand", truth, est, rep)
    np.testing.assert_allclose(np.degrees(e["index"]), [4.0, 0.0], atol=1e-9)
    e = peak_errors("fist_clench", truth, est, rep)
    np.testing.assert_allclose(np.degrees(e["index"]), [0.0, 0.0], atol=1e-9)


def test_posterior_parts_rebuild_the_mixtures_angles_and_sd_and_the_floor_only_widens(hand):
    _, rot = measured("fist_clench", seed=13, impairment=0.2)
    solver = solver_for_layout(hand, REDUCED)
    angles, sd = solver.solve_with_sd(rot)
    solver.reset()
    th, sd_c, score = solver.posterior_parts(rot)
    np.testing.assert_array_equal(th[np.argmax(score, axis=0), np.arange(rot.shape[0])], angles)
    np.testing.assert_array_equal(solver.combine_sd(th, sd_c, score), sd)
    bare = solver.combine_sd(th, sd_c, score, floor=False)
    u = undetermined_joints(hand, REDUCED)
    assert np.all(bare <= sd) and np.any(bare[:, u] < 0.5 * sd[:, u])  # the floor widens, never narrows
    kept = [j for j in range(20) if j not in set(u.tolist())]
    np.testing.assert_array_equal(bare[:, kept], sd[:, kept])
