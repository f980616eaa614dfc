"""Forward kinematics and Jacobians of the hand as Denavit-Hartenberg chains (paper Tables 1-2).

Each digit is a chain rooted in the palm: a fixed base transform from the palm frame to the digit's first
joint (the paper's ``T_w``), then one standard DH row per joint,

    T_i = Rz(theta_i + offset_i) · Tz(d_i) · Tx(a_i) · Rx(alpha_i),

extended beyond the paper with MCP abduction for the fingers and a 2-DOF TMC (abduction, flexion) for the
thumb: joint 1 of every chain is the abduction, joint 2 the flexion of the root joint, joints 3-4 the
distal flexions. Every pose is relative to the palm frame (origin at the wrist joint centre, x distal,
y radial, z dorsal; see ``resources/hand_model.json``).

Segment frames (where an IMU sits) follow the palm's convention on each bone: origin at the bone's proximal
joint centre, x along the bone distally, y towards the bone's radial side (its flexion axis), z dorsal (the
nail side).

Both hands: the DH chains describe the right hand (the canonical model). :func:`forward` of a left hand
(``hand.side == 'left'``) is the right hand's pose mirrored across the palm's x-z plane
(:mod:`glove.hand_model.handedness`): positions ``F p``, frames ``F R F`` (right-handed: x distal, y ulnar, z dorsal),
joint axes ``-F a``, for the same joint angles. :func:`jacobians` follow from that pose, and
:func:`sensor_offset_m` is the same in each hand's own segment frame.

All functions are vectorised over postures: angles ``(20,)`` or ``(N, 20)`` in radians, in
:data:`glove.hand_model.joints.JOINT_NAMES` order.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from glove.hand_model.hand import Hand
from glove.hand_model.handedness import mirror_axial, mirror_points, mirror_rotations
from glove.hand_model.joints import (
    DIGIT_SEGMENTS,
    DIGITS,
    FINGERS,
    FINGERTIPS,
    JOINT_INDEX,
    N_JOINTS,
    SEGMENT_INDEX,
    SEGMENT_NAMES,
)

N_SEGMENTS = len(SEGMENT_NAMES)

# Joints of each chain in DH order, root to tip: the root joint's abduction comes before its flexion.
CHAIN_JOINTS: dict[str, tuple[str, str, str, str]] = {
    "thumb": ("thumb_tmc_abd", "thumb_tmc_flex", "thumb_mcp_flex", "thumb_ip_flex"),
    **{f: (f"{f}_mcp_abd", f"{f}_mcp_flex", f"{f}_pip_flex", f"{f}_dip_flex") for f in FINGERS},
}

# DH frame of a flexion joint (x along the bone, z = flexion axis = radial, y palmar) to the segment
# convention (x along the bone, y radial, z dorsal): a quarter turn about x.
_DH_TO_SEGMENT = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


@dataclass(frozen=True)
class DHRow:
    """One joint of a chain: standard DH parameters (metres, radians) and the joint angle driving it."""

    joint: str
    a_m: float
    alpha_rad: float
    d_m: float = 0.0
    theta_offset_rad: float = 0.0


@dataclass(frozen=True)
class DigitChain:
    """A digit's DH chain: fixed base ``(4, 4)`` palm -> joint-1 frame, then four rows, root to tip."""

    digit: str
    base: np.ndarray
    rows: tuple[DHRow, ...]
    segments: tuple[str, ...]


def _rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _homogeneous(r: np.ndarray, p) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = p
    return t


def digit_chain(hand: Hand, digit: str) -> DigitChain:
    """The DH chain of one digit of ``hand`` (``'thumb'``, ``'index'``, ... ``'little'``).

    The base frame's z axis is the abduction axis, oriented so that a positive angle moves the digit away
    from the middle finger (radially for thumb, index and middle; ulnarly for ring and little). Row 1's
    twist then turns z onto the radial flexion axis, so every flexion is a positive rotation that takes the
    bone towards the palm.

    The chain is the right hand's whatever ``hand.side`` says: the canonical model, in which the solvers
    work (a left glove's orientations are mirrored into it by the pipeline, ``docs/hands.md``).
    """
    lengths = hand.segment_lengths_m[digit]
    if digit == "thumb":
        splay, tilt, pronation = hand.thumb_rest_rad
        # Thumb metacarpal at rest: splayed radially, tilted palmarly, and rolled so that its pad faces the
        # fingers (its nail, the segment z axis, faces radially and dorsally).
        r0 = _rot_z(splay) @ _rot_y(tilt) @ _rot_x(-pronation)
        base = _homogeneous(r0, hand.mcp_position_m["thumb"])
        names = CHAIN_JOINTS["thumb"]
        links = (0.0,) + tuple(lengths)  # metacarpal, proximal, distal
        radial_side = 1.0
    else:
        radial_side = 1.0 if digit in ("index", "middle") else -1.0
        # z0 = +-z_palm; x0 = the finger's rest direction. With z0 = -z_palm the frame's y0 is ulnar.
        r0 = _rot_z(hand.mcp_splay_rad[digit]) @ (np.eye(3) if radial_side > 0 else _rot_x(np.pi))
        base = _homogeneous(r0, hand.mcp_position_m[digit])
        names = CHAIN_JOINTS[digit]
        links = (0.0,) + tuple(lengths[1:])  # the metacarpal is part of the rigid palm
    # alpha of row 1 turns z from the abduction axis onto the radial flexion axis (+y0 when z0 is dorsal,
    # -y0 when z0 is palmar).
    alpha1 = -np.pi / 2 if radial_side > 0 else np.pi / 2
    rows = (DHRow(names[0], links[0], alpha1),) + tuple(DHRow(n, a, 0.0) for n, a in zip(names[1:], links[1:]))
    return DigitChain(digit=digit, base=base, rows=rows, segments=DIGIT_SEGMENTS[digit])


