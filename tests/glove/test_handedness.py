"""Left and right hands: the mirror's algebra, the left hand's geometry, and the sensor-reading relations."""

import json

import numpy as np
import pytest

from glove import quaternion as quat
from glove.hand_model.hand import Hand, default_hand, hand_from_size, joint_limits_rad
from glove.hand_model.handedness import (
    F,
    mirror_axial,
    mirror_points,
    mirror_quaternions,
    mirror_readings,
    mirror_rotations,
)
from glove.hand_model.joints import FINGERTIPS, JOINT_INDEX, JOINT_NAMES, SEGMENT_INDEX
from glove.hand_model.kinematics import forward, jacobians
from glove.simulator.imu_model import Mpu9250ErrorModel
from glove.simulator.scenario import Scenario, run_scenario


def random_rotations(n, seed=0):
    return quat.to_matrix(quat.normalize(np.random.default_rng(seed).normal(size=(n, 4))))


def test_the_mirror_of_a_rotation_is_a_rotation_and_its_quaternion_is_w_minus_x_y_minus_z():
    r = random_rotations(200)
    m = mirror_rotations(r)
    np.testing.assert_allclose(m, F @ r @ F, atol=1e-15)
    np.testing.assert_allclose(np.linalg.det(m), 1.0, atol=1e-12)  # still right-handed
    q = quat.from_matrix(r)
    np.testing.assert_allclose(quat.to_matrix(mirror_quaternions(q)), m, atol=1e-12)
    np.testing.assert_allclose(mirror_rotations(m), r, atol=1e-15)  # an involution


def test_a_rotation_about_an_axis_mirrors_to_the_same_angle_about_minus_f_axis():
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(50, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-np.pi, np.pi, 50)
    r = quat.to_matrix(quat.from_axis_angle(axes, angles))
    expected = quat.to_matrix(quat.from_axis_angle(mirror_axial(axes), angles))
    np.testing.assert_allclose(mirror_rotations(r), expected, atol=1e-12)
    # So a flexion (about y) keeps its sign and an abduction (about z) is mirrored with the hand.
    np.testing.assert_allclose(mirror_axial([0.0, 1.0, 0.0]), [0.0, 1.0, 0.0])
    np.testing.assert_allclose(mirror_axial([0.0, 0.0, 1.0]), [0.0, 0.0, -1.0])


def test_readings_map_polar_by_f_and_axial_by_minus_f():
    """``(F R F)ᵀ F v = F Rᵀ v`` for acceleration and field; the body rate of ``F R(t) F`` is ``-F omega``."""
    r0, r1 = random_rotations(2, seed=2)
    dt = 1e-4
    omega = quat.to_rotation_vector(quat.from_matrix(r0.T @ r1)) / dt
    omega_m = quat.to_rotation_vector(quat.from_matrix(mirror_rotations(r0).T @ mirror_rotations(r1))) / dt
    v = np.array([0.3, -9.1, 2.0])
    gyr, acc, mag = mirror_readings(omega, r0.T @ v, r0.T @ v)
    np.testing.assert_allclose(omega_m, gyr, rtol=1e-9)
    np.testing.assert_allclose(mirror_rotations(r0).T @ mirror_points(v), acc, atol=1e-12)
    np.testing.assert_allclose(mag, acc)


def test_a_left_hand_has_its_thumb_on_the_other_side_of_the_palm():
    """Chirality, not just a difference: with x distal and z dorsal, the thumb lies along z × x on a right
    hand and along -(z × x) on a left hand, in every posture and at every size."""
    lim = joint_limits_rad()
    angles = np.random.default_rng(3).uniform(lim[:, 0], lim[:, 1], (100, 20))
    for length in (150.0, 200.0):
        for side, sign in (("right", 1.0), ("left", -1.0)):
            pose = forward(hand_from_size(length, side=side), angles)
            o = pose.segment_origin_m
            distal = o[:, SEGMENT_INDEX["middle_proximal"]]  # the middle MCP, from the wrist
            dorsal = pose.segment_rotation[:, SEGMENT_INDEX["palm"], :, 2]
            thumb = o[:, SEGMENT_INDEX["thumb_metacarpal"]] - distal  # the TMC joint, from the middle MCP
            assert np.all(sign * np.einsum("ni,ni->n", thumb, np.cross(dorsal, distal)) > 0.0), side
            # The thumb's TMC and the index MCP on one side, the little finger's MCP on the other.
            index, little = o[:, SEGMENT_INDEX["index_proximal"], 1], o[:, SEGMENT_INDEX["little_proximal"], 1]
            assert np.all(sign * index > 0) and np.all(sign * little < 0) and np.all(sign * thumb[:, 1] > 0)


