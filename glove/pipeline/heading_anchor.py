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
from glove.hand_model.hand import Hand
from glove.hand_model.joints import FINGERS, N_JOINTS, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.pipeline.alignment import Alignment
from glove.solver.geometry import digit_geometry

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


#: When at least this fraction of a glove's IMUs have no trusted field at the reference pose (disturbed there, or
#: a heading the joints do not allow), the others' fields are not trusted either: :func:`implausible_headings`.
#: Chosen on CyberGlove subjects s1-s3 (``docs/simulator-disturbance.md``): 0.25-0.5 gave the same figures.
MAJORITY_FRACTION = 0.5


def implausible_headings(mean_wxyz: np.ndarray, sensor_segments, hand: Hand, anchored: np.ndarray,
                         limit_rad: float, majority: float = MAJORITY_FRACTION) -> np.ndarray:
    """(S,) bool: the IMUs not ``anchored`` whose heading at the reference pose disagrees with the hand model.

    At the reference pose the joints hold every segment at a known heading relative to the palm, so the
    mounting twist an IMU's measured heading implies (:func:`mounting_twists`) is that of the glove's fabric, a
    few degrees, plus the palm IMU's own yaw, common to all. A twist further than ``limit_rad`` from the median
    of the finger IMUs taken as undisturbed (zero, the palm's, with fewer than three of them and an undisturbed
    palm) is a field the screen did not see bent (its norm and dip happen to
    match): such an IMU is to take its heading from the model too. Thumb IMUs count only against the palm (their
    rest pose is tilted, where a heading error is not a pure twist).

    When ``anchored`` and these make up at least ``majority`` of the IMUs, every IMU is returned with them: a
    hand lying on a steel table sits in a field bent by different amounts a few centimetres apart, and an IMU
    whose bent heading happens to pass both tests (by less than ``limit_rad``) then set a heading the others,
    on the model, do not share (a ring MCP abduction off by 14 deg). 1 or more: no such rule.
    """
    segs = tuple(sensor_segments)
    anchored = np.asarray(anchored, dtype=bool)
    p = segs.index("palm")
    tw = mounting_twists(mean_wxyz, segs, hand, np.zeros(len(segs)))
    free = [i for i in range(len(segs)) if i != p and not anchored[i]]
    if not free:
        return np.zeros(len(segs), dtype=bool)
    fingers = [i for i in free if segs[i].split("_", 1)[0] in FINGERS]
    # The palm IMU's own yaw on the hand (unknown until refined) turns every other twist alike: the fingers'
    # median is the centre whenever there are enough of them to have one.
    centre = float(np.median(tw[fingers])) if len(fingers) >= 3 or (anchored[p] and fingers) else 0.0
    out = np.zeros(len(segs), dtype=bool)
    out[free] = np.abs(_wrap(tw[free] - centre)) > limit_rad
    if np.mean(anchored | out) >= majority:
        out[free] = True
    return out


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


