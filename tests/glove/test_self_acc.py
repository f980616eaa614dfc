"""Accelerometer offsets and scales of an uncalibrated glove from the session itself (glove.calibration.self_acc),
against the simulator's true errors, and through the pipeline (live == batch, the status bit, the joint angles)."""

import numpy as np

from glove import quaternion as quat
from glove.calibration.self_acc import AccSelfCalibration, SelfAccSettings, angular_span_deg, fit_offset_scale
from glove.hand_model.hand import hand_from_size
from glove.orientation import Status
from glove.pipeline import Pipeline, PipelineSettings, reconstruct
from glove.simulator import imu_errors_of
from glove.simulator.scenario import Scenario, run_scenario
from glove.solver import FullLayoutSolver
from tests.glove.pipeline_feeding import batch_and_live

G = 9.81
OFFSET = np.array([0.45, -0.5, 0.6])  # m/s^2, about the MPU9250's zero-g tolerance
SCALE = np.array([1.02, 0.985, 1.025])


def _readings(directions, rng, noise=0.02):
    """Raw block means (N, 3) of still directions (N, 3) with OFFSET and SCALE: ``a = (g u) / k + offset``."""
    u = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    return G * u / SCALE + OFFSET + rng.normal(0.0, noise, u.shape)


def test_directions_all_round_give_the_offset_and_the_scales():
    rng = np.random.default_rng(0)
    m = _readings(rng.normal(size=(60, 3)), rng)
    offset, matrix = fit_offset_scale(m, G, SelfAccSettings())
    np.testing.assert_allclose(offset, OFFSET, atol=0.03)  # measured within 0.01
    np.testing.assert_allclose(np.diag(matrix), SCALE, atol=0.004)


def test_directions_in_one_plane_give_the_offset_in_that_plane_only():
    # A finger flexing about its y axis: gravity sweeps the sensor's x-z plane through 120 deg.
    rng = np.random.default_rng(1)
    t = np.radians(rng.uniform(-10.0, 110.0, 80))
    m = _readings(np.stack([np.sin(t), np.zeros_like(t), np.cos(t)], axis=1), rng)
    offset, _ = fit_offset_scale(m, G, SelfAccSettings())
    # x and z come back (measured within 0.05); y, along which gravity never points, stays near the prior's 0.
    np.testing.assert_allclose(offset[[0, 2]], OFFSET[[0, 2]], atol=0.1)
    assert abs(offset[1]) < 0.1


def test_an_estimate_waits_for_diverse_directions():
    settings = SelfAccSettings()
    rate = 100.0
    est = AccSelfCalibration(1, rate, settings)
    rng = np.random.default_rng(2)

    def hold(angle_deg, seconds=1.0):
        t = np.radians(angle_deg)
        n = int(seconds * rate)
        a = G * np.array([np.sin(t), 0.0, np.cos(t)]) / SCALE + OFFSET + rng.normal(0.0, 0.03, (n, 3))
        est.feed(a[:, None], np.zeros((n, 1, 3)))
        est.update()

    hold(0.0)
    hold(settings.min_angle_deg * 0.7)  # two orientations closer than the threshold: nothing is used
    assert est.n_blocks()[0] == 20 and not est.active[0]
    np.testing.assert_array_equal(est.offset_m_s2, 0.0)
    hold(settings.min_angle_deg * 1.3)
    assert est.active[0] and angular_span_deg(np.array(est._means)[:, 0]) > settings.min_angle_deg
    # A block that moved (a fast turn) is not quiet.
    est.feed(np.tile(G * np.array([0.0, 0.0, 1.0]), (10, 1, 1)), np.full((10, 1, 3), 1.0))
    assert est.n_blocks()[0] == 30


def test_change_turns_move_a_state_where_the_new_correction_puts_gravity():
    est = AccSelfCalibration(2, 100.0)
    old = est.offset_m_s2.copy(), est.matrix.copy()
    est.offset_m_s2[:] = OFFSET
    est.matrix[:] = np.diag(SCALE)
    raw = np.array([[0.3, -0.2, 9.9], [9.7, 0.4, 1.0]])
    raw *= G / np.linalg.norm(raw, axis=1, keepdims=True)  # still: norm g under the old correction (none)
    turns = est.change_turns(est.correct(raw, *old), *old)
    # q C sees the new correction's direction where q saw the old one's.
    new_dir = est.correct(raw)
    old_dir = raw / np.linalg.norm(raw, axis=1, keepdims=True)
    np.testing.assert_allclose(quat.rotate(turns, new_dir / np.linalg.norm(new_dir, axis=1, keepdims=True)), old_dir,
                               atol=1e-12)