def test_the_left_pose_is_the_right_pose_mirrored_for_the_same_angles():
    lim = joint_limits_rad()
    angles = np.random.default_rng(4).uniform(lim[:, 0], lim[:, 1], (20, 20))
    right, left = forward(default_hand(), angles), forward(default_hand("left"), angles)
    np.testing.assert_allclose(left.fingertip_m, right.fingertip_m * [1, -1, 1], atol=1e-15)
    np.testing.assert_allclose(left.segment_rotation, F @ right.segment_rotation @ F, atol=1e-15)
    np.testing.assert_allclose(left.joint_axis, -(right.joint_axis * [1, -1, 1]), atol=1e-15)
    jr, jl = jacobians(default_hand(), angles), jacobians(default_hand("left"), angles)
    np.testing.assert_allclose(jl.fingertip_linear, np.einsum("ij,nsjk->nsik", F, jr.fingertip_linear), atol=1e-15)
    np.testing.assert_allclose(jl.segment_angular, -np.einsum("ij,nsjk->nsik", F, jr.segment_angular), atol=1e-15)


def test_one_sign_convention_a_left_fist_and_a_left_spread_move_like_the_right_ones():
    """Flexion takes every tip palmar (-z) and abduction takes the index away from the middle finger, on
    both hands, with the same positive numbers."""
    fist = np.zeros(20)
    fist[[JOINT_INDEX[n] for n in JOINT_NAMES if n.endswith("_flex")]] = np.radians(40.0)
    spread = np.zeros(20)
    spread[JOINT_INDEX["index_mcp_abd"]] = np.radians(15.0)
    for side in ("right", "left"):
        hand = default_hand(side)
        rest, closed, open_ = (forward(hand, a).fingertip_m[0] for a in (np.zeros(20), fist, spread))
        assert np.all(closed[:, 2] < rest[:, 2] - 0.01), side
        i, m = FINGERTIPS.index("index_tip"), FINGERTIPS.index("middle_tip")
        assert abs(open_[i, 1] - rest[m, 1]) > abs(rest[i, 1] - rest[m, 1]) + 0.01, side


def test_a_hand_knows_its_side_and_keeps_it_through_json():
    left = hand_from_size(172.0, 80.0, side="left")
    assert left.side == "left" and left.with_side("right").side == "right" and left.with_side("left") is left
    back = Hand.from_json(left.to_json())
    assert back.side == "left" and back.to_json() == left.to_json() and back.mcp_position_m == left.mcp_position_m
    old = json.dumps({"hand_length_mm": 172.0, "hand_breadth_mm": 80.0})  # stored before hands had a side
    assert Hand.from_json(old).side == "right"
    with pytest.raises(ValueError, match="hand side must be 'right' or 'left'"):
        default_hand("both")


@pytest.fixture(scope="module")
def mirrored_pair():
    """The same motion simulated on a right and a left hand, same seeds, error-free sensors."""
    s = Scenario(motion="fist_clench", layout="full", reps=1, seed=5, reference_s=1.0)
    return tuple(run_scenario(Scenario(**{**s.__dict__, "hand": side}), errors=Mpu9250ErrorModel.ideal())
                 for side in ("right", "left"))


def test_the_simulated_left_hand_reads_what_the_mirror_relations_say(mirrored_pair):
    """The simulator computes a left hand's readings from its own poses in the real world (gravity, the
    earth's field); for the mirror-image motion they obey the relations of ``glove.hand_model.handedness``: a check of
    those relations by an independent path."""
    right, left = mirrored_pair
    assert left.glove.hand == "left" and right.glove.hand == "right"
    np.testing.assert_allclose(left.truth.angles_rad, right.truth.angles_rad)
    gyr, acc, mag = mirror_readings(right.truth.gyr_rad_s, right.truth.acc_m_s2, right.truth.mag_uT)
    np.testing.assert_allclose(left.truth.gyr_rad_s, gyr, atol=1e-7)
    np.testing.assert_allclose(left.truth.acc_m_s2, acc, atol=1e-6)
    np.testing.assert_allclose(left.truth.mag_uT, mag, atol=1e-9)
    # And the orientations are not the right hand's mirrored by the palm reflection alone: the left arm
    # is mirrored in the room (east -> west), so earth <- sensor differs by that reflection too.
    q_l, q_r = left.truth.sensor_quat_wxyz, right.truth.sensor_quat_wxyz
    e = np.diag([-1.0, 1.0, 1.0])
    np.testing.assert_allclose(quat.to_matrix(q_l), e @ quat.to_matrix(q_r) @ F, atol=1e-9)


@pytest.mark.shared_data
@pytest.mark.slow  # one repetition, both layouts, both hands, four calibrations: about 15 s
def test_bench_reconstruction_reports_both_hands_side_by_side(shared_data, capsys):
    from app.cli import main

    assert main(["bench", "reconstruction", "--motion-data", str(shared_data / "cyberglove"), "--max-repetitions", "1",
                 "--gloves", "1", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["hands"] == ["right", "left"] and res["rmse_deg"] == res["rmse_deg_by_hand"]["right"]
    for lay in ("full", "reduced"):
        d = res["left_minus_right"][lay]
        assert d["max_abs_joint_rmse_difference_deg"] < 0.5 and d["left_vs_right_angles_rms_deg_max_joint"] < 0.5
        assert len(res["rmse_deg_by_hand"]["left"][lay]) == len(JOINT_NAMES)
