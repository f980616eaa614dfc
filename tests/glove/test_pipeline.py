"""The pipeline from raw counts to segment orientations: accuracy against the simulator, live == batch.

The tests of the chain run for a right and a left glove (``side``); a left glove's orientations are mirrored
into the canonical (right-hand) model before alignment, so ``segment_rot_palm`` is compared with the right
hand's model.
"""

import dataclasses

import numpy as np
import pytest

from glove import quaternion as quat
from glove.calibration.session import calibrate_session
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import JOINT_NAMES, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.pipeline import Pipeline, PipelineError, PipelineOutput, reconstruct
from glove.pipeline.reference import ReferenceSettings, causal_still, find_reference
from glove.simulator.scenario import Scenario, run_scenario

SEED = 7


@pytest.fixture(scope="module", params=["right", "left"])
def side(request):
    return request.param


@pytest.fixture(scope="module")
def calibration(side):
    return calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=SEED,
                                                   hand=side))).calibration


@pytest.fixture(scope="module")
def session(side):
    return run_scenario(Scenario(motion="fist_clench", layout="full", reps=4, seed=SEED, impairment=0.3, hand=side))


def relative_error_deg(out, rec, hand):
    segs = rec.glove.sensor_segments
    canonical = hand.with_side("right")  # where the pipeline aligns and solves
    cols = [SEGMENT_INDEX[s] for s in segs]
    truth = forward(canonical, rec.truth.angles_rad[out.frame_index]).segment_rotation[:, cols]
    return np.degrees(quat.angle_between(quat.from_matrix(out.segment_rot_palm), quat.from_matrix(truth)))


def test_segment_orientations_relative_to_palm_match_truth(session, calibration, side):
    hand = hand_from_size(180.0, side=side)
    out = reconstruct(session, hand, calibration)
    assert out.frame_index.tolist() == list(range(session.n_frames))
    assert out.refined[-1] and not out.refined[0]
    err = relative_error_deg(out, session, hand)
    # MPU9250 errors left after calibration (gyroscope scale and cross-axis, noise) and the EKF's lag in fast
    # finger motion: a couple of degrees typically.
    assert np.median(err) < 2.5
    assert np.percentile(err, 95) < 8.0


def test_feeding_frame_by_frame_gives_the_batch_numbers(session, calibration, side):
    hand = hand_from_size(180.0, side=side)
    n = 900  # through the reference pose, its release, and the palm-yaw refinement
    part = session.__class__(
        glove=session.glove, device_timestamp_us=session.device_timestamp_us[:n], seq=session.seq[:n],
        raw_gyr=session.raw_gyr[:n], raw_acc=session.raw_acc[:n], raw_mag=session.raw_mag[:n],
        imu_status=session.imu_status[:n],
    )  # fmt: skip
    batch = reconstruct(part, hand, calibration)
    p = Pipeline(session.glove, hand, calibration)
    pieces = []
    rng = np.random.default_rng(0)
    k = 0
    while k < n:  # chunks of random size, single frames included
        m = int(rng.integers(1, 40))
        sl = slice(k, min(n, k + m))
        pieces.append(p.feed(session.raw_gyr[sl], session.raw_acc[sl], session.raw_mag[sl], session.imu_status[sl],
                             session.device_timestamp_us[sl]))
        k = sl.stop
    live = PipelineOutput.concatenate(pieces)
    np.testing.assert_array_equal(live.frame_index, batch.frame_index)
    np.testing.assert_array_equal(live.refined, batch.refined)
    np.testing.assert_allclose(live.segment_rot_palm, batch.segment_rot_palm, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(live.orientation_status, batch.orientation_status)
    assert batch.refined.any()


def test_magnetic_disturbance_is_reported_per_frame(calibration, side):
    from glove.simulator.magnetic import MagneticDisturbance

    dist = MagneticDisturbance(start_s=12.0, duration_s=6.0, field_uT=(30.0, 0.0, 20.0))
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=4, seed=SEED, hand=side),
                       magnetic_disturbances=(dist,))
    out = reconstruct(rec, hand_from_size(180.0, side=side), calibration)
    t = (out.device_timestamp_us - out.device_timestamp_us[0]) * 1e-6
    inside = (t > 12.8) & (t < 17.2)
    assert out.magnetic_disturbance[inside].mean() > 0.9
    assert out.magnetic_disturbance[t < 11.5].mean() < 0.05