class TwistRefiner:
    """Measures, once per IMU, the mounting twist of the finger IMUs whose heading came from the model.

    :func:`anchor_offsets` assumed a mounting twist of zero. With a true twist ``phi`` the anchor turned the IMU
    by ``-phi`` about the earth's vertical, so its segment, seen from the palm, is ``R_u(-phi) R Rz(phi)`` instead
    of ``R``, ``u`` the vertical in the palm's frame (its z only while the hand lies flat: modelling it as the
    palm's z biases ``phi`` by a third on reach-and-grasp motion, where the palm tilts by 20 deg) and ``Rz(phi)``
    about the segment's own z. Its flexion axis then leaves the plane the finger's MCP allows: for a 2-DoF MCP
    (abduction about an axis ``b`` fixed in the palm, then flexions about an axis ``f`` fixed in the segments,
    Laidig et al. 2019) ``b . (R f) = 0`` in every pose, whatever the abduction. Each IMU keeps its frames
    flexed more than ``min_flexion_deg`` (where ``phi`` shows, as ``sin(flexion) sin(phi)``) until it has
    ``frames_needed``; then ``phi`` is the least-squares solution of ``b . (R_u(phi) R Rz(-phi) f) = 0`` over
    them (a grid of 0.1 deg within :data:`MAX_TWIST_DEG`), and
    the caller turns the IMU's mounting to ``Rz(phi) M`` (segment frame) and its heading by ``phi`` about the
    vertical from the next frame on, which leaves the reference pose as it was. A minimum at the grid's edge is
    not applied (the flexions did not show a twist a glove allows).

    Parameters
    ----------
    sensor_segments : the segment of each IMU.
    hand : the hand model (the digits' axes).
    which : (S,) bool, the IMUs to measure (palm and thumb IMUs are skipped).
    min_flexion_deg : a frame counts when its segment turned more than this from its rest pose.
    frames_needed : counting frames per IMU before its twist is taken.
    """

    def __init__(self, sensor_segments, hand: Hand, which: np.ndarray, min_flexion_deg: float = 25.0,
                 frames_needed: int = 150, stages: int = 1) -> None:
        segs = tuple(sensor_segments)
        geometry = digit_geometry(hand.with_side("right"))
        self.min_cos = float(np.cos(np.radians(min_flexion_deg)))
        #: the counting-frame totals at which an IMU's twist is (re-)estimated: ``frames_needed`` doubled each stage.
        self.checkpoints = tuple(int(frames_needed) * 2**j for j in range(max(1, int(stages))))
        self._axes = {}
        for i, seg in enumerate(segs):
            digit = seg.split("_", 1)[0]
            if which[i] and digit in FINGERS:
                g = geometry[digit]
                self._axes[i] = (g.base[:, 2].copy(), g.to_segment.T @ _Z)
        self._rest = _rest_matrices(segs, hand)
        # Per IMU: chunks (palm <- segment, vertical in the palm, the twist already applied to them).
        self._frames: dict[int, list[tuple[np.ndarray, np.ndarray, float]]] = {i: [] for i in self._axes}
        self._count = dict.fromkeys(self._axes, 0)
        self._stage = dict.fromkeys(self._axes, 0)
        #: (S,) rad, the twist applied so far to each IMU.
        self.twist_rad = np.zeros(len(segs))

    @property
    def pending(self) -> bool:
        return bool(self._frames)

    def feed(self, rel_rot: np.ndarray, up_palm: np.ndarray, active: np.ndarray) -> list[tuple[int, int, float]]:
        """Frames (n, S, 3, 3) palm <- segment, the earth's vertical (n, 3) in the palm's frame, ``active`` (n,)
        bool the frames that may count.

        Returns ``(imu, k, delta)`` for every IMU whose twist was (re-)estimated at frame ``k`` of this block:
        turn it by ``delta`` more from frame ``k + 1`` on (0 for an estimate rejected at the grid's edge).
        """
        out = []
        for i in list(self._frames):
            r = rel_rot[:, i]
            # cos of the angle turned from the rest pose: (trace(R0^T R) - 1) / 2.
            cos_turn = (np.einsum("ij,nij->n", self._rest[i], r) - 1.0) / 2.0
            idx = np.flatnonzero((cos_turn < self.min_cos) & active)
            start = 0
            while True:
                need = self.checkpoints[self._stage[i]] - self._count[i]
                take = idx[start : start + need]
                self._frames[i].append((r[take], up_palm[take], float(self.twist_rad[i])))
                self._count[i] += take.size
                if take.size < need:
                    break
                k = int(take[-1])
                phi = self._solve(i)
                delta = 0.0 if phi is None else phi - float(self.twist_rad[i])
                self.twist_rad[i] += delta
                out.append((i, k, delta))
                start += need
                self._stage[i] += 1
                if self._stage[i] == len(self.checkpoints):
                    del self._frames[i]
                    break
                # Frames after k are seen with the new twist applied (the caller turns them from k + 1 on), and
                # counted as the next block will count them, turned: else the frames counted would depend on
                # where the blocks happen to end.
                after = np.arange(k + 1, r.shape[0])
                if after.size:
                    r = r.copy()
                    r[after] = _retwist(r[after], up_palm[after], delta)
                    cos_turn[after] = (np.einsum("ij,nij->n", self._rest[i], r[after]) - 1.0) / 2.0
                    idx = np.concatenate((idx[:start], after[(cos_turn[after] < self.min_cos) & active[after]]))
        return out

    def _solve(self, i: int) -> float | None:
        """The least-squares twist over the frames kept, rad (None at the grid's edge)."""
        b, f = self._axes[i]
        grid = np.radians(np.arange(-MAX_TWIST_DEG, MAX_TWIST_DEG + 1e-9, 0.1))
        cost = np.zeros(grid.size)
        for r, up, applied in self._frames[i]:
            if r.shape[0] == 0:
                continue
            # The frames carry the twist already applied to them: what is left to find is phi - applied.
            res = grid - applied
            c, s = np.cos(res), np.sin(res)
            rz = np.zeros((grid.size, 3, 3))
            rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1], rz[:, 2, 2] = c, -s, s, c, 1.0
            fs = np.einsum("gji,j->gi", rz, f)  # Rz(-res) f = Rz(res)^T f
            # b^T R_u(res) = (R_u(-res) b)^T by Rodrigues, for every grid point and frame: (G, n, 3).
            u = up / np.linalg.norm(up, axis=-1, keepdims=True)
            ub = u @ b
            cross = np.cross(u, b)
            bp = (c[:, None, None] * b[None, None] - s[:, None, None] * cross[None]
                  + (1.0 - c)[:, None, None] * (ub[:, None] * u)[None])
            cost += np.sum(np.einsum("gnj,njk,gk->gn", bp, r, fs) ** 2, axis=1)
        k = int(np.argmin(cost))
        return None if k in (0, grid.size - 1) else float(grid[k])


def _retwist(r: np.ndarray, up: np.ndarray, delta: float) -> np.ndarray:
    """Frames (n, 3, 3) palm <- segment as they are once the IMU is turned by ``delta`` more:
    ``R_u(delta) R Rz(-delta)``."""
    u = up / np.linalg.norm(up, axis=-1, keepdims=True)
    left = quat.to_matrix(quat.from_axis_angle(u, np.full(u.shape[0], delta)))
    c, s = np.cos(delta), np.sin(delta)
    rz = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # Rz(-delta)
    return left @ r @ rz


def _rest_matrices(sensor_segments, hand: Hand) -> np.ndarray:
    rest = forward(hand.with_side("right"), np.zeros(N_JOINTS)).segment_rotation[0]
    return rest[[SEGMENT_INDEX[s] for s in sensor_segments]]


def with_twist(alignment: Alignment, imu: int, phi_rad: float) -> Alignment:
    """``alignment`` with IMU ``imu``'s mounting turned to ``Rz(phi) M`` about its segment's z."""
    m = alignment.mounting_wxyz.copy()
    m[imu] = quat.positive_w(quat.multiply(quat.from_axis_angle(_Z, phi_rad), m[imu]))
    return Alignment(alignment.sensor_segments, m, alignment.quality, alignment.palm_yaw_correction_rad,
                     alignment.notes)
