"""The hand's rotation structure, digit by digit, for fast forward kinematics and per-joint decomposition.

Every digit of the model (:mod:`glove.hand_model.kinematics`) is
``palm <- segment_k = B · Rz(abd) · X · Rz(f_1 + ... + f_k) · D``:
a fixed base rotation ``B`` (the digit's rest direction), the root abduction about the base's z axis, a fixed
quarter-turn twist ``X = Rx(alpha_1)``, then flexions about parallel axes (so a segment sees only the *sum* of
the flexions up to it), and a fixed change ``D`` from the DH frame to the segment frame. One IMU on a digit
therefore observes two numbers: the abduction and a flexion sum. Lengths play no part in orientations.

:func:`digit_geometry` reads ``B``, ``X`` and ``D`` off :mod:`glove.hand_model.kinematics` so that the two never
disagree (a test holds :func:`segment_rotations` to :func:`glove.hand_model.kinematics.forward`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove import quaternion as quat
from glove.hand_model.hand import Hand
from glove.hand_model.joints import DIGIT_SEGMENTS, DIGITS, JOINT_INDEX, N_JOINTS, SEGMENT_INDEX
from glove.hand_model.kinematics import CHAIN_JOINTS, digit_chain, forward


@dataclass(frozen=True)
class DigitGeometry:
    """Fixed rotations of one digit and the columns of its joints.

    Attributes
    ----------
    digit : str
    base : (3, 3)
        ``B``, palm <- the digit's abduction frame at zero angles.
    twist : (3, 3)
        ``X = Rx(alpha_1)``, from the abduction axis onto the flexion axis.
    twist_sin : float
        ``sin(alpha_1)`` (+-1).
    to_segment : (3, 3)
        ``D``, DH frame -> segment frame.
    abd : int
        Column of the root abduction in JOINT_NAMES.
    flex : tuple of 3 int
        Columns of the three flexions, root to tip.
    segments : tuple of 3 str
        The digit's segments, root to tip.
    """

    digit: str
    base: np.ndarray
    twist: np.ndarray
    twist_sin: float
    to_segment: np.ndarray
    abd: int
    flex: tuple[int, int, int]
    segments: tuple[str, str, str]


def _rz(a: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations about z by ``a`` (...,) rad."""
    c, s = np.cos(a), np.sin(a)
    r = np.zeros(np.shape(a) + (3, 3))
    r[..., 0, 0] = c
    r[..., 0, 1] = -s
    r[..., 1, 0] = s
    r[..., 1, 1] = c
    r[..., 2, 2] = 1.0
    return r


def digit_geometry(hand: Hand) -> dict[str, DigitGeometry]:
    """The :class:`DigitGeometry` of every digit of ``hand``, in the canonical (right-hand) frame.

    The solvers work in that frame for either hand: the pipeline mirrors a left glove's orientations into
    it before alignment (``docs/hands.md``), and a left hand's joint angles are the same numbers.
    """
    zero = forward(hand.with_side("right"), np.zeros(N_JOINTS)).segment_rotation[0]
    out = {}
    for d in DIGITS:
        chain = digit_chain(hand, d)
        b = chain.base[:3, :3]
        alpha = chain.rows[0].alpha_rad
        c, s = np.cos(alpha), np.sin(alpha)
        x = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
        # At zero angles palm <- segment = B X D for every segment of the digit.
        dmat = x.T @ b.T @ zero[SEGMENT_INDEX[DIGIT_SEGMENTS[d][0]]]
        names = CHAIN_JOINTS[d]
        out[d] = DigitGeometry(
            digit=d, base=b, twist=x, twist_sin=float(np.sign(s)), to_segment=dmat,
            abd=JOINT_INDEX[names[0]], flex=tuple(JOINT_INDEX[n] for n in names[1:]), segments=DIGIT_SEGMENTS[d],
        )  # fmt: skip
    return out


def segment_position(segment: str) -> tuple[str, int]:
    """``(digit, k)``: the digit a segment belongs to and how many flexions it sees (1-3); palm -> ('palm', 0)."""
    if segment == "palm":
        return "palm", 0
    digit = segment.split("_", 1)[0]
    return digit, DIGIT_SEGMENTS[digit].index(segment) + 1


def segment_rotations(geometry: dict[str, DigitGeometry], theta: np.ndarray, segments) -> np.ndarray:
    """Palm <- segment rotations (N, S, 3, 3) of ``segments`` at postures ``theta`` (N, 20) rad."""
    theta = np.atleast_2d(theta)
    out = np.empty((theta.shape[0], len(segments), 3, 3))
    for i, seg in enumerate(segments):
        digit, k = segment_position(seg)
        if k == 0:
            out[:, i] = np.eye(3)
            continue
        g = geometry[digit]
        flex = theta[:, list(g.flex[:k])].sum(axis=1)
        out[:, i] = (g.base @ _rz(theta[:, g.abd])) @ (g.twist @ _rz(flex)) @ g.to_segment
    return out


