"""The default model's per-frame loop (:class:`~glove.orientation.vector_ekf.VectorEkf`) compiled with numba.

The EKF is sequential in time: frame ``k`` needs the state left by frame ``k - 1``, so the loop cannot be
vectorised over the N frames of a recording, only over the S sensors of a frame. With S = 12 each numpy call of
:meth:`VectorEkf.step <glove.orientation.vector_ekf.VectorEkf.step>` handles a dozen numbers, and the ~100 calls per
frame cost far more in call overhead than in arithmetic. :func:`run_frames` runs the same equations as one compiled
loop over sensors and frames, on the same state arrays, so it can take over from the numpy step at any frame.

It is written to reproduce the numpy step term by term (same formulas, same order of operations where the numpy
code fixes one); the two agree to rounding (about 1e-15 per frame; BLAS may fuse or reorder the small matrix
products), well inside the 1e-9 the tests check. :mod:`glove.orientation.vector_ekf` stays the readable reference: the
comments there explain the equations, this file only follows them.

What runs here, per sensor and frame:

- prediction: ``q <- q ⊗ exp((omega - b) dt / 2)`` by its series, gated where the rate is invalid;
  ``P <- F P F^T + Q`` with ``F = [[I, -R dt], [0, I]]``, widened where the rate is invalid or clipped;
- gravity: with ``acc_lowpass_tau_s`` the earth-frame accelerometer through a second-order low-pass first;
  then two sequential scalar updates of ``(dtheta_x, dtheta_y)``, variance divided by the acceleration gain;
- heading: the magnetic reference (start, disturbance test, reference and candidate tracking, adoption of a new
  field) of :class:`~glove.orientation.magnetic.MagneticReference`, then the scalar heading update with its
  ``tan(dip)`` tilt coupling;
- rest: three scalar bias observations where the rest detector (run per block beforehand) says still;
- fold of the error state into ``q`` and ``b``, the status bits ``MAG_DISTURBED`` and ``MAG_NEW_FIELD``.

Sensor start-up (the first valid accelerometer sample) stays in numpy: it happens once per sensor.

Compilation: ``cache=True`` keeps the machine code in ``__pycache__`` beside this file, so only the first run on
a machine (or after this file changes) compiles; later processes load it from the cache (times in
``docs/orientation.md``, measured with ``glove-rehab bench throughput``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from glove.orientation.frames import Frames
from glove.orientation.inputs import Status
from glove.orientation.vector_ekf import VectorEkf

_MAG_DISTURBED = int(Status.MAG_DISTURBED)
_NEW_FIELD = int(Status.MAG_NEW_FIELD)


@njit(cache=True, nogil=True)
def _kernel(  # noqa: PLR0913, PLR0915 - one flat signature keeps the call cheap and the types fixed
    k0: int,
    gyr: np.ndarray,
    gyr_gate: np.ndarray,
    gyr_widen: np.ndarray,
    acc_gain: np.ndarray,
    acc_mag: np.ndarray,
    mag_ok: np.ndarray,
    mag_norm: np.ndarray,
    gyr_norm: np.ndarray,
    rest: np.ndarray,
    q: np.ndarray,
    bias: np.ndarray,
    P_all: np.ndarray,
    qd: np.ndarray,
    valid: np.ndarray,
    ref_norm: np.ndarray,
    ref_dip: np.ndarray,
    cand_norm: np.ndarray,
    cand_dip: np.ndarray,
    cand_s: np.ndarray,
    lp_state: np.ndarray,
    lp_started: np.ndarray,
    params: np.ndarray,
    status: np.ndarray,
    out: np.ndarray,
) -> None:
    n = gyr.shape[0]
    n_sensors = gyr.shape[1]
    dt = params[0]
    widen_var = params[1]
    r_acc = params[2]
    r_mag = params[3]
    r_rest = params[4]
    norm_tol = params[5]
    dip_tol = params[6]
    new_field_s = params[7]
    new_field_min_gyr = params[8]
    alpha = params[9]
    alpha_candidate = params[10]
    lp_on = params[11] > 0.0
    lb0 = params[12]
    lb1 = params[13]
    lb2 = params[14]
    la1 = params[15]
    la2 = params[16]
    h2_weight = 0.25 * dt * dt
    half_dt = 0.5 * dt
    sixth_half_dt = 0.5 * dt / 6.0

    P = np.empty((6, 6))
    T = np.empty((6, 6))
    A = np.empty((3, 3))
    R = np.empty((3, 3))
    p1 = np.empty(6)
    p2 = np.empty(6)
    p3 = np.empty(6)
    k1 = np.empty(6)
    k2 = np.empty(6)
    k3 = np.empty(6)
    ph = np.empty(6)
    kr = np.empty(6)
    dx = np.empty(6)

    for s in range(n_sensors):
        qw = q[s, 0]
        qx = q[s, 1]
        qy = q[s, 2]
        qz = q[s, 3]
        b0 = bias[s, 0]
        b1 = bias[s, 1]
        b2 = bias[s, 2]
        for i in range(6):
            for j in range(6):
                P[i, j] = P_all[s, i, j]
        s_valid = valid[s]
        s_norm = ref_norm[s]
        s_dip = ref_dip[s]
        s_cnorm = cand_norm[s]
        s_cdip = cand_dip[s]
        s_cs = cand_s[s]
        s_lps = lp_started[s]
        l10 = lp_state[s, 0, 0]
        l11 = lp_state[s, 1, 0]
        l12 = lp_state[s, 2, 0]
        l20 = lp_state[s, 0, 1]
        l21 = lp_state[s, 1, 1]
        l22 = lp_state[s, 2, 1]

        for k in range(k0, n):
            # --- Prediction.
            gate = gyr_gate[k, s]
            o0 = (gyr[k, s, 0] - b0) * gate
            o1 = (gyr[k, s, 1] - b1) * gate
            o2 = (gyr[k, s, 2] - b2) * gate
            h2 = o0 * o0 * h2_weight + o1 * o1 * h2_weight + o2 * o2 * h2_weight
            dw = 1.0 - 0.5 * h2
            f = half_dt - sixth_half_dt * h2
            dxq = o0 * f
            dyq = o1 * f
            dzq = o2 * f
            # qp = q ⊗ dq
            pw = qw * dw - qx * dxq - qy * dyq - qz * dzq
            px = qw * dxq + qx * dw + qy * dzq - qz * dyq
            py = qw * dyq - qx * dzq + qy * dw + qz * dxq
            pz = qw * dzq + qx * dyq - qy * dxq + qz * dw

            # Rotation matrix in its homogeneous quadratic form (qp is not normalised).
            ww = pw * pw
            xx = px * px
            yy = py * py
            zz = pz * pz
            xy = px * py
            xz = px * pz
            yz = py * pz
            wx = pw * px
            wy = pw * py
            wz = pw * pz
            R[0, 0] = ww + xx - yy - zz
            R[0, 1] = 2.0 * (xy - wz)
            R[0, 2] = 2.0 * (xz + wy)
            R[1, 0] = 2.0 * (xy + wz)
            R[1, 1] = ww - xx + yy - zz
            R[1, 2] = 2.0 * (yz - wx)
            R[2, 0] = 2.0 * (xz - wy)
            R[2, 1] = 2.0 * (yz + wx)
            R[2, 2] = ww - xx - yy + zz

            # P <- F P F^T + Q, F = [[I, A], [0, I]], A = -R dt:
            # F P = [[Paa + A Pba, Pab + A Pbb], [Pba, Pbb]], then (F P) F^T adds (F P)[:, 3:] A^T to the left.
            for i in range(3):
                for j in range(3):
                    A[i, j] = R[i, j] * -dt
            for i in range(3):
                for j in range(6):
                    acc = P[i, j]
                    for m in range(3):
                        acc += A[i, m] * P[3 + m, j]
                    T[i, j] = acc
            for i in range(3, 6):
                for j in range(6):
                    T[i, j] = P[i, j]
            for i in range(6):
                for j in range(3):
                    acc = T[i, j]
                    for m in range(3):
                        acc += T[i, 3 + m] * A[j, m]
                    P[i, j] = acc
                for j in range(3, 6):
                    P[i, j] = T[i, j]
            for i in range(6):
                P[i, i] += qd[i]
            if gyr_widen[k, s]:
                for i in range(3):
                    P[i, i] += widen_var

            # Accelerometer and magnetometer in the earth frame.
            a0 = acc_mag[k, s, 0, 0]
            a1 = acc_mag[k, s, 1, 0]
            a2 = acc_mag[k, s, 2, 0]
            m0 = acc_mag[k, s, 0, 1]
            m1 = acc_mag[k, s, 1, 1]
            m2 = acc_mag[k, s, 2, 1]
            ea0 = R[0, 0] * a0 + R[0, 1] * a1 + R[0, 2] * a2
            ea1 = R[1, 0] * a0 + R[1, 1] * a1 + R[1, 2] * a2
            em0 = R[0, 0] * m0 + R[0, 1] * m1 + R[0, 2] * m2
            em1 = R[1, 0] * m0 + R[1, 1] * m1 + R[1, 2] * m2
            em2 = R[2, 0] * m0 + R[2, 1] * m1 + R[2, 2] * m2

            # --- Gravity: two sequential scalar updates.
            gain = acc_gain[k, s]
            if lp_on and gyr_widen[k, s]:
                s_lps = False
            if lp_on and gain > 0.0:
                ea2 = R[2, 0] * a0 + R[2, 1] * a1 + R[2, 2] * a2
                if not s_lps:
                    l10 = (1.0 - lb0) * ea0
                    l11 = (1.0 - lb0) * ea1
                    l12 = (1.0 - lb0) * ea2
                    l20 = (lb2 - la2) * ea0
                    l21 = (lb2 - la2) * ea1
                    l22 = (lb2 - la2) * ea2
                    s_lps = True
                y0 = lb0 * ea0 + l10
                y1 = lb0 * ea1 + l11
                y2 = lb0 * ea2 + l12
                l10 = lb1 * ea0 - la1 * y0 + l20
                l11 = lb1 * ea1 - la1 * y1 + l21
                l12 = lb1 * ea2 - la1 * y2 + l22
                l20 = lb2 * ea0 - la2 * y0
                l21 = lb2 * ea1 - la2 * y1
                l22 = lb2 * ea2 - la2 * y2
                ea0 = y0
                ea1 = y1
            for i in range(6):
                p1[i] = P[i, 0]
            c1 = gain / (p1[0] * gain + r_acc)
            for i in range(6):
                k1[i] = p1[i] * c1
                dx[i] = k1[i] * ea1
            for i in range(6):
                p2[i] = P[i, 1] - k1[i] * p1[1]
            c2 = gain / (p2[1] * gain + r_acc)
            t = ea0 + dx[1]
            for i in range(6):
                k2[i] = p2[i] * c2
                dx[i] -= k2[i] * t

            # --- Heading, behind the magnetic disturbance test.
            use_mag = mag_ok[k, s]
            if use_mag:
                norm = mag_norm[k, s]
                dip = math.asin(min(max(em2 / -norm, -1.0), 1.0))
                if not s_valid:
                    s_norm = norm
                    s_dip = dip
                    s_valid = True
                    s_cs = 0.0
                d_norm = norm - s_norm
                d_dip = dip - s_dip
                accepted = abs(d_norm) <= norm_tol * s_norm and abs(d_dip) <= dip_tol
                if accepted:
                    s_norm = s_norm + alpha * d_norm
                    s_dip = s_dip + alpha * d_dip
                    # An accepted sample ends any candidate: the old field is back.
                    s_cs = 0.0
                else:
                    bits = _MAG_DISTURBED
                    steady = abs(norm - s_cnorm) <= norm_tol * s_cnorm and abs(dip - s_cdip) <= dip_tol
                    if not steady:
                        s_cnorm = norm
                        s_cdip = dip
                        s_cs = 0.0
                    else:
                        s_cnorm = s_cnorm + alpha_candidate * (norm - s_cnorm)
                        s_cdip = s_cdip + alpha_candidate * (dip - s_cdip)
                        if gyr_norm[k, s] >= new_field_min_gyr:
                            s_cs = s_cs + dt
                        if s_cs >= new_field_s:
                            s_norm = s_cnorm
                            s_dip = s_cdip
                            s_cs = 0.0
                            bits |= _NEW_FIELD
                    status[k, s] |= bits
                cd = math.tan(s_dip)
                psi = math.atan2(em0, em1)
                u1 = p1[1] * cd + p1[2]
                u2 = p2[1] * cd + p2[2]
                for i in range(6):
                    p3[i] = P[i, 1] * cd + P[i, 2] - k1[i] * u1 - k2[i] * u2
                c3 = (1.0 if accepted else 0.0) / (p3[1] * cd + p3[2] + r_mag)
                t = psi - cd * dx[1] - dx[2]
                for i in range(6):
                    k3[i] = p3[i] * c3
                    dx[i] += k3[i] * t
                for i in range(6):
                    for j in range(6):
                        P[i, j] -= k1[i] * p1[j] + k2[i] * p2[j] + k3[i] * p3[j]
            else:
                for i in range(6):
                    for j in range(6):
                        P[i, j] -= k1[i] * p1[j] + k2[i] * p2[j]

            # --- Rest: the gyroscope reads its bias (bias before this frame's fold).
            if rest[k, s]:
                nu0 = gyr[k, s, 0] - b0
                nu1 = gyr[k, s, 1] - b1
                nu2 = gyr[k, s, 2] - b2
                for i in range(3):
                    j = 3 + i
                    nu = nu0 if i == 0 else (nu1 if i == 1 else nu2)
                    for m in range(6):
                        ph[m] = P[m, j]
                    c = 1.0 / (ph[j] + r_rest)
                    t = nu - dx[j]
                    for m in range(6):
                        kr[m] = ph[m] * c
                        dx[m] += kr[m] * t
                    for a in range(6):
                        for b in range(6):
                            P[a, b] -= kr[a] * ph[b]

            # --- Fold: q <- (1, dtheta / 2) ⊗ qp, normalised; b <- b + db.
            cx = dx[0] * 0.5
            cy = dx[1] * 0.5
            cz = dx[2] * 0.5
            nw = pw - cx * px - cy * py - cz * pz
            nx = px + cx * pw + cy * pz - cz * py
            ny = py - cx * pz + cy * pw + cz * px
            nz = pz + cx * py - cy * px + cz * pw
            inv = math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
            qw = nw / inv
            qx = nx / inv
            qy = ny / inv
            qz = nz / inv
            if lp_on:
                # The low-pass memory turns with the correction of the estimated earth frame.
                t0 = dx[0]
                t1 = dx[1]
                t2 = dx[2]
                c0 = t1 * l12 - t2 * l11
                c1 = t2 * l10 - t0 * l12
                c2 = t0 * l11 - t1 * l10
                l10 = l10 + c0
                l11 = l11 + c1
                l12 = l12 + c2
                c0 = t1 * l22 - t2 * l21
                c1 = t2 * l20 - t0 * l22
                c2 = t0 * l21 - t1 * l20
                l20 = l20 + c0
                l21 = l21 + c1
                l22 = l22 + c2
            b0 += dx[3]
            b1 += dx[4]
            b2 += dx[5]
            out[k, s, 0] = qw
            out[k, s, 1] = qx
            out[k, s, 2] = qy
            out[k, s, 3] = qz

        q[s, 0] = qw
        q[s, 1] = qx
        q[s, 2] = qy
        q[s, 3] = qz
        bias[s, 0] = b0
        bias[s, 1] = b1
        bias[s, 2] = b2
        for i in range(6):
            for j in range(6):
                P_all[s, i, j] = P[i, j]
        valid[s] = s_valid
        ref_norm[s] = s_norm
        ref_dip[s] = s_dip
        cand_norm[s] = s_cnorm
        cand_dip[s] = s_cdip
        cand_s[s] = s_cs
        lp_started[s] = s_lps
        lp_state[s, 0, 0] = l10
        lp_state[s, 1, 0] = l11
        lp_state[s, 2, 0] = l12
        lp_state[s, 0, 1] = l20
        lp_state[s, 1, 1] = l21
        lp_state[s, 2, 1] = l22


def _c(a: np.ndarray, dtype: type) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=dtype)


class NumbaLoop:
    """The compiled loop bound to one :class:`VectorEkf` (its constants are gathered once).

    ``loop(frames, k0, status, out)`` is the equivalent of ``for k in range(k0, n): added = core.step(frames, k);
    status[k] |= added; out[k] = core.q`` for sensors that have all started. ``status`` (N, S) uint16 and ``out``
    (N, S, 4) float64 must be C-contiguous; the state of ``core`` and its magnetic reference is updated in place,
    so the numpy step can carry on from it (and the other way round).
    """

    def __init__(self, core: VectorEkf) -> None:
        self.core = core
        ref = core.mag_ref
        self.params = np.array(
            [
                core.dt_s,
                core.widen_var,
                core.r_acc,
                core.r_mag,
                core.r_rest,
                ref.norm_tol,
                ref.dip_tol,
                ref.new_field_s,
                ref.new_field_min_gyr,
                ref.alpha,
                ref.alpha_candidate,
                1.0 if core.lp else 0.0,
                *core.lp_b,
                *core.lp_a,
            ]
        )
        self.qd = np.ascontiguousarray(np.diag(core.Qd))

    def __call__(self, frames: Frames, k0: int, status: np.ndarray, out: np.ndarray) -> None:
        core = self.core
        ref = core.mag_ref
        q = _c(core.q, np.float64)
        bias = _c(core.bias_rad_s, np.float64)
        P = _c(core.P, np.float64)
        valid = _c(ref.valid, np.bool_)
        ref_norm = _c(ref.norm_uT, np.float64)
        ref_dip = _c(ref.dip_rad, np.float64)
        cand_norm = _c(ref.candidate_norm_uT, np.float64)
        cand_dip = _c(ref.candidate_dip_rad, np.float64)
        cand_s = _c(ref.candidate_s, np.float64)
        lp_state = _c(core.lp_state, np.float64)
        lp_started = _c(core.lp_started, np.bool_)
        _kernel(
            int(k0),
            _c(frames.gyr_rad_s, np.float64),
            _c(frames.gyr_gate, np.float64),
            _c(frames.gyr_widen, np.bool_),
            _c(frames.acc_gain, np.float64),
            _c(frames.acc_mag, np.float64),
            _c(frames.mag_ok, np.bool_),
            _c(frames.mag_norm_uT, np.float64),
            _c(frames.gyr_norm_rad_s, np.float64),
            _c(frames.rest, np.bool_),
            q,
            bias,
            P,
            self.qd,
            valid,
            ref_norm,
            ref_dip,
            cand_norm,
            cand_dip,
            cand_s,
            lp_state,
            lp_started,
            self.params,
            status,
            out,
        )
        # Arrays that were already contiguous were updated in place; copies are put back.
        core.q, core.bias_rad_s, core.P = q, bias, P
        core.lp_state, core.lp_started = lp_state, lp_started
        core.lp_all_started = bool(lp_started.all())
        ref.valid, ref.norm_uT, ref.dip_rad = valid, ref_norm, ref_dip
        ref.candidate_norm_uT, ref.candidate_dip_rad, ref.candidate_s = cand_norm, cand_dip, cand_s
        # The numpy step's shortcuts, kept consistent in case it takes over again.
        ref.all_valid = bool(valid.all())
        ref.tan_dip = np.tan(ref_dip)
        ref._candidates = bool(np.count_nonzero(cand_s))
