"""Which magnetometers are disturbed (glove.orientation.mag_screen), model headings (glove.pipeline.heading_anchor)
and the per-joint heading sources (glove.pipeline.heading_status), on simulated sources and real BROAD trials."""

import numpy as np
import pytest

from glove import quaternion as quat
from glove.calibration.session import calibrate_session
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import JOINT_INDEX, N_JOINTS, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.orientation import Status
from glove.orientation.mag_screen import MagScreen, MagScreenSettings, consensus_dip
from glove.pipeline import Pipeline, PipelineSettings, reconstruct
from glove.pipeline.heading_anchor import anchor_offsets, mounting_twists, turn_about_vertical
from glove.pipeline.heading_status import GYRO, MAGNETOMETER, disturbed_imus, joint_heading_sources
from glove.simulator.scenario import Scenario, run_scenario
from glove.solver import FullLayoutSolver
from tests.glove.pipeline_feeding import batch_and_live

SCREEN = PipelineSettings()  # the screen and model headings are on by default
OFF = PipelineSettings(mag_screen=None, model_headings=False)  # the filter's own test only, as before


@pytest.fixture(scope="module")
def calibration():
    return calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=3))).calibration


def _flags(rec, cal):
    """(N, S) the screen's flags over a whole simulated recording, its dip reference from the first second."""
    hand = hand_from_size(180.0)
    p = Pipeline(rec.glove, hand, cal)
    gyr, acc, mag = p._to_si(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status)
    screen = MagScreen(np.array([i.mag.field_uT for i in cal.imus]), rec.glove.rate_hz)
    feat = screen.features(gyr, acc, mag)
    screen.set_reference_dip(consensus_dip(feat, slice(0, 100), screen.settings.norm_tolerance))
    return screen.classify(feat)


def _session(**sources):
    return run_scenario(Scenario(motion="fist_clench", layout="full", reps=2, seed=3, **sources))


def test_undisturbed_simulated_session_flags_nothing(calibration):
    flags = _flags(_session(), calibration)
    assert flags.mean() < 0.01, flags.mean(axis=0)  # measured: none (seed 3)


def test_a_watch_flags_the_palm_not_the_fingertips(calibration):
    rec = _session(watch=True)
    flags = _flags(rec, calibration).mean(axis=0)
    segs = rec.glove.sensor_segments
    assert flags[segs.index("palm")] > 0.9
    # Measured: palm 1.0, the finger middle phalanges 0.13-0.28, the thumb's tip 0.03.
    tips = [flags[segs.index(f"{f}_middle")] for f in ("index", "middle", "ring", "little")]
    assert np.mean(tips) < 0.3 and flags[segs.index("thumb_distal")] < 0.1, dict(zip(segs, flags.round(2)))


def test_a_steel_table_flags_every_imu_near_it(calibration):
    rec = _session(steel_table=True)
    flags = _flags(rec, calibration).mean(axis=0)
    assert flags.min() > 0.6, dict(zip(rec.glove.sensor_segments, flags.round(2)))  # measured 0.71-1.0


def test_chunks_give_the_batch_flags(calibration):
    rec = _session(phone_cm=10.0, moving_sources=True)
    hand = hand_from_size(180.0)
    p = Pipeline(rec.glove, hand, calibration)
    gyr, acc, mag = p._to_si(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status)
    fields = np.array([i.mag.field_uT for i in calibration.imus])
    settings = MagScreenSettings(rate_uT_s=100.0)  # every test exercised
    dip = consensus_dip(MagScreen(fields, rec.glove.rate_hz).features(gyr, acc, mag), slice(0, 100), 0.04)

    def screen():
        s = MagScreen(fields, rec.glove.rate_hz, settings)
        s.set_reference_dip(dip)
        return s

    batch = screen().block(gyr, acc, mag)
    s, parts, k = screen(), [], 0
    rng = np.random.default_rng(1)
    while k < gyr.shape[0]:
        sl = slice(k, k + int(rng.integers(1, 50)))
        parts.append(s.block(gyr[sl], acc[sl], mag[sl]))
        k = sl.stop
    np.testing.assert_array_equal(np.concatenate(parts), batch)
    assert 0.0 < batch.mean() < 1.0


