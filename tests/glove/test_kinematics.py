"""Forward kinematics against hand-computed poses, Jacobians against finite differences and paper eq. 25.

Every test runs for a right and a left hand: the left hand's pose is the right's mirrored across the palm's
x-z plane (``glove.hand_model.handedness``), so its radial side is -y; hand-computed positions are mirrored with
``radial``, the sign of the palm's y along the radial side.
"""

import dataclasses

import numpy as np
import pytest

from glove import quaternion as quat
from glove.hand_model.hand import default_hand, hand_from_size, joint_limits_rad
from glove.hand_model.joints import FINGERTIPS, JOINT_INDEX, JOINT_NAMES, SEGMENT_INDEX, SEGMENT_NAMES
from glove.hand_model.kinematics import forward, jacobians, sensor_offset_m


@pytest.fixture(scope="module", params=["right", "left"])
def hand(request):
    return default_hand(request.param)


def radial(hand) -> float:
    """+1 when the palm's y axis points radially (right hand), -1 when ulnarly (left hand)."""
    return 1.0 if hand.side == "right" else -1.0


def posture(**deg):
    a = np.zeros(len(JOINT_NAMES))
    for name, value in deg.items():
        a[JOINT_INDEX[name]] = np.radians(value)
    return a


def test_flat_hand_fingers_lie_along_their_rest_direction(hand):
    pose = forward(hand, np.zeros(20))
    for finger in ("index", "middle", "ring", "little"):
        m = np.diag([1.0, radial(hand), 1.0])
        mcp = m @ hand.mcp_position_m[finger]
        length = sum(hand.segment_lengths_m[finger][1:])
        splay = radial(hand) * hand.mcp_splay_rad[finger]  # towards the radial side
        expected = mcp + length * np.array([np.cos(splay), np.sin(splay), 0.0])
        tip = pose.fingertip_m[0, FINGERTIPS.index(f"{finger}_tip")]
        np.testing.assert_allclose(tip, expected, atol=1e-12)
        # Flat: every phalanx has the finger's rest orientation, a pure rotation about the palm's z.
        for seg in ("proximal", "middle", "distal"):
            r = pose.segment_rotation[0, SEGMENT_INDEX[f"{finger}_{seg}"]]
            c, s = np.cos(splay), np.sin(splay)
            np.testing.assert_allclose(r, [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-12)


def test_middle_finger_flexion_by_hand(hand):
    # MCP 90 deg, PIP 90 deg: the proximal phalanx points palmar, the middle phalanx points proximally.
    pose = forward(hand, posture(middle_mcp_flex=90, middle_pip_flex=90))
    mcp = np.array(hand.mcp_position_m["middle"]) * [1.0, radial(hand), 1.0]
    _, l1, l2, l3 = hand.segment_lengths_m["middle"]
    expected_tip = mcp + np.array([-(l2 + l3), 0.0, -l1])
    np.testing.assert_allclose(pose.fingertip_m[0, 2], expected_tip, atol=1e-12)
    np.testing.assert_allclose(pose.segment_origin_m[0, SEGMENT_INDEX["middle_middle"]], mcp + [0, 0, -l1], atol=1e-12)
    # Rotation palm <- proximal phalanx: its x axis now points along -z of the palm, its z along +x.
    r = pose.segment_rotation[0, SEGMENT_INDEX["middle_proximal"]]
    np.testing.assert_allclose(r[:, 0], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(r[:, 1], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(r[:, 2], [1, 0, 0], atol=1e-12)


@pytest.mark.parametrize("finger,sign", [("index", 1), ("middle", 1), ("ring", -1), ("little", -1)])
def test_abduction_moves_away_from_middle_finger(hand, finger, sign):
    rest = forward(hand, np.zeros(20)).fingertip_m[0, FINGERTIPS.index(f"{finger}_tip"), 1]
    moved = forward(hand, posture(**{f"{finger}_mcp_abd": 15})).fingertip_m[0, FINGERTIPS.index(f"{finger}_tip"), 1]
    # metres, radially (+y on a right hand, -y on a left) for index/middle, ulnarly for ring/little
    assert sign * radial(hand) * (moved - rest) > 0.01


def test_flexion_moves_every_tip_towards_the_palm(hand):
    rest = forward(hand, np.zeros(20))
    fist = forward(hand, posture(**{n: 40 for n in JOINT_NAMES if n.endswith("_flex")}))
    middle_mcp = np.array(hand.mcp_position_m["middle"])
    for k, tip in enumerate(FINGERTIPS):
        assert fist.fingertip_m[0, k, 2] < rest.fingertip_m[0, k, 2] - 0.01, tip
    # The flexed thumb crosses the palm towards the little finger.
    assert radial(hand) * (fist.fingertip_m[0, 0, 1] - rest.fingertip_m[0, 0, 1]) < -0.03
    middle_mcp = middle_mcp * [1.0, radial(hand), 1.0]
    assert np.linalg.norm(fist.fingertip_m[0, 0] - middle_mcp) < np.linalg.norm(rest.fingertip_m[0, 0] - middle_mcp)


def test_thumb_palmar_abduction_lifts_thumb_from_palm(hand):
    rest = forward(hand, np.zeros(20)).fingertip_m[0, 0]
    abd = forward(hand, posture(thumb_tmc_abd=30)).fingertip_m[0, 0]
    assert abd[2] < rest[2] - 0.02  # palmar


def test_rotations_are_orthonormal_and_vectorised(hand):
    rng = np.random.default_rng(1)
    lim = joint_limits_rad()
    angles = rng.uniform(lim[:, 0], lim[:, 1], size=(50, 20))
    pose = forward(hand, angles)
    r = pose.segment_rotation
    np.testing.assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), r.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-12)
    one = forward(hand, angles[17])
    np.testing.assert_allclose(one.segment_rotation[0], r[17], atol=1e-14)
    np.testing.assert_allclose(one.fingertip_m[0], pose.fingertip_m[17], atol=1e-14)


def test_segment_lengths_preserved_in_any_posture(hand):
    rng = np.random.default_rng(2)
    pose = forward(hand, rng.uniform(-0.5, 1.5, size=(20, 20)))
    for finger in ("index", "ring"):
        _, l1, l2, l3 = hand.segment_lengths_m[finger]
        o = pose.segment_origin_m
        prox, mid, dist = (SEGMENT_INDEX[f"{finger}_{s}"] for s in ("proximal", "middle", "distal"))
        np.testing.assert_allclose(np.linalg.norm(o[:, mid] - o[:, prox], axis=-1), l1)
        np.testing.assert_allclose(np.linalg.norm(o[:, dist] - o[:, mid], axis=-1), l2)
        tip = pose.fingertip_m[:, FINGERTIPS.index(f"{finger}_tip")]
        np.testing.assert_allclose(np.linalg.norm(tip - o[:, SEGMENT_INDEX[f"{finger}_distal"]], axis=-1), l3)


def test_bigger_hand_scales_positions(hand):
    big = hand_from_size(200.0, 90.0, side=hand.side)
    small = hand_from_size(160.0, 72.0, side=hand.side)
    a = posture(index_mcp_flex=30, index_pip_flex=40)
    np.testing.assert_allclose(forward(big, a).fingertip_m * 160 / 200, forward(small, a).fingertip_m, atol=1e-12)


def test_hand_size_out_of_range_is_refused():
    with pytest.raises(ValueError, match="outside the model's range"):
        hand_from_size(40.0)


def test_bad_angle_arrays_are_refused(hand):
    with pytest.raises(ValueError, match=r"\(N, 20\)"):
        forward(hand, np.zeros(19))
    with pytest.raises(ValueError, match="NaN"):
        forward(hand, np.full(20, np.nan))


def test_jacobians_match_finite_differences(hand):
    rng = np.random.default_rng(3)
    lim = joint_limits_rad()
    angles = rng.uniform(lim[:, 0], lim[:, 1], size=(5, 20))
    jac = jacobians(hand, angles)
    eps = 1e-6
    for j in range(20):
        plus = angles.copy()
        minus = angles.copy()
        plus[:, j] += eps
        minus[:, j] -= eps
        fp, fm = forward(hand, plus), forward(hand, minus)
        np.testing.assert_allclose(jac.fingertip_linear[..., j], (fp.fingertip_m - fm.fingertip_m) / (2 * eps),
                                   atol=1e-8)
        # Angular: the small rotation R(theta+eps) R(theta-eps)^T, as a palm-frame rotation vector.
        dq = quat.multiply(quat.from_matrix(fp.segment_rotation), quat.conjugate(quat.from_matrix(fm.segment_rotation)))
        omega = quat.to_rotation_vector(dq) / (2 * eps)
        np.testing.assert_allclose(jac.segment_angular[..., j], omega, atol=1e-7)
    assert np.all(jac.segment_angular[:, 0] == 0)  # the palm does not move with any finger joint


def test_planar_finger_jacobian_is_paper_eq_25(hand):
    """With no abduction or splay, the index finger is the paper's planar 3-link chain."""
    planar = dataclasses.replace(hand, mcp_splay_rad={**hand.mcp_splay_rad, "index": 0.0})
    t1, t2, t3 = np.radians([35.0, 50.0, 20.0])
    a = posture(index_mcp_flex=35, index_pip_flex=50, index_dip_flex=20)
    _, l1, l2, l3 = planar.segment_lengths_m["index"]
    s1, s12, s123 = np.sin(t1), np.sin(t1 + t2), np.sin(t1 + t2 + t3)
    c1, c12, c123 = np.cos(t1), np.cos(t1 + t2), np.cos(t1 + t2 + t3)
    # gamma = [x, y, phi] in the flexion plane: x distal, y palmar, phi = total flexion (eq. 25).
    closed_form = np.array(
        [
            [-l1 * s1 - l2 * s12 - l3 * s123, -l2 * s12 - l3 * s123, -l3 * s123],
            [l1 * c1 + l2 * c12 + l3 * c123, l2 * c12 + l3 * c123, l3 * c123],
            [1.0, 1.0, 1.0],
        ]
    )
    jac = jacobians(planar, a)
    cols = [JOINT_INDEX[n] for n in ("index_mcp_flex", "index_pip_flex", "index_dip_flex")]
    lin = jac.fingertip_linear[0, 1][:, cols]
    ang = jac.segment_angular[0, SEGMENT_INDEX["index_distal"]][:, cols]
    ours = np.vstack((lin[0], -lin[2], ang[1]))  # palmar = -z; flexion rate about the radial (y) axis
    np.testing.assert_allclose(ours, closed_form, atol=1e-12)
    tip = forward(planar, a).fingertip_m[0, 1] - np.array(planar.mcp_position_m["index"])
    np.testing.assert_allclose([tip[0], -tip[2]], [l1 * c1 + l2 * c12 + l3 * c123, l1 * s1 + l2 * s12 + l3 * s123],
                               atol=1e-12)


def test_sensor_sits_on_the_dorsal_skin(hand):
    for seg in SEGMENT_NAMES:
        off = sensor_offset_m(hand, seg)
        assert off[0] > 0 and off[2] > 0 and off[1] == 0