def _chains(hand: Hand) -> tuple[DigitChain, ...]:
    return tuple(digit_chain(hand, d) for d in DIGITS)


def _dh_transforms(row: DHRow, theta: np.ndarray) -> np.ndarray:
    """``(N, 4, 4)`` transforms of one DH row for joint angles ``theta`` (N,)."""
    th = theta + row.theta_offset_rad
    ct, st = np.cos(th), np.sin(th)
    ca, sa = np.cos(row.alpha_rad), np.sin(row.alpha_rad)
    t = np.zeros(theta.shape + (4, 4))
    t[..., 0, 0] = ct
    t[..., 0, 1] = -st * ca
    t[..., 0, 2] = st * sa
    t[..., 0, 3] = row.a_m * ct
    t[..., 1, 0] = st
    t[..., 1, 1] = ct * ca
    t[..., 1, 2] = -ct * sa
    t[..., 1, 3] = row.a_m * st
    t[..., 2, 1] = sa
    t[..., 2, 2] = ca
    t[..., 2, 3] = row.d_m
    t[..., 3, 3] = 1.0
    return t


@dataclass(frozen=True)
class HandPose:
    """Forward kinematics of N postures, all in the palm frame.

    Attributes
    ----------
    segment_rotation : (N, 16, 3, 3)
        Rotation palm <- segment, for :data:`SEGMENT_NAMES` (the palm's own is the identity).
    segment_origin_m : (N, 16, 3)
        Proximal joint centre of each segment (the palm's origin is the wrist).
    fingertip_m : (N, 5, 3)
        Tip of each digit, :data:`FINGERTIPS` order.
    joint_axis : (N, 20, 3)
        Unit rotation axis of each joint in :data:`JOINT_NAMES` order.
    joint_origin_m : (N, 20, 3)
        A point on each joint's axis (its joint centre).
    """

    segment_rotation: np.ndarray
    segment_origin_m: np.ndarray
    fingertip_m: np.ndarray
    joint_axis: np.ndarray
    joint_origin_m: np.ndarray


def _as_postures(angles_rad) -> tuple[np.ndarray, bool]:
    a = np.asarray(angles_rad, dtype=float)
    single = a.ndim == 1
    a = np.atleast_2d(a)
    if a.ndim != 2 or a.shape[1] != N_JOINTS:
        raise ValueError(f"joint angles must be (20,) or (N, 20) radians, got shape {np.shape(angles_rad)}")
    if not np.all(np.isfinite(a)):
        raise ValueError("joint angles contain NaN or infinity")
    return a, single


def forward(hand: Hand, angles_rad) -> HandPose:
    """Poses of every segment, fingertip and joint axis for postures ``angles_rad`` (20,) or (N, 20).

    The pose is that of ``hand.side`` in its own palm frame: a left hand's is the mirror image of the right
    hand's (module docstring). A single posture gives arrays with a leading axis of length 1.
    """
    pose = _forward_right(hand, angles_rad)
    if hand.side == "left":
        return mirror_pose(pose)
    return pose


def mirror_pose(pose: HandPose) -> HandPose:
    """The other hand's pose for the same joint angles: points ``F p``, frames ``F R F``, axes ``-F a``."""
    return HandPose(
        mirror_rotations(pose.segment_rotation), mirror_points(pose.segment_origin_m), mirror_points(pose.fingertip_m),
        mirror_axial(pose.joint_axis), mirror_points(pose.joint_origin_m),
    )  # fmt: skip