def segment_jacobians(geometry: dict[str, DigitGeometry], theta: np.ndarray, segments) -> np.ndarray:
    """Angular Jacobians (N, S, 3, 20) in the palm frame of ``segments`` at postures ``theta`` (N, 20).

    ``omega_palm = J @ theta_dot``: the abduction turns a segment about ``B e_z``, each flexion up to it about
    ``B Rz(abd) X e_z``.
    """
    theta = np.atleast_2d(theta)
    n = theta.shape[0]
    out = np.zeros((n, len(segments), 3, N_JOINTS))
    # (kept simple: the solver uses segment_axes)
    for i, seg in enumerate(segments):
        digit, k = segment_position(seg)
        if k == 0:
            continue
        g = geometry[digit]
        out[:, i, :, g.abd] = g.base[:, 2]
        flex_axis = (g.base @ _rz(theta[:, g.abd])) @ g.twist[:, 2]
        for j in g.flex[:k]:
            out[:, i, :, j] = flex_axis
    return out


def segment_axes(geometry: dict[str, DigitGeometry], theta: np.ndarray, segments) -> tuple[np.ndarray, np.ndarray]:
    """Palm-frame rotation axes of the non-palm ``segments``: abduction axes (S, 3), flexion axes (N, S, 3).

    The compact form of :func:`segment_jacobians`: a segment's Jacobian column is its abduction axis for the
    digit's abduction and its flexion axis for each flexion up to it.
    """
    theta = np.atleast_2d(theta)
    abd = np.empty((len(segments), 3))
    flex = np.empty((theta.shape[0], len(segments), 3))
    for i, seg in enumerate(segments):
        g = geometry[segment_position(seg)[0]]
        abd[i] = g.base[:, 2]
        flex[:, i] = (g.base @ _rz(theta[:, g.abd])) @ g.twist[:, 2]
    return abd, flex


def abduction_and_flexion(g: DigitGeometry, rot: np.ndarray, refine: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """The two angles one segment's orientation shows: root abduction and the sum of flexions up to it.

    Parameters
    ----------
    g
        The segment's digit.
    rot : np.ndarray, shape (N, 3, 3)
        Palm <- segment rotations (possibly noisy).
    refine
        Alternating exact maximisations of ``trace(Q^T Rz(a) X Rz(b))`` after the closed-form start: with a
        noisy rotation, the pair closest to it (chordal distance) rather than one read off two matrix entries.

    Returns
    -------
    abd, flex : np.ndarray, shape (N,)
        Radians.
    """
    q = g.base.T @ np.asarray(rot, dtype=float) @ g.to_segment.T  # = Rz(a) X Rz(b)
    s = g.twist_sin
    # Q e_z = Rz(a) X e_z = (s sin a, -s cos a, 0); e_z^T Q = e_z^T X Rz(b) = (s sin b, s cos b, 0).
    a = np.arctan2(s * q[:, 0, 2], -s * q[:, 1, 2])
    b = np.arctan2(s * q[:, 2, 0], s * q[:, 2, 1])
    for _ in range(refine):
        # trace(Rz(t) N) is largest at t = atan2(N01 - N10, N00 + N11).
        na = (g.twist @ _rz(b)) @ np.swapaxes(q, -1, -2)
        a = np.arctan2(na[:, 0, 1] - na[:, 1, 0], na[:, 0, 0] + na[:, 1, 1])
        nb = np.swapaxes(q, -1, -2) @ (_rz(a) @ g.twist)
        b = np.arctan2(nb[:, 0, 1] - nb[:, 1, 0], nb[:, 0, 0] + nb[:, 1, 1])
    return a, b


def flexion_between(proximal: np.ndarray, distal: np.ndarray) -> np.ndarray:
    """Flexion (N,) rad of the joint between two neighbouring segments of a digit, from palm <- segment
    rotations (N, 3, 3) of each: the angle about the proximal segment's y axis (its flexion axis) of the
    one-parameter rotation closest to the relative orientation."""
    r = np.swapaxes(proximal, -1, -2) @ distal
    return np.arctan2(r[:, 0, 2] - r[:, 2, 0], r[:, 0, 0] + r[:, 2, 2])


def rotation_log(r: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3) rad of rotation matrices (..., 3, 3)."""
    return quat.to_rotation_vector(quat.from_matrix(r))
