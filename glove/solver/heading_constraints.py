"""Relative headings from kinematic constraints: joint angles that need no magnetometer (issue 16, part 2).

With a disturbed magnetometer, or none (6-axis), each IMU's orientation is right up to an unknown rotation
about the vertical (its heading), and the headings of neighbouring IMUs drift apart. The joints between them
constrain that difference (Laidig et al. 2017 for hinge joints, 2019 for 2-DoF joints):

- **hinge** (finger PIP, thumb MCP and IP): the joint axis ``j`` is fixed in both segments, so in the earth
  frame ``R_p j = Rz(delta) R_c j``, ``delta`` the child's heading error relative to its parent. With
  ``a = R_p j`` and ``b = R_c j`` and their horizontal parts as complex numbers ``a_h = a_x + i a_y``,
  ``|a - Rz(delta) b|^2 = const - 2 Re(a_h conj(b_h) e^{-i delta})``, so over a window the offset is
  ``delta = arg sum(a_h conj(b_h))`` (an atan2). Each frame weighs by ``|a_h| |b_h|``: nothing is learnt while the
  axis is vertical, where ``delta`` does not show.
- **2-DoF** (finger MCP, thumb TMC: abduction about an axis fixed in the parent, then flexion about an axis
  fixed in the child, the two always perpendicular): ``(R_p j1) . Rz(delta) (R_c j2) = 0``, one scalar
  equation per frame, ``P cos delta + Q sin delta + a_z b_z = 0`` with ``P + i Q = a_h conj(b_h)``; least
  squares over a window is a quadratic form ``u^T M u`` in ``u = (cos delta, sin delta, 1)``, minimised by a
  grid and Newton steps. It sees ``delta`` only when the parent's axis (the palm's normal) is tilted.

Both sums are exponentially weighted averages over the past (time constant ``window_s``), so ``delta`` follows
the slow drift of a gyroscope bias or a change of field, causally: the sums run through
:func:`scipy.signal.lfilter` with its state carried from one chunk to the next, so frames fed in chunks of any
size give the same numbers to rounding. A prior ``prior_weight`` pulls ``delta`` towards 0 (the headings of the
reference pose, where the alignment made them agree) where the motion does not show it: it counts as that
many fully observing frames' worth of the average.

Corrections compose along each digit from the palm: a child's heading correction is its parent's plus the
pair's ``delta`` (rotations about the vertical commute). Everything is in the canonical (right-hand) model:
mirroring a left hand's orientations (``docs/hands.md``) keeps the vertical, so the same maths applies.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

from glove.hand_model.hand import Hand
from glove.solver.geometry import digit_geometry

HINGE, TWO_DOF = "hinge", "2dof"
_GRID = np.linspace(-np.pi, np.pi, 72, endpoint=False)  # 5 deg: finer than the spacing of the cost's minima


@dataclass(frozen=True)
class HeadingConstraintSettings:
    """Settings of :class:`HeadingConstraints`.

    The defaults were chosen with ``bench disturbance`` on CyberGlove subjects s1-s3 (clean, phone at 10 cm,
    steel table, uncalibrated; the mean joint RMSE over them), not on the subjects it scores (s4, s5):
    ``docs/simulator-disturbance.md``.

    Attributes
    ----------
    window_s : time constant (s) of the exponentially weighted averages of the constraint sums.
    prior_weight : pull of ``delta`` towards 0, in fully observing frames' worth of the average (>= 0).
    two_dof : also constrain the 2-DoF joints (MCP, TMC) to the palm; else the hinges only.
    two_dof_prior_weight : the same pull for the 2-DoF joints, on their cost ``u^T M u + w (1 - cos delta)``;
        ``M`` holds squared residuals of the perpendicularity, small where the palm is nearly level, so this
        weight is on another scale than the hinges'.
    thumb : also constrain the thumb's hinges (MCP, IP). Its axes are steep in the world on a hand resting on
        a table, where a small mismatch between the model's axis and the real one (the mounting found at the
        reference pose) becomes a large heading error: measured on simulated sessions, the thumb's hinge
        corrections helped over a steel table and hurt by tens of degrees with a phone beside a left thumb.
    observability_power : a hinge frame counts with weight ``(|a_h| |b_h|)^p``: with ``p > 1`` frames whose axis
        is nearly vertical count less than the least-squares ``p = 1``. There an inclination error of either
        IMU turns into a large heading error (about ``eps / |b_h|``) and, the axis being nearly the
        vertical, straight into the flexion.
    """

    window_s: float = 5.0
    prior_weight: float = 0.05
    observability_power: float = 1.0
    two_dof: bool = False
    two_dof_prior_weight: float = 0.01
    thumb: bool = False


@dataclass(frozen=True)
class Constraint:
    """One joint between two measured segments.

    Attributes
    ----------
    kind : ``'hinge'`` or ``'2dof'``.
    parent, child : IMU columns of the two segments (parent nearer the palm).
    axis_parent : (3,) unit axis fixed in the parent's frame (the hinge axis; for 2-DoF the abduction axis).
    axis_child : (3,) unit axis fixed in the child's frame (the hinge axis; for 2-DoF the flexion axis).
    name : the joint, for messages and status (``'index_pip'`` ...).
    """

    kind: str
    parent: int
    child: int
    axis_parent: np.ndarray
    axis_child: np.ndarray
    name: str


def joint_constraints(hand: Hand, sensor_segments, two_dof: bool = True, thumb: bool = True) -> list[Constraint]:
    """The constraints between measured neighbours of a layout, each parent before its children.

    The axes come from the hand model's digit geometry (:func:`glove.solver.geometry.digit_geometry`): a
    digit's flexion axes are ``D^T e_z`` in each of its segments' frames, its abduction axis ``B e_z`` in the
    palm's. ``thumb=False`` leaves out the thumb's hinges.
    """
    col = {s: i for i, s in enumerate(sensor_segments)}
    names = {"thumb": ("tmc", "mcp", "ip")}
    out = []
    if "palm" not in col:
        return out
    for d, g in digit_geometry(hand.with_side("right")).items():
        flex_axis = g.to_segment.T @ np.array([0.0, 0.0, 1.0])
        joint = names.get(d, ("mcp", "pip", "dip"))
        if two_dof and g.segments[0] in col:
            out.append(Constraint(TWO_DOF, col["palm"], col[g.segments[0]], g.base[:, 2].copy(), flex_axis,
                                  f"{d}_{joint[0]}"))
        for k in (1, 2):
            if (thumb or d != "thumb") and g.segments[k] in col and g.segments[k - 1] in col:
                out.append(Constraint(HINGE, col[g.segments[k - 1]], col[g.segments[k]], flex_axis, flex_axis,
                                      f"{d}_{joint[k]}"))
    return out


def _rz(delta: np.ndarray) -> np.ndarray:
    """Rotations (..., 3, 3) about the earth's vertical by ``delta`` (...) rad."""
    c, s = np.cos(delta), np.sin(delta)
    r = np.zeros(np.shape(delta) + (3, 3))
    r[..., 0, 0], r[..., 0, 1], r[..., 1, 0], r[..., 1, 1], r[..., 2, 2] = c, -s, s, c, 1.0
    return r