def _forward_right(hand: Hand, angles_rad) -> HandPose:
    """:func:`forward` of the right hand of this size (the DH chains as written)."""
    a, _ = _as_postures(angles_rad)
    n = a.shape[0]
    rot = np.empty((n, N_SEGMENTS, 3, 3))
    origin = np.empty((n, N_SEGMENTS, 3))
    rot[:, 0] = np.eye(3)
    origin[:, 0] = 0.0
    tips = np.empty((n, len(FINGERTIPS), 3))
    axes = np.empty((n, N_JOINTS, 3))
    joint_origin = np.empty((n, N_JOINTS, 3))
    for k, chain in enumerate(_chains(hand)):
        t = np.broadcast_to(chain.base, (n, 4, 4))
        frames = [t]
        for row in chain.rows:
            j = JOINT_INDEX[row.joint]
            axes[:, j] = t[:, :3, 2]
            joint_origin[:, j] = t[:, :3, 3]
            t = t @ _dh_transforms(row, a[:, j])
            frames.append(t)
        # frames[i] is the DH frame after row i; the segment after flexion row i (i = 2, 3, 4) has that
        # frame's orientation and starts where the previous frame sits.
        for s_i, seg in enumerate(chain.segments):
            f = frames[s_i + 2]
            s = SEGMENT_INDEX[seg]
            rot[:, s] = f[:, :3, :3] @ _DH_TO_SEGMENT
            origin[:, s] = frames[s_i + 1][:, :3, 3]
        tips[:, k] = frames[-1][:, :3, 3]
    return HandPose(rot, origin, tips, axes, joint_origin)


@lru_cache(maxsize=1)
def _dependency_masks() -> tuple[np.ndarray, np.ndarray]:
    """Which joints move which segment (16, 20) and which fingertip (5, 20)."""
    seg = np.zeros((N_SEGMENTS, N_JOINTS), dtype=bool)
    tip = np.zeros((len(FINGERTIPS), N_JOINTS), dtype=bool)
    for k, digit in enumerate(DIGITS):
        names = CHAIN_JOINTS[digit]
        for s_i, s_name in enumerate(DIGIT_SEGMENTS[digit]):
            for name in names[: s_i + 2]:
                seg[SEGMENT_INDEX[s_name], JOINT_INDEX[name]] = True
        for name in names:
            tip[k, JOINT_INDEX[name]] = True
    return seg, tip


@dataclass(frozen=True)
class HandJacobians:
    """Geometric Jacobians with respect to the 20 joint angles, in the palm frame.

    Attributes
    ----------
    segment_angular : (N, 16, 3, 20)
        Angular velocity of each segment (rad/s) per joint rate (rad/s): ``omega = J @ theta_dot``.
    fingertip_linear : (N, 5, 3, 20)
        Fingertip velocity (m/s) per joint rate (rad/s).
    """

    segment_angular: np.ndarray
    fingertip_linear: np.ndarray


def jacobians(hand: Hand, angles_rad, pose: HandPose | None = None) -> HandJacobians:
    """Jacobians of segment orientations and fingertip positions at postures (20,) or (N, 20).

    Column j of a segment's angular Jacobian is joint j's axis when j lies on the chain before that
    segment; of a fingertip's linear Jacobian, ``axis_j x (tip - joint_origin_j)``. For a left hand both
    come from its mirrored pose: angular columns ``-F a``, linear ``(-F a) x (F l) = F (a x l)``.
    """
    if pose is None:
        pose = forward(hand, angles_rad)
    seg_mask, tip_mask = _dependency_masks()
    axes = pose.joint_axis  # (N, 20, 3)
    j_ang = np.where(seg_mask[None, :, None, :], np.swapaxes(axes, 1, 2)[:, None, :, :], 0.0)
    lever = pose.fingertip_m[:, :, None, :] - pose.joint_origin_m[:, None, :, :]  # (N, 5, 20, 3)
    lin = np.cross(axes[:, None, :, :], lever)  # (N, 5, 20, 3)
    j_lin = np.where(tip_mask[None, :, None, :], np.swapaxes(lin, 2, 3), 0.0)
    return HandJacobians(j_ang, j_lin)


def sensor_offset_m(hand: Hand, segment: str) -> np.ndarray:
    """Where an IMU sits on ``segment``, in that segment's frame: mid-bone on the dorsal skin (metres, (3,)).

    On the palm: over the middle metacarpal's midpoint, on the back of the hand (the palm is about twice as
    thick as a finger).
    """
    if segment == "palm":
        return np.array([0.5 * hand.segment_lengths_m["middle"][0], 0.0, 2.0 * hand.segment_thickness_m])
    digit = segment.split("_", 1)[0]
    bone = DIGIT_SEGMENTS[digit].index(segment)
    # Thumb lengths list its three bones; finger lengths start with the (rigid) metacarpal.
    length = hand.segment_lengths_m[digit][bone if digit == "thumb" else bone + 1]
    return np.array([0.5 * length, 0.0, hand.segment_thickness_m])
