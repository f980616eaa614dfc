"""Error-state (multiplicative) quaternion EKF with the gyroscope bias in the state: the default observation model.

The nominal state of each sensor is a unit quaternion ``q`` (sensor to ENU) and a gyroscope bias ``b`` (rad/s).
The filter estimates the small error ``x = [dtheta, db]`` (6,), with ``dtheta`` a rotation vector in the *earth*
frame (``q_true = exp(dtheta / 2) ⊗ q``) and ``db = b_true - b``, and folds it into the nominal state after every
frame. Writing the attitude error in the earth frame makes both observations linear with constant Jacobians:

- prediction (paper eqs. 32-33, 44-45 in error form): ``q <- q ⊗ exp((omega - b) dt / 2)``;
  ``dtheta' = dtheta - R dt db + noise``, so ``F = [[I, -R dt], [0, I]]``, ``R`` the rotation matrix of ``q``;
- gravity: the accelerometer in g rotated to the earth frame, ``u = R a / g ≈ (-dtheta_y, dtheta_x, 1)``
  plus linear acceleration / g; the observation ``(u_y, -u_x)`` of ``(dtheta_x, dtheta_y)`` is linear in the
  acceleration, so the hand's back-and-forth accelerations average out instead of biasing the tilt. By default
  ``u`` first goes through a second-order low-pass in that (almost inertial) frame, whose memory is turned with
  every correction of the frame (``acc_lowpass_tau_s``; VQF's idea, Laidig & Seel 2023), so translations of a
  second or two average out before they reach the estimate; after an invalid or clipped rate it restarts;
- heading: the magnetometer rotated to the earth frame, ``psi = atan2(m_x, m_y) ≈ dtheta_z + tan(dip) dtheta_y``
  (north is +y). The ``tan(dip)`` term is the tilt error leaking into the heading (about 2.5 deg per deg at
  Berlin's 68 deg dip); modelling it keeps the heading observation from being corrupted by tilt errors;
- rest: at rest the gyroscope reads its bias, a direct observation of ``db``.

Observations are applied one scalar at a time (the noise is uncorrelated), so no matrix is ever inverted. The
loop is vectorised over S sensors and written component-wise: a 12-IMU glove costs one set of numpy calls per
frame. The reset Jacobian of the error state (second order in ``dtheta``) is neglected.

This is the reference implementation. :mod:`glove.orientation.kernel_numba` is the same loop compiled with numba
(the default backend when numba is installed); a change here must be made there too, and the tests compare the two.
"""

from __future__ import annotations

import numpy as np

from glove import quaternion as quat
from glove.orientation.frames import Frames
from glove.orientation.inputs import Status
from glove.orientation.magnetic import MagneticReference
from glove.orientation.settings import OrientationSettings

_MAG_DISTURBED = np.uint16(Status.MAG_DISTURBED)
_NEW_FIELD = np.uint16(Status.MAG_NEW_FIELD)


def _product_tensor() -> np.ndarray:
    """(16, 4) ``C`` with ``p ⊗ q = (p[:, :, None] * q[:, None, :]).reshape(-1, 16) @ C``.

    A quaternion product as one outer product and one small matrix product: three numpy calls instead of
    twenty-eight element-wise ones, which is what the per-frame cost of a 12-IMU glove is made of.
    """
    eye = np.eye(4)
    return np.stack([quat.multiply(eye[j], eye[k]) for j in range(4) for k in range(4)])


def _rotation_tensor() -> np.ndarray:
    """(16, 9) ``C`` with ``R(q).reshape(-1, 9) = (q[:, :, None] * q[:, None, :]).reshape(-1, 16) @ C``.

    The rotation matrix of a unit quaternion (paper eq. 31) in its homogeneous quadratic form
    (``R00 = w² + x² - y² - z²``, ...), the cross terms split evenly between ``(a, b)`` and ``(b, a)``.
    """
    C = np.zeros((4, 4, 9))
    w, x, y, z = range(4)

    def put(entry: int, a: int, b: int, coef: float) -> None:
        if a == b:
            C[a, a, entry] += coef
        else:
            C[a, b, entry] += coef / 2
            C[b, a, entry] += coef / 2

    for entry, terms in enumerate(
        (
            ((w, w, 1), (x, x, 1), (y, y, -1), (z, z, -1)),
            ((x, y, 2), (w, z, -2)),
            ((x, z, 2), (w, y, 2)),
            ((x, y, 2), (w, z, 2)),
            ((w, w, 1), (x, x, -1), (y, y, 1), (z, z, -1)),
            ((y, z, 2), (w, x, -2)),
            ((x, z, 2), (w, y, -2)),
            ((y, z, 2), (w, x, 2)),
            ((w, w, 1), (x, x, -1), (y, y, -1), (z, z, 1)),
        )
    ):
        for a, b, coef in terms:
            put(entry, a, b, coef)
    return C.reshape(16, 9)


