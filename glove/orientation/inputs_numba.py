"""The input screening of :func:`glove.orientation.inputs.prepare` in one compiled pass.

``prepare`` in numpy walks the (N, S, 3) arrays some thirty times (finiteness, clipping, three norms, the
flags, the gates), which cost about as much as the filter loop itself in a batch run (6 ms of 17 ms for
3,000 frames of 12 IMUs, measured with ``bench throughput``'s recording). This does the same per sample in one
loop. It computes the same IEEE operations in the same order (the norms as ``sqrt((x0*x0 + x1*x1) + x2*x2)``,
the division by gravity last), so its results are bit for bit those of the numpy code, which stays the readable
reference (tests/glove/test_orientation_inputs.py compares the two on clean, missing, non-finite, clipped and
gated samples).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def screen_all(  # noqa: PLR0913 - one flat signature keeps the types fixed
    gyr: np.ndarray,
    acc: np.ndarray,
    mag: np.ndarray,
    limits: np.ndarray,
    bits: np.ndarray,
    gyr_out: np.ndarray,
    acc_g_out: np.ndarray,
    mag_out: np.ndarray,
    gyr_ok: np.ndarray,
    acc_ok: np.ndarray,
    mag_ok: np.ndarray,
    acc_dev_out: np.ndarray,
    mag_norm_out: np.ndarray,
    gyr_norm_out: np.ndarray,
    flags: np.ndarray,
) -> None:
    """Screen (N, S, 3) samples into the outputs (see :class:`glove.orientation.inputs.Prepared`).

    ``limits``: clip levels of gyro, acc, mag (full scale times the saturation fraction), gravity, the
    accelerometer gate, the acc and mag missing norms. ``bits``: the Status bits GYR_INVALID, GYR_SATURATED,
    ACC_INVALID, ACC_SATURATED, ACC_REJECTED, MAG_INVALID, MAG_MISSING, MAG_SATURATED.
    """
    gyr_clip, acc_clip, mag_clip = limits[0], limits[1], limits[2]
    gravity, acc_gate, acc_missing, mag_missing = limits[3], limits[4], limits[5], limits[6]
    n, s_count = gyr.shape[0], gyr.shape[1]
    for k in range(n):
        for s in range(s_count):
            f = 0
            # gyroscope
            g0, g1, g2 = gyr[k, s, 0], gyr[k, s, 1], gyr[k, s, 2]
            g_fin = math.isfinite(g0) and math.isfinite(g1) and math.isfinite(g2)
            if not g_fin:
                g0 = g1 = g2 = 0.0
                f |= bits[0]
            if abs(g0) >= gyr_clip or abs(g1) >= gyr_clip or abs(g2) >= gyr_clip:
                f |= bits[1]
            gyr_out[k, s, 0], gyr_out[k, s, 1], gyr_out[k, s, 2] = g0, g1, g2
            gyr_norm_out[k, s] = math.sqrt(g0 * g0 + g1 * g1 + g2 * g2)
            gyr_ok[k, s] = g_fin
            # accelerometer
            a0, a1, a2 = acc[k, s, 0], acc[k, s, 1], acc[k, s, 2]
            a_fin = math.isfinite(a0) and math.isfinite(a1) and math.isfinite(a2)
            if not a_fin:
                a0 = a1 = a2 = 0.0
                f |= bits[2]
            a_clipped = abs(a0) >= acc_clip or abs(a1) >= acc_clip or abs(a2) >= acc_clip
            if a_clipped:
                f |= bits[3]
            a_norm = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
            a_ok = a_fin and not a_clipped and a_norm >= acc_missing
            if a_fin and a_norm < acc_missing:
                f |= bits[2]
            a_dev = abs(a_norm - gravity)
            if a_ok and a_dev > acc_gate:
                f |= bits[4]
                a_ok = False
            acc_g_out[k, s, 0], acc_g_out[k, s, 1], acc_g_out[k, s, 2] = a0 / gravity, a1 / gravity, a2 / gravity
            acc_ok[k, s] = a_ok
            acc_dev_out[k, s] = a_dev if a_ok else 0.0
            # magnetometer
            m0, m1, m2 = mag[k, s, 0], mag[k, s, 1], mag[k, s, 2]
            m_fin = math.isfinite(m0) and math.isfinite(m1) and math.isfinite(m2)
            if not m_fin:
                m0 = m1 = m2 = 0.0
                f |= bits[5]
            m_clipped = abs(m0) >= mag_clip or abs(m1) >= mag_clip or abs(m2) >= mag_clip
            if m_clipped:
                f |= bits[7]
            m_norm = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
            m_missing = m_fin and m_norm < mag_missing
            if m_missing:
                f |= bits[6]
            m_ok = m_fin and not m_clipped and not m_missing
            mag_out[k, s, 0], mag_out[k, s, 1], mag_out[k, s, 2] = m0, m1, m2
            mag_ok[k, s] = m_ok
            mag_norm_out[k, s] = m_norm if m_ok else 0.0
            flags[k, s] = f