def test_model_headings_undo_heading_errors_at_the_reference_pose():
    hand = hand_from_size(180.0)
    segs = layout_segments("full")
    rest = forward(hand, np.zeros(N_JOINTS)).segment_rotation[0]
    palm = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), np.radians(37.0))
    true = quat.multiply(palm[None], quat.from_matrix(rest[[SEGMENT_INDEX[s] for s in segs]]))  # mounting = I
    rng = np.random.default_rng(2)
    err = np.radians(rng.uniform(-30.0, 30.0, len(segs)))
    err[segs.index("palm")] = 0.0
    measured = turn_about_vertical(true, err)
    anchored = np.ones(len(segs), dtype=bool)
    eps = anchor_offsets(measured, segs, hand, anchored)
    np.testing.assert_allclose(eps[1:], -err[1:], atol=1e-6)
    np.testing.assert_allclose(mounting_twists(measured, segs, hand, eps), 0.0, atol=1e-6)
    # A disturbed palm is turned to agree with the undisturbed fingers instead.
    err[segs.index("palm")] = np.radians(12.0)
    anchored = np.zeros(len(segs), dtype=bool)
    anchored[segs.index("palm")] = True
    eps = anchor_offsets(turn_about_vertical(true, np.where(anchored, err, 0.0)), segs, hand, anchored)
    assert abs(eps[segs.index("palm")] + err[segs.index("palm")]) < np.radians(0.1)


def test_implausible_headings_and_the_majority_rule():
    from glove.pipeline.heading_anchor import MAJORITY_FRACTION, implausible_headings

    hand = hand_from_size(180.0)
    segs = layout_segments("full")
    rest = forward(hand, np.zeros(N_JOINTS)).segment_rotation[0]
    true = quat.from_matrix(rest[[SEGMENT_INDEX[s] for s in segs]])  # the reference pose, mountings = I
    bent = np.zeros(len(segs))
    ring = segs.index("ring_proximal")
    bent[ring] = np.radians(7.0)  # a field bent by less than the limit: passes the twist test
    measured = turn_about_vertical(true, bent)
    limit = np.radians(10.0)
    anchored = np.zeros(len(segs), dtype=bool)
    anchored[[segs.index(s) for s in ("index_proximal", "index_middle", "middle_proximal")]] = True
    assert not implausible_headings(measured, segs, hand, anchored, limit).any()
    bent[ring] = np.radians(15.0)
    odd = implausible_headings(turn_about_vertical(true, bent), segs, hand, anchored, limit)
    assert np.flatnonzero(odd).tolist() == [ring]
    # Half the glove without a trusted field (a hand on a steel table): the 7 deg IMU is not trusted either.
    bent[ring] = np.radians(7.0)
    anchored[:] = False
    anchored[: int(np.ceil(MAJORITY_FRACTION * len(segs)))] = True
    odd = implausible_headings(measured, segs, hand, anchored, limit)
    np.testing.assert_array_equal(odd, ~anchored)
    assert not implausible_headings(measured, segs, hand, anchored, limit, majority=1.01).any()


@pytest.fixture(scope="module")
def phone_session():
    cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=4))).calibration
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=3, seed=4, phone_cm=10.0))
    return cal, rec


def _rmse(out, rec):
    scored = rec.truth.phase_labels != "reference"
    d = out.angles_rad[scored] - rec.truth.angles_rad[scored]
    dip = [JOINT_INDEX[f"{f}_dip_flex"] for f in ("index", "middle", "ring", "little")]
    return np.degrees(np.sqrt(np.mean(d * d, axis=0)))[[j for j in range(N_JOINTS) if j not in dip]]


def test_a_phone_at_10_cm_costs_little_with_the_screen(phone_session):
    cal, rec = phone_session
    hand = hand_from_size(180.0)
    segs = rec.glove.sensor_segments
    clean = run_scenario(Scenario(motion="fist_clench", layout="full", reps=3, seed=4))
    base = _rmse(reconstruct(clean, hand, cal, SCREEN, solver=FullLayoutSolver(hand, segs)), clean)
    old = _rmse(reconstruct(rec, hand, cal, OFF,
                            solver=FullLayoutSolver(hand, segs)), rec)
    out = reconstruct(rec, hand, cal, SCREEN, solver=FullLayoutSolver(hand, segs))
    new = _rmse(out, rec)
    # Measured (seed 4): worst joint 1.91 clean, 1.97 with the phone, 4.10 with the phone and no screen.
    assert new.max() - base.max() < 1.0 and new.max() < old.max() - 2.0, (base.max(), old.max(), new.max())
    # The status says so: the IMUs near the phone were flagged and run on the gyroscope.
    flagged = disturbed_imus(out.orientation_status).mean(axis=0)
    assert flagged[segs.index("palm")] > 0.9
    src = joint_heading_sources(out.orientation_status, segs)
    assert np.all(src[:, JOINT_INDEX["little_mcp_abd"]] == GYRO)
    clean_src = joint_heading_sources(
        reconstruct(clean, hand, cal, SCREEN, solver=FullLayoutSolver(hand, segs)).orientation_status, segs)
    assert np.mean(clean_src == MAGNETOMETER) > 0.7  # measured 0.79: each joint leans on up to 4 IMUs


