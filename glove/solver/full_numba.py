"""The full layout's SD (:func:`glove.solver.uncertainty.full_layout_sd`) compiled with numba.

The numpy function builds the (N, 20, 32) design of :func:`~glove.solver.uncertainty.full_layout_design` and
multiplies it by the error model's variances: for a live frame that is ~200 small numpy calls (about half
the full layout's live latency). :func:`full_layout_var` sums the same terms frame by frame, in the design's
formulas, without the design; the two agree to rounding (tests/glove/test_solver_reference.py).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def full_layout_var(theta, base, twist, to_seg, abd_col, flex0_col, cls_first, v, between, dip_var_add, coupling):
    """Variance (N, 20) rad^2 of the full layout's joint angles ``theta`` (N, 20).

    Per digit with its first segment measured (D of them): ``base``, ``twist``, ``to_seg`` (D, 3, 3), the
    columns of its abduction and first flexion (D,), the parameter index of the first segment's IMU class x
    axis (D,). ``v`` (32,): :meth:`ImuErrorModel.variances_rad2`. ``between`` (M, 3): joint column and the
    parameter indices of the y axes of the two IMUs around it. ``dip_var_add`` (4, 3): DIP column, PIP
    column, the coupling's own variance, for the DIPs no IMU measures (column -1: none).
    """
    n = theta.shape[0]
    n_imu = 12
    var = np.zeros((n, theta.shape[1]))
    rz = np.empty((3, 3))
    m1 = np.empty((3, 3))
    br = np.empty((3, 3))
    rel = np.empty((3, 3))
    fx = np.empty(3)
    p = np.empty((2, 3))
    for f in range(n):
        for d in range(base.shape[0]):
            a_ang = theta[f, abd_col[d]]
            b_ang = theta[f, flex0_col[d]]
            ca, sa = math.cos(a_ang), math.sin(a_ang)
            cb, sb = math.cos(b_ang), math.sin(b_ang)
            # B Rz(a)
            for i in range(3):
                x, y = base[d, i, 0], base[d, i, 1]
                rz[i, 0] = x * ca + y * sa
                rz[i, 1] = -x * sa + y * ca
                rz[i, 2] = base[d, i, 2]
            # X Rz(b)
            for i in range(3):
                x, y = twist[d, i, 0], twist[d, i, 1]
                m1[i, 0] = x * cb + y * sb
                m1[i, 1] = -x * sb + y * cb
                m1[i, 2] = twist[d, i, 2]
            # rz @ m1 @ to_seg[d], written out: numba's @ on 3x3 matrices is a BLAS call and an allocation each.
            for i in range(3):
                for j in range(3):
                    br[i, j] = rz[i, 0] * m1[0, j] + rz[i, 1] * m1[1, j] + rz[i, 2] * m1[2, j]
            for i in range(3):
                for j in range(3):
                    rel[i, j] = br[i, 0] * to_seg[d, 0, j] + br[i, 1] * to_seg[d, 1, j] + br[i, 2] * to_seg[d, 2, j]
            # A = [abduction axis, flexion axis] (palm frame); pinv = (A^T A)^-1 A^T.
            ax0, ax1, ax2 = base[d, 0, 2], base[d, 1, 2], base[d, 2, 2]
            for i in range(3):
                fx[i] = rz[i, 0] * twist[d, 0, 2] + rz[i, 1] * twist[d, 1, 2] + rz[i, 2] * twist[d, 2, 2]
            g00 = ax0 * ax0 + ax1 * ax1 + ax2 * ax2
            g01 = ax0 * fx[0] + ax1 * fx[1] + ax2 * fx[2]
            g11 = fx[0] * fx[0] + fx[1] * fx[1] + fx[2] * fx[2]
            det = g00 * g11 - g01 * g01
            for i in range(3):
                ai = base[d, i, 2]
                p[0, i] = (g11 * ai - g01 * fx[i]) / det
                p[1, i] = (-g01 * ai + g00 * fx[i]) / det
            for row in range(2):
                j = abd_col[d] if row == 0 else flex0_col[d]
                acc = v[n_imu + j]
                for k in range(3):
                    on = p[row, 0] * rel[0, k] + p[row, 1] * rel[1, k] + p[row, 2] * rel[2, k]
                    acc += on * on * v[cls_first[d] + k]
                    acc += p[row, k] * p[row, k] * v[k]  # the palm's class comes first
                var[f, j] = acc
        for m in range(between.shape[0]):
            j = between[m, 0]
            var[f, j] = v[n_imu + j] + v[between[m, 1]] + v[between[m, 2]]
        for m in range(dip_var_add.shape[0]):
            j = int(dip_var_add[m, 0])
            if j >= 0:
                var[f, j] = dip_var_add[m, 2] + coupling**2 * var[f, int(dip_var_add[m, 1])]
    return var


@njit(cache=True, nogil=True)
def flexions_between(r, pairs):
    """Flexion (N, M) rad of the joints between IMU pairs (M, 2) (proximal, distal) of palm <- segment rotations
    ``r`` (N, S, 3, 3): :func:`glove.solver.geometry.flexion_between` of each pair, the four entries of
    ``P^T D`` it reads written out (numpy's stacked 3x3 products cost more than the arithmetic)."""
    n, m_pairs = r.shape[0], pairs.shape[0]
    out = np.empty((n, m_pairs))
    for f in range(n):
        for m in range(m_pairs):
            i, j = pairs[m, 0], pairs[m, 1]
            r00 = r[f, i, 0, 0] * r[f, j, 0, 0] + r[f, i, 1, 0] * r[f, j, 1, 0] + r[f, i, 2, 0] * r[f, j, 2, 0]
            r02 = r[f, i, 0, 0] * r[f, j, 0, 2] + r[f, i, 1, 0] * r[f, j, 1, 2] + r[f, i, 2, 0] * r[f, j, 2, 2]
            r20 = r[f, i, 0, 2] * r[f, j, 0, 0] + r[f, i, 1, 2] * r[f, j, 1, 0] + r[f, i, 2, 2] * r[f, j, 2, 0]
            r22 = r[f, i, 0, 2] * r[f, j, 0, 2] + r[f, i, 1, 2] * r[f, j, 1, 2] + r[f, i, 2, 2] * r[f, j, 2, 2]
            out[f, m] = math.atan2(r02 - r20, r00 + r22)
    return out
