"""Headings at the reference pose for IMUs whose magnetometer cannot give them (issue 16, part 2).

The alignment (:mod:`glove.alignment`) learns each IMU's mounting from its measured orientation at the reference
pose, its heading included. An IMU whose field is disturbed there (a phone beside the little finger, a steel
table under the fingertips) or that has no usable magnetometer (no calibration) measures its heading wrong by
some ``delta``, and the mounting absorbs it; that is harmless while the finger lies still, but every flexion then
turns about an axis off by ``delta`` in the horizontal, which shows as abduction and twist (phone at 10 cm: 10 deg
on the little finger's MCP abduction).

For those IMUs the heading comes from the hand model instead: at the reference pose every segment's orientation
relative to the palm is known (all joint angles zero), and a glove holds its IMUs along their segments, so the
mounting's twist about the segment's normal is taken as its nominal value (zero) and the IMU's measured
orientation is turned about the earth's vertical by the ``epsilon`` that makes it so. After the reference pose
such an IMU runs on its gyroscope (and the joints' constraints, :mod:`glove.solver.heading_constraints`), so
``epsilon`` stays valid. What this costs is the mounting's own yaw on the segment (up to a few degrees on glove
fabric), which an undisturbed magnetometer would have measured.

When the palm's own field is disturbed, the palm is turned instead to agree with the undisturbed IMUs (the
median of their mounting twists, which are zero-mean about the truth), so that their headings, which do come from
the field, stay consistent with it.
"""

from __future__ import annotations

import numpy as np

from glove import quaternion as quat
from glove.alignment import Alignment
from glove.hand import Hand
from glove.joints import FINGERS, N_JOINTS, SEGMENT_INDEX
from glove.kinematics import forward

#: The largest mounting twist :func:`refine_model_twists` accepts, deg (the simulator's glove: up to 6 deg).
MAX_TWIST_DEG = 15.0
_GRID = np.radians(np.arange(-180.0, 180.0, 0.5))
_Z = np.array([0.0, 0.0, 1.0])


def _wrap(a: np.ndarray) -> np.ndarray:
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def _twist_z(q: np.ndarray) -> np.ndarray:
    """The twist (...) rad about z of rotations (..., 4) wxyz (swing-twist decomposition)."""
    return _wrap(2.0 * np.arctan2(q[..., 3], q[..., 0]))


def _yaw_of_x(q: np.ndarray) -> np.ndarray:
    x = quat.rotate(q, np.array([1.0, 0.0, 0.0]))
    return np.arctan2(x[..., 1], x[..., 0])


def _rest_quats(sensor_segments, hand: Hand) -> np.ndarray:
    """(S, 4) palm <- segment of each IMU's segment at zero joint angles (canonical model)."""
    rest = forward(hand.with_side("right"), np.zeros(N_JOINTS)).segment_rotation[0]
    return quat.from_matrix(rest[[SEGMENT_INDEX[s] for s in sensor_segments]])


def _twists(mean_wxyz: np.ndarray, rest_q: np.ndarray, psi: float, turn: np.ndarray) -> np.ndarray:
    """Twists (..., S) of the mountings ``rest^T Rz(turn - psi) mean`` for turns (..., S) rad."""
    rz = quat.from_axis_angle(_Z, np.asarray(turn, dtype=float) - psi)
    return _twist_z(quat.multiply(quat.conjugate(rest_q), quat.multiply(rz, mean_wxyz)))


def mounting_twists(mean_wxyz: np.ndarray, sensor_segments, hand: Hand, eps_rad: np.ndarray) -> np.ndarray:
    """(S,) twist rad about the segment normal of the mounting each IMU would get from the reference pose's
    mean orientations ``mean_wxyz`` (S, 4) turned about the vertical by ``eps_rad`` (S,) (as
    :func:`glove.alignment.reference_alignment` computes it; canonical right-hand model)."""
    segs = tuple(sensor_segments)
    p = segs.index("palm")
    eps = np.asarray(eps_rad, dtype=float)
    mean = np.asarray(mean_wxyz, dtype=float)
    psi = float(_yaw_of_x(quat.multiply(quat.from_axis_angle(_Z, eps[p]), mean[p])))
    return _twists(mean, _rest_quats(segs, hand), psi, eps)