def _uncalibrated(seed=7, **kw):
    return run_scenario(Scenario(motion="fist_clench", layout="full", reps=4, seed=seed, **kw))


def test_offsets_of_an_uncalibrated_glove_against_the_simulator():
    rec = _uncalibrated()
    p = Pipeline(rec.glove, hand_from_size(180.0), None)
    out = p.feed(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status, rec.device_timestamp_us)
    est = p.acc_self
    segs = rec.glove.sensor_segments
    fingers = [i for i, s in enumerate(segs) if s.split("_")[0] in ("index", "middle", "ring", "little")]
    assert est.active[fingers].all()  # a fist shows every finger IMU through 90 deg and more
    true = np.array([e.acc_bias_m_s2 for e in imu_errors_of(rec)])
    # Along the directions gravity took (the sensor's x-z plane of a finger segment), the offsets come back;
    # measured: the error's rms over those finger IMUs 0.12 m/s^2 against 0.40 uncorrected.
    err = np.sqrt(np.mean((est.offset_m_s2[fingers][:, [0, 2]] - true[fingers][:, [0, 2]]) ** 2))
    raw = np.sqrt(np.mean(true[fingers][:, [0, 2]] ** 2))
    assert err < 0.5 * raw, (err, raw)
    # Along the flexion axis (the segment's y), which the norm cannot see, the joints' feedback brings the offsets
    # back to within 0.18 m/s^2 rms (0.37 uncorrected; measured).
    axis = np.array([quat.rotate_inverse(e.mounting_quat_wxyz, np.array([0.0, 1.0, 0.0])) for e in imu_errors_of(rec)])
    along_true = np.sum(true * axis, axis=1)[fingers]
    along_est = np.sum(est.offset_m_s2 * axis, axis=1)[fingers]
    assert np.sqrt(np.mean((along_est - along_true) ** 2)) < 0.7 * np.sqrt(np.mean(along_true**2))
    # The status says which IMUs run on self-estimated accelerometers, from the first refit on.
    flag = (out.orientation_status & np.uint16(Status.ACC_SELF_CALIBRATED)) != 0
    assert not flag[: p.reference_window.stop].any() and flag[-1, fingers].all()


def test_self_estimated_offsets_improve_the_joint_angles_live_as_batch():
    rec = _uncalibrated(seed=8)
    hand = hand_from_size(180.0)
    scored = ~np.isin(rec.truth.phase_labels, ("reference", "transition"))

    def rmse(settings):
        out = reconstruct(rec, hand, None, settings, solver=FullLayoutSolver(hand, rec.glove.sensor_segments))
        return np.degrees(np.sqrt(np.mean((out.angles_rad[scored] - rec.truth.angles_rad[scored]) ** 2, axis=0)))

    with_est, without = rmse(PipelineSettings()), rmse(PipelineSettings(acc_self_calibration=None))
    # Measured: mean joint RMSE 1.88 deg against 2.58 (worst 4.1 against 5.7).
    assert with_est.mean() < 0.85 * without.mean(), (with_est.mean(), without.mean())

    segs = rec.glove.sensor_segments
    batch, live = batch_and_live(lambda: Pipeline(rec.glove, hand, None, solver=FullLayoutSolver(hand, segs)), rec, 900)
    np.testing.assert_allclose(live.angles_rad, batch.angles_rad, atol=1e-9)
    np.testing.assert_array_equal(live.orientation_status, batch.orientation_status)
    assert np.any(batch.orientation_status & np.uint16(Status.ACC_SELF_CALIBRATED))


def test_a_left_glove_estimates_the_mirror_image_offsets():
    # A left glove of a glove seed is the mirror image of its right glove (ImuErrors.mirrored): the same quiet
    # blocks mirrored, the offsets F b, the same joint angles.
    outs = {}
    for side in ("right", "left"):
        rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=2, seed=7, hand=side))
        hand = hand_from_size(180.0, side=side)
        p = Pipeline(rec.glove, hand, None, solver=FullLayoutSolver(hand.with_side("right"), rec.glove.sensor_segments))
        out = p.feed(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status, rec.device_timestamp_us)
        outs[side] = out.angles_rad, p.acc_self.offset_m_s2, p.acc_self.active
    (a_r, b_r, on_r), (a_l, b_l, on_l) = outs["right"], outs["left"]
    assert on_r.sum() >= 8 and np.array_equal(on_r, on_l)
    np.testing.assert_allclose(b_l, b_r * [1.0, -1.0, 1.0], atol=1e-6)
    np.testing.assert_allclose(a_l, a_r, atol=np.radians(0.05))
