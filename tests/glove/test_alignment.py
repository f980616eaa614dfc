"""Sensor-to-segment alignment from the reference pose, its quality verdict, and the palm-yaw refinement.

The alignment works in the canonical (right-hand) model: a left glove's orientations are mirrored into it
first, as the pipeline does (``canonical``), and the simulated fists check both sides that way.
"""

import numpy as np
import pytest

from glove import quaternion as quat
from glove.hand_model.hand import hand_from_size
from glove.hand_model.handedness import mirror_quaternions
from glove.hand_model.joints import JOINT_INDEX, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.pipeline.alignment import mean_quaternion, reference_alignment, refine_palm_yaw
from glove.simulator import SimulationConfig, simulate
from glove.simulator.scenario import Scenario, run_scenario

RATE = 100.0


@pytest.fixture(scope="module", params=["right", "left"])
def fist(request):
    return run_scenario(Scenario(motion="fist_clench", layout="full", reps=3, seed=2, hand_length_mm=172.0,
                                 hand=request.param))


def canonical(rec):
    """True orientations and mountings of a recording in the canonical model (mirrored for a left glove)."""
    q = rec.truth.sensor_quat_wxyz
    mounts = np.array([d["mounting_quat_wxyz"] for d in rec.truth.details["imu_errors"]])
    if rec.glove.hand == "left":
        return mirror_quaternions(q), mirror_quaternions(mounts)
    return q, mounts


def relative_error_deg(alignment, rec, hand):
    segs = rec.glove.sensor_segments
    truth = forward(hand, rec.truth.angles_rad).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    est = alignment.relative_to_palm(canonical(rec)[0])
    return np.degrees(quat.angle_between(quat.from_matrix(est), quat.from_matrix(truth)))


def test_reference_pose_then_flexion_recovers_every_mounting(fist):
    hand = hand_from_size(172.0)
    segs = fist.glove.sensor_segments
    q, true_mounts = canonical(fist)
    ref = reference_alignment(q, segs, hand, slice(0, 250), RATE)
    assert ref.quality.ok, ref.quality.problems
    # Before refinement the palm IMU's unseen yaw (up to 6 deg here) tilts the flexion axes of the fingers.
    assert relative_error_deg(ref, fist, hand).max() > 3.0
    refined = refine_palm_yaw(ref, q, hand)
    true_yaw = quat.to_rotation_vector(true_mounts[0])[2]
    assert refined.palm_yaw_correction_rad == pytest.approx(true_yaw, abs=np.radians(0.5))
    assert relative_error_deg(refined, fist, hand).max() < 0.5
    # The simulated palm lies truly flat, so every mounting is recovered (up to the arm's micro-motion).
    err = np.degrees(quat.angle_between(refined.mounting_wxyz, true_mounts))
    assert err.max() < 0.3


def test_noisy_orientations_still_align_within_noise(fist):
    hand = hand_from_size(172.0)
    rng = np.random.default_rng(0)
    noise = quat.from_rotation_vector(rng.normal(0, np.radians(1.0), fist.truth.sensor_quat_wxyz.shape[:-1] + (3,)))
    q = canonical(fist)[0]
    noisy = quat.multiply(q, noise)
    ref = refine_palm_yaw(reference_alignment(noisy, fist.glove.sensor_segments, hand, slice(0, 250), RATE), noisy,
                          hand)
    segs = fist.glove.sensor_segments
    truth = forward(hand, fist.truth.angles_rad).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    est = ref.relative_to_palm(q)
    err = np.degrees(quat.angle_between(quat.from_matrix(est), quat.from_matrix(truth)))
    assert np.median(err) < 1.0 and err.max() < 3.0


def posture_session(reference_angles_deg=None, move_during_reference=False):
    t = np.arange(int(8 * RATE)) / RATE
    a = np.zeros((t.size, 20))
    for name, deg in (reference_angles_deg or {}).items():
        a[:, JOINT_INDEX[name]] = np.radians(deg)
    if move_during_reference:
        a[:, JOINT_INDEX["index_mcp_flex"]] += np.radians(15) * np.sin(2 * np.pi * 1.0 * t)
    return simulate(t, a, SimulationConfig(layout="reduced", seed=1, still_until_s=3.0))


