"""Sensor-to-segment alignment: how each IMU sits on its segment, learnt at the start of a session.

Every session starts with the hand still in the reference pose: flat on the table, fingers in natural
extension, which the hand model describes as all joint angles zero. There, the orientation of every segment
relative to the palm is known from the model, so each IMU's mounting rotation (segment <- sensor) follows
from its measured orientation:

    R_earth<-segment(ref) = Rz(psi) · R_palm<-segment(0)        (the palm lies flat, heading psi unknown)
    M_segment<-sensor     = R_palm<-segment(0)ᵀ · Rz(-psi) · R_earth<-sensor(ref)

The palm IMU's own tilt on the hand follows from gravity, but its yaw on the back of the hand is
indistinguishable from the hand's heading; :func:`reference_alignment` takes it as zero, and
:func:`refine_palm_yaw` measures it from a flex-and-extend movement, whose rotation axes (the fingers'
flexion axes) lie along the palm's y axis in the model.

Orientations are wxyz quaternions earth (ENU) <- sensor; rotations are 3x3 matrices.

Both hands: alignment works in the canonical (right-hand) model. A left glove's orientations are first
mirrored into it (``glove.hand_model.handedness.mirror_quaternions``; the pipeline does this) and aligned with the
right hand of the same size; a left ``Hand`` is refused here rather than aligned with the wrong geometry.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from glove import quaternion as quat
from glove.hand_model.hand import Hand
from glove.hand_model.joints import FINGERS, N_JOINTS, SEGMENT_INDEX, segment_display_name
from glove.hand_model.kinematics import forward

# Quality limits of the reference pose (model choices, loose enough for real hands, tight enough to catch
# a hand that moved or was not laid flat).
MAX_REFERENCE_SPREAD_DEG = 2.0  # orientation wander of any IMU while the pose is held
MAX_PALM_TILT_DEG = 20.0  # the palm's normal away from vertical: the hand is not on the table
MAX_SEGMENT_TILT_DEG = 20.0  # an IMU normal away from its segment normal: a bent finger or a sensor askew
MIN_REFERENCE_S = 1.0


@dataclass(frozen=True)
class AlignmentQuality:
    """What the reference pose looked like, with a plain verdict the GUI can show.

    Attributes
    ----------
    spread_deg : (S,) largest angle of any IMU from its mean orientation during the window.
    palm_tilt_deg : the palm IMU's z axis from vertical.
    segment_tilt_deg : (S,) each IMU's z axis from its segment's z axis at the flat pose (0 for the palm).
    duration_s : length of the window used.
    problems : plain-language reasons to repeat the pose; empty when it is good.
    """

    spread_deg: np.ndarray
    palm_tilt_deg: float
    segment_tilt_deg: np.ndarray
    duration_s: float
    problems: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.problems


@dataclass(frozen=True)
class Alignment:
    """Mounting of every IMU on its segment.

    Attributes
    ----------
    sensor_segments : the segment of each IMU, wire order.
    mounting_wxyz : (S, 4) rotation segment <- sensor.
    quality : how good the reference pose was.
    palm_yaw_correction_rad : the palm IMU's yaw found by :func:`refine_palm_yaw` (0 before refinement).
    """

    sensor_segments: tuple[str, ...]
    mounting_wxyz: np.ndarray
    quality: AlignmentQuality
    palm_yaw_correction_rad: float = 0.0
    notes: tuple[str, ...] = field(default=())

    def segment_quats(self, sensor_wxyz: np.ndarray) -> np.ndarray:
        """Segment orientations (..., S, 4) earth <- segment from sensor orientations (..., S, 4)."""
        kernels = _kernels()
        q = np.asarray(sensor_wxyz, dtype=float)
        if kernels is not None and q.ndim == 3:
            return kernels.segment_quats(np.ascontiguousarray(q), np.ascontiguousarray(self.mounting_wxyz))
        return quat.multiply(q, quat.conjugate(self.mounting_wxyz))

    def relative_to_palm(self, sensor_wxyz: np.ndarray) -> np.ndarray:
        """Rotations (..., S, 3, 3) palm <- segment of each IMU's segment (the palm's own is the identity)."""
        kernels = _kernels()
        q = np.asarray(sensor_wxyz, dtype=float)
        palm = self.sensor_segments.index("palm")
        if kernels is not None and q.ndim == 3:
            return kernels.relative_to_palm(np.ascontiguousarray(q), np.ascontiguousarray(self.mounting_wxyz), palm)
        return relative_to_palm_numpy(self.mounting_wxyz, palm, q)


def relative_to_palm_numpy(mounting_wxyz: np.ndarray, palm: int, sensor_wxyz: np.ndarray) -> np.ndarray:
    """:meth:`Alignment.relative_to_palm` in numpy (the reference of the compiled one, and its fallback)."""
    seg = quat.multiply(sensor_wxyz, quat.conjugate(mounting_wxyz))
    return quat.to_matrix(quat.multiply(quat.conjugate(seg[..., palm, :])[..., None, :], seg))


def _kernels():
    """The compiled alignment (:mod:`glove.pipeline.kernels_numba`), or None without numba (the numpy path then
    gives the same numbers)."""
    global _KERNELS
    if _KERNELS is False:
        try:
            from glove.pipeline import kernels_numba
        except (ImportError, RuntimeError):  # no numba, or it cannot cache (e.g. a frozen app without sources)
            kernels_numba = None
        _KERNELS = kernels_numba
    return _KERNELS


_KERNELS = False  # not looked for yet


def load_compiled_code() -> None:
    """Load the compiled alignment from numba's cache now (a fraction of a second, once per process), not on the
    first frame after the reference pose, when seconds of held-back frames wait behind it."""
    kernels = _kernels()
    if kernels is not None:
        q = np.array([[[1.0, 0.0, 0.0, 0.0]]])
        kernels.relative_to_palm(q, q[0], 0)
        kernels.segment_quats(q, q[0])


def mean_quaternion(q: np.ndarray) -> np.ndarray:
    """Average orientation of quaternions (N, ..., 4) over the first axis (Markley et al. 2007, eigenvector)."""
    q = np.asarray(q, dtype=float)
    m = np.einsum("n...i,n...j->...ij", q, q)
    _, vecs = np.linalg.eigh(m)
    return quat.positive_w(vecs[..., :, -1])


def _canonical(hand: Hand) -> Hand:
    if hand.side != "right":
        raise ValueError("alignment works in the canonical right-hand model: mirror a left glove's orientations "
                         "(glove.hand_model.handedness.mirror_quaternions) and align with hand.with_side('right')")
    return hand


def _yaw_of_x_axis(q: np.ndarray) -> np.ndarray:
    x = quat.rotate(q, np.array([1.0, 0.0, 0.0]))
    return np.arctan2(x[..., 1], x[..., 0])


def _z_angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=-1), -1.0, 1.0)))


def reference_alignment(
    sensor_wxyz: np.ndarray, sensor_segments, hand: Hand, window: slice, rate_hz: float
) -> Alignment:
    """Mountings from a window of the reference pose.

    Parameters
    ----------
    sensor_wxyz : (N, S, 4) orientations earth <- sensor, from the orientation filter.
    sensor_segments : the segment of each IMU; one must be the palm.
    hand : the hand model (the segments' orientations at the reference pose).
    window : the frames of the still reference pose.
    rate_hz : sample rate, for the duration check.
    """
    segs = tuple(sensor_segments)
    hand = _canonical(hand)
    q = np.asarray(sensor_wxyz, dtype=float)[window]
    if q.ndim != 3 or q.shape[1] != len(segs) or q.shape[2] != 4:
        raise ValueError(f"sensor orientations must be (N, {len(segs)}, 4), got {q.shape}")
    if q.shape[0] < 2:
        raise ValueError("the reference window holds fewer than two frames")
    mean = mean_quaternion(q)  # (S, 4)
    p = segs.index("palm")
    psi = float(_yaw_of_x_axis(mean[p]))
    heading_inv = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), -psi)
    rest = forward(hand, np.zeros(N_JOINTS)).segment_rotation[0]  # (16, 3, 3) palm <- segment at zero
    rest_q = quat.from_matrix(rest[[SEGMENT_INDEX[s] for s in segs]])  # (S, 4)
    mounting = quat.multiply(quat.conjugate(rest_q), quat.multiply(heading_inv, mean))
    mounting = quat.positive_w(quat.normalize(mounting))

    spread = np.degrees(quat.angle_between(q, mean[None])).max(axis=0)
    up = np.array([0.0, 0.0, 1.0])
    palm_tilt = float(_z_angle_deg(quat.rotate(mean[p], up), up))
    # How far each IMU's normal sits from its segment's, with the segment in the model's flat pose: a bent
    # finger, or a sensor sitting askew on the glove, shows here.
    seg_tilt = _z_angle_deg(quat.rotate(mounting, up), up)
    seg_tilt[p] = 0.0
    duration = q.shape[0] / rate_hz
    problems = []
    if duration < MIN_REFERENCE_S:
        problems.append(f"Hold the hand still for longer (held {duration:.1f} s, need {MIN_REFERENCE_S:.0f} s).")
    moving = [segs[i] for i in np.flatnonzero(spread > MAX_REFERENCE_SPREAD_DEG)]
    if moving:
        problems.append("The hand moved during the reference pose (" + "; ".join(map(segment_display_name, moving))
                        + "): keep it still.")
    if palm_tilt > MAX_PALM_TILT_DEG:
        problems.append(f"Lay the hand flat on the table: the back of the hand is tilted {palm_tilt:.0f} degrees.")
    bent = [segs[i] for i in np.flatnonzero(seg_tilt > MAX_SEGMENT_TILT_DEG)]
    if bent:
        problems.append("Straighten the fingers and lay them flat: " + "; ".join(map(segment_display_name, bent))
                        + " not flat.")
    quality = AlignmentQuality(spread, palm_tilt, seg_tilt, duration, tuple(problems))
    return Alignment(segs, mounting, quality)


def refine_palm_yaw(
    alignment: Alignment, sensor_wxyz: np.ndarray, hand: Hand, min_flexion_deg: float = 20.0
) -> Alignment:
    """Find the palm IMU's yaw on the hand from finger flexion and correct every mounting for it.

    In the model each finger flexes about the palm's y axis turned by its splay (and abduction, small on
    average). The axis of the rotation between a finger segment's reference orientation and a flexed one,
    expressed in the palm frame as currently aligned, shows the yaw error of that frame. The median over
    fingers and frames with at least ``min_flexion_deg`` of flexion is the correction; without such frames
    the alignment is returned unchanged with a note.

    Parameters
    ----------
    sensor_wxyz : (N, S, 4) orientations earth <- sensor over a stretch with finger flexion.
    """
    segs = alignment.sensor_segments
    hand = _canonical(hand)
    rel = alignment.relative_to_palm(np.asarray(sensor_wxyz, dtype=float))  # (N, S, 3, 3)
    estimates = []
    splay = hand.mcp_splay_rad
    for i, seg in enumerate(segs):
        finger = seg.split("_", 1)[0]
        if finger not in FINGERS:
            continue
        rest = np.array([[np.cos(splay[finger]), -np.sin(splay[finger]), 0.0],
                         [np.sin(splay[finger]), np.cos(splay[finger]), 0.0], [0.0, 0.0, 1.0]])
        step = rel[:, i] @ rest.T  # rotation from the reference orientation, palm frame
        rv = quat.to_rotation_vector(quat.from_matrix(step))
        angle = np.linalg.norm(rv, axis=-1)
        use = angle > np.radians(min_flexion_deg)
        if not np.any(use):
            continue
        axis = rv[use] / angle[use, None]
        # Flexion turns about +y (rotated by the splay); measure the axis's heading in the xy-plane.
        heading = np.arctan2(-axis[:, 0], axis[:, 1]) - splay[finger]
        # The axis's sign says flexion (+y) or extension past the reference (-y), not the yaw: folded to within
        # a quarter turn, so frames of a finger straighter than at the reference pose cannot turn the palm
        # half round (every flexion then read as extension; CyberGlove s3's harness trials did).
        estimates.append((heading + np.pi / 2) % np.pi - np.pi / 2)
    if not estimates:
        return Alignment(segs, alignment.mounting_wxyz, alignment.quality, alignment.palm_yaw_correction_rad,
                         alignment.notes + ("no finger flexion found: palm yaw not refined",))
    # Each estimate is the axis heading minus its model heading: minus the palm IMU's unseen yaw delta.
    delta = -float(np.median(np.concatenate(estimates)))
    # With the palm frame turned by delta, every mounting found at the reference pose is off by
    # R0ᵀ Rz(-delta) R0 (R0: the segment's rest orientation in the palm); undo that on the left.
    rest = forward(hand, np.zeros(N_JOINTS)).segment_rotation[0][[SEGMENT_INDEX[s] for s in segs]]
    turn = quat.to_matrix(quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), delta))
    fix = quat.from_matrix(np.swapaxes(rest, -1, -2) @ turn @ rest)
    mounting = quat.positive_w(quat.multiply(fix, alignment.mounting_wxyz))
    return Alignment(segs, mounting, alignment.quality, alignment.palm_yaw_correction_rad + delta, alignment.notes)
