"""Accelerometer offsets and scales of a glove without a calibration, estimated during the session itself.

A still accelerometer reads gravity, so after the right correction its quiet samples have norm g whatever
their orientation: ``|matrix @ (a - offset)| = g`` (the model of :mod:`glove.calibration.accelerometer`). A
session shows each IMU at several orientations (a finger's IMU turns as it flexes), and the quiet stretches of
those orientations fix the offset along the directions they span. The fit is MAP with the datasheet's
tolerances as the prior, so a direction the session has not shown (the axis a finger flexes about, along
which gravity never points) stays at the nominal 0 instead of fitting noise.

Streaming: samples are averaged in blocks of ``block_s`` (stream frames ``[k L, (k + 1) L)``); a block counts
when its samples scatter little and the IMU turned slowly (linear acceleration and sway then add little to its
norm). :meth:`AccSelfCalibration.update` refits from all the blocks completed so far; the pipeline calls it at
fixed stream positions, so a session fed frame by frame and the same session fed at once get the same
estimates at the same frames (the estimate applied to a frame only uses frames before it).

An IMU's estimate is used only once its quiet directions span :attr:`SelfAccSettings.min_angle_deg`: gravity
seen from a single orientation fixes only the offset along it, which a scale error of the same axis mimics.

The norm cannot see the offset along an axis gravity never points along (a finger's flexion axis, which stays
about horizontal as it flexes). That offset tilts the axis the filter believes the finger turns about, by
``e = offset / g`` about the segment's x, and so bends its abduction; the joints show it. A finger segment's
flexion axis ``f`` stays normal to the palm's abduction axis (the 2-DoF MCP, Laidig et al. 2019; the PIP's axis
is the proximal phalanx's), so ``(R f)_z = 0`` for its rotation ``R`` relative to the palm. Turned about the
segment's z by a mounting twist ``phi`` and tilted by ``e``, a flexion ``theta`` gives instead ``phi sin(theta) +
e (1 - cos(theta))`` (to first order): the pipeline feeds these residuals (:meth:`AccSelfCalibration.
feed_joint_residuals`), and at each refit ``axis_gain`` of the least-squares ``e`` is added to the offset along
the axis (:meth:`add_axis_offset`), a feedback that converges over a few refits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove import quaternion as quat
from glove.calibration.accelerometer import GRAVITY_M_S2


@dataclass(frozen=True)
class SelfAccSettings:
    """Choices of the in-session accelerometer fit (chosen on CyberGlove subjects s1-s3: see
    ``docs/simulator-disturbance.md``).

    Attributes
    ----------
    block_s : length of one averaged block, s.
    update_s : the estimate is refitted every this many seconds of the stream, s.
    max_block_sd_m_s2 : rms scatter of a block's samples about their mean above which it is not quiet, m/s^2.
    max_rate_rad_s : mean angular rate of a block above which it is not quiet, rad/s (well above the
        uncalibrated gyroscope bias, up to 0.09 rad/s).
    norm_sd_m_s2 : error of one quiet block's norm (noise, linear acceleration of a moving hand), m/s^2.
    prior_offset_sd_m_s2 : prior SD of each offset, m/s^2 (MPU9250 zero-g tolerance +-60/60/80 mg).
    prior_scale_sd : prior SD of each axis' scale error (sensitivity tolerance +-3 %); 0: offsets only.
    min_angle_deg : an IMU's estimate is used once two of its quiet blocks differ in direction by this much, deg.
    history_s : the fit uses the blocks of the last this many seconds (a long session's refits stay as cheap as
        a ten-minute one's, and an offset that drifts with temperature is followed), s.
    prior_cross_sd : prior SD of each symmetric cross-axis term (cross-axis sensitivity +-2 %); 0 (default): none.
        1 % scored 1.52 against 1.54 deg on s1-s3, within the noise, and leaves the offsets of one finger's planar
        sweep far less determined (``test_directions_in_one_plane_give_the_offset_in_that_plane_only`` fails).
    axis_gain : the fraction of the flexion-axis offset the joints show (:meth:`AccSelfCalibration.take_axis_tilts`)
        added at each refit; 0: none (the norm's estimate only).
    axis_ridge : the ridge of that least-squares fit (frames weigh ``sin^2`` of their flexion each).
    """

    block_s: float = 0.1
    update_s: float = 1.0
    max_block_sd_m_s2: float = 0.3
    max_rate_rad_s: float = 1.0
    norm_sd_m_s2: float = 0.1
    prior_offset_sd_m_s2: float = 0.4
    prior_scale_sd: float = 0.03
    min_angle_deg: float = 10.0
    history_s: float = 600.0
    prior_cross_sd: float = 0.0
    axis_gain: float = 0.75
    axis_ridge: float = 1.0


class AccSelfCalibration:
    """Running MAP fit of each of S accelerometers' offset (and per-axis scale) from a session's quiet blocks.

    Parameters
    ----------
    n_imus : S.
    rate_hz : the stream's sample rate, Hz.
    settings : the fit's choices.
    gravity_m_s2 : local gravity, m/s^2.
    """

    def __init__(self, n_imus: int, rate_hz: float, settings: SelfAccSettings = SelfAccSettings(),
                 gravity_m_s2: float = GRAVITY_M_S2) -> None:
        self.settings = settings
        self.gravity = float(gravity_m_s2)
        self.n_imus = int(n_imus)
        self.block_frames = max(1, int(round(settings.block_s * rate_hz)))
        self.update_frames = max(self.block_frames, int(round(settings.update_s * rate_hz)))
        self.max_blocks = max(2, int(round(settings.history_s * rate_hz / self.block_frames)))
        self._block: list[tuple[np.ndarray, np.ndarray]] = []  # the samples of the block in progress
        self._in_block = 0  # frames of the block in progress
        self._means: list[np.ndarray] = []  # (S, 3) mean of every completed block
        self._quiet: list[np.ndarray] = []  # (S,) bool, which IMUs were quiet in it
        #: (S, 3) offsets and (S, 3, 3) matrices now in use: ``corrected = matrix @ (raw - offset)``.
        self.offset_m_s2 = np.zeros((n_imus, 3))
        self.matrix = np.broadcast_to(np.eye(3), (n_imus, 3, 3)).copy()
        #: (S,) bool, the IMU's estimate is in use (its quiet blocks span ``min_angle_deg``).
        self.active = np.zeros(n_imus, dtype=bool)
        #: (S, 3) offsets along the flexion axes, from the joints (:meth:`add_axis_offset`), on top of the fit.
        self.axis_offset_m_s2 = np.zeros((n_imus, 3))
        self._residuals: list[tuple[np.ndarray, ...]] = []  # the MCP constraint's frames since the last refit

    def feed_joint_residuals(self, residual: np.ndarray, sin_flex: np.ndarray, one_minus_cos: np.ndarray) -> None:
        """Frames (n, S) of the 2-DoF MCP constraint's residual ``(R f)_z`` of each finger IMU's segment relative to
        the palm, with its flexion's ``sin`` and ``1 - cos`` (NaN: not used): a mounting twist shows as ``phi sin``,
        a tilt ``e`` about the segment's x (an offset ``g e`` along the flexion axis) as ``e (1 - cos)``."""
        # Kept, not summed: summed at the refit over all its frames at once, they give the same sums to the last
        # bit however the frames arrived (a rounding difference could tip a later decision, a twist's grid step).
        self._residuals.append(tuple(np.array(x, dtype=float) for x in (residual, sin_flex, one_minus_cos)))

    def take_axis_tilts(self) -> np.ndarray:
        """(S,) the tilt ``e`` (rad) of the joint residuals fed since the last call (0 without any), and start over."""
        if not self._residuals:
            return np.zeros(self.n_imus)
        residual, sin_flex, one_minus_cos = (np.concatenate(x) for x in zip(*self._residuals))
        self._residuals = []
        ok = np.isfinite(residual) & np.isfinite(sin_flex) & np.isfinite(one_minus_cos)
        a = np.stack([np.where(ok, sin_flex, 0.0), np.where(ok, one_minus_cos, 0.0)], axis=-1)  # (n, S, 2)
        m = np.einsum("nsi,nsj->sij", a, a) + self.settings.axis_ridge * np.eye(2)
        return np.linalg.solve(m, np.einsum("nsi,ns->si", a, np.where(ok, residual, 0.0))[..., None])[:, 1, 0]

    def add_axis_offset(self, offset_m_s2: np.ndarray) -> None:
        """Add (S, 3) offsets (along the flexion axes) to those in use from the next :meth:`update` on."""
        self.axis_offset_m_s2 += offset_m_s2

    # -- data ---------------------------------------------------------------------------------------------
    def feed(self, acc_m_s2: np.ndarray, gyr_rad_s: np.ndarray) -> None:
        """Add the next frames: raw accelerometer (n, S, 3) m/s^2 and gyroscope (n, S, 3) rad/s (NaN = missing)."""
        acc = np.asarray(acc_m_s2, dtype=float)
        rate = np.linalg.norm(np.asarray(gyr_rad_s, dtype=float), axis=-1)
        start = 0
        n = acc.shape[0]
        while start < n:
            take = min(self.block_frames - self._in_block, n - start)
            self._block.append((acc[start : start + take], rate[start : start + take]))
            self._in_block += take
            start += take
            if self._in_block == self.block_frames:
                self._close_block()

    def _close_block(self) -> None:
        # One block's samples summed at once, however they arrived: the same means to the last bit.
        a = np.concatenate([b[0] for b in self._block])
        w = np.concatenate([b[1] for b in self._block])
        self._block, self._in_block = [], 0
        ok = np.all(np.isfinite(a), axis=-1) & np.isfinite(w)
        full = ok.all(axis=0)  # a block with a missing sample is not used
        a0 = np.where(ok[..., None], a, 0.0)
        mean = a0.mean(axis=0)
        sd = np.sqrt(np.mean(np.sum((a0 - mean) ** 2, axis=-1), axis=0))
        rate = np.where(ok, w, 0.0).mean(axis=0)
        quiet = full & (sd <= self.settings.max_block_sd_m_s2) & (rate <= self.settings.max_rate_rad_s)
        self._means.append(mean)
        self._quiet.append(quiet)
        if len(self._means) > self.max_blocks:
            del self._means[0], self._quiet[0]

    def n_blocks(self) -> np.ndarray:
        """(S,) quiet blocks collected so far."""
        return np.sum(self._quiet, axis=0) if self._quiet else np.zeros(self.n_imus, dtype=np.int64)

    # -- fit ----------------------------------------------------------------------------------------------
    def update(self) -> None:
        """Refit every IMU from its quiet blocks so far; IMUs whose blocks do not yet span ``min_angle_deg``
        keep the nominal correction (none)."""
        if not self._means:
            return
        means, quiet = np.array(self._means), np.array(self._quiet)
        for s in range(self.n_imus):
            m = means[quiet[:, s], s]
            if len(m) < 2 or angular_span_deg(m) < self.settings.min_angle_deg:
                continue  # not yet (or not in the history kept): the estimate in use stays
            self.offset_m_s2[s], self.matrix[s] = fit_offset_scale(m, self.gravity, self.settings)
            self.offset_m_s2[s] += self.axis_offset_m_s2[s]
            self.active[s] = True

    def change_turns(self, up: np.ndarray, old_offset_m_s2: np.ndarray, old_matrix: np.ndarray) -> np.ndarray:
        """(..., S, 4) sensor-frame turns ``C`` from the correction ``old`` to the one now in use: for gravity
        directions ``up`` (..., S, 3) under the old correction, ``C`` takes the new correction's direction of the
        same raw reading onto ``up``; a filter state ``q`` then becomes ``q C`` (it sees gravity where the new
        correction puts it). The identity where ``up`` is not finite (an IMU not started)."""
        u = np.asarray(up, dtype=float)
        u = self.gravity * u / np.linalg.norm(u, axis=-1, keepdims=True)
        raw = np.einsum("sij,...sj->...si", np.linalg.inv(old_matrix), u) + old_offset_m_s2
        turn = quat.from_two_vectors(self.correct(raw), u)
        return np.where(np.all(np.isfinite(turn), axis=-1, keepdims=True), turn, quat.IDENTITY)

    def apply(self, acc_m_s2: np.ndarray) -> np.ndarray:
        """Raw accelerometer samples (n, S, 3) corrected with the estimates now in use."""
        return np.einsum("sij,nsj->nsi", self.matrix, np.asarray(acc_m_s2, dtype=float) - self.offset_m_s2)

    def correct(self, acc_m_s2: np.ndarray, offset_m_s2: np.ndarray | None = None,
                matrix: np.ndarray | None = None) -> np.ndarray:
        """Samples (..., S, 3) corrected with the given estimates (default: those now in use)."""
        off = self.offset_m_s2 if offset_m_s2 is None else offset_m_s2
        mat = self.matrix if matrix is None else matrix
        return np.einsum("sij,...sj->...si", mat, np.asarray(acc_m_s2, dtype=float) - off)


def angular_span_deg(vectors: np.ndarray) -> float:
    """The largest angle (deg) between any two of the directions (N, 3), from the two extremes of the
    direction farthest from their mean (exact for directions on one arc, a lower bound otherwise)."""
    u = vectors / np.linalg.norm(vectors, axis=1, keepdims=True)
    far = u[np.argmin(u @ u.mean(axis=0))]
    return float(np.degrees(np.arccos(np.clip(np.min(u @ far), -1.0, 1.0))))


def fit_offset_scale(means: np.ndarray, gravity_m_s2: float, settings: SelfAccSettings,
                     iterations: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """MAP offset (3,) and symmetric matrix (3, 3) such that ``|matrix @ (m - offset)| = g`` for quiet block
    means ``means`` (N, 3) m/s^2, the datasheet's tolerances as the prior (Gauss-Newton from the nominal): per-axis
    scales (``prior_scale_sd``) and, with ``prior_cross_sd``, the symmetric cross-axis terms."""
    n_scale = 3 if settings.prior_scale_sd > 0 else 0
    n_cross = 3 if settings.prior_cross_sd > 0 and n_scale else 0
    prior = np.concatenate((np.full(3, settings.prior_offset_sd_m_s2), np.full(n_scale, settings.prior_scale_sd),
                            np.full(n_cross, settings.prior_cross_sd)))
    pairs = ((0, 1), (0, 2), (1, 2))
    p = np.zeros(prior.size)
    w = 1.0 / settings.norm_sd_m_s2

    def matrix_of(p: np.ndarray) -> np.ndarray:
        mat = np.eye(3)
        if n_scale:
            mat[np.diag_indices(3)] += p[3:6]
        for k, (i, j) in enumerate(pairs[:n_cross]):
            mat[i, j] = mat[j, i] = p[6 + k]
        return mat

    for _ in range(iterations):
        mat = matrix_of(p)
        d = means - p[:3]
        v = d @ mat.T  # corrected samples
        norm = np.linalg.norm(v, axis=1)
        u = v / norm[:, None]
        cols = [-u @ mat]  # d|v|/d offset
        if n_scale:
            cols.append(u * d)  # d|v|/d scale_i = u_i d_i
        if n_cross:
            cols.append(np.stack([u[:, i] * d[:, j] + u[:, j] * d[:, i] for i, j in pairs], axis=1))
        jac = np.vstack((np.hstack(cols) * w, np.diag(1.0 / prior)))
        res = np.concatenate(((norm - gravity_m_s2) * w, p / prior))
        step = np.linalg.lstsq(jac, -res, rcond=None)[0]
        p = p + step
        if np.max(np.abs(step)) < 1e-9:
            break
    return p[:3].copy(), matrix_of(p)