def test_recording_without_a_reference_pose_is_refused(calibration):
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=2, seed=1, reference_s=0.2))
    gyr = rec.raw_gyr.copy()
    gyr[:] = gyr[:] + np.random.default_rng(0).integers(-400, 400, gyr.shape, dtype=np.int16)  # never still
    noisy = rec.__class__(glove=rec.glove, device_timestamp_us=rec.device_timestamp_us, seq=rec.seq, raw_gyr=gyr,
                          raw_acc=rec.raw_acc, raw_mag=rec.raw_mag, imu_status=rec.imu_status)
    with pytest.raises(PipelineError, match="reference pose"):
        reconstruct(noisy, hand_from_size(180.0), calibration)


def test_calibration_for_another_glove_is_refused(calibration):
    rec = run_scenario(Scenario(motion="rest", layout="reduced", reps=1, seed=1))
    with pytest.raises(PipelineError, match="12 IMUs"):
        Pipeline(rec.glove, hand_from_size(180.0), calibration)


def test_reference_detection_is_causal():
    rate = 100.0
    s = ReferenceSettings()
    still = np.zeros(600, dtype=bool)
    still[49:250] = True  # 2 s still, then moving
    full = find_reference(still, rate, s)
    assert full == slice(0, 250)
    for n in (100, 200, 249):  # a prefix that ends inside the still run cannot decide yet
        assert find_reference(still[:n], rate, s) is None
    assert find_reference(still[:251], rate, s) == full
    assert find_reference(still[:200], rate, s, final=True) == slice(0, 200)  # the stream ended while still
    assert find_reference(still[:120], rate, s, final=True) is None  # too short even so
    long = np.ones(1000, dtype=bool)
    long[:49] = False
    assert find_reference(long, rate, s) == slice(0, 349)  # capped at max_s
    t = np.arange(300) / rate
    gyr = np.zeros((300, 2, 3))
    gyr[150:, 1, 0] = np.sin(2 * np.pi * 2 * t[150:])
    acc = np.zeros((300, 2, 3))
    flags = causal_still(gyr, acc, rate, s)
    assert flags[49:150].all() and not flags[:49].any() and not flags[160:].any()


@pytest.mark.parametrize("hand_side", ["right", "left"])
@pytest.mark.parametrize("layout", ["full", "reduced"])
def test_joint_angles_and_their_sd_live_equal_batch(layout, hand_side):
    from glove.solver import solver_for_layout

    rec = run_scenario(Scenario(motion="fist_clench", layout=layout, reps=1, seed=SEED, impairment=0.2, hand=hand_side))
    n = min(rec.n_frames, 700)
    part = rec.__class__(
        glove=rec.glove, device_timestamp_us=rec.device_timestamp_us[:n], seq=rec.seq[:n], raw_gyr=rec.raw_gyr[:n],
        raw_acc=rec.raw_acc[:n], raw_mag=rec.raw_mag[:n], imu_status=rec.imu_status[:n],
    )  # fmt: skip
    hand = hand_from_size(180.0, side=hand_side)
    batch = reconstruct(part, hand, None, solver=solver_for_layout(hand, rec.glove.sensor_segments))
    p = Pipeline(rec.glove, hand, None, solver=solver_for_layout(hand, rec.glove.sensor_segments))
    pieces, k, rng = [], 0, np.random.default_rng(1)
    while k < n:
        sl = slice(k, min(n, k + int(rng.integers(1, 30))))
        pieces.append(p.feed(rec.raw_gyr[sl], rec.raw_acc[sl], rec.raw_mag[sl], rec.imu_status[sl],
                             rec.device_timestamp_us[sl]))
        k = sl.stop
    live = PipelineOutput.concatenate(pieces)
    assert batch.angles_sd_rad.shape == batch.angles_rad.shape == (n, 20)
    assert np.all(np.isfinite(batch.angles_sd_rad)) and np.all(batch.angles_sd_rad > 0)
    np.testing.assert_allclose(live.angles_rad, batch.angles_rad, rtol=0, atol=1e-9)
    np.testing.assert_allclose(live.angles_sd_rad, batch.angles_sd_rad, rtol=0, atol=1e-9)