def minimise_two_dof(m: np.ndarray, prior: float, newton: int = 3) -> np.ndarray:
    """``argmin u^T M u + prior (1 - cos delta)``, ``u = (cos delta, sin delta, 1)``, for M (N, 3, 3); (N,) rad.

    The global minimum on a 5-degree grid, then Newton steps (kept only where the cost is convex there).
    """
    c, s = np.cos(_GRID), np.sin(_GRID)
    u = np.stack([c, s, np.ones_like(c)], axis=-1)  # (G, 3)
    cost = np.einsum("gi,nij,gj->ng", u, m, u) + prior * (1.0 - c)
    delta = _GRID[np.argmin(cost, axis=1)]
    m00, m11, m01, m02, m12 = m[:, 0, 0], m[:, 1, 1], m[:, 0, 1], m[:, 0, 2], m[:, 1, 2]
    for _ in range(newton):
        c, s = np.cos(delta), np.sin(delta)
        d1 = 2 * (m11 - m00) * c * s + 2 * m01 * (c * c - s * s) - 2 * m02 * s + 2 * m12 * c + prior * s
        d2 = 2 * (m11 - m00) * (c * c - s * s) - 8 * m01 * c * s - 2 * m02 * c - 2 * m12 * s + prior * c
        step = np.where(d2 > 1e-12, d1 / np.where(d2 > 1e-12, d2, 1.0), 0.0)
        delta = delta - np.clip(step, -np.radians(5.0), np.radians(5.0))
    return delta