def test_pipeline_with_the_screen_live_equals_batch(phone_session):
    cal, rec = phone_session
    hand = hand_from_size(180.0)
    n = 900  # through the reference pose, its release and the palm-yaw (and twist) refinement
    pipelines = []

    def make():
        pipelines.append(Pipeline(rec.glove, hand, cal, SCREEN, FullLayoutSolver(hand, rec.glove.sensor_segments)))
        return pipelines[-1]

    batch, live = batch_and_live(make, rec, n)
    p = pipelines[-1]  # the one fed in chunks
    assert live.refined[-1] and p.model_heading.any()
    np.testing.assert_allclose(live.angles_rad, batch.angles_rad, atol=1e-9)
    np.testing.assert_array_equal(live.orientation_status, batch.orientation_status)
    assert np.any(batch.orientation_status & np.uint16(Status.HEADING_FROM_MODEL))


def test_gyroscope_biases_of_an_uncalibrated_glove_against_the_simulator():
    from glove.simulator import imu_errors_of

    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=4, seed=7))
    p = Pipeline(rec.glove, hand_from_size(180.0), None)
    p.feed(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status, rec.device_timestamp_us)
    true = np.array([e.gyr_bias_rad_s for e in imu_errors_of(rec)])
    assert np.degrees(np.abs(true)).max() > 3.0  # up to 5 deg/s uncalibrated
    # Measured 0.19 deg/s at worst (0.13 from the reference pose alone: the hand drifts 0.12 deg/s there).
    assert np.degrees(np.abs(p.gyr_bias_rad_s - true)).max() < 0.25


def test_mounting_twists_come_back_from_the_mcp_constraint_on_a_tilting_palm():
    from glove.pipeline.heading_anchor import TwistRefiner

    hand = hand_from_size(180.0)
    segs = layout_segments("full")
    rng = np.random.default_rng(0)
    n = 600
    ang = np.zeros((n, N_JOINTS))
    for f in ("index", "middle", "ring", "little"):
        ang[:, JOINT_INDEX[f + "_mcp_flex"]] = rng.uniform(0.3, 1.4, n)
        ang[:, JOINT_INDEX[f + "_pip_flex"]] = rng.uniform(0.0, 1.4, n)
        ang[:, JOINT_INDEX[f + "_mcp_abd"]] = rng.uniform(-0.2, 0.2, n)  # abduction does not bias it
    rel = forward(hand, ang).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    tilt = rng.uniform(-0.5, 0.5, (n, 2))  # the palm tilts by up to 30 deg
    up = np.stack([np.sin(tilt[:, 0]), np.sin(tilt[:, 1]), np.ones(n)], axis=1)
    up /= np.linalg.norm(up, axis=1, keepdims=True)
    phi = np.radians(rng.uniform(-8.0, 8.0, len(segs)))
    # A twist phi on the segment, and the anchor's turn by -phi about the earth's vertical.
    shape = (n, len(segs))
    left = quat.to_matrix(quat.from_axis_angle(np.broadcast_to(up[:, None], shape + (3,)),
                                               np.broadcast_to(-phi[None], shape)))  # (n, S, 3, 3)
    right = quat.to_matrix(quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), phi))  # (S, 3, 3)
    measured = left @ rel @ right[None]
    fingers = [i for i, s in enumerate(segs) if s.split("_")[0] in ("index", "middle", "ring", "little")]
    refiner = TwistRefiner(segs, hand, np.ones(len(segs), dtype=bool), 25.0, 100, stages=1)
    refiner.feed(measured, up, np.ones(n, dtype=bool))
    np.testing.assert_allclose(refiner.twist_rad[fingers], phi[fingers], atol=np.radians(0.06))
    assert not refiner.twist_rad[[i for i in range(len(segs)) if i not in fingers]].any()


@pytest.mark.shared_data
def test_false_alarms_on_real_undisturbed_broad_trials(shared_data):
    from glove.benchmarks.mag_screen import measure

    res = measure(shared_data / "broad")["trials"]
    clean = [r["flagged"] for name, r in res.items() if "undisturbed" in name]
    assert len(clean) == 8
    # Measured: 0.1 % of the frames on average, 0.5 % at worst (docs/simulator-disturbance.md).
    assert np.mean(clean) < 0.01 and max(clean) < 0.02, res
    # A magnet attached at 1 cm is flagged in most of the frames it moves in (measured 60 %).
    assert res["32_disturbed_attached_magnet_1cm"]["flagged_moving"] > 0.4