@pytest.fixture(scope="module")
def mirrored_sessions():
    """The same motion on a right and a left hand (same seeds), each with its glove's own calibration."""
    from glove.solver import solver_for_layout

    out = {}
    for layout in ("full", "reduced"):
        for hand_side in ("right", "left"):
            cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout=layout, seed=3,
                                                          hand=hand_side))).calibration
            rec = run_scenario(Scenario(motion="fist_clench", layout=layout, reps=2, seed=3, impairment=0.2,
                                        hand=hand_side))
            hand = hand_from_size(180.0, side=hand_side)
            solver = solver_for_layout(hand, rec.glove.sensor_segments)
            out[layout, hand_side] = rec, reconstruct(rec, hand, cal, solver=solver)
    return out


@pytest.mark.slow  # four simulated calibrations and sessions: about 15 s on one core
@pytest.mark.parametrize("layout", ["full", "reduced"])
def test_a_mirrored_simulation_gives_the_same_joint_angles(mirrored_sessions, layout):
    """A left hand doing the right hand's motion gives the right hand's joint angles, within 0.5 deg RMS per joint.

    The left session is simulated physically (its own poses, readings from them in the real world); only
    the pipeline's mirror brings it back into the canonical model. Both are also held to the truth.
    """
    (rec_r, right), (rec_l, left) = mirrored_sessions[layout, "right"], mirrored_sessions[layout, "left"]
    assert rec_l.glove.hand == "left" and not np.array_equal(rec_l.raw_gyr, rec_r.raw_gyr)
    np.testing.assert_array_equal(left.frame_index, right.frame_index)
    rms = np.degrees(np.sqrt(np.mean((left.angles_rad - right.angles_rad) ** 2, axis=0)))
    assert rms.max() < 0.5, dict(zip(JOINT_NAMES, rms.round(3)))
    # How sure each angle is does not depend on the side either: the same SDs, joint by joint, within 2 %.
    assert left.angles_sd_rad is not None and right.angles_sd_rad is not None
    np.testing.assert_allclose(left.angles_sd_rad, right.angles_sd_rad, rtol=0.02, atol=np.radians(0.01))
    truth = rec_l.truth.angles_rad[left.frame_index]
    flex = [i for i, n in enumerate(JOINT_NAMES) if n.endswith(("mcp_flex", "pip_flex"))]
    err_l = np.degrees(np.sqrt(np.mean((left.angles_rad[:, flex] - truth[:, flex]) ** 2)))
    err_r = np.degrees(np.sqrt(np.mean((right.angles_rad[:, flex] - truth[:, flex]) ** 2)))
    assert err_l < 6.0 and abs(err_l - err_r) < 0.5


def test_a_glove_for_the_other_hand_is_refused_and_an_unknown_one_is_taken_as_the_session_says():
    left = run_scenario(Scenario(motion="rest", layout="reduced", reps=1, seed=1, hand="left"))
    with pytest.raises(PipelineError, match="This glove is for the left hand. Today.s exercise is for the right hand"):
        Pipeline(left.glove, hand_from_size(180.0))
    right = run_scenario(Scenario(motion="rest", layout="reduced", reps=1, seed=1, reference_s=1.0))
    with pytest.raises(PipelineError, match="This glove is for the right hand. Today.s exercise is for the left hand"):
        reconstruct(right, hand_from_size(180.0, side="left"))
    # A glove that cannot say (protocol 1.0): processed as the session's hand, either one.
    unknown = run_scenario(Scenario(motion="rest", layout="reduced", reps=1, seed=1, hand="unknown", reference_s=1.0))
    assert unknown.glove.hand == "unknown"
    for hand_side in ("right", "left"):
        assert Pipeline(unknown.glove, hand_from_size(180.0, side=hand_side)).hand.side == hand_side
    # A left glove that cannot say (its hello of protocol 1.0), worn on the left hand and processed as the left
    # hand, gives what it gives when it says so.
    mute = dataclasses.replace(left, glove=dataclasses.replace(left.glove, hand="unknown"))
    says, silent = (reconstruct(r, hand_from_size(180.0, side="left")) for r in (left, mute))
    np.testing.assert_array_equal(silent.segment_rot_palm, says.segment_rot_palm)