def anchor_offsets(mean_wxyz: np.ndarray, sensor_segments, hand: Hand, anchored: np.ndarray) -> np.ndarray:
    """Turns (S,) rad about the earth's vertical for the IMUs ``anchored`` (S,) bool, 0 for the others.

    Parameters
    ----------
    mean_wxyz : (S, 4) mean orientation (earth <- sensor) of each IMU over the reference pose, canonical model.
    sensor_segments : the segment of each IMU; one is the palm.
    hand : the hand model.
    anchored : the IMUs whose heading is not to be trusted.

    Returns
    -------
    (S,) ``epsilon``: turning IMU ``i``'s orientations by ``Rz(epsilon_i)`` (premultiplied) makes its mounting's
    twist zero (anchored non-palm IMUs) or, for an anchored palm, the median twist of the undisturbed fingers'
    IMUs zero.
    """
    segs = tuple(sensor_segments)
    anchored = np.asarray(anchored, dtype=bool)
    mean = np.asarray(mean_wxyz, dtype=float)
    n = len(segs)
    p = segs.index("palm")
    rest_q = _rest_quats(segs, hand)
    eps = np.zeros(n)
    psi0 = float(_yaw_of_x(mean[p]))
    if anchored[p]:
        free = [i for i in range(n) if i != p and not anchored[i]]
        # The thumb's segments are tilted at rest, where a turn about the vertical is not a pure twist.
        fingers = [i for i in free if segs[i].split("_", 1)[0] in FINGERS] or free
        if fingers:
            # Turning the palm by e turns every other mounting's twist by about -e.
            eps[p] = float(np.median(_twists(mean, rest_q, psi0, eps)[fingers]))
    psi = psi0 + eps[p]
    for i in np.flatnonzero(anchored):
        if i == p:
            continue
        # One equation in one unknown: the grid's best point, then secant steps on the smooth twist(epsilon).
        tw = _twists(mean[i], rest_q[i], psi, _GRID)
        k = int(np.argmin(np.abs(tw)))
        x0, x1, f0 = _GRID[k], _GRID[k] + np.radians(0.25), float(tw[k])
        for _ in range(4):
            f1 = float(_twists(mean[i], rest_q[i], psi, np.array(x1)))
            if abs(f1 - f0) < 1e-12:
                break
            x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        eps[i] = float(_wrap(x1))
    return eps


def turn_about_vertical(q_wxyz: np.ndarray, eps_rad: np.ndarray) -> np.ndarray:
    """Orientations (..., S, 4) earth <- sensor turned by ``Rz(eps_rad)`` (S,) in the earth frame."""
    r = quat.from_axis_angle(_Z, np.asarray(eps_rad, dtype=float))  # (S, 4)
    return quat.normalize(quat.multiply(r, q_wxyz))


def refine_model_twists(alignment: Alignment, sensor_wxyz: np.ndarray, hand: Hand, which: np.ndarray,
                        min_flexion_deg: float = 25.0, min_frames: int = 20) -> tuple[Alignment, np.ndarray]:
    """Measure the mounting twist of the finger IMUs in ``which`` from their flexion axes, and correct for it.

    An IMU given its heading by :func:`anchor_offsets` assumed a mounting twist of zero; with a true twist
    ``phi`` every flexion of its segment shows, in the palm frame, about an axis turned by ``-phi`` from the
    model's (the palm's y axis turned by the finger's splay), which is what :func:`glove.alignment.refine_palm_yaw`
    reads for the palm. Here each IMU reads its own: ``phi`` is minus the median heading error of its rotation
    axis over the frames flexed more than ``min_flexion_deg``, and the IMU's mounting becomes ``Rz(phi) M``
    (segment frame) while its heading turns by ``phi`` about the vertical, which leaves the reference pose as it
    was and turns the flexions back onto the model's axes.

    Parameters
    ----------
    alignment : the alignment after the palm's yaw was refined.
    sensor_wxyz : (N, S, 4) orientations (canonical model, already turned by the anchor offsets) over a stretch
        with finger flexion.
    hand : the hand model.
    which : (S,) bool, the IMUs whose twist to measure (thumb and palm IMUs are skipped).
    min_flexion_deg, min_frames : a frame counts when the segment turned more than this from its rest pose;
        an IMU with fewer such frames is left as it was.

    Returns
    -------
    The new alignment and the (S,) turn rad to add to each IMU's anchor offset (0 where unchanged).
    """
    segs = alignment.sensor_segments
    hand = hand.with_side("right")
    rel = alignment.relative_to_palm(np.asarray(sensor_wxyz, dtype=float))
    splay = hand.mcp_splay_rad
    phi = np.zeros(len(segs))
    for i, seg in enumerate(segs):
        finger = seg.split("_", 1)[0]
        if not which[i] or finger not in FINGERS:
            continue
        c, s = np.cos(splay[finger]), np.sin(splay[finger])
        rest = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        rv = quat.to_rotation_vector(quat.from_matrix(rel[:, i] @ rest.T))
        angle = np.linalg.norm(rv, axis=-1)
        use = angle > np.radians(min_flexion_deg)
        if np.count_nonzero(use) < min_frames:
            continue
        axis = rv[use] / angle[use, None]
        err = _wrap(np.arctan2(-axis[:, 0], axis[:, 1]) - splay[finger])
        # Only flexions (not an extension's reversed axis) and only axes near the model's count; a twist beyond
        # what glove fabric allows means the flexion was not a hinge-like turn, and is left unmeasured.
        err = err[np.abs(err) < np.radians(45.0)]
        if err.size < min_frames:
            continue
        estimate = -float(np.median(err))
        if abs(estimate) <= np.radians(MAX_TWIST_DEG):
            phi[i] = estimate
    if not phi.any():
        return alignment, phi
    twist = quat.from_axis_angle(_Z, phi)  # (S, 4), about each segment's own z
    mounting = quat.positive_w(quat.multiply(twist, alignment.mounting_wxyz))
    return Alignment(segs, mounting, alignment.quality, alignment.palm_yaw_correction_rad, alignment.notes), phi