class HeadingConstraints:
    """Causal estimator of each measured joint's relative heading offset, and the corrected orientations.

    Parameters
    ----------
    hand : the hand model (its joint axes); used in the canonical right-hand frame.
    sensor_segments : segment of each IMU, in the order of the orientations given to :meth:`correct`.
    rate_hz : frame rate (Hz), for the averages' time constant.
    settings : window, prior, which joints.

    Attributes
    ----------
    constraints : the joints used, parents first.
    offsets_rad : (C,) each constraint's latest ``delta`` (child relative to parent), rad.
    """

    def __init__(self, hand: Hand, sensor_segments, rate_hz: float,
                 settings: HeadingConstraintSettings = HeadingConstraintSettings()):
        if settings.window_s <= 0 or settings.prior_weight < 0 or settings.two_dof_prior_weight < 0:
            raise ValueError(f"window_s must be > 0 and prior_weight >= 0, got {settings}")
        self.settings = settings
        self.sensor_segments = tuple(sensor_segments)
        self.constraints = joint_constraints(hand, self.sensor_segments, settings.two_dof, settings.thumb)
        self._lam = float(np.exp(-1.0 / (settings.window_s * float(rate_hz))))
        self.reset()

    def reset(self) -> None:
        """Forget the averages (a new session)."""
        n = len(self.constraints)
        self._hinge_state = np.zeros(n, dtype=complex)  # lfilter state: lam * the last average
        self._moment_state = np.zeros((n, 6))
        self.offsets_rad = np.zeros(n)

    def _average(self, x: np.ndarray, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Exponentially weighted running average of ``x`` (n, ...) along axis 0 from ``state`` (...)."""
        lam = self._lam
        y, zf = lfilter([1.0 - lam], [1.0, -lam], x, axis=0, zi=state[None])
        return y, zf[0]

    def offsets(self, seg_rot_earth: np.ndarray) -> np.ndarray:
        """Each constraint's ``delta`` (n, C) rad for frames (n, S, 3, 3) earth <- segment; advances the state."""
        r = np.asarray(seg_rot_earth, dtype=float)
        n = r.shape[0]
        out = np.zeros((n, len(self.constraints)))
        if n == 0:
            return out
        for k, c in enumerate(self.constraints):
            a = r[:, c.parent] @ c.axis_parent
            b = r[:, c.child] @ c.axis_child
            z = (a[:, 0] + 1j * a[:, 1]) * (b[:, 0] - 1j * b[:, 1])
            if c.kind == HINGE:
                if self.settings.observability_power != 1.0:
                    z = z * np.abs(z) ** (self.settings.observability_power - 1.0)
                avg, self._hinge_state[k] = self._average(z, np.array(self._hinge_state[k]))
                out[:, k] = np.angle(avg + self.settings.prior_weight)
            else:
                w = np.stack([z.real, z.imag, a[:, 2] * b[:, 2]], axis=1)
                iu = np.triu_indices(3)
                moments = (w[:, :, None] * w[:, None, :])[:, iu[0], iu[1]]  # (n, 6) upper triangle
                avg, self._moment_state[k] = self._average(moments, self._moment_state[k])
                m = np.zeros((n, 3, 3))
                m[:, iu[0], iu[1]] = avg
                m[:, iu[1], iu[0]] = avg
                out[:, k] = minimise_two_dof(m, self.settings.two_dof_prior_weight)
        self.offsets_rad = out[-1].copy()
        return out

    def correct(self, palm_rot_earth: np.ndarray, seg_rot_palm: np.ndarray) -> np.ndarray:
        """Corrected palm <- segment rotations (n, S, 3, 3) from the palm's earth orientation (n, 3, 3) and the
        measured palm <- segment rotations (n, S, 3, 3); advances the state."""
        rel = np.asarray(seg_rot_palm, dtype=float)
        if not self.constraints or rel.shape[0] == 0:
            return rel
        palm = np.asarray(palm_rot_earth, dtype=float)
        world = palm[:, None] @ rel
        delta = self.offsets(world)
        total = np.zeros(rel.shape[:2])  # each segment's heading correction, rad
        for k, c in enumerate(self.constraints):
            # R_p j = Rz(delta) R_c j: turning the child by delta (on top of its parent's turn) restores it.
            total[:, c.child] = total[:, c.parent] + delta[:, k]
        corrected = _rz(total) @ world
        return np.swapaxes(palm, -1, -2)[:, None] @ corrected