def _skew_tensor() -> np.ndarray:
    """(3, 9) ``C`` with ``(v @ C).reshape(-1, 3, 3)`` the cross-product matrix ``[v]x`` of each row of ``v``."""
    C = np.zeros((3, 3, 3))
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        C[k, i, j] = -1.0  # [v]x[i, j] = -v_k for the cyclic (i, j, k)
        C[k, j, i] = 1.0
    return C.reshape(3, 9)


_PRODUCT = _product_tensor()
_ROTATION = _rotation_tensor()
_SKEW = _skew_tensor()


class VectorEkf:
    """State and one-frame step of S error-state EKFs.

    Parameters
    ----------
    n_sensors
        S.
    dt_s
        Sample period, s.
    settings
        Noise densities and rejection settings.
    """

    def __init__(self, n_sensors: int, dt_s: float, settings: OrientationSettings) -> None:
        s = settings
        self.dt_s = dt_s
        self.q = np.tile([1.0, 0.0, 0.0, 0.0], (n_sensors, 1))
        self.bias_rad_s = np.zeros((n_sensors, 3))
        self.P = np.zeros((n_sensors, 6, 6))
        self.P0 = np.diag([s.attitude_initial_rad**2] * 3 + [s.gyr_bias_initial_rad_s**2] * 3)
        # Discrete process noise: attitude random walk from rate noise, bias random walk.
        self.Qd = np.diag([(s.gyr_noise_rad_s_sqrt_hz**2) * dt_s] * 3 + [(s.gyr_bias_walk_rad_s_sqrt_s**2) * dt_s] * 3)
        # An invalid or clipped rate sample: the attitude may have moved by up to the full range in one frame.
        self.widen_var = (s.gyr_range_rad_s * dt_s) ** 2
        # Per-sample observation variances from the densities.
        self.r_acc = s.acc_noise_rad_sqrt_s**2 / dt_s
        self.r_mag = s.mag_noise_rad_sqrt_s**2 / dt_s
        self.r_rest = s.rest_gyr_noise_rad_s_sqrt_hz**2 / dt_s
        self.F = np.tile(np.eye(6), (n_sensors, 1, 1))
        self.dq = np.zeros((n_sensors, 4))
        self.K_block = np.zeros((n_sensors, 6, 3))
        self.P_block = np.zeros((n_sensors, 3, 6))
        # Row sums as small matrix products (cheaper than reductions on arrays this small).
        self.h2_weights = np.full(3, 0.25 * dt_s * dt_s)
        self.ones4 = np.ones(4)
        self.correction = np.zeros((n_sensors, 4))
        self.correction[:, 0] = 1.0
        self.mag_ref = MagneticReference(n_sensors, dt_s, settings)
        # Optional second-order Butterworth low-pass of the earth-frame accelerometer (VQF's idea, Laidig & Seel
        # 2023): a hand's accelerations change sign within a second or two, so averaging them out before the
        # gravity observation keeps the inclination in fast translation. Cut-off sqrt(2) / (2 pi tau) Hz as in
        # VQF; direct form II transposed; coefficients by the bilinear transform.
        self.lp = s.acc_lowpass_tau_s > 0
        self.lp_b = (0.0, 0.0, 0.0)
        self.lp_a = (0.0, 0.0)
        if self.lp:
            fc = np.sqrt(2.0) / (2.0 * np.pi * s.acc_lowpass_tau_s)
            C = np.tan(np.pi * fc * dt_s)
            D = C * C + np.sqrt(2.0) * C + 1.0
            b0 = C * C / D
            self.lp_b = (b0, 2.0 * b0, b0)
            self.lp_a = (2.0 * (C * C - 1.0) / D, (1.0 - np.sqrt(2.0) * C + C * C) / D)
        # The two delay states of each axis, (S, 3, 2), in the estimated earth frame.
        self.lp_state = np.zeros((n_sensors, 3, 2))
        self.lp_started = np.zeros(n_sensors, dtype=bool)
        self.lp_all_started = False

    def initialise(self, which: np.ndarray, q0: np.ndarray, heading_known: np.ndarray) -> None:
        """Start the sensors selected by ``which`` (S,) at ``q0`` (S, 4) with zero bias and wide uncertainty.

        Without a heading (no magnetometer) the heading variance is huge, so that the first field seen sets it.
        """
        self.q = np.where(which[:, None], q0, self.q)
        self.bias_rad_s = np.where(which[:, None], 0.0, self.bias_rad_s)
        P0 = np.broadcast_to(self.P0, self.P.shape).copy()
        P0[~heading_known, 2, 2] = np.pi**2
        self.P = np.where(which[:, None, None], P0, self.P)

    def step(self, frames: Frames, k: int) -> np.ndarray:
        """Advance all sensors by frame ``k`` of ``frames``; returns the (S,) uint16 status bits it adds."""
        dt = self.dt_s
        n = self.q.shape[0]

        # --- Prediction: q <- q ⊗ exp(omega dt / 2). The exponential by its series, (1 - h²/2, (1 - h²/6) h u)
        # for the half angle h: after the renormalisation below its rotation angle is 2 atan(tan h + O(h⁵/30)),
        # an error below 5e-6 rad per frame even at 2000 deg/s and 100 Hz (h = 0.17 rad).
        omega = frames.gyr_rad_s[k] - self.bias_rad_s
        if frames.any_gyr_bad[k]:
            omega *= frames.gyr_gate[k][:, None]
        h2 = (omega * omega) @ self.h2_weights
        dq = self.dq
        np.subtract(1.0, 0.5 * h2, out=dq[:, 0])
        np.multiply(omega, (0.5 * dt) - ((0.5 * dt / 6.0) * h2)[:, None], out=dq[:, 1:])
        qp = (self.q[:, :, None] * dq[:, None, :]).reshape(n, 16) @ _PRODUCT

        # --- Rotation matrix of the predicted quaternion (eq. 31) and the covariance P <- F P F^T + Q,
        # F = [[I, -R dt], [0, I]].
        R = ((qp[:, :, None] * qp[:, None, :]).reshape(n, 16) @ _ROTATION).reshape(n, 3, 3)
        F = self.F
        np.multiply(R, -dt, out=F[:, :3, 3:])
        P = np.matmul(np.matmul(F, self.P), F.transpose(0, 2, 1))
        P += self.Qd
        if frames.any_widen[k]:
            widen = frames.gyr_widen[k]
            for i in range(3):
                P[widen, i, i] += self.widen_var

        # Accelerometer and magnetometer in the earth frame in one product: columns [R a / g, R m].
        E = np.matmul(R, frames.acc_mag[k])

        # --- Gravity (dtheta_x = u_y, dtheta_y = -u_x) and heading, as three sequential scalar updates. Each
        # needs only P h of the covariance left by the previous ones, P_i h = P h - sum_j k_j (p_j . h), so the
        # three rank-one corrections of P are applied at the end in one (S, 6, 3) @ (S, 3, 6) product.
        # The acceleration gain divides the variance: gain / (P gain + r) is 0 (skip) with no division by zero.
        gain = frames.acc_gain_col[k]
        if self.lp:
            # E is this frame's own array: its accelerometer column is replaced by the filtered one.
            x = E[:, :, 0]
            (b0, b1, b2), (a1, a2) = self.lp_b, self.lp_a
            L = self.lp_state
            if frames.any_widen[k]:
                # After an invalid or clipped rate the estimated frame may have jumped: the memory is stale.
                self.lp_started &= ~frames.gyr_widen[k]
                self.lp_all_started = False
            if not self.lp_all_started:
                new = frames.acc_ok[k] & ~self.lp_started
                if new.any():
                    # Start in steady state for the first sample (as if it had always been seen).
                    L[new, :, 0] = (1.0 - b0) * x[new]
                    L[new, :, 1] = (b2 - a2) * x[new]
                    self.lp_started |= new
                self.lp_all_started = bool(self.lp_started.all())
            y = b0 * x + L[:, :, 0]
            s1 = b1 * x - a1 * y + L[:, :, 1]
            s2 = b2 * x - a2 * y
            if frames.all_acc_ok[k]:
                L[:, :, 0] = s1
                L[:, :, 1] = s2
                E[:, :, 0] = y
            else:
                ok = frames.acc_ok[k][:, None]
                L[:, :, 0] = np.where(ok, s1, L[:, :, 0])
                L[:, :, 1] = np.where(ok, s2, L[:, :, 1])
                E[:, :, 0] = np.where(ok, y, x)
        Kb, Pb = self.K_block, self.P_block
        p1 = P[:, :, 0]
        k1 = p1 * (gain / (p1[:, 0:1] * gain + self.r_acc))
        dx = k1 * E[:, 1, 0:1]
        p2 = P[:, :, 1] - k1 * p1[:, 1:2]
        k2 = p2 * (gain / (p2[:, 1:2] * gain + self.r_acc))
        dx -= k2 * (E[:, 0, 0:1] + dx[:, 1:2])
        Kb[:, :, 0] = k1
        Kb[:, :, 1] = k2
        Pb[:, 0] = p1
        Pb[:, 1] = p2

        flags = None
        if frames.any_mag_ok[k]:
            ref = self.mag_ref
            mag_ok = frames.mag_ok[k]
            norm = frames.mag_norm_uT[k]
            dip = np.arcsin(np.minimum(np.maximum(E[:, 2, 1] / -norm, -1.0), 1.0))
            if not ref.all_valid:
                ref.start(mag_ok & ~ref.valid, norm, dip)
            accepted, disturbed, renewed = ref.check(mag_ok, norm, dip, frames.gyr_norm_rad_s[k])
            if disturbed is not None:
                flags = disturbed * _MAG_DISTURBED | renewed * _NEW_FIELD
            cd = ref.tan_dip[:, None]
            psi = np.arctan2(E[:, 0, 1:2], E[:, 1, 1:2])
            # h3 = (0, tan(dip), 1, 0, 0, 0): the heading with the tilt error that leaks into it.
            p3 = P[:, :, 1] * cd + P[:, :,
                                     2] - k1 * (p1[:, 1:2] * cd + p1[:, 2:3]) - k2 * (p2[:, 1:2] * cd + p2[:, 2:3])
            k3 = p3 * (accepted[:, None] / (p3[:, 1:2] * cd + p3[:, 2:3] + self.r_mag))
            dx += k3 * (psi - cd * dx[:, 1:2] - dx[:, 2:3])
            Kb[:, :, 2] = k3
            Pb[:, 2] = p3
        else:
            Kb[:, :, 2] = 0.0
        P -= np.matmul(Kb, Pb)

        # --- Rest: the gyroscope reads its bias.
        if frames.any_rest[k]:
            gate = frames.rest[k][:, None]
            nu = frames.gyr_rad_s[k] - self.bias_rad_s
            for i in range(3):
                j = 3 + i
                ph = P[:, :, j]
                K = ph * (gate / (ph[:, j : j + 1] + self.r_rest))
                dx += K * (nu[:, i : i + 1] - dx[:, j : j + 1])
                P -= K[:, :, None] * ph[:, None, :]

        # --- Fold the error into the nominal state: q <- exp(dtheta / 2) ⊗ q (to first order), b <- b + db.
        c = self.correction
        np.multiply(dx[:, :3], 0.5, out=c[:, 1:])
        qc = (c[:, :, None] * qp[:, None, :]).reshape(n, 16) @ _PRODUCT
        qc /= np.sqrt((qc * qc) @ self.ones4)[:, None]
        self.q = qc
        if self.lp:
            # The filter's memory is in the estimated earth frame: turn it with the correction of that frame.
            L = self.lp_state
            L += np.matmul((dx[:, :3] @ _SKEW).reshape(n, 3, 3), L)
        self.bias_rad_s += dx[:, 3:]
        self.P = P
        return flags