def test_quality_flags_a_bent_finger_a_moving_hand_and_a_short_hold():
    hand = hand_from_size(180.0)
    good = posture_session()
    q = good.truth.sensor_quat_wxyz
    assert reference_alignment(q, good.glove.sensor_segments, hand, slice(0, 250), RATE).quality.ok
    bent = posture_session({"ring_mcp_flex": 35, "ring_pip_flex": 30})
    qual = reference_alignment(bent.truth.sensor_quat_wxyz, bent.glove.sensor_segments, hand, slice(0, 250),
                               RATE).quality
    assert not qual.ok and any("ring finger" in p for p in qual.problems)
    assert not any("_" in p for p in qual.problems)  # plain words, not internal segment names
    moving = posture_session(move_during_reference=True)
    qual = reference_alignment(moving.truth.sensor_quat_wxyz, moving.glove.sensor_segments, hand, slice(0, 250),
                               RATE).quality
    assert not qual.ok and any("moved" in p for p in qual.problems)
    short = reference_alignment(q, good.glove.sensor_segments, hand, slice(0, 50), RATE).quality
    assert any("longer" in p for p in short.problems)


def test_tilted_palm_is_flagged():
    hand = hand_from_size(180.0)
    rec = posture_session()
    tilt = quat.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.radians(35.0))
    q = quat.multiply(tilt, rec.truth.sensor_quat_wxyz)  # the whole hand tipped over
    qual = reference_alignment(q, rec.glove.sensor_segments, hand, slice(0, 250), RATE).quality
    assert any("flat on the table" in p for p in qual.problems)


def test_refinement_without_flexion_changes_nothing_and_says_so():
    hand = hand_from_size(180.0)
    rec = posture_session()
    ref = reference_alignment(rec.truth.sensor_quat_wxyz, rec.glove.sensor_segments, hand, slice(0, 250), RATE)
    same = refine_palm_yaw(ref, rec.truth.sensor_quat_wxyz, hand)
    np.testing.assert_array_equal(same.mounting_wxyz, ref.mounting_wxyz)
    assert same.notes and "not refined" in same.notes[0]


def test_mean_quaternion_ignores_sign_and_averages():
    base = quat.from_rotation_vector(np.array([0.2, -0.4, 1.0]))
    offsets = quat.from_rotation_vector(np.array([[0.01, 0, 0], [-0.01, 0, 0], [0, 0.02, 0], [0, -0.02, 0]]))
    qs = quat.multiply(base, offsets)
    qs[1] *= -1
    assert np.degrees(quat.angle_between(mean_quaternion(qs), base)) < 1e-6


def test_wrong_shapes_are_refused():
    with pytest.raises(ValueError, match=r"\(N, 2, 4\)"):
        reference_alignment(np.zeros((10, 3, 4)), ("palm", "index_middle"), hand_from_size(180.0), slice(0, 10), RATE)


def test_a_left_hand_model_is_refused_with_the_way_to_align_it(fist):
    with pytest.raises(ValueError, match="mirror a left glove's orientations"):
        reference_alignment(fist.truth.sensor_quat_wxyz, fist.glove.sensor_segments, hand_from_size(172.0, side="left"),
                            slice(0, 250), RATE)


def test_fingers_straighter_than_at_the_reference_do_not_turn_the_palm_half_round():
    """Most flexed-enough frames are the fingers extended past the reference pose (their rotation axis is -y,
    not +y): the palm's yaw still comes back, not half a turn off (a regression: every flexion then read as
    extension, MCP errors of 85-139 deg on CyberGlove s3's harness trials)."""
    from glove.hardware.layouts import layout_segments

    hand = hand_from_size(180.0)
    segs = layout_segments("full")
    idx = [SEGMENT_INDEX[s] for s in segs]
    angles = np.zeros((400, len(JOINT_INDEX)))
    mcp = [JOINT_INDEX[f"{f}_mcp_flex"] for f in ("index", "middle", "ring", "little")]
    angles[100:320, mcp] = np.radians(-35.0)  # extended past the reference, most of the frames
    angles[320:, mcp] = np.radians(40.0)  # flexed, fewer
    seg_rot = forward(hand, angles).segment_rotation[:, idx]  # (N, S, 3, 3) palm <- segment
    yaw = np.radians(5.0)
    mounts = np.tile(np.eye(3), (len(segs), 1, 1))
    mounts[0] = quat.to_matrix(quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), yaw))  # the palm IMU's unseen yaw
    q = quat.from_matrix(seg_rot @ mounts)
    ref = reference_alignment(q, segs, hand, slice(0, 100), RATE)
    refined = refine_palm_yaw(ref, q, hand)
    assert abs(refined.palm_yaw_correction_rad - yaw) < np.radians(0.5), np.degrees(refined.palm_yaw_correction_rad)
